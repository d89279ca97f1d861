// Human-readable and JSON summaries of the results (layout: docs/output.md).
// Only nlohmann's forward declarations here; include <nlohmann/json.hpp> to use summary_json().
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>

#include "analysis/results.hpp"

namespace colibri {

// Terminal table: a header with the case and analysis, then one block per point with the
// rotor speed, the equilibrium status and one row per mode (index, frequency in rad/s and Hz,
// damping ratio, label, displacement shares flap/lag/torsion/axial).
std::string summary_table(const Results& r);

// {"case", "analysis", "colibri_version", "points": [{"omega", "converged", ..., "modes": [...]}]}.
// Non-finite numbers (a NaN damping ratio of a zero-frequency mode) become null.
nlohmann::json summary_json(const Results& r);

// summary_json(r) serialized with a 2-space indent and a final newline.
std::string summary_json_text(const Results& r);

// Writes summary_json_text(r) to `path.tmp`, then renames it to `path`, so a reader never sees
// a half-written file. Throws std::runtime_error naming the path and the reason on failure.
void write_summary_json(const Results& r, const std::string& path);

}  // namespace colibri
