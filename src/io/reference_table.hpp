// Reference tables (../shared/benchmarks/ format): '#' comment lines, one header row, then
// comma-separated numbers. Used by tests and benchmarks to compare against published data.
#pragma once

#include <string>
#include <vector>

namespace colibri {

// Rows of numbers; throws std::runtime_error naming the file and line on a bad cell.
std::vector<std::vector<double>> read_reference_table(const std::string& path);

}  // namespace colibri
