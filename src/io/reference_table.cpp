#include "io/reference_table.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace colibri {

std::vector<std::vector<double>> read_reference_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open reference table '" + path + "'");
  std::vector<std::vector<double>> rows;
  std::string line;
  bool header = true;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::vector<double> row;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      try {
        row.push_back(std::stod(cell));
      } catch (const std::exception&) {
        throw std::runtime_error(path + ":" + std::to_string(number) + ": not a number: '" + cell +
                                 "'");
      }
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace colibri
