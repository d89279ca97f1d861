#include "io/hdf5_util.hpp"

#include <algorithm>

namespace colibri::hdf5 {

namespace {

herr_t innermost_error(unsigned n, const H5E_error2_t* err, void* client) {
  if (n == 0 && err->desc != nullptr) *static_cast<std::string*>(client) = err->desc;
  return 0;
}

}  // namespace

std::string describe(const H5::Exception& e) {
  std::string desc;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, innermost_error, &desc);
  const std::string key = "error message = '";
  const std::size_t start = desc.find(key);
  if (start != std::string::npos) {
    const std::size_t end = desc.find('\'', start + key.size());
    const std::size_t len = end == std::string::npos ? end : end - start - key.size();
    desc = desc.substr(start + key.size(), len);
  }
  std::replace(desc.begin(), desc.end(), '\n', ' ');
  const std::string call = e.getDetailMsg();
  if (desc.empty()) return call;
  return desc + " (" + call + ")";
}

H5::StrType vlen_string() {
  H5::StrType t(H5::PredType::C_S1, H5T_VARIABLE);
  t.setCset(H5T_CSET_UTF8);
  return t;
}

void write_attr(H5::H5Object& obj, const std::string& name, double value) {
  H5::Attribute a = obj.createAttribute(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace());
  a.write(H5::PredType::NATIVE_DOUBLE, &value);
}

void write_attr(H5::H5Object& obj, const std::string& name, int value) {
  H5::Attribute a = obj.createAttribute(name, H5::PredType::NATIVE_INT, H5::DataSpace());
  a.write(H5::PredType::NATIVE_INT, &value);
}

void write_attr(H5::H5Object& obj, const std::string& name, const std::string& value) {
  H5::StrType t = vlen_string();
  H5::Attribute a = obj.createAttribute(name, t, H5::DataSpace());
  a.write(t, value);
}

H5::DSetMemXferPropList string_transfer() {
  H5::DSetMemXferPropList p;
  p.setBuffer(4096, nullptr, nullptr);
  return p;
}

void write_string(H5::Group& g, const std::string& name, const std::string& value) {
  H5::StrType t = vlen_string();
  H5::DataSet d = g.createDataSet(name, t, H5::DataSpace());
  d.write(value, t, H5::DataSpace::ALL, H5::DataSpace::ALL, string_transfer());
}

}  // namespace colibri::hdf5
