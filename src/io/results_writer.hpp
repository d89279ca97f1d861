// HDF5 results file, written incrementally: one sweep point at a time, flushed after each,
// so that a run killed mid-way keeps every completed point. Layout: docs/output.md.
//
// Uses the serial HDF5 C++ API (deps.md, pitfalls 1-3); H5Cpp.h stays in the .cpp.
#pragma once

#include <memory>
#include <string>

#include "analysis/results.hpp"

namespace colibri {

class ResultsWriter {
 public:
  // Creates (truncates) `path`, writes /case (the case file's path and text, the analysis
  // name, the frame of the modes (rotating | multiblade) and COLIBRI_VERSION), creates the
  // empty /points and /sweep, and flushes.
  // Throws std::runtime_error naming `path` and HDF5's reason when the file cannot be created.
  ResultsWriter(const std::string& path, const std::string& case_path, const std::string& case_text,
                const std::string& analysis, const std::string& frame = "rotating");
  ~ResultsWriter();  // calls close(), never throws
  ResultsWriter(ResultsWriter&&) noexcept;
  ResultsWriter& operator=(ResultsWriter&&) noexcept;
  ResultsWriter(const ResultsWriter&) = delete;
  ResultsWriter& operator=(const ResultsWriter&) = delete;

  // Writes /points/NNNN for the next point number k = 0, 1, 2, ..., appends row k to every
  // /sweep dataset, then flushes the file to disk (H5Fflush). Throws std::invalid_argument when
  // the modes of `point` have inconsistent shape sizes, std::logic_error after close(), and
  // std::runtime_error naming the path on an HDF5 failure.
  void write_point(const SweepPoint& point);

  // Writes /stability (datasets omega [rad/s], becomes_unstable (1/0), tolerance [rad/s]
  // and the attribute modes, the labels joined by ';') for the boundaries of a fan plot, then
  // flushes. Throws std::logic_error after close(), std::runtime_error on an HDF5 failure.
  void write_boundaries(const std::vector<StabilityBoundary>& boundaries);

  // Flushes and closes the file. Idempotent. Throws std::runtime_error on an HDF5 failure.
  void close();

  int points_written() const;
  const std::string& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace colibri
