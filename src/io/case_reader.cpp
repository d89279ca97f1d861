// Case reader: each map of the case is read through a MapReader, which knows its file, its
// line and its dotted key path, rejects unknown and duplicate keys on construction, and reads
// each value with its type, range and unit. Values are converted to SI and radians here only.
#include "io/case_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cassert>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

#include "spec/sweep_parameter.hpp"
#include "structure/section_law.hpp"

namespace colibri {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDegree = 3.14159265358979323846 / 180.0;  // [rad/deg]
constexpr int kNoLimit = std::numeric_limits<int>::max();
constexpr int kMaxElements = 10000;
constexpr int kMaxModes = 500;
constexpr int kMaxSweepPoints = 100000;
constexpr double kStationTolerance = 1e-9;  // relative to the blade length
constexpr double kMinNodeSpacing = 1e-9;    // [m]

const std::vector<std::string> kCaseKeys = {"title", "analysis", "omega",       "sweep",
                                            "rotor", "loads",    "equilibrium", "eigen",
                                            "speed", "march",    "output",      "aerodynamics"};
const std::vector<std::string> kAeroKeys = {"inflow", "tip_loss", "stations",      "root_cutout",
                                            "air",    "flight",   "linear_inflow", "sections"};
const std::vector<std::string> kAirKeys = {"density", "speed_of_sound", "altitude"};
const std::vector<std::string> kFlightKeys = {"climb_velocity", "forward_velocity",
                                              "shaft_tilt_deg"};
const std::vector<std::string> kLinearInflowKeys = {"kx", "ky"};
const std::vector<std::string> kAeroSectionKeys = {"r", "chord", "ac_offset", "airfoil"};
const std::vector<std::string> kSpeedKeys = {"profile", "omega", "time"};
const std::vector<std::string> kMarchKeys = {"t_end",       "dt",        "rho_inf", "start",
                                             "output_every", "flush_every", "tolerance", "initial"};
const std::vector<std::string> kInitialKeys = {"coordinate", "value"};
const std::vector<std::string> kHistoryKeys = {"type", "frequency", "phase_deg", "t_on", "t_off"};
const std::vector<std::string> kSweepKeys = {"omega", "omega_range"};
const std::vector<std::string> kCollectiveSweepKeys = {"collective_deg", "collective_deg_range"};
const std::vector<std::string> kRangeKeys = {"from", "to", "points"};
const std::vector<std::string> kParameterSweepKeys = {"parameter", "values", "range"};
const std::vector<std::string> kRotorKeys = {
    "blades", "hub_radius",  "precone_deg", "collective_deg",
    "blade",  "rigid_blade", "hub",         "blade_changes", "cyclic_cos_deg", "cyclic_sin_deg"};
const std::vector<std::string> kRigidBladeKeys = {
    "hinge",  "hinge_offset", "length",           "mass",
    "first_moment", "second_moment", "spring", "damper",
    "damper_law",   "damper_knee_rate", "damper_post_knee"};
const std::vector<std::string> kBladeChangeKeys = {"blade", "hinge", "damper", "spring"};
const std::vector<std::string> kHubKeys = {"mass",         "stiffness",      "damping",
                                           "tilt_inertia", "tilt_stiffness", "tilt_damping",
                                           "centre_below_hub"};
const std::vector<std::string> kBladeKeys = {"length",        "elements", "root",
                                             "curvature_flap", "curvature_lag", "sections",
                                             "hinges",        "kink",     "masses"};
const std::vector<std::string> kMassKeys = {"station", "mass", "offset", "inertia"};
const std::vector<std::string> kKinkKeys = {"station", "sweep_deg", "droop_deg"};
const std::vector<std::string> kHingeKeys = {
    "type",       "station",          "spring",           "spring_law",
    "spring_knee_deg", "spring_post_knee", "damper",      "damper_law",
    "damper_knee_rate", "damper_post_knee", "control"};
const std::vector<std::string> kEngineeringKeys = {
    "EA", "GA_lag", "GA_flap", "GJ", "EI_flap", "EI_lag", "elastic_axis", "shear_centre"};
const std::vector<std::string> kSectionKeys = {
    "r",        "EA",     "GA_lag",       "GA_flap",      "GJ",
    "EI_flap",  "EI_lag", "elastic_axis", "shear_centre", "stiffness_matrix",
    "mass",     "cg",     "inertia_flap", "inertia_lag",  "inertia_polar",
    "twist_deg"};
const std::vector<std::string> kLoadKeys = {"r", "force", "moment", "history"};
const std::vector<std::string> kEquilibriumKeys = {"steps", "max_steps", "tolerance",
                                                   "max_iterations"};
const std::vector<std::string> kEigenKeys = {"modes", "target", "frame", "neutral_damping_ratio"};
const std::vector<std::string> kOutputKeys = {"file"};
const std::vector<std::string> kBladeFileKeys = {"blade"};

std::string format(double x) {
  std::ostringstream s;
  s.precision(12);
  s << x;
  return s.str();
}

std::string join(const std::vector<std::string>& words, const std::string& separator) {
  std::string s;
  for (std::size_t i = 0; i < words.size(); ++i) s += (i > 0 ? separator : "") + words[i];
  return s;
}

std::string map_with_keys(const std::vector<std::string>& keys) {
  return "a map with keys: " + join(keys, ", ");
}

// Accepted interval of a number; infinite bounds are absent.
struct Range {
  double lo = -kInf;
  double hi = kInf;
  bool lo_open = false;
  bool hi_open = false;

  bool contains(double x) const {
    return (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
  }
  std::string text() const {
    const bool has_lo = lo > -kInf;
    const bool has_hi = hi < kInf;
    if (has_lo && has_hi) {
      return std::string("in ") + (lo_open ? "(" : "[") + format(lo) + ", " + format(hi) +
             (hi_open ? ")" : "]");
    }
    if (has_lo) return (lo_open ? "> " : ">= ") + format(lo);
    if (has_hi) return (hi_open ? "< " : "<= ") + format(hi);
    return "";
  }
};

Range finite() { return {}; }
Range positive() { return {0.0, kInf, true, false}; }
Range non_negative() { return {0.0, kInf, false, false}; }
Range closed(double lo, double hi) { return {lo, hi, false, false}; }
Range above(double lo) { return {lo, kInf, true, false}; }

std::string expected_number(const Range& range, const std::string& unit) {
  std::string s = "a finite number";
  const std::string interval = range.text();
  if (!interval.empty()) s += " " + interval;
  if (!unit.empty()) s += " [" + unit + "]";
  return s;
}

std::string expected_integer(int lo, int hi) {
  if (hi == kNoLimit) return "an integer >= " + std::to_string(lo);
  return "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

std::string expected_numbers(int n, const Range& range, const std::string& unit) {
  return "a list of " + std::to_string(n) + " numbers, each " + expected_number(range, unit);
}

// yaml-cpp marks are 0-based; a node without a mark (an empty document) is put on line 1.
int line_of(const YAML::Node& node) {
  const int line = node.Mark().line;
  return line >= 0 ? line + 1 : 1;
}

std::string location(const std::string& file, int line) {
  return file + ":" + std::to_string(line);
}

std::string found(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      // A quoted scalar carries the non-specific tag "!": it is text, never a number.
      return node.Tag() == "!" ? "the quoted text \"" + node.Scalar() + "\""
                               : "'" + node.Scalar() + "'";
    case YAML::NodeType::Sequence:
      return "a list of " + std::to_string(node.size()) +
             (node.size() == 1 ? " entry" : " entries");
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Null:
      return "an empty value";
    default:
      return "nothing";
  }
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above_left = diagonal;
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, above_left + (a[i - 1] != b[j - 1])});
    }
  }
  return row[b.size()];
}

// " (did you mean 'x'?)" for the accepted keys closest to a misspelt one, or "".
std::string suggestion(const std::string& key, const std::vector<std::string>& accepted) {
  std::size_t best = 3;  // suggest only within two edits
  std::vector<std::string> closest;
  for (const std::string& candidate : accepted) {
    const std::size_t d = edit_distance(lower(key), lower(candidate));
    if (d < best) {
      best = d;
      closest.clear();
    }
    if (d == best) closest.push_back("'" + candidate + "'");
  }
  return closest.empty() ? "" : " (did you mean " + join(closest, " or ") + "?)";
}

// One value of the case: its node, file, line and dotted key path.
struct Value {
  YAML::Node node;
  std::string file;
  std::string path;
  int line = 1;

  std::string where() const { return location(file, line); }
  [[noreturn]] void fail(const std::string& what) const { throw InputError(where(), path, what); }
  [[noreturn]] void wrong(const std::string& expected) const {
    fail("found " + found(node) + "; expected " + expected);
  }

  double number(const Range& range, const std::string& unit) const {
    double x = 0.0;
    if (!node.IsScalar() || node.Tag() == "!" || !YAML::convert<double>::decode(node, x) ||
        !std::isfinite(x) || !range.contains(x)) {
      wrong(expected_number(range, unit));
    }
    return x;
  }

  int integer(int lo, int hi) const {
    double x = 0.0;
    if (!node.IsScalar() || node.Tag() == "!" || !YAML::convert<double>::decode(node, x) ||
        !std::isfinite(x) || std::floor(x) != x || x < lo || x > hi) {
      wrong(expected_integer(lo, hi));
    }
    return static_cast<int>(x);
  }

  std::string text() const {
    if (!node.IsScalar()) wrong("a text");
    return node.Scalar();
  }

  std::string choice(const std::vector<std::string>& choices) const {
    const std::string s = node.IsScalar() ? node.Scalar() : std::string();
    if (!node.IsScalar() || std::find(choices.begin(), choices.end(), s) == choices.end()) {
      wrong("one of: " + join(choices, " | "));
    }
    return s;
  }

  // The entries of a list of at least `min_size` entries, each with its own line and path.
  std::vector<Value> list(const std::string& expected, std::size_t min_size) const {
    if (!node.IsSequence() || node.size() < min_size) wrong(expected);
    std::vector<Value> entries;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const YAML::Node entry = node[i];
      entries.push_back({entry, file, path + "[" + std::to_string(i) + "]",
                         entry.IsNull() ? line : line_of(entry)});
    }
    return entries;
  }

  template <int N>
  Eigen::Matrix<double, N, 1> vec(const Range& range, const std::string& unit) const {
    if (!node.IsSequence() || node.size() != static_cast<std::size_t>(N)) {
      wrong(expected_numbers(N, range, unit));
    }
    Eigen::Matrix<double, N, 1> v;
    const std::vector<Value> entries = list(expected_numbers(N, range, unit), N);
    for (int i = 0; i < N; ++i) v(i) = entries[i].number(range, unit);
    return v;
  }
};

// A map of the case. Construction rejects a non-map, duplicate keys and keys not in
// `accepted` (listing the accepted ones); the accessors read one key each.
class MapReader {
 public:
  MapReader(const Value& self, const std::vector<std::string>& accepted)
      : self_(self), accepted_(accepted) {
    if (!self.node.IsMap()) self.wrong(map_with_keys(accepted));
    for (YAML::const_iterator it = self.node.begin(); it != self.node.end(); ++it) {
      const YAML::Node key_node = it->first;
      const std::string key = key_node.IsScalar() ? key_node.Scalar() : found(key_node);
      const Value entry{it->second, self.file, path(key), line_of(key_node)};
      if (!key_node.IsScalar() ||
          std::find(accepted.begin(), accepted.end(), key) == accepted.end()) {
        entry.fail("unknown key; accepted keys here: " + join(accepted, ", ") +
                   suggestion(key, accepted));
      }
      const auto previous = entries_.find(key);
      if (previous != entries_.end()) {
        entry.fail("duplicate key (first given on line " + std::to_string(previous->second.line) +
                   "); expected each key once");
      }
      entries_.emplace(key, entry);
    }
  }

  const Value& self() const { return self_; }
  bool has(const std::string& key) const {
    assert(std::find(accepted_.begin(), accepted_.end(), key) != accepted_.end());
    return entries_.count(key) > 0;
  }
  std::string path(const std::string& key) const {
    return self_.path.empty() ? key : self_.path + "." + key;
  }

  // The value of a key known to be present.
  const Value& at(const std::string& key) const {
    assert(has(key));
    return entries_.at(key);
  }
  // The value of a key that must be present; a missing key is reported at the map's line.
  const Value& get(const std::string& key, const std::string& expected) const {
    if (!has(key)) {
      throw InputError(self_.where(), path(key), "missing required key; expected " + expected);
    }
    return entries_.at(key);
  }

  double number(const std::string& key, const Range& range, const std::string& unit) const {
    return get(key, expected_number(range, unit)).number(range, unit);
  }
  double number(const std::string& key, double fallback, const Range& range,
                const std::string& unit) const {
    return has(key) ? number(key, range, unit) : fallback;
  }
  int integer(const std::string& key, int lo, int hi) const {
    return get(key, expected_integer(lo, hi)).integer(lo, hi);
  }
  int integer(const std::string& key, int fallback, int lo, int hi) const {
    return has(key) ? integer(key, lo, hi) : fallback;
  }
  std::string choice(const std::string& key, const std::vector<std::string>& choices) const {
    return get(key, "one of: " + join(choices, " | ")).choice(choices);
  }
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& choices) const {
    return has(key) ? choice(key, choices) : fallback;
  }
  std::string text(const std::string& key, const std::string& fallback) const {
    return has(key) ? at(key).text() : fallback;
  }
  // A list of N numbers, zeros when absent.
  template <int N>
  Eigen::Matrix<double, N, 1> vec(const std::string& key, const Range& range,
                                  const std::string& unit) const {
    if (!has(key)) return Eigen::Matrix<double, N, 1>::Zero();
    return at(key).template vec<N>(range, unit);
  }

 private:
  Value self_;
  std::vector<std::string> accepted_;
  std::map<std::string, Value> entries_;
};

std::string read_text(const std::string& file, const std::string& where, const std::string& key,
                      const std::string& what) {
  std::ifstream in(file, std::ios::binary);
  if (!std::filesystem::is_regular_file(file) || !in) {
    throw InputError(where, key, "cannot open the " + what + " '" + file + "'");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The single YAML document of a file (a null node when the file is empty).
YAML::Node parse(const std::string& file, const std::string& text) {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    throw InputError(location(file, std::max(e.mark.line, 0) + 1), "",
                     "YAML syntax error: " + e.msg);
  }
  if (documents.size() > 1) {
    throw InputError(location(file, line_of(documents[1])), "",
                     "found " + std::to_string(documents.size()) +
                         " YAML documents (separated by '---'); expected one");
  }
  return documents.empty() ? YAML::Node() : documents.front();
}

Mat6 read_matrix6(const Value& value) {
  const std::string expected = "a list of 6 rows, each a list of 6 finite numbers [N, N m, N m^2]";
  Mat6 d;
  if (!value.node.IsSequence() || value.node.size() != 6) value.wrong(expected);
  const std::vector<Value> rows = value.list(expected, 6);
  for (int i = 0; i < 6; ++i) d.row(i) = rows[i].vec<6>(finite(), "N, N m, N m^2").transpose();
  return d;
}

SectionSpec read_section(const MapReader& m) {
  SectionSpec s;
  s.line = m.self().line;
  if (m.has("stiffness_matrix")) {
    for (const std::string& key : kEngineeringKeys) {
      if (m.has(key)) {
        m.at(key).fail("found both '" + key +
                       "' and 'stiffness_matrix'; expected either the engineering "
                       "properties (" +
                       join(kEngineeringKeys, ", ") + ") or a stiffness_matrix, not both");
      }
    }
    const Value& matrix = m.at("stiffness_matrix");
    s.stiffness = read_matrix6(matrix);
    check_section_stiffness(s.stiffness, matrix.where(), matrix.path);
  } else {
    if (std::none_of(kEngineeringKeys.begin(), kEngineeringKeys.end(),
                     [&](const std::string& key) { return m.has(key); })) {
      m.self().fail(
          "missing the section stiffness; expected the engineering properties "
          "EA, GA_lag, GA_flap, GJ, EI_flap, EI_lag (with optional elastic_axis and "
          "shear_centre) or a 6x6 stiffness_matrix");
    }
    const double ea = m.number("EA", positive(), "N");
    const double ga_lag = m.number("GA_lag", positive(), "N");
    const double ga_flap = m.number("GA_flap", positive(), "N");
    const double gj = m.number("GJ", positive(), "N m^2");
    const double ei_flap = m.number("EI_flap", positive(), "N m^2");
    const double ei_lag = m.number("EI_lag", positive(), "N m^2");
    const Eigen::Vector2d elastic_axis = m.vec<2>("elastic_axis", finite(), "m");
    const Eigen::Vector2d shear_centre = m.vec<2>("shear_centre", finite(), "m");
    s.stiffness =
        stiffness_from_engineering(ea, ga_lag, ga_flap, gj, ei_flap, ei_lag, elastic_axis(0),
                                   elastic_axis(1), shear_centre(0), shear_centre(1));
    check_section_stiffness(s.stiffness, m.self().where(), m.self().path);
  }
  s.mass = m.number("mass", positive(), "kg/m");
  const Eigen::Vector2d cg = m.vec<2>("cg", finite(), "m");
  s.cg_lag = cg(0);
  s.cg_flap = cg(1);
  const double inertia_flap = m.number("inertia_flap", 0.0, non_negative(), "kg m");
  const double inertia_lag = m.number("inertia_lag", 0.0, non_negative(), "kg m");
  double inertia_polar = inertia_flap + inertia_lag;
  if (m.has("inertia_polar")) {
    inertia_polar = m.number("inertia_polar", positive(), "kg m");
  } else if (!(inertia_polar > 0.0)) {
    throw InputError(
        m.self().where(), m.path("inertia_polar"),
        "found no inertia_polar and inertia_flap + inertia_lag = " + format(inertia_polar) +
            "; expected a polar inertia > 0 [kg m]: give inertia_polar, or "
            "inertia_flap and inertia_lag");
  }
  s.inertia = Eigen::Vector3d(inertia_polar, inertia_flap, inertia_lag).asDiagonal();
  s.twist = m.number("twist_deg", 0.0, finite(), "deg") * kDegree;
  return s;
}

// A damper's law (rigid-blade hinges and the hinges of elastic blades): damper_law linear
// (default) or piecewise_linear, which needs damper_knee_rate [rad/s] and damper_post_knee
// [N m s/rad]; those two are refused with a linear law.
void read_damper_law(const MapReader& r, std::string& law, double& knee_rate,
                     double& post_knee) {
  law = r.choice("damper_law", "linear", {"linear", "piecewise_linear"});
  if (law == "piecewise_linear") {
    knee_rate = r.number("damper_knee_rate", positive(), "rad/s");
    post_knee = r.number("damper_post_knee", non_negative(), "N m s/rad");
    return;
  }
  for (const char* key : {"damper_knee_rate", "damper_post_knee"})
    if (r.has(key))
      r.at(key).fail("found '" + std::string(key) +
                     "' with damper_law linear; expected it only with damper_law "
                     "piecewise_linear");
}

BladeSpec read_blade(const Value& value) {
  const MapReader m(value, kBladeKeys);
  BladeSpec b;
  b.length = m.number("length", positive(), "m");
  b.elements = m.integer("elements", 1, kMaxElements);
  // Three-node elements: 2 elements + 1 equally spaced nodes.
  const double spacing = b.length / (2.0 * b.elements);
  if (spacing < kMinNodeSpacing) {
    m.at("elements")
        .fail("coincident nodes: length / (2 elements) = " + format(spacing) +
              " m between nodes (length " + format(b.length) + " m, " + std::to_string(b.elements) +
              " three-node elements); expected a node spacing >= " + format(kMinNodeSpacing) +
              " m");
  }
  b.root = m.choice("root", "clamped", {"clamped", "free"});
  b.curvature_flap = m.number("curvature_flap", 0.0, finite(), "1/m");
  b.curvature_lag = m.number("curvature_lag", 0.0, finite(), "1/m");

  if (m.has("hinges")) {
    const double boundary = b.length / b.elements;  // element length: hinges sit between elements
    for (const Value& entry :
         m.at("hinges").list("a list of hinge maps (" + map_with_keys(kHingeKeys) + ")", 1)) {
      const MapReader h(entry, kHingeKeys);
      HingeSpec hinge;
      hinge.type = h.choice("type", {"flap", "lag", "pitch", "spherical"});
      hinge.station = h.number("station", 0.0, Range{0.0, b.length, false, true}, "m");
      const double k = std::round(hinge.station / boundary);
      if (std::abs(hinge.station - k * boundary) > kStationTolerance * b.length)
        h.at("station").wrong(
            "a station at an element boundary, a multiple of length / elements = " +
            format(boundary) + " m (nearest: " + format(std::floor(hinge.station / boundary) * boundary) +
            " or " + format(std::ceil(hinge.station / boundary) * boundary) + " m)");
      hinge.station = k * boundary;
      if (!b.hinges.empty() && hinge.station < b.hinges.back().station)
        h.at("station").wrong("a station >= " + format(b.hinges.back().station) +
                              " m, the previous hinge's (hinges are listed root to tip)");
      // A spherical bearing turns about every axis: no other hinge may share its station (the
      // massless node between them would turn freely).
      for (const HingeSpec& other : b.hinges)
        if (other.station == hinge.station && (other.type == "spherical" || hinge.type == "spherical"))
          h.at("type").fail("a spherical hinge and a " +
                            (other.type == "spherical" ? hinge.type : other.type) +
                            " hinge at the same station " + format(hinge.station) +
                            " m (line " + std::to_string(other.line) +
                            "): the spherical one already turns about every axis; expected "
                            "one of them, or another station");
      if (hinge.type == "spherical")
        for (const char* key : {"damper", "damper_law", "damper_knee_rate", "damper_post_knee",
                                "control", "spring_law", "spring_knee_deg", "spring_post_knee"})
          if (h.has(key))
            h.at(key).fail("found '" + std::string(key) +
                           "' on a spherical hinge; expected only spring (the pitch link, "
                           "linear). A lag damper needs a lag axis: use flap, lag and pitch "
                           "hinges at the same station instead");
      hinge.spring = h.number("spring", 0.0, non_negative(), "N m/rad");
      hinge.damper = h.number("damper", 0.0, non_negative(), "N m s/rad");
      read_damper_law(h, hinge.damper_law, hinge.damper_knee_rate, hinge.damper_post_knee);
      // The spring's law: as the damper's, in the angle from the command.
      hinge.spring_law = h.choice("spring_law", "linear", {"linear", "piecewise_linear"});
      if (hinge.spring_law == "piecewise_linear") {
        hinge.spring_knee = h.number("spring_knee_deg", Range{0.0, 90.0, true, false}, "deg") * kDegree;
        hinge.spring_post_knee = h.number("spring_post_knee", non_negative(), "N m/rad");
      } else {
        for (const char* key : {"spring_knee_deg", "spring_post_knee"})
          if (h.has(key))
            h.at(key).fail("found '" + std::string(key) +
                           "' with spring_law linear; expected it only with spring_law "
                           "piecewise_linear");
      }
      if (hinge.type == "pitch") {
        hinge.control = h.choice("control", "link", {"link", "prescribed"});
        if (hinge.control == "link" && !(hinge.spring > 0.0))
          h.self().fail("a pitch hinge with control 'link' needs its pitch-link (control "
                        "system) stiffness: give spring > 0 [N m/rad], or control: prescribed");
        if (hinge.control == "prescribed" &&
            (h.has("spring") || h.has("damper") || h.has("damper_law") || h.has("spring_law")))
          h.at(h.has("spring")        ? "spring"
               : h.has("damper")      ? "damper"
               : h.has("damper_law")  ? "damper_law"
                                      : "spring_law")
              .fail("a prescribed pitch hinge follows the controls rigidly; expected no "
                    "spring or damper with control: prescribed");
      } else if (hinge.type == "spherical") {
        // A spherical bearing: flap and lag free, the pitch through the pitch link.
        if (!(hinge.spring > 0.0))
          h.self().fail("a spherical hinge turns freely in flap and lag and takes its pitch "
                        "through the pitch link: give its stiffness, spring > 0 [N m/rad]");
      } else if (h.has("control")) {
        h.at("control").fail("control applies to pitch hinges only; expected it with type pitch");
      }
      hinge.line = entry.line;
      b.hinges.push_back(hinge);
    }
    if (b.root != "clamped")
      m.at("hinges").fail("hinges join the blade to its clamped root; expected root: clamped");
  }

  if (m.has("masses")) {
    // Rigid bodies on nodes: nodes sit every length / (2 elements).
    const double spacing = b.length / (2.0 * b.elements);
    for (const Value& entry : m.at("masses").list(
             "a list of mass maps (" + map_with_keys(kMassKeys) + ")", 1)) {
      const MapReader c(entry, kMassKeys);
      BladeMassSpec mass;
      mass.station = c.number("station", closed(0.0, b.length), "m");
      const double n = std::round(mass.station / spacing);
      if (std::abs(mass.station - n * spacing) > kStationTolerance * b.length)
        c.at("station").wrong("a node's station, a multiple of length / (2 elements) = " +
                              format(spacing) + " m (nearest: " +
                              format(std::floor(mass.station / spacing) * spacing) + " or " +
                              format(std::ceil(mass.station / spacing) * spacing) + " m)");
      mass.station = n * spacing;
      mass.mass = c.number("mass", positive(), "kg");
      mass.offset = c.vec<3>("offset", finite(), "m");
      mass.inertia = c.vec<3>("inertia", non_negative(), "kg m^2");
      // Principal moments of a real body: each at most the sum of the other two.
      const Vec3& J = mass.inertia;
      for (int a = 0; a < 3; ++a)
        if (J[a] > J[(a + 1) % 3] + J[(a + 2) % 3] + 1e-12 * J.sum())
          c.at("inertia").wrong("principal moments of a real body: each at most the sum of "
                                "the other two (found " + format(J[a]) + " > " +
                                format(J[(a + 1) % 3] + J[(a + 2) % 3]) + " kg m^2)");
      b.masses.push_back(mass);
    }
  }

  if (m.has("kink")) {
    const MapReader k(m.at("kink"), kKinkKeys);
    const double boundary = b.length / b.elements;
    const double station =
        k.number("station", Range{0.0, b.length, true, true}, "m");
    const double n = std::round(station / boundary);
    if (std::abs(station - n * boundary) > kStationTolerance * b.length)
      k.at("station").wrong("a station at an element boundary, a multiple of length / elements = " +
                            format(boundary) + " m (nearest: " +
                            format(std::floor(station / boundary) * boundary) + " or " +
                            format(std::ceil(station / boundary) * boundary) + " m)");
    b.kink_station = n * boundary;
    b.sweep = k.number("sweep_deg", 0.0, closed(-60.0, 60.0), "deg") * kDegree;
    b.droop = k.number("droop_deg", 0.0, closed(-45.0, 45.0), "deg") * kDegree;
  }

  const std::vector<Value> entries =
      m.get("sections", "a list of section maps").list("a list of at least one section map", 1);
  const double tolerance = kStationTolerance * b.length;
  std::vector<Value> stations;  // the r of each section, for the order checks below
  for (const Value& entry : entries) {
    const MapReader section(entry, kSectionKeys);
    b.sections.push_back(read_section(section));
    if (entries.size() == 1) {
      // A uniform blade: r is optional and must be 0.
      if (section.has("r") && std::abs(section.number("r", finite(), "m")) > tolerance) {
        section.at("r").wrong(
            "0 [m]: a single section describes a uniform blade (for a varying blade give "
            "sections from r = 0 to r = length = " +
            format(b.length) + " m)");
      }
      b.sections.back().r = 0.0;
    } else {
      b.sections.back().r = section.number("r", finite(), "m");
      stations.push_back(section.at("r"));
    }
  }
  if (entries.size() > 1) {
    std::vector<SectionSpec>& s = b.sections;
    if (std::abs(s.front().r) > tolerance) {
      stations.front().wrong(
          "the first section at r = 0 [m] (sections span 0..length = " + format(b.length) + " m)");
    }
    if (std::abs(s.back().r - b.length) > tolerance) {
      stations.back().wrong("the last section at r = length = " + format(b.length) +
                            " [m] (within 1e-9 length)");
    }
    s.front().r = 0.0;
    s.back().r = b.length;
    for (std::size_t i = 1; i < s.size(); ++i) {
      if (!(s[i].r > s[i - 1].r)) {
        stations[i].wrong("r > " + format(s[i - 1].r) + " [m], the r of the previous section " +
                          "(span stations must be strictly increasing)");
      }
    }
  }
  return b;
}

// blade_changes: blades made different from the others (damper-failure studies). Each entry
// replaces the damper or spring of one blade: of its rigid blade, or of one hinge of its
// elastic blade (`hinge`, the hinge's type; it may be left out when the blade has one hinge).
void read_blade_changes(const MapReader& m, RotorSpec& rotor) {
  if (!m.has("blade_changes")) return;
  const std::string expected =
      "a list of maps (" + map_with_keys(kBladeChangeKeys) + "), one per modified blade";
  const bool rigid = rotor.rigid_blade.enabled;
  for (const Value& entry : m.at("blade_changes").list(expected, 1)) {
    const MapReader c(entry, kBladeChangeKeys);
    BladeChangeSpec change;
    change.blade = c.integer("blade", 1, rotor.blades);
    change.line = entry.line;
    if (rigid) {
      if (c.has("hinge"))
        c.at("hinge").fail("a rigid blade has one hinge; expected no 'hinge' key (it is for the "
                           "hinges of elastic blades)");
    } else {
      const std::vector<HingeSpec>& hinges = rotor.blade.hinges;
      if (hinges.empty())
        c.self().fail("the blade has no hinges, so there is no damper or spring to change; "
                      "expected rotor.blade.hinges");
      std::vector<std::string> types;
      for (const HingeSpec& h : hinges) types.push_back(h.type);
      change.hinge = hinges.size() == 1 ? c.choice("hinge", types.front(), types)
                                        : c.choice("hinge", types);
      if (std::count(types.begin(), types.end(), change.hinge) > 1)
        c.at("hinge").fail("the blade has more than one " + change.hinge +
                           " hinge; expected a hinge type that names one of them");
    }
    const HingeSpec* hinge = rotor.changed_hinge(change);
    if (hinge && hinge->type == "pitch" && hinge->control == "prescribed")
      c.self().fail("a prescribed pitch hinge has no spring or damper to change; expected "
                    "another hinge");
    change.has_damper = c.has("damper");
    change.has_spring = c.has("spring");
    if (!change.has_damper && !change.has_spring)
      c.self().fail("a blade change without 'damper' or 'spring' changes nothing; expected "
                    "at least one of them");
    const double damper = hinge ? hinge->damper : rotor.rigid_blade.damper;
    const double spring = hinge ? hinge->spring : rotor.rigid_blade.spring;
    change.damper = c.number("damper", damper, non_negative(), "N m s/rad");
    change.spring = c.number("spring", spring, non_negative(), "N m/rad");
    if (hinge && hinge->type == "spherical" && change.has_damper)
      c.at("damper").fail("a spherical hinge has no damper; expected spring only");
    if (hinge && ((hinge->type == "pitch" && hinge->control == "link") ||
                  hinge->type == "spherical") && !(change.spring > 0.0))
      c.at("spring").wrong("a pitch-link stiffness > 0 [N m/rad] (the pitch would be free)");
    for (const BladeChangeSpec& other : rotor.blade_changes)
      if (other.blade == change.blade && other.hinge == change.hinge)
        c.at("blade").fail("blade " + std::to_string(change.blade) +
                           (change.hinge.empty() ? "" : " (" + change.hinge + " hinge)") +
                           " is changed twice (first on line " + std::to_string(other.line) +
                           "); expected one entry per blade and hinge");
    rotor.blade_changes.push_back(change);
  }
}

RotorSpec read_rotor(const Value& value, const std::filesystem::path& case_directory) {
  const MapReader m(value, kRotorKeys);
  RotorSpec rotor;
  rotor.blades = m.integer("blades", 1, 1, kNoLimit);
  rotor.hub_radius = m.number("hub_radius", 0.0, non_negative(), "m");
  rotor.precone = m.number("precone_deg", 0.0, closed(-30.0, 30.0), "deg") * kDegree;
  rotor.collective = m.number("collective_deg", 0.0, closed(-90.0, 90.0), "deg") * kDegree;
  rotor.cyclic_cos = m.number("cyclic_cos_deg", 0.0, closed(-30.0, 30.0), "deg") * kDegree;
  rotor.cyclic_sin = m.number("cyclic_sin_deg", 0.0, closed(-30.0, 30.0), "deg") * kDegree;
  if (m.has("hub")) {
    const MapReader h(m.at("hub"), kHubKeys);
    rotor.hub.enabled = true;
    // Each a number (both in-plane directions) or a list [x, y].
    auto xy = [&h](const std::string& key, bool required, const Range& range,
                   const std::string& unit, double& x, double& y) {
      if (!h.has(key)) {
        if (required) h.get(key, expected_number(range, unit) + " or a list [x, y] of them");
        x = y = 0.0;
        return;
      }
      const Value& v = h.at(key);
      if (v.node.IsSequence()) {
        const Eigen::Vector2d p = v.vec<2>(range, unit);
        x = p.x();
        y = p.y();
      } else {
        x = y = v.number(range, unit);
      }
    };
    HubSpec& hub = rotor.hub;
    xy("mass", true, positive(), "kg", hub.mass_x, hub.mass_y);
    xy("stiffness", true, positive(), "N/m", hub.stiffness_x, hub.stiffness_y);
    xy("damping", false, non_negative(), "N s/m", hub.damping_x, hub.damping_y);
    // Roll and pitch with the airframe: one value each (the same about both axes).
    hub.tilts = h.has("tilt_inertia");
    if (hub.tilts) {
      hub.tilt_inertia = h.number("tilt_inertia", positive(), "kg m^2");
      hub.tilt_stiffness = h.number("tilt_stiffness", positive(), "N m/rad");
      hub.tilt_damping = h.number("tilt_damping", 0.0, non_negative(), "N m s/rad");
      hub.centre_below_hub = h.number("centre_below_hub", 0.0, non_negative(), "m");
    } else {
      for (const char* key : {"tilt_stiffness", "tilt_damping", "centre_below_hub"})
        if (h.has(key))
          h.at(key).fail("found '" + std::string(key) +
                         "' without 'tilt_inertia'; expected tilt_inertia [kg m^2] too (roll "
                         "and pitch of the hub with the airframe), or no tilt keys");
    }
  }
  if (m.has("rigid_blade")) {
    if (m.has("blade"))
      m.at("rigid_blade").fail("found both 'blade' and 'rigid_blade'; expected one of them");
    const MapReader r(m.at("rigid_blade"), kRigidBladeKeys);
    RigidBladeSpec& b = rotor.rigid_blade;
    b.enabled = true;
    b.hinge = r.choice("hinge", {"lag", "flap"});
    b.hinge_offset = r.number("hinge_offset", 0.0, non_negative(), "m");
    b.mass = r.number("mass", positive(), "kg");
    // Either a uniform rod (length) or the mass moments about the hinge.
    if (r.has("length")) {
      for (const char* key : {"first_moment", "second_moment"})
        if (r.has(key))
          r.at(key).fail("found both 'length' and '" + std::string(key) +
                         "'; expected either length (a uniform rod) or first_moment and "
                         "second_moment");
      b.length = r.number("length", positive(), "m");
      b.first_moment = b.mass * b.length / 2.0;
      b.second_moment = b.mass * b.length * b.length / 3.0;
    } else {
      const std::string expected = " (or give 'length' for a uniform rod)";
      if (!r.has("first_moment"))
        r.get("first_moment", expected_number(positive(), "kg m") + expected);
      b.first_moment = r.number("first_moment", positive(), "kg m");
      b.second_moment = r.number("second_moment", positive(), "kg m^2");
      // Cauchy-Schwarz: (int s dm)^2 <= m int s^2 dm for any mass distribution.
      if (b.first_moment * b.first_moment > b.mass * b.second_moment)
        r.at("second_moment")
            .wrong("at least first_moment^2 / mass = " +
                   format(b.first_moment * b.first_moment / b.mass) +
                   " kg m^2 (no mass distribution has a smaller second moment)");
    }
    b.spring = r.number("spring", 0.0, non_negative(), "N m/rad");
    b.damper = r.number("damper", 0.0, non_negative(), "N m s/rad");
    read_damper_law(r, b.damper_law, b.damper_knee_rate, b.damper_post_knee);
    read_blade_changes(m, rotor);
    if (rotor.hub.tilts)
      m.at("hub").fail(
          "the hub's roll and pitch (tilt_inertia) are modelled with elastic blades only (so "
          "far); expected a 'blade' instead of the 'rigid_blade', or no tilt keys");
    for (const char* key : {"hub_radius", "precone_deg"})
      if (m.has(key))
        m.at(key).fail("found '" + std::string(key) +
                       "' with a rigid_blade; expected it only with an elastic 'blade' (the "
                       "rigid blade's hinge_offset places it)");
    return rotor;
  }
  if (m.has("hub") && !rotor.hub.isotropic())
    m.at("hub").fail(
        "an anisotropic hub (different x and y values) with elastic blades: its equations are "
        "periodic in the rotating frame, and the multiblade route is built for rigid_blade "
        "rotors only (so far); expected one value each for mass, stiffness and damping");
  const Value& blade = m.get("blade", map_with_keys(kBladeKeys) + ", or the path of a blade file");
  if (!blade.node.IsScalar()) {
    rotor.blade = read_blade(blade);
  } else {
    const std::filesystem::path name = blade.text();
    const std::string file = (name.is_absolute() ? name : case_directory / name).string();
    const std::string text = read_text(file, blade.where(), blade.path, "blade file");
    const YAML::Node root = parse(file, text);
    const MapReader top(Value{root, file, "", line_of(root)}, kBladeFileKeys);
    rotor.blade = read_blade(top.get("blade", map_with_keys(kBladeKeys)));
  }
  read_blade_changes(m, rotor);
  return rotor;
}

std::vector<double> read_sweep(const Value& value) {
  const MapReader m(value, kSweepKeys);
  std::vector<double> omega;
  if (m.has("omega") && m.has("omega_range")) {
    m.at("omega_range").fail("found both 'omega' and 'omega_range'; expected exactly one of them");
  }
  if (m.has("omega")) {
    const std::string expected = "a list of at least one rotor speed >= 0 [rad/s]";
    for (const Value& entry : m.at("omega").list(expected, 1)) {
      omega.push_back(entry.number(non_negative(), "rad/s"));
    }
  } else if (m.has("omega_range")) {
    const MapReader range(m.at("omega_range"), kRangeKeys);
    const double from = range.number("from", non_negative(), "rad/s");
    const double to = range.number("to", above(from), "rad/s");
    const int points = range.integer("points", 2, kMaxSweepPoints);
    for (int i = 0; i < points; ++i) {
      omega.push_back(i + 1 == points ? to : from + (to - from) * i / (points - 1));
    }
  } else {
    throw InputError(value.where(), value.path,
                     "missing the rotor speeds; expected exactly one of 'omega' (a list of "
                     "rotor speeds >= 0 [rad/s]) or 'omega_range' (" +
                         map_with_keys(kRangeKeys) + ")");
  }
  return omega;
}

// The collectives of a collective sweep [rad], from degrees.
std::vector<double> read_collective_sweep(const Value& value) {
  const MapReader m(value, kCollectiveSweepKeys);
  std::vector<double> out;
  if (m.has("collective_deg") && m.has("collective_deg_range"))
    m.at("collective_deg_range")
        .fail("found both 'collective_deg' and 'collective_deg_range'; expected exactly one");
  if (m.has("collective_deg")) {
    for (const Value& entry :
         m.at("collective_deg").list("a list of at least one collective in -90..90 [deg]", 1))
      out.push_back(entry.number(closed(-90.0, 90.0), "deg") * kDegree);
  } else if (m.has("collective_deg_range")) {
    const MapReader range(m.at("collective_deg_range"), kRangeKeys);
    const double from = range.number("from", closed(-90.0, 90.0), "deg");
    const double to = range.number("to", Range{from, 90.0, true, false}, "deg");
    const int points = range.integer("points", 2, kMaxSweepPoints);
    for (int i = 0; i < points; ++i)
      out.push_back((i + 1 == points ? to : from + (to - from) * i / (points - 1)) * kDegree);
  } else {
    throw InputError(value.where(), value.path,
                     "missing the collectives; expected exactly one of 'collective_deg' (a list "
                     "[deg]) or 'collective_deg_range' (" +
                         map_with_keys(kRangeKeys) + ")");
  }
  return out;
}

// sweep: {parameter: NAME, values: [...] | range: {from, to, points}} (case-file units).
void read_parameter_sweep(const Value& value, CaseSpec& c) {
  const MapReader m(value, kParameterSweepKeys);
  std::vector<std::string> names;
  for (const SweepParameter& p : sweep_parameters()) names.push_back(p.name);
  c.sweep_parameter = m.choice("parameter", names);
  const SweepParameter& p = *find_sweep_parameter(c.sweep_parameter);
  const Range range{p.min, p.max, p.min_open, false};
  if (m.has("values") == m.has("range"))
    value.fail("expected exactly one of 'values' (a list [" + p.unit + "]) or 'range' (" +
               map_with_keys(kRangeKeys) + ")");
  if (m.has("values")) {
    for (const Value& entry : m.at("values").list("a list of at least one value [" + p.unit + "]", 1))
      c.sweep_values.push_back(entry.number(range, p.unit) * p.to_si);
  } else {
    const MapReader r(m.at("range"), kRangeKeys);
    const double from = r.number("from", range, p.unit);
    const double to = r.number("to", Range{from, p.max, true, false}, p.unit);
    const int points = r.integer("points", 2, kMaxSweepPoints);
    for (int i = 0; i < points; ++i)
      c.sweep_values.push_back((i + 1 == points ? to : from + (to - from) * i / (points - 1)) *
                               p.to_si);
  }
}

LoadSpec read_load(const Value& value, double length) {
  const MapReader m(value, kLoadKeys);
  LoadSpec load;
  load.r = m.number("r", closed(0.0, length), "m");
  load.force = m.vec<3>("force", finite(), "N");
  load.moment = m.vec<3>("moment", finite(), "N m");
  if (m.has("history")) {
    const MapReader h(m.at("history"), kHistoryKeys);
    LoadHistorySpec& hs = load.history;
    hs.type = h.choice("type", {"constant", "harmonic", "pulse"});
    if (hs.type == "harmonic") {
      hs.frequency = h.number("frequency", non_negative(), "rad/s");
      hs.phase = h.number("phase_deg", 0.0, finite(), "deg") * kDegree;
    } else if (hs.type == "pulse") {
      hs.t_on = h.number("t_on", non_negative(), "s");
      hs.t_off = h.number("t_off", above(hs.t_on), "s");
    }
    for (const char* key : {"frequency", "phase_deg"})
      if (hs.type != "harmonic" && h.has(key))
        h.at(key).fail("found '" + std::string(key) + "' with history type " + hs.type +
                       "; expected it only with type harmonic");
    for (const char* key : {"t_on", "t_off"})
      if (hs.type != "pulse" && h.has(key))
        h.at(key).fail("found '" + std::string(key) + "' with history type " + hs.type +
                       "; expected it only with type pulse");
  }
  return load;
}

SpeedSpec read_speed(const Value& value) {
  const MapReader m(value, kSpeedKeys);
  SpeedSpec sp;
  sp.profile = m.choice("profile", "constant", {"constant", "ramp", "spin_up"});
  sp.omega = m.number("omega", non_negative(), "rad/s");
  if (sp.profile == "constant") {
    if (m.has("time"))
      m.at("time").fail(
          "found 'time' with profile constant; expected it only with ramp or spin_up");
  } else {
    sp.time = m.number("time", positive(), "s");
  }
  return sp;
}

MarchSpec read_march(const Value& value) {
  const MapReader m(value, kMarchKeys);
  MarchSpec ms;
  ms.t_end = m.number("t_end", positive(), "s");
  ms.dt = m.number("dt", {0.0, ms.t_end, true, false}, "s");
  if (ms.t_end / ms.dt > 1e8)
    m.at("dt").fail("found " + format(ms.t_end / ms.dt) + " steps; expected at most 1e8");
  ms.rho_inf = m.number("rho_inf", ms.rho_inf, closed(0.0, 1.0), "dimensionless");
  ms.start = m.choice("start", ms.start, {"equilibrium", "rest"});
  ms.output_every = m.integer("output_every", ms.output_every, 1, kNoLimit);
  ms.flush_every = m.integer("flush_every", ms.flush_every, 1, kNoLimit);
  ms.tolerance = m.number("tolerance", ms.tolerance, {0.0, 1e-2, true, false}, "dimensionless");
  if (m.has("initial")) {
    const std::string expected = "a list of maps (" + map_with_keys(kInitialKeys) + ")";
    for (const Value& entry : m.at("initial").list(expected, 1)) {
      const MapReader e(entry, kInitialKeys);
      const Value& name = e.get("coordinate", "the label of a generalized coordinate");
      ms.initial.emplace_back(name.text(), e.number("value", finite(), "rad or m"));
      ms.initial_lines.push_back(name.line);
    }
  }
  return ms;
}

EquilibriumSpec read_equilibrium(const Value& value) {
  const MapReader m(value, kEquilibriumKeys);
  EquilibriumSpec e;
  e.steps = m.integer("steps", e.steps, 1, kNoLimit);
  e.max_steps = m.integer("max_steps", e.max_steps, 1, kNoLimit);
  if (e.max_steps < e.steps) {
    const Value& where = m.has("max_steps") ? m.at("max_steps") : m.at("steps");
    where.fail("found max_steps = " + std::to_string(e.max_steps) +
               " < steps = " + std::to_string(e.steps) + "; expected max_steps >= steps");
  }
  e.tolerance = m.number("tolerance", e.tolerance, {0.0, 1e-2, true, false}, "dimensionless");
  e.max_iterations = m.integer("max_iterations", e.max_iterations, 1, kNoLimit);
  return e;
}

EigenSpec read_eigen(const Value& value) {
  const MapReader m(value, kEigenKeys);
  EigenSpec e;
  e.modes = m.integer("modes", e.modes, 1, kMaxModes);
  e.target = m.number("target", e.target, non_negative(), "rad/s");
  e.frame = m.choice("frame", "auto", {"auto", "rotating", "multiblade"});
  e.neutral_damping_ratio =
      m.number("neutral_damping_ratio", 0.0, closed(0.0, 1e-2), "(damping ratio)");
  return e;
}

// The first blade change that makes its blade differ from the others.
const BladeChangeSpec& first_difference(const RotorSpec& rotor) {
  for (const BladeChangeSpec& change : rotor.blade_changes) {
    const HingeSpec* h = rotor.changed_hinge(change);
    if ((change.has_damper && change.damper != (h ? h->damper : rotor.rigid_blade.damper)) ||
        (change.has_spring && change.spring != (h ? h->spring : rotor.rigid_blade.spring)))
      return change;
  }
  return rotor.blade_changes.front();
}

// Which coordinates make the linearized rotor time-invariant, so that an eigen analysis is
// right: the rotating frame for a rotor on an isotropic hub (any blades), multiblade
// coordinates for identical blades (three or more on a moving hub) on any hub; neither for
// dissimilar blades on an anisotropic hub (periodic in every frame: Floquet analysis).
void resolve_stability_frame(const MapReader& m, CaseSpec& c) {
  const RotorSpec& rotor = c.rotor;
  const bool anisotropic = rotor.hub.enabled && !rotor.hub.isotropic();
  const MapReader* eigen = nullptr;
  std::unique_ptr<MapReader> eigen_reader;
  if (m.has("eigen")) {
    eigen_reader = std::make_unique<MapReader>(m.at("eigen"), kEigenKeys);
    if (eigen_reader->has("frame")) eigen = eigen_reader.get();
  }
  const MapReader rotor_map(m.at("rotor"), kRotorKeys);
  // A time march (or a static equilibrium) integrates periodic equations as they are: a
  // damper failure on an anisotropic hub is a time-domain study. Only the modes need a
  // time-invariant frame.
  if (c.analysis == "march" || c.analysis == "equilibrium") {
    if (c.eigen.frame == "auto") c.eigen.frame = anisotropic ? "multiblade" : "rotating";
    return;
  }
  const std::string floquet =
      ": its equations are periodic in every frame, so no eigen analysis is right for it; "
      "it needs Floquet analysis, which colibri does not have yet";
  if (anisotropic && !rotor.identical_blades()) {
    const BladeChangeSpec& change = first_difference(rotor);
    const Value& where = rotor_map.at("blade_changes");
    throw InputError(location(where.file, change.line), where.path,
                     "blade " + std::to_string(change.blade) +
                         " differs from the others on an anisotropic hub" + floquet +
                         "; expected identical blades (remove blade_changes) or an isotropic hub");
  }
  if (anisotropic && rotor.blades < 3)
    rotor_map.at("blades").fail("found " + std::to_string(rotor.blades) +
                                " blades on an anisotropic hub" + floquet +
                                " (multiblade coordinates are time-invariant from 3 blades); "
                                "expected at least 3 blades or an isotropic hub");
  auto fail_frame = [&](const std::string& what) {
    if (eigen) eigen->at("frame").fail(what);
    rotor_map.self().fail(what);
  };
  std::string& frame = c.eigen.frame;
  if (frame == "auto") frame = anisotropic ? "multiblade" : "rotating";
  if (frame == "rotating" && anisotropic)
    fail_frame(
        "found frame rotating with an anisotropic hub (x and y supports differ): its "
        "equations are periodic in the rotating frame; expected frame: multiblade");
  if (frame == "multiblade") {
    if (!rotor.rigid_blade.enabled)
      fail_frame(
          "the multiblade route is implemented for rigid_blade rotors so far; expected frame: "
          "rotating for elastic blades");
    if (!rotor.identical_blades()) {
      const BladeChangeSpec& change = first_difference(rotor);
      const Value& where = rotor_map.at("blade_changes");
      throw InputError(location(where.file, change.line), where.path,
                       "blade " + std::to_string(change.blade) +
                           " differs from the others: in multiblade coordinates the rotor is "
                           "periodic (the transform mixes the blades), so the multiblade route "
                           "would be wrong; expected identical blades for frame multiblade, or "
                           "frame: rotating (time-invariant on an isotropic hub)");
    }
    if (rotor.hub.enabled && rotor.blades < 3)
      rotor_map.at("blades").fail("found " + std::to_string(rotor.blades) +
                                  " blades on a moving hub with frame multiblade: periodic in "
                                  "multiblade coordinates; expected at least 3 blades or frame: "
                                  "rotating");
  }
}

}  // namespace

// International Standard Atmosphere, troposphere (ICAO Doc 7488): density and speed of
// sound at a geopotential altitude h [m].
void isa(double h, double& density, double& speed_of_sound) {
  const double T = 288.15 - 0.0065 * h;
  const double p = 101325.0 * std::pow(T / 288.15, 5.25588);
  density = p / (287.053 * T);
  speed_of_sound = std::sqrt(1.4 * 287.053 * T);
}

AeroSpec read_aero(const Value& value, const std::filesystem::path& case_directory,
                   double blade_length) {
  const MapReader m(value, kAeroKeys);
  AeroSpec a;
  a.enabled = true;
  a.line = value.line;
  a.inflow = m.choice("inflow", "uniform", {"none", "uniform", "linear", "bemt", "pitt_peters"});
  a.tip_loss = m.choice("tip_loss", "false", {"true", "false"}) == "true";
  if (a.tip_loss && a.inflow != "bemt")
    m.at("tip_loss")
        .fail(
            "Prandtl tip loss is applied in the annulus momentum balance; "
            "expected it with inflow: bemt (found inflow: " +
            a.inflow + ")");
  a.stations = m.integer("stations", a.stations, 1, 20);
  a.root_cutout = m.number("root_cutout", 0.0, non_negative(), "m");
  if (m.has("air")) {
    const MapReader air(m.at("air"), kAirKeys);
    if (air.has("altitude")) {
      for (const char* key : {"density", "speed_of_sound"})
        if (air.has(key))
          air.at(key).fail("found both 'altitude' (ISA) and '" + std::string(key) +
                           "'; expected one way of giving the air");
      isa(air.number("altitude", closed(-1000.0, 11000.0), "m"), a.density, a.speed_of_sound);
    } else {
      a.density = air.number("density", a.density, positive(), "kg/m^3");
      a.speed_of_sound = air.number("speed_of_sound", a.speed_of_sound, positive(), "m/s");
    }
  }
  if (m.has("flight")) {
    const MapReader f(m.at("flight"), kFlightKeys);
    a.climb_velocity = f.number("climb_velocity", 0.0, finite(), "m/s");
    a.forward_velocity = f.number("forward_velocity", 0.0, non_negative(), "m/s");
    a.shaft_tilt = f.number("shaft_tilt_deg", 0.0, closed(-90.0, 90.0), "deg") * kDegree;
    if (a.forward_velocity > 0.0 && a.inflow == "bemt")
      f.at("forward_velocity")
          .fail(
              "blade-element momentum inflow is for hover and axial flight; expected inflow: "
              "uniform or linear in forward flight");
  }
  if (m.has("linear_inflow")) {
    if (a.inflow != "linear")
      m.at("linear_inflow")
          .fail("found linear_inflow with inflow: " + a.inflow +
                "; expected it only with inflow: linear");
    const MapReader l(m.at("linear_inflow"), kLinearInflowKeys);
    a.kx = l.number("kx", a.kx, closed(-10.0, 10.0), "");
    a.ky = l.number("ky", a.ky, closed(-10.0, 10.0), "");
  }
  const std::vector<Value> entries = m.get("sections", "a list of aerodynamic section maps (" +
                                                           map_with_keys(kAeroSectionKeys) + ")")
                                         .list("a list of at least one aerodynamic section map", 1);
  const double tolerance = kStationTolerance * blade_length;
  for (const Value& entry : entries) {
    const MapReader sm(entry, kAeroSectionKeys);
    AeroSectionSpec sec;
    sec.line = entry.line;
    sec.r = entries.size() == 1 ? sm.number("r", 0.0, finite(), "m")
                                : sm.number("r", closed(0.0, blade_length), "m");
    sec.chord = sm.number("chord", positive(), "m");
    sec.ac_offset = sm.number("ac_offset", 0.0, finite(), "m");
    const Value& foil = sm.get("airfoil", "the path of a C81 airfoil table");
    const std::filesystem::path name = foil.text();
    const std::filesystem::path file = name.is_absolute() ? name : case_directory / name;
    if (!std::filesystem::is_regular_file(file))
      foil.fail("airfoil table not found: " + file.string() +
                " (paths are relative to the case file's directory); expected a C81 file, "
                "for example the project's airfoils/naca0012.c81");
    sec.airfoil = file.string();
    if (!a.sections.empty() && !(sec.r > a.sections.back().r))
      sm.at("r").wrong("r > " + format(a.sections.back().r) +
                       " [m], the r of the previous section (strictly increasing)");
    a.sections.push_back(sec);
  }
  if (entries.size() > 1 && (std::abs(a.sections.front().r) > tolerance ||
                             std::abs(a.sections.back().r - blade_length) > tolerance))
    m.at("sections")
        .fail("aerodynamic sections must span the blade, r = 0 to r = length = " +
              format(blade_length) + " m");
  return a;
}

CaseSpec read_case(const std::string& path) {
  CaseSpec c;
  c.path = path;
  c.text = read_text(path, path, "", "case file");
  const YAML::Node root = parse(path, c.text);
  const MapReader m(Value{root, path, "", line_of(root)}, kCaseKeys);

  c.title = m.text("title", "");
  c.analysis =
      m.choice("analysis",
               {"equilibrium", "eigen", "fan_plot", "collective_sweep", "parameter_sweep", "march"});
  for (const char* key : {"speed", "march"}) {
    if (c.analysis != "march" && m.has(key))
      m.at(key).fail("found '" + std::string(key) + "' with analysis " + c.analysis +
                     "; expected it only with analysis march");
  }
  if (c.analysis == "fan_plot") {
    if (m.has("omega")) {
      m.at("omega").fail(
          "found omega with analysis fan_plot; expected the rotor speeds "
          "of a fan plot in sweep.omega or sweep.omega_range");
    }
    c.sweep_omega =
        read_sweep(m.get("sweep", map_with_keys(kSweepKeys) + " (required by analysis fan_plot)"));
  } else if (c.analysis == "march") {
    for (const char* key : {"omega", "sweep"}) {
      if (m.has(key))
        m.at(key).fail("found '" + std::string(key) +
                       "' with analysis march; expected the "
                       "rotor speed history in 'speed'");
    }
    c.speed =
        read_speed(m.get("speed", map_with_keys(kSpeedKeys) + " (required by analysis march)"));
    c.march =
        read_march(m.get("march", map_with_keys(kMarchKeys) + " (required by analysis march)"));
    c.omega = c.speed.profile == "constant" ? c.speed.omega : 0.0;
  } else if (c.analysis == "collective_sweep") {
    c.omega = m.number("omega", positive(), "rad/s");
    c.sweep_collective = read_collective_sweep(m.get(
        "sweep", map_with_keys(kCollectiveSweepKeys) + " (required by analysis collective_sweep)"));
    if (!m.has("aerodynamics"))
      m.self().fail(
          "analysis collective_sweep needs an 'aerodynamics' section (thrust and "
          "power against collective)");
  } else if (c.analysis == "parameter_sweep") {
    c.omega = m.number("omega", 0.0, non_negative(), "rad/s");
    read_parameter_sweep(
        m.get("sweep", map_with_keys(kParameterSweepKeys) + " (required by analysis parameter_sweep)"),
        c);
  } else {
    c.omega = m.number("omega", 0.0, non_negative(), "rad/s");
    if (m.has("sweep")) {
      m.at("sweep").fail("found a sweep with analysis " + c.analysis +
                         "; expected a sweep only with analysis fan_plot or collective_sweep");
    }
  }
  c.rotor = read_rotor(m.get("rotor", map_with_keys(kRotorKeys)),
                       std::filesystem::path(path).parent_path());
  {
    const MapReader r(m.at("rotor"), kRotorKeys);
    for (const char* key : {"cyclic_cos_deg", "cyclic_sin_deg"}) {
      if (!r.has(key)) continue;
      if (!c.rotor.rigid_blade.enabled && !c.rotor.blade.has_pitch_hinge())
        r.at(key).fail("cyclic pitch acts through a pitch hinge of elastic blades, or on the "
                       "aerodynamic sections of rigid blades; expected a blade hinge of type "
                       "pitch, or a rigid_blade with an aerodynamics section");
      if (c.rotor.rigid_blade.enabled && !m.has("aerodynamics"))
        r.at(key).fail("cyclic pitch acts on the aerodynamic sections of rigid blades; "
                       "expected an aerodynamics section");
      if (c.analysis != "march")
        r.at(key).fail("cyclic pitch makes the rotor periodic in every frame (no equilibrium "
                       "or eigen analysis is right for it: trim and Floquet analysis are not "
                       "there yet); expected analysis march");
    }
  }
  if (c.rotor.rigid_blade.enabled) {
    if (m.has("loads"))
      m.at("loads").fail(
          "found 'loads' with a rigid_blade rotor; expected them only with elastic blades (so far)");
    if (m.has("aerodynamics")) {
      const MapReader a(m.at("aerodynamics"), kAeroKeys);
      if (c.rotor.hub.enabled)
        m.at("aerodynamics")
            .fail("aerodynamics on rigid blades on a moving hub are not modelled yet; expected "
                  "either the hub or the aerodynamics");
      if (a.has("inflow") && a.at("inflow").node.IsScalar() &&
          a.at("inflow").node.Scalar() != "none" && a.at("inflow").node.Scalar() != "uniform")
        a.at("inflow").wrong("none | uniform (the inflow models of rigid blades so far)");
      if (!(c.rotor.rigid_blade.length > 0.0) ||
          !MapReader(MapReader(m.at("rotor"), kRotorKeys).at("rigid_blade"), kRigidBladeKeys)
               .has("length"))
        m.at("aerodynamics")
            .fail("aerodynamics on a rigid blade need its length; expected rotor.rigid_blade.length "
                  "(a uniform rod) instead of first_moment and second_moment");
    }
    if (c.analysis == "march") {
      // The labels of the rotor's coordinates (rotor/rotor_model.cpp).
      std::vector<std::string> labels;
      for (int k = 1; k <= c.rotor.blades; ++k)
        labels.push_back("blade" + std::to_string(k) + "." + c.rotor.rigid_blade.hinge);
      if (c.rotor.hub.enabled) {
        labels.push_back("hub.x");
        labels.push_back("hub.y");
      }
      const MapReader march(m.at("march"), kMarchKeys);
      for (size_t i = 0; i < c.march.initial.size(); ++i)
        if (std::find(labels.begin(), labels.end(), c.march.initial[i].first) == labels.end())
          throw InputError(location(march.at("initial").file, c.march.initial_lines[i]),
                           march.path("initial") + "[" + std::to_string(i) + "].coordinate",
                           "found '" + c.march.initial[i].first + "'; expected one of: " +
                               join(labels, " | "));
    }
  }
  if (c.analysis == "march" && !c.rotor.rigid_blade.enabled && !c.march.initial.empty())
    MapReader(m.at("march"), kMarchKeys)
        .at("initial")
        .fail("initial coordinates are for rigid_blade rotors (hinge angles, hub) so far; "
              "expected no 'initial' with elastic blades");
  if (m.has("loads")) {
    const std::string expected = "a list of load maps (" + map_with_keys(kLoadKeys) + ")";
    for (const Value& entry : m.at("loads").list(expected, 0)) {
      c.loads.push_back(read_load(entry, c.rotor.blade.length));
    }
  }
  if (m.has("aerodynamics")) {
    // Rigid blades: sections along the blade from the hinge.
    const bool rigid = c.rotor.rigid_blade.enabled;
    c.aero = read_aero(m.at("aerodynamics"), std::filesystem::path(path).parent_path(),
                       rigid ? c.rotor.rigid_blade.length : c.rotor.blade.length);
    // The tip radius of a straight blade; a cut-out at or beyond it leaves no airfoil.
    const double tip =
        rigid ? c.rotor.rigid_blade.hinge_offset + c.rotor.rigid_blade.length
              : c.rotor.hub_radius + c.rotor.blade.length * std::cos(c.rotor.precone);
    const MapReader a(m.at("aerodynamics"), kAeroKeys);
    // In edgewise flight the freestream turns with the blades: the linearized rotor is
    // periodic in every frame, and modes at a frozen azimuth would be wrong numbers.
    const bool modes = c.analysis == "eigen" || c.analysis == "fan_plot" ||
                       c.analysis == "collective_sweep" || c.analysis == "parameter_sweep";
    if (modes && c.aero.forward_velocity * std::cos(c.aero.shaft_tilt) > 1e-9)
      MapReader(a.at("flight"), kFlightKeys)
          .at("forward_velocity")
          .fail("found forward flight with analysis " + c.analysis +
                ": the rotor's equations are periodic in edgewise flight (the freestream turns "
                "with the blades), so modes at a frozen azimuth would be wrong; Floquet analysis "
                "is not there yet; expected analysis march or equilibrium, or no edgewise "
                "freestream");
    if (a.has("root_cutout") && !(c.aero.root_cutout < tip))
      a.at("root_cutout")
          .wrong("a radius below the blade tip (" + format(tip) +
                 " m from the shaft): at or beyond it no airfoil remains [m]");
  }
  if (m.has("equilibrium")) c.equilibrium = read_equilibrium(m.at("equilibrium"));
  if (m.has("eigen")) c.eigen = read_eigen(m.at("eigen"));
  resolve_stability_frame(m, c);
  // Hinged elastic blades with no pitch bearing have their collective built in.
  const bool built_in_pitch = !c.rotor.rigid_blade.enabled && !c.rotor.blade.hinges.empty() &&
                              !c.rotor.blade.has_pitch_hinge();
  const bool collective_varies =
      c.analysis == "collective_sweep" ||
      (c.analysis == "parameter_sweep" && c.sweep_parameter == "rotor.collective_deg");
  if (built_in_pitch && collective_varies)
    MapReader(m.at("rotor"), kRotorKeys)
        .at("blade")
        .fail("a collective sweep needs a pitch bearing on blades with hinges (without one the "
              "collective is built into the blade outboard of its hinges); expected a blade "
              "hinge of type pitch (control: prescribed for rigid controls)");
  if (c.analysis == "parameter_sweep") {
    const SweepParameter& p = *find_sweep_parameter(c.sweep_parameter);
    if (!p.applies(c))
      MapReader(m.at("sweep"), kParameterSweepKeys)
          .at("parameter")
          .fail("found parameter " + p.name + "; it needs " + p.needs + " in the case");
    // Every point's modes need a time-invariant rotor: no edgewise freestream at any value.
    for (const double v : c.sweep_values) {
      CaseSpec point = c;
      p.apply(point, v);
      if (point.aero.forward_velocity * std::cos(point.aero.shaft_tilt) > 1e-9)
        MapReader(m.at("sweep"), kParameterSweepKeys)
            .at("parameter")
            .fail("found parameter " + p.name + " reaching edgewise flight (forward velocity " +
                  format(point.aero.forward_velocity) + " m/s at shaft tilt " +
                  format(point.aero.shaft_tilt / kDegree) +
                  " deg): its modes are periodic and a frozen azimuth would give wrong numbers; "
                  "Floquet analysis is not there yet; expected values with no edgewise component "
                  "(shaft_tilt_deg 90 or -90, or forward_velocity 0)");
    }
  }
  if (m.has("output")) c.output = MapReader(m.at("output"), kOutputKeys).text("file", "");
  return c;
}

const HingeSpec* RotorSpec::changed_hinge(const BladeChangeSpec& change) const {
  if (rigid_blade.enabled) return nullptr;
  for (const HingeSpec& h : blade.hinges)
    if (h.type == change.hinge) return &h;
  return nullptr;
}

bool RotorSpec::identical_blades() const {
  for (const BladeChangeSpec& change : blade_changes) {
    const HingeSpec* h = changed_hinge(change);
    if (change.has_damper && change.damper != (h ? h->damper : rigid_blade.damper)) return false;
    if (change.has_spring && change.spring != (h ? h->spring : rigid_blade.spring)) return false;
  }
  return true;
}

}  // namespace colibri
