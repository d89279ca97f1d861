// Mode tracking by the modal assurance criterion (analysis/mode_tracking.hpp): MAC's
// invariances, a crossing of two modes followed through the swap of their frequency order,
// new tracks for unmatched modes; and on the uniform rotating beam's fan plot every track
// keeps its kind (flap or lag) and its frequency rises with the rotor speed.
#include <gtest/gtest.h>

#include <complex>
#include <map>

#include "analysis/mode_tracking.hpp"
#include "analysis/run_case.hpp"
#include "io/case_reader.hpp"

using namespace colibri;

namespace {

Mode mode(double frequency, const Eigen::VectorXcd& v, const std::string& label) {
  Mode m;
  m.frequency = m.imag = frequency;
  m.vector = v;
  m.label = label;
  return m;
}

TEST(ModeTracking, ModalAssuranceInvariances) {
  Eigen::VectorXcd a(3), b(3);
  a << std::complex<double>(1, 2), 0.5, std::complex<double>(0, -1);
  b << 0.0, 1.0, 0.5;
  EXPECT_NEAR(modal_assurance(a, a), 1.0, 1e-15);
  // Any complex scale (normalization, phase) leaves it unchanged.
  EXPECT_NEAR(modal_assurance(a, std::complex<double>(-3.0, 0.7) * a), 1.0, 1e-15);
  const double ab = modal_assurance(a, b);
  EXPECT_NEAR(ab, modal_assurance(b, a), 1e-15);
  // By hand: |a^H b|^2 / (|a|^2 |b|^2) = |0.5 + 0.5 i|^2 / (6.25 * 1.25).
  EXPECT_NEAR(ab, 0.5 / (6.25 * 1.25), 1e-15);
  Eigen::VectorXcd e1 = Eigen::VectorXcd::Unit(3, 0), e2 = Eigen::VectorXcd::Unit(3, 1);
  EXPECT_EQ(modal_assurance(e1, e2), 0.0);
  EXPECT_EQ(modal_assurance(e1, Eigen::VectorXcd::Zero(3)), 0.0);
  EXPECT_EQ(modal_assurance(e1, Eigen::VectorXcd::Unit(2, 0)), 0.0);  // sizes differ
}

TEST(ModeTracking, FollowsACrossing) {
  Eigen::VectorXcd flap(3), lag(3), torsion(3);
  flap << 1.0, 0.1, 0.0;
  lag << 0.1, 1.0, 0.05;
  torsion << 0.0, 0.0, 1.0;
  SweepPoint p0, p1, p2;
  p0.modes = {mode(1.0, flap, "flap"), mode(2.0, lag, "lag")};
  // Past the crossing: lag below flap, slightly changed shapes, and a new mode.
  Eigen::VectorXcd flap1 = flap, lag1 = lag;
  flap1[1] = 0.2;
  lag1[0] = 0.2;
  p1.modes = {mode(1.8, lag1, "lag"), mode(2.1, flap1, "flap"), mode(5.0, torsion, "torsion")};
  p2.modes = {mode(1.9, torsion, "torsion")};  // matches nothing of p1 above kMinMac but torsion
  int next = 0;
  assign_tracks(nullptr, p0, next);
  EXPECT_EQ(p0.modes[0].track, 0);
  EXPECT_EQ(p0.modes[1].track, 1);
  assign_tracks(&p0, p1, next);
  EXPECT_EQ(p1.modes[0].track, 1);  // lag keeps its track through the swap of order
  EXPECT_EQ(p1.modes[1].track, 0);
  EXPECT_EQ(p1.modes[2].track, 2);  // new
  EXPECT_EQ(p1.modes[2].mac, 0.0);
  EXPECT_GT(p1.modes[0].mac, 0.9);
  assign_tracks(&p1, p2, next);
  EXPECT_EQ(p2.modes[0].track, 2);
  EXPECT_NEAR(p2.modes[0].mac, 1.0, 1e-15);
  EXPECT_EQ(next, 3);
}

TEST(ModeTracking, FanPlotTracksKeepTheirKind) {
  const Results r = run_case(read_case("cases/fan_plot_uniform_beam.yaml"), nullptr);
  // From Omega > 0 (at rest flap and lag of the square section are degenerate).
  std::map<int, std::string> kind;
  std::map<int, double> last;
  int crossings = 0;
  for (const SweepPoint& p : r.points) {
    if (p.omega == 0.0) continue;
    for (size_t i = 0; i < p.modes.size(); ++i) {
      const Mode& m = p.modes[i];
      ASSERT_GE(m.track, 0);
      if (kind.count(m.track)) {
        EXPECT_EQ(kind[m.track], m.label) << "track " << m.track << " at Omega " << p.omega;
        EXPECT_GT(m.frequency, last[m.track]) << "track " << m.track << " at Omega " << p.omega;
        EXPECT_GT(m.mac, 0.9);
      }
      kind[m.track] = m.label;
      last[m.track] = m.frequency;
      // Order by frequency against order by track: tracks cross.
      if (i > 0 && p.modes[i - 1].track > m.track) ++crossings;
    }
  }
  EXPECT_GT(crossings, 0);
}

}  // namespace
