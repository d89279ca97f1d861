// HDF5 time-history file of a time march (analysis "march"), written incrementally: records are
// buffered and written every `flush_every` records to extendible datasets, then the file is
// flushed (H5Fflush) and the count /history@records committed in a second flush, so that a run
// killed at any moment leaves a file holding every record up to the last flush. Beside it, an
// XDMF 3 sidecar (`run.h5` -> `run.xmf`) describes the blades as polylines moving in time, for
// ParaView's Xdmf3 readers; it is rewritten (atomically) after each flush and lists exactly the
// committed records (or fewer, if the run is killed between the two). The file is opened
// without HDF5's file lock, so h5py, ParaView and postproc/time_history.py can read it while
// the march runs. Layout and caveats: docs/output.md, "Time-history file".
//
// Uses the serial HDF5 C++ API (deps.md, pitfalls 1-3); H5Cpp.h stays in the .cpp.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "analysis/results.hpp"

namespace colibri {

class HistoryWriter {
 public:
  // Creates (truncates) `path`, writes /case (the case file's path and text, analysis "march",
  // COLIBRI_VERSION), the empty one-dimensional /history datasets and the empty XDMF sidecar,
  // and flushes. `blade_nodes[b]` lists the node indices (rows of TimeRecord::positions) of
  // blade b from root to tip; they become the XDMF polylines. Throws std::invalid_argument when
  // `flush_every` < 1, `blade_nodes` is empty, a blade has fewer than 2 nodes or a negative
  // index (before creating any file), and std::runtime_error naming the path and the reason
  // when the HDF5 file or the sidecar cannot be created.
  HistoryWriter(const std::string& path, const std::string& case_path, const std::string& case_text,
                const std::vector<std::vector<int>>& blade_nodes, int flush_every,
                const std::vector<std::string>& coordinate_labels = {});
  ~HistoryWriter();  // calls close(), never throws
  HistoryWriter(HistoryWriter&&) noexcept;
  HistoryWriter& operator=(HistoryWriter&&) noexcept;
  HistoryWriter(const HistoryWriter&) = delete;
  HistoryWriter& operator=(const HistoryWriter&) = delete;

  // Buffers `r`; every `flush_every` buffered records, calls flush(). The first record fixes
  // n_blades (rows of tip_deflection, which must equal blade_nodes.size()) and n_nodes (rows of
  // positions, which must exceed every index in blade_nodes). Throws std::invalid_argument,
  // before buffering anything, when `r` does not have the shapes n_blades x 3, n_blades x 6 and
  // n_nodes x 3 (and coordinates of one size); std::logic_error after close();
  // std::runtime_error as flush(). Coordinates go to /history/coordinates (records x
  // n_coordinates, attribute labels: coordinate_labels joined by spaces) when there are any.
  void append(const TimeRecord& r);

  // Writes the buffered records to the datasets (creating the three-dimensional ones at the
  // first record), H5Fflush, sets /history@records, H5Fflush, then rewrites the XDMF sidecar.
  // Nothing buffered: only H5Fflush. Throws std::runtime_error naming the file on an HDF5 or
  // sidecar failure (the records stay buffered if HDF5 failed), std::logic_error after close().
  // A second HDF5 handle on the file in this process must also disable file locking
  // (H5Pset_file_locking), or HDF5 refuses to open it; other processes need nothing.
  void flush();

  // Flushes and closes the file. Idempotent. Throws std::runtime_error on a failure.
  void close();

  int records_written() const;   // complete records on disk, /history@records
  int records_buffered() const;  // appended, not yet written
  const std::string& path() const;
  const std::string& xdmf_path() const;

  // The sidecar's path for an HDF5 path: a trailing ".h5" replaced by ".xmf", else ".xmf"
  // appended ("out/run.h5" -> "out/run.xmf", "out/run.hdf5" -> "out/run.hdf5.xmf").
  static std::string xdmf_path_for(const std::string& path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace colibri
