// The case file reader: YAML in, a validated CaseSpec (SI units, radians) out.
//
// Every key is checked: unknown keys (the message lists the accepted ones), wrong types,
// missing required keys, numbers out of range (NaN and inf are never accepted), the final
// 6x6 stiffness of every section (symmetric, positive definite), the span stations, the node
// spacing, and YAML syntax. Every failure is an InputError whose message names the file and
// line (1-based), the dotted key path (e.g. rotor.blade.sections[2].EA), the value found and
// what is accepted, with its unit. The keys, their types, units, ranges and defaults come from
// the case schema (io/case_schema.hpp), from which docs/case_schema.md is generated. The specs
// keep the lines of their keys (SourceLines), for checks made after reading.
#pragma once

#include <string>

#include "spec/case_spec.hpp"
#include "spec/input_error.hpp"

namespace colibri {

// Reads and validates the case file at `path`. A blade given as a file name is read from that
// file (relative to the case file's directory); errors inside it name that file, with key paths
// starting at its top-level key `blade`. Throws InputError on any bad input, including a
// missing or unreadable file.
CaseSpec read_case(const std::string& path);

// The text of a complete, valid case file in which every key appears (alternatives commented
// out) with its default, unit, accepted range and meaning, generated from the case schema.
// Printed by `colibri template`.
std::string case_template();

}  // namespace colibri
