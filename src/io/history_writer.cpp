#include "io/history_writer.hpp"

#include <H5Cpp.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <limits>
#include <stdexcept>

#include "io/hdf5_util.hpp"

namespace colibri {

namespace {

using hdf5::describe;
using hdf5::write_attr;
using hdf5::write_string;

constexpr hsize_t kChunkRecords = 64;        // records per chunk ...
constexpr hsize_t kChunkBytes = 256 * 1024;  // ... fewer when a chunk would exceed this
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string count_of(const Eigen::MatrixXd& m) {
  return std::to_string(m.rows()) + " x " + std::to_string(m.cols());
}

// An empty dataset (0, inner...) extendible without limit in its first dimension. Not
// compressed: an uncompressed chunk keeps its place in the file when a later flush rewrites
// it with more records, so the bytes of records already on disk are only ever rewritten with
// the same values.
H5::DataSet create_records(H5::Group& g, const std::string& name, const H5::PredType& type,
                           const std::vector<hsize_t>& inner, const std::string& units) {
  const int rank = 1 + static_cast<int>(inner.size());
  std::vector<hsize_t> dims{0}, maxdims{H5S_UNLIMITED}, chunk{kChunkRecords};
  hsize_t record_bytes = type.getSize();
  for (hsize_t n : inner) {
    dims.push_back(n);
    maxdims.push_back(n);
    chunk.push_back(n);
    record_bytes *= n;
  }
  chunk[0] = std::clamp<hsize_t>(kChunkBytes / record_bytes, 1, kChunkRecords);
  H5::DataSpace space(rank, dims.data(), maxdims.data());
  H5::DSetCreatPropList props;
  props.setChunk(rank, chunk.data());
  if (type.getClass() == H5T_FLOAT) props.setFillValue(type, &kNaN);
  H5::DataSet d = g.createDataSet(name, type, space, props);
  write_attr(d, "units", units);
  return d;
}

// Grows `d` to `row0 + rows` records and writes `data` (rows x inner..., C order) there.
void write_records(H5::DataSet& d, const H5::PredType& type, hsize_t row0, hsize_t rows,
                   const void* data) {
  H5::DataSpace old_space = d.getSpace();
  const int rank = old_space.getSimpleExtentNdims();
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  old_space.getSimpleExtentDims(dims.data());
  std::vector<hsize_t> start(dims.size(), 0), count = dims;
  dims[0] = row0 + rows;
  d.extend(dims.data());
  start[0] = row0;
  count[0] = rows;
  H5::DataSpace file_space = d.getSpace();
  file_space.selectHyperslab(H5S_SELECT_SET, count.data(), start.data());
  H5::DataSpace mem_space(rank, count.data());
  d.write(data, type, mem_space, file_space);
}

// The shortest of %.15g, %.16g, %.17g that reads back to `x` (0.005, not 0.0050000000000000001).
std::string shortest_text(double x) {
  char text[32];
  for (int digits = 15; digits < 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, x);
    if (std::strtod(text, nullptr) == x) return text;
  }
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// The XDMF topology of the blades: one polyline per blade when all blades have the same
// number of nodes (XDMF's Polyline needs one NodesPerElement), else one 2-node polyline per
// segment between consecutive nodes, which draws the same lines.
std::string polyline_topology(const std::vector<std::vector<int>>& blade_nodes) {
  const std::size_t per_blade = blade_nodes[0].size();
  bool uniform = true;
  for (const std::vector<int>& b : blade_nodes) uniform = uniform && b.size() == per_blade;
  std::string ids;
  std::size_t elements = 0, per_element = 0;
  for (const std::vector<int>& b : blade_nodes) {
    if (uniform) {
      for (int i : b) ids += (ids.empty() ? "" : " ") + std::to_string(i);
      ++elements;
    } else {
      for (std::size_t i = 0; i + 1 < b.size(); ++i) {
        ids += (ids.empty() ? "" : " ") + std::to_string(b[i]) + " " + std::to_string(b[i + 1]);
        ++elements;
      }
    }
  }
  per_element = uniform ? per_blade : 2;
  const std::string n = std::to_string(elements), k = std::to_string(per_element);
  return "        <Topology TopologyType=\"Polyline\" NumberOfElements=\"" + n +
         "\" NodesPerElement=\"" + k + "\">\n          <DataItem Dimensions=\"" + n + " " + k +
         "\" NumberType=\"Int\" Format=\"XML\">" + ids + "</DataItem>\n        </Topology>\n";
}

}  // namespace

struct HistoryWriter::Impl {
  std::string path, xmf_path, h5_name;  // h5_name: file name only, as the sidecar refers to it
  std::vector<std::vector<int>> blade_nodes;
  std::string topology;  // XDMF <Topology> element, the same for every record
  int flush_every = 1;
  H5::H5File file;
  bool open = false;
  int written = 0;
  int buffered = 0;

  // Fixed by the first record; -1 before it.
  Eigen::Index n_blades = -1, n_nodes = -1, n_coords = -1;
  std::vector<std::string> coord_labels;

  // Buffers for flush_every records, C order, allocated at the first record (no allocation
  // per append afterwards).
  std::vector<double> time, omega, azimuth, thrust, power, inflow, tip, loads, positions, coords;
  std::vector<int> newton, factorizations, substeps;
  std::string xdmf_grids;  // the sidecar's <Grid> of every record on disk

  H5::Group history;
  H5::DataSet d_time, d_omega, d_azimuth, d_newton, d_factorizations, d_substeps;
  H5::DataSet d_thrust, d_power, d_inflow;  // rotor aerodynamics (0 without)
  H5::DataSet d_tip, d_loads, d_positions, d_coords;
  bool have_3d = false;  // the (n, *, *) datasets exist

  void check_shapes(const TimeRecord& r) const;
  void write_buffered();
  void add_xdmf_grids();
  void write_xdmf() const;
};

std::string HistoryWriter::xdmf_path_for(const std::string& path) {
  const std::string ext = ".h5";
  if (path.size() > ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0) {
    return path.substr(0, path.size() - ext.size()) + ".xmf";
  }
  return path + ".xmf";
}

HistoryWriter::HistoryWriter(const std::string& path, const std::string& case_path,
                             const std::string& case_text,
                             const std::vector<std::vector<int>>& blade_nodes, int flush_every,
                             const std::vector<std::string>& coordinate_labels)
    : impl_(std::make_unique<Impl>()) {
  const std::string where = "time-history file '" + path + "': ";
  if (flush_every < 1) {
    throw std::invalid_argument(where + "flush_every must be >= 1, got " +
                                std::to_string(flush_every));
  }
  if (blade_nodes.empty()) throw std::invalid_argument(where + "blade_nodes is empty");
  for (std::size_t b = 0; b < blade_nodes.size(); ++b) {
    const std::vector<int>& nodes = blade_nodes[b];
    if (nodes.size() < 2) {
      throw std::invalid_argument(where + "blade " + std::to_string(b) + " has " +
                                  std::to_string(nodes.size()) + " node(s), expected >= 2");
    }
    for (int i : nodes) {
      if (i < 0) {
        throw std::invalid_argument(where + "blade " + std::to_string(b) +
                                    " has the negative node index " + std::to_string(i));
      }
    }
  }

  Impl& m = *impl_;
  m.path = path;
  m.xmf_path = xdmf_path_for(path);
  const std::size_t slash = path.find_last_of('/');
  m.h5_name = slash == std::string::npos ? path : path.substr(slash + 1);
  m.blade_nodes = blade_nodes;
  m.coord_labels = coordinate_labels;
  m.topology = polyline_topology(blade_nodes);
  m.flush_every = flush_every;

  H5::Exception::dontPrint();
  // No file lock: HDF5 1.10 otherwise holds an exclusive lock while the file is open, and
  // h5py, ParaView or postproc/time_history.py could not read the history of a running march.
  // Made before the try block: closing it (an HDF5 call) would clear the error stack that
  // describe() reads.
  H5::FileAccPropList access;
#if H5_VERSION_GE(1, 10, 7)
  H5Pset_file_locking(access.getId(), false, true);
#endif
  try {
    m.file = H5::H5File(path, H5F_ACC_TRUNC, H5::FileCreatPropList::DEFAULT, access);
    m.open = true;
    H5::Group root = m.file.openGroup("/");
    write_attr(root, "format", std::string("colibri-history"));
    write_attr(root, "format_version", 1);

    H5::Group c = m.file.createGroup("/case");
    write_string(c, "path", case_path);
    write_string(c, "text", case_text);
    write_attr(c, "analysis", std::string("march"));
    write_attr(c, "colibri_version", std::string(COLIBRI_VERSION));

    m.history = m.file.createGroup("/history");
    write_attr(m.history, "records", 0);
    const H5::PredType& dbl = H5::PredType::NATIVE_DOUBLE;
    const H5::PredType& integer = H5::PredType::NATIVE_INT;
    m.d_time = create_records(m.history, "time", dbl, {}, "s");
    m.d_omega = create_records(m.history, "omega", dbl, {}, "rad/s");
    m.d_azimuth = create_records(m.history, "azimuth", dbl, {}, "rad");
    m.d_newton = create_records(m.history, "newton_iterations", integer, {}, "-");
    m.d_factorizations = create_records(m.history, "factorizations", integer, {}, "-");
    m.d_substeps = create_records(m.history, "substeps", integer, {}, "-");
    m.d_thrust = create_records(m.history, "thrust", dbl, {}, "N");
    m.d_power = create_records(m.history, "power", dbl, {}, "W");
    m.d_inflow = create_records(m.history, "inflow", dbl, {}, "m/s");
    m.file.flush(H5F_SCOPE_GLOBAL);
  } catch (const H5::Exception& e) {
    throw std::runtime_error("cannot create " + where + describe(e));
  }
  m.write_xdmf();
}

HistoryWriter::~HistoryWriter() {
  try {
    close();
  } catch (...) {
    // A destructor must not throw; call close() explicitly to see the error.
  }
}

HistoryWriter::HistoryWriter(HistoryWriter&&) noexcept = default;
HistoryWriter& HistoryWriter::operator=(HistoryWriter&& other) noexcept {
  if (this != &other) {
    try {
      close();
    } catch (...) {
    }
    impl_ = std::move(other.impl_);
  }
  return *this;
}

int HistoryWriter::records_written() const { return impl_ ? impl_->written : 0; }
int HistoryWriter::records_buffered() const { return impl_ ? impl_->buffered : 0; }

const std::string& HistoryWriter::path() const {
  static const std::string none;
  return impl_ ? impl_->path : none;
}

const std::string& HistoryWriter::xdmf_path() const {
  static const std::string none;
  return impl_ ? impl_->xmf_path : none;
}

void HistoryWriter::Impl::check_shapes(const TimeRecord& r) const {
  const Eigen::Index blades = n_blades >= 0 ? n_blades : r.tip_deflection.rows();
  const Eigen::Index nodes = n_nodes >= 0 ? n_nodes : r.positions.rows();
  const bool ok = r.tip_deflection.rows() == blades && r.tip_deflection.cols() == 3 &&
                  r.root_loads.rows() == blades && r.root_loads.cols() == 6 &&
                  r.positions.rows() == nodes && r.positions.cols() == 3 &&
                  (n_coords < 0 || r.coordinates.size() == n_coords);
  if (ok && n_blades >= 0) return;  // every record but the first: no string built, no allocation
  const std::string where = "time-history file '" + path + "', record " +
                            std::to_string(written + buffered) + " (t = " + std::to_string(r.time) +
                            " s): ";
  if (!ok) {
    const std::string expected =
        n_blades >= 0 ? "the shapes of the first record, " : "consistent shapes, ";
    throw std::invalid_argument(where + "expected " + expected +
                                "tip_deflection n_blades x 3, root_loads n_blades x 6, "
                                "positions n_nodes x 3 with n_blades = " +
                                std::to_string(blades) + ", n_nodes = " + std::to_string(nodes) +
                                "; got tip_deflection " + count_of(r.tip_deflection) +
                                ", root_loads " + count_of(r.root_loads) + ", positions " +
                                count_of(r.positions));
  }
  // The first record: check it against the blades given to the constructor.
  if (static_cast<std::size_t>(blades) != blade_nodes.size()) {
    throw std::invalid_argument(where + "the record has " + std::to_string(blades) +
                                " blade(s), blade_nodes " + std::to_string(blade_nodes.size()));
  }
  for (std::size_t b = 0; b < blade_nodes.size(); ++b) {
    for (int i : blade_nodes[b]) {
      if (i >= nodes) {
        throw std::invalid_argument(where + "blade " + std::to_string(b) + " lists node " +
                                    std::to_string(i) + ", but positions has " +
                                    std::to_string(nodes) + " rows");
      }
    }
  }
}

void HistoryWriter::append(const TimeRecord& r) {
  if (!impl_ || !impl_->open) throw std::logic_error("HistoryWriter::append after close()");
  Impl& m = *impl_;
  m.check_shapes(r);
  if (m.n_blades < 0) {
    m.n_blades = r.tip_deflection.rows();
    m.n_nodes = r.positions.rows();
    const auto n = static_cast<std::size_t>(m.flush_every);
    const auto blades = static_cast<std::size_t>(m.n_blades);
    const auto nodes = static_cast<std::size_t>(m.n_nodes);
    for (std::vector<double>* v : {&m.time, &m.omega, &m.azimuth, &m.thrust, &m.power, &m.inflow})
      v->resize(n);
    for (std::vector<int>* v : {&m.newton, &m.factorizations, &m.substeps}) v->resize(n);
    m.tip.resize(n * blades * 3);
    m.loads.resize(n * blades * 6);
    m.positions.resize(n * nodes * 3);
    m.n_coords = r.coordinates.size();
    m.coords.resize(n * static_cast<std::size_t>(m.n_coords));
  }
  const auto k = static_cast<std::size_t>(m.buffered);
  m.time[k] = r.time;
  m.omega[k] = r.omega;
  m.azimuth[k] = r.azimuth;
  m.thrust[k] = r.thrust;
  m.power[k] = r.power;
  m.inflow[k] = r.inflow;
  m.newton[k] = r.newton_iterations;
  m.factorizations[k] = r.factorizations;
  m.substeps[k] = r.substeps;
  // C order: record, row, column.
  double* tip = m.tip.data() + k * static_cast<std::size_t>(m.n_blades * 3);
  double* loads = m.loads.data() + k * static_cast<std::size_t>(m.n_blades * 6);
  double* pos = m.positions.data() + k * static_cast<std::size_t>(m.n_nodes * 3);
  for (Eigen::Index b = 0; b < m.n_blades; ++b) {
    for (Eigen::Index j = 0; j < 3; ++j) *tip++ = r.tip_deflection(b, j);
    for (Eigen::Index j = 0; j < 6; ++j) *loads++ = r.root_loads(b, j);
  }
  for (Eigen::Index i = 0; i < m.n_nodes; ++i) {
    for (Eigen::Index j = 0; j < 3; ++j) *pos++ = r.positions(i, j);
  }
  double* q = m.coords.data() + k * static_cast<std::size_t>(m.n_coords);
  for (Eigen::Index i = 0; i < m.n_coords; ++i) *q++ = r.coordinates[i];
  ++m.buffered;
  if (m.buffered == m.flush_every) flush();
}

void HistoryWriter::Impl::write_buffered() {
  const H5::PredType& dbl = H5::PredType::NATIVE_DOUBLE;
  const H5::PredType& integer = H5::PredType::NATIVE_INT;
  if (!have_3d) {
    const auto blades = static_cast<hsize_t>(n_blades);
    const auto nodes = static_cast<hsize_t>(n_nodes);
    d_tip = create_records(history, "tip_deflection", dbl, {blades, 3}, "m");
    d_loads = create_records(history, "root_loads", dbl, {blades, 6}, "N, N m");
    d_positions = create_records(history, "positions", dbl, {nodes, 3}, "m");
    if (n_coords > 0) {
      d_coords = create_records(history, "coordinates", dbl, {static_cast<hsize_t>(n_coords)},
                                "rad, m or m/s (see labels)");
      std::string labels;
      for (const std::string& l : coord_labels) labels += (labels.empty() ? "" : " ") + l;
      write_attr(d_coords, "labels", labels);
    }
    have_3d = true;
  }
  const auto row0 = static_cast<hsize_t>(written);
  const auto rows = static_cast<hsize_t>(buffered);
  write_records(d_time, dbl, row0, rows, time.data());
  write_records(d_omega, dbl, row0, rows, omega.data());
  write_records(d_azimuth, dbl, row0, rows, azimuth.data());
  write_records(d_thrust, dbl, row0, rows, thrust.data());
  write_records(d_power, dbl, row0, rows, power.data());
  write_records(d_inflow, dbl, row0, rows, inflow.data());
  write_records(d_newton, integer, row0, rows, newton.data());
  write_records(d_factorizations, integer, row0, rows, factorizations.data());
  write_records(d_substeps, integer, row0, rows, substeps.data());
  write_records(d_tip, dbl, row0, rows, tip.data());
  write_records(d_loads, dbl, row0, rows, loads.data());
  write_records(d_positions, dbl, row0, rows, positions.data());
  if (n_coords > 0) write_records(d_coords, dbl, row0, rows, coords.data());
  file.flush(H5F_SCOPE_GLOBAL);
  // The commit: /history@records changes only once the records are on disk, in a second flush
  // that rewrites one small object header in place. A run killed during the first flush may
  // leave longer datasets (rows that are partly written or still the NaN fill value), but
  // @records still counts the complete ones.
  const int records = written + buffered;
  history.openAttribute("records").write(integer, &records);
  file.flush(H5F_SCOPE_GLOBAL);
}

void HistoryWriter::flush() {
  if (!impl_ || !impl_->open) throw std::logic_error("HistoryWriter::flush after close()");
  Impl& m = *impl_;
  try {
    if (m.buffered == 0) {
      m.file.flush(H5F_SCOPE_GLOBAL);
      return;
    }
    m.write_buffered();
  } catch (const H5::Exception& e) {
    throw std::runtime_error("cannot write records " + std::to_string(m.written) + " to " +
                             std::to_string(m.written + m.buffered - 1) +
                             " to time-history file '" + m.path + "': " + describe(e));
  }
  m.add_xdmf_grids();
  m.written += m.buffered;
  m.buffered = 0;
  // After H5Fflush: the sidecar never lists a record that is not on disk yet.
  m.write_xdmf();
}

// Appends the <Grid> of each buffered record (records written .. written + buffered - 1, just
// flushed) to xdmf_grids. Its geometry is the slab (k, all nodes, xyz) of /history/positions,
// in XDMF 3's heavy-data syntax "file:dataset|start:stride:count:dataspace dimensions". (The
// ItemType="HyperSlab" DataItem of XDMF 2 is not read by ParaView's Xdmf3 readers: checked with
// ParaView 5.11, the points come out empty.) The dataspace given is the k + 1 records that are
// on disk whenever this Grid is, so the text of a Grid never changes once written.
void HistoryWriter::Impl::add_xdmf_grids() {
  const std::string nodes = std::to_string(n_nodes);
  const std::string heavy = xml_escape(h5_name) + ":/history/positions|";
  for (int i = 0; i < buffered; ++i) {
    const std::string k = std::to_string(written + i);
    const std::string k1 = std::to_string(written + i + 1);
    xdmf_grids += "      <Grid Name=\"record " + k +
                  "\" GridType=\"Uniform\">\n"
                  "        <Time Value=\"" +
                  shortest_text(time[static_cast<std::size_t>(i)]) + "\"/>\n" + topology +
                  "        <Geometry GeometryType=\"XYZ\">\n"
                  "          <DataItem Dimensions=\"1 " +
                  nodes + " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" + heavy + k +
                  " 0 0:1 1 1:1 " + nodes + " 3:" + k1 + " " + nodes +
                  " 3</DataItem>\n"
                  "        </Geometry>\n"
                  "      </Grid>\n";
  }
}

// Writes the whole sidecar to `xmf_path.tmp`, then renames it over `xmf_path`, so a reader (or
// a run killed here) sees either the previous complete sidecar or the new one, never a part.
void HistoryWriter::Impl::write_xdmf() const {
  const std::string head =
      "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
      "<!-- colibri time history: the blades as polylines, one Grid per record on disk; heavy "
      "data in " +
      xml_escape(h5_name) +
      " (docs/output.md) -->\n"
      "<Xdmf Version=\"3.0\">\n"
      "  <Domain>\n"
      "    <Grid Name=\"blades\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  const std::string tail =
      "    </Grid>\n"
      "  </Domain>\n"
      "</Xdmf>\n";

  const std::string tmp = xmf_path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) {
    throw std::runtime_error("cannot write XDMF file '" + tmp + "': " + std::strerror(errno));
  }
  bool wrote = true;
  for (const std::string* part : {&head, &xdmf_grids, &tail}) {
    wrote = wrote && std::fwrite(part->data(), 1, part->size(), f) == part->size();
  }
  const int write_errno = errno;
  if (std::fclose(f) != 0 || !wrote) {
    const int err = wrote ? errno : write_errno;
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write XDMF file '" + tmp + "': " + std::strerror(err));
  }
  if (std::rename(tmp.c_str(), xmf_path.c_str()) != 0) {
    const int err = errno;
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot rename '" + tmp + "' to XDMF file '" + xmf_path +
                             "': " + std::strerror(err));
  }
}

void HistoryWriter::close() {
  if (!impl_ || !impl_->open) return;
  Impl& m = *impl_;
  std::exception_ptr error;
  try {
    flush();
  } catch (...) {
    error = std::current_exception();
  }
  m.open = false;  // even if closing fails: a second close() must not retry
  try {
    for (H5::DataSet* d :
         {&m.d_time, &m.d_omega, &m.d_azimuth, &m.d_newton, &m.d_factorizations, &m.d_substeps,
          &m.d_thrust, &m.d_power, &m.d_inflow, &m.d_tip, &m.d_loads, &m.d_positions}) {
      d->close();
    }
    m.history.close();
    m.file.close();
  } catch (const H5::Exception& e) {
    if (!error) {
      error = std::make_exception_ptr(
          std::runtime_error("cannot close time-history file '" + m.path + "': " + describe(e)));
    }
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace colibri
