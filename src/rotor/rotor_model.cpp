#include "rotor/rotor_model.hpp"

#include <cmath>
#include <string>

#include "io/input_error.hpp"
#include "math/rotation.hpp"
#include "structure/finite_volume_beam.hpp"
#include "structure/point_load.hpp"
#include "structure/spanwise_sections.hpp"

namespace colibri {

namespace {

// Reference geometry of a blade at arc length s, in the root frame B.
struct Reference {
  Vec3 curvature;  // (0, k_flap, k_lag) [1/m]
  Vec3 position(double s) const { return s * tangent_so3(s * curvature) * Vec3::UnitX(); }
  Mat3 line_frame(double s) const { return exp_so3(s * curvature); }
};

Mat3 twist_frame(double twist) { return exp_so3(twist * Vec3::UnitX()); }

// Rigid inertia of the blade volume between arc lengths s_lo and s_hi, about the node at
// (x_node, R_node), all in B. Gauss-Legendre over the volume (6 points: exact for the
// polynomial parts of a linearly varying section on a straight blade).
RigidInertia volume_inertia(const SpanwiseSections& sections, const Reference& ref, double s_lo,
                            double s_hi, const Vec3& x_node, const Mat3& R_node) {
  static const double xg[6] = {-0.9324695142031521, -0.6612093864662645, -0.2386191860831969,
                               0.2386191860831969,  0.6612093864662645,  0.9324695142031521};
  static const double wg[6] = {0.1713244923791704, 0.3607615730481386, 0.4679139345726910,
                               0.4679139345726910, 0.3607615730481386, 0.1713244923791704};
  double m = 0.0;
  Vec3 S = Vec3::Zero();
  Mat3 J = Mat3::Zero();
  const double half = 0.5 * (s_hi - s_lo);
  for (int q = 0; q < 6; ++q) {
    const double s = 0.5 * (s_lo + s_hi) + half * xg[q];
    const double ds = half * wg[q];
    const SectionSpec sec = sections.at(s);
    const Mat3 R = ref.line_frame(s) * twist_frame(sec.twist);
    const Vec3 d = ref.position(s) + R * Vec3(0.0, sec.cg_lag, sec.cg_flap) - x_node;
    const Mat3 dx = skew(d);
    m += sec.mass * ds;
    S += sec.mass * d * ds;
    J += (-sec.mass * dx * dx + R * sec.inertia * R.transpose()) * ds;
  }
  RigidInertia body;
  body.mass = m;
  body.offset = m > 0.0 ? Vec3(R_node.transpose() * S / m) : Vec3::Zero();
  body.inertia = R_node.transpose() * J * R_node;
  return body;
}

}  // namespace

std::unique_ptr<RotorModel> build_rotor_model(const CaseSpec& spec) {
  auto rotor = std::make_unique<RotorModel>();
  const BladeSpec& blade = spec.rotor.blade;
  const int ne = blade.elements;
  const double L = blade.length;
  const double h = L / (2.0 * ne);  // node spacing in arc length
  if (!(h > 1e-9))
    throw InputError(spec.path, "rotor.blade.elements",
                     "coincident nodes: length / (2 elements) = " + std::to_string(h) +
                         " m; use fewer elements or a longer blade");
  const SpanwiseSections sections(blade.sections);
  Reference ref;
  ref.curvature = Vec3(0.0, blade.curvature_flap, blade.curvature_lag);
  const int nb = spec.rotor.blades;

  for (int k = 0; k < nb; ++k) {
    BladeNodes bn;
    const double azimuth = 2.0 * M_PI * k / nb;
    bn.root_frame = exp_so3(azimuth * Vec3::UnitZ()) * exp_so3(-spec.rotor.precone * Vec3::UnitY());
    const Vec3 root = exp_so3(azimuth * Vec3::UnitZ()) * Vec3(spec.rotor.hub_radius, 0.0, 0.0);
    const Mat3& RB = bn.root_frame;
    std::vector<Vec3> x_B;
    std::vector<Mat3> R_B;
    for (int i = 0; i <= 2 * ne; ++i) {
      const double s = i * h;
      x_B.push_back(ref.position(s));
      R_B.push_back(ref.line_frame(s) * twist_frame(sections.at(s).twist));
      Node node;
      node.label = "blade" + std::to_string(k + 1) + ".node" + std::to_string(i);
      node.x0 = root + RB * x_B.back();
      node.R0 = RB * R_B.back();
      node.clamped = (i == 0 && blade.root == "clamped");
      bn.nodes.push_back(rotor->model.add_node(node));
      bn.span.push_back(s);
    }
    for (int e = 0; e < ne; ++e) {
      const int i0 = 2 * e;
      std::array<int, 3> nodes;
      std::array<Vec3, 3> x0;
      std::array<Mat3, 3> R0;
      for (int j = 0; j < 3; ++j) {
        nodes[j] = bn.nodes[i0 + j];
        x0[j] = rotor->model.nodes()[nodes[j]].x0;
        R0[j] = rotor->model.nodes()[nodes[j]].R0;
      }
      const double s_mid = (i0 + 1) * h;
      const double s_a = s_mid - FiniteVolumeBeam::xi_eval * h;
      const double s_b = s_mid + FiniteVolumeBeam::xi_eval * h;
      const std::array<Mat6, 2> D = {sections.at(s_a).stiffness, sections.at(s_b).stiffness};
      // Node-centred volumes in arc length: [s_0, s_a], [s_a, s_b], [s_b, s_2].
      const double bounds[4] = {(i0)*h, s_a, s_b, (i0 + 2) * h};
      std::array<RigidInertia, 3> inertia;
      for (int j = 0; j < 3; ++j)
        inertia[j] =
            volume_inertia(sections, ref, bounds[j], bounds[j + 1], x_B[i0 + j], R_B[i0 + j]);
      rotor->model.add_element(std::make_unique<FiniteVolumeBeam>(
          "blade" + std::to_string(k + 1) + ".beam" + std::to_string(e + 1), nodes, x0, R0, D,
          inertia));
    }
    for (size_t l = 0; l < spec.loads.size(); ++l) {
      const LoadSpec& load = spec.loads[l];
      const int i = static_cast<int>(std::lround(load.r / h));
      LoadHistory history;
      history.type = load.history.type == "harmonic" ? LoadHistory::Type::harmonic
                     : load.history.type == "pulse"  ? LoadHistory::Type::pulse
                                                     : LoadHistory::Type::constant;
      history.frequency = load.history.frequency;
      history.phase = load.history.phase;
      history.t_on = load.history.t_on;
      history.t_off = load.history.t_off;
      rotor->model.add_element(std::make_unique<PointLoad>(
          "load" + std::to_string(l + 1) + ".blade" + std::to_string(k + 1), bn.nodes[i],
          RB * load.force, RB * load.moment, history));
    }
    rotor->blades.push_back(std::move(bn));
  }
  rotor->model.finalize();
  return rotor;
}

}  // namespace colibri
