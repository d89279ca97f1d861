// Small helpers shared by the HDF5 writers (results_writer, history_writer): error text and
// scalar attributes and strings. Internal header: include it from .cpp files only, so that
// H5Cpp.h stays out of the public headers (deps.md, pitfalls 1-3).
#pragma once

#include <H5Cpp.h>

#include <string>

namespace colibri::hdf5 {

// The reason for an HDF5 failure, from the innermost entry of HDF5's error stack (call it in
// the catch block, before any other HDF5 call clears the stack): the system's message when
// there is one ("No such file or directory"), else HDF5's own description, followed by the
// failing call that the C++ exception names.
std::string describe(const H5::Exception& e);

// Variable-length UTF-8 string type.
H5::StrType vlen_string();

// The transfer settings of a string dataset write: HDF5 converts variable-length strings
// through a type-conversion buffer, by default 1 MiB allocated and zeroed at every write
// (about 1 ms each, most of a small results file's writing time); a few strings need a
// few bytes of it, so 4 KiB (HDF5 converts larger data in pieces).
H5::DSetMemXferPropList string_transfer();

// Scalar attributes.
void write_attr(H5::H5Object& obj, const std::string& name, double value);
void write_attr(H5::H5Object& obj, const std::string& name, int value);
void write_attr(H5::H5Object& obj, const std::string& name, const std::string& value);

// A scalar variable-length string dataset.
void write_string(H5::Group& g, const std::string& name, const std::string& value);

}  // namespace colibri::hdf5
