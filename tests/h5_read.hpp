// Small readers for the HDF5 writer tests (H5 C++ API).
#pragma once

#include <H5Cpp.h>

#include <string>

namespace colibri::test {

inline std::string read_string_attr(const H5::H5Object& o, const std::string& name) {
  H5::Attribute a = o.openAttribute(name);
  std::string s;
  a.read(a.getStrType(), s);
  return s;
}

inline std::string read_string(const H5::Group& g, const std::string& name) {
  H5::DataSet d = g.openDataSet(name);
  std::string s;
  d.read(s, d.getStrType());
  return s;
}

}  // namespace colibri::test
