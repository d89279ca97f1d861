// libFuzzer target for the C81 airfoil-table reader (aero/c81.hpp), read from memory.
//
// Any input must give a C81Data or an InputError; anything else (a crash, another exception, a
// sanitizer report, a hang or a huge allocation) is a finding. An accepted table must also
// survive the writer: parse_c81(write_c81(d)) == d, the contract stated in c81.hpp. The one
// table write_c81 refuses by contract is one whose title holds a '\r' (the reader drops only
// a line's trailing '\r').
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "aero/c81.hpp"
#include "spec/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using colibri::C81Data;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  C81Data table;
  try {
    table = colibri::parse_c81(in, "fuzz.c81");
  } catch (const colibri::InputError&) {
    return 0;
  }
  std::ostringstream out;
  try {
    colibri::write_c81(table, out);
  } catch (const std::invalid_argument& e) {
    if (table.title.find('\r') != std::string::npos) return 0;
    std::cerr << "write_c81 refused a table parse_c81 accepted: " << e.what() << "\n";
    std::abort();
  }
  std::istringstream again(out.str());
  if (colibri::parse_c81(again, "fuzz_written.c81") != table) {
    std::cerr << "parse_c81(write_c81(d)) != d; written:\n" << out.str();
    std::abort();
  }
  return 0;
}
