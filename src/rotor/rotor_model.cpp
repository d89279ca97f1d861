#include "rotor/rotor_model.hpp"

#include <gsl/gsl_integration.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>

#include "aero/inflow.hpp"
#include "math/rotation.hpp"
#include "rotor/operating_point.hpp"
#include "spec/input_error.hpp"
#include "structure/finite_volume_beam.hpp"
#include "structure/hinged_rigid_blade.hpp"
#include "structure/hub_node.hpp"
#include "structure/joint.hpp"
#include "structure/point_load.hpp"
#include "structure/rigid_body.hpp"
#include "structure/spanwise_sections.hpp"

namespace colibri {

namespace {

// Reference geometry of a blade at arc length s, in the root frame B.
// Outboard of a kink (sweep and droop) the line continues turned by K about the kink point.
struct Reference {
  Vec3 curvature;      // (0, k_flap, k_lag) [1/m]
  double kink = -1.0;  // arc length of the kink, < 0: none
  Mat3 K = Mat3::Identity();
  Vec3 position(double s) const {
    if (kink < 0.0 || s <= kink) return unkinked(s);
    return unkinked(kink) + K * (unkinked(s) - unkinked(kink));
  }
  // At the kink itself the inboard frame unless `outboard`.
  Mat3 line_frame(double s, bool outboard = false) const {
    const Mat3 F = exp_so3(s * curvature);
    return kink >= 0.0 && (s > kink || (outboard && s == kink)) ? Mat3(K * F) : F;
  }
  Vec3 unkinked(double s) const { return s * tangent_so3(s * curvature) * Vec3::UnitX(); }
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

// Aerodynamic stations of the blades: Gauss points in each node volume, over the part of
// the volume outboard of the root cut-out (straight reference lines map arc length to
// radius linearly; curved ones through the reference position).
class AeroBuilder {
 public:
  AeroBuilder(const CaseSpec& spec, const Reference& ref, RotorModel& rotor)
      : spec_(spec), ref_(ref), a_(spec.aero) {
    auto env = std::make_shared<RotorAeroEnvironment>();
    env->density = a_.density;
    env->speed_of_sound = a_.speed_of_sound;
    env->blades = spec.rotor.blades;
    env->tip_radius = radius(spec.rotor.blade.length);
    env->inflow = a_.inflow == "none"          ? InflowModel::none
                  : a_.inflow == "uniform"     ? InflowModel::uniform
                  : a_.inflow == "linear"      ? InflowModel::linear
                  : a_.inflow == "pitt_peters" ? InflowModel::pitt_peters
                                               : InflowModel::blade_element_momentum;
    env->tip_loss = a_.tip_loss;
    env->kx = a_.kx;
    env->ky = a_.ky;
    rotor.aero = env;
    for (const AeroSectionSpec& sec : a_.sections) {
      std::shared_ptr<const AirfoilTable> table;
      for (size_t i = 0; i < files_.size(); ++i)
        if (files_[i] == sec.airfoil) table = rotor.airfoils[i];
      if (!table) {
        table = load_airfoil(sec.airfoil);
        files_.push_back(sec.airfoil);
        rotor.airfoils.push_back(table);
      }
      tables_.push_back(table.get());
    }
    if (env->inflow == InflowModel::uniform || env->inflow == InflowModel::linear ||
        env->inflow == InflowModel::pitt_peters) {
      // Starting guess: hover momentum and blade-element theory with a = 2 pi at 0.75 R
      // (Leishman 3.3); Omega from the case.
      const double R = env->tip_radius;
      const double omega = std::max(spec.omega, spec.speed.omega);
      double chord = 0.0;
      for (const AeroSectionSpec& sec : a_.sections) chord += sec.chord / a_.sections.size();
      const double sigma = spec.rotor.blades * chord / (M_PI * R);
      const SpanwiseSections sections(spec.rotor.blade.sections);
      const double theta =
          std::max(0.0, spec.rotor.collective + sections.at(0.75 * spec.rotor.blade.length).twist);
      const double sa = sigma * 2.0 * M_PI;
      rotor.inflow_guess.omega = omega;
      rotor.inflow_guess.solidity_slope = sa;
      rotor.inflow_guess.tip_radius = R;
      rotor.inflow_guess.twist_75 = sections.at(0.75 * spec.rotor.blade.length).twist;
      const double lambda = sa / 16.0 * (std::sqrt(1.0 + 32.0 * theta / (3.0 * sa)) - 1.0);
      Scalar s;
      s.label = "rotor.inflow";
      s.unit = "m/s";
      s.scale = std::max(1.0, 0.05 * omega * R);
      s.initial = lambda * omega * R;
      s.algebraic = env->inflow != InflowModel::pitt_peters;
      rotor.inflow_state = rotor.model.add_scalar(s);
      rotor.inflow_states.push_back(rotor.inflow_state);
      if (env->inflow == InflowModel::pitt_peters) {
        for (const char* name : {"rotor.inflow_sine", "rotor.inflow_cosine"}) {
          Scalar cyclic = s;
          cyclic.label = name;
          cyclic.initial = 0.0;
          rotor.inflow_states.push_back(rotor.model.add_scalar(cyclic));
        }
      }
    }
    table_ = gsl_integration_glfixed_table_alloc(static_cast<size_t>(a_.stations));
  }
  ~AeroBuilder() { gsl_integration_glfixed_table_free(table_); }
  AeroBuilder(const AeroBuilder&) = delete;
  AeroBuilder& operator=(const AeroBuilder&) = delete;

  // Distance of the reference line at arc length s from the shaft.
  double radius(double s) const {
    const Vec3 x = Vec3(spec_.rotor.hub_radius, 0.0, 0.0) +
                   exp_so3(-spec_.rotor.precone * Vec3::UnitY()) * ref_.position(s);
    return std::hypot(x.x(), x.y());
  }

  // Stations of the node volume [s_lo, s_hi] owned by local node `owner` of the element
  // centred at s_mid (half length h).
  void add_stations(double s_lo, double s_hi, int owner, double s_mid, double h,
                    std::vector<AeroStation>& out) const {
    // Arc length of the cut-out: bisection on the monotone radius(s).
    double lo = 0.0, hi = spec_.rotor.blade.length;
    if (radius(lo) >= a_.root_cutout) {
      hi = lo;
    } else if (radius(hi) <= a_.root_cutout) {
      lo = hi;
    } else {
      for (int it = 0; it < 100; ++it) {
        const double mid = 0.5 * (lo + hi);
        (radius(mid) < a_.root_cutout ? lo : hi) = mid;
      }
    }
    const double s_cut = hi;
    const double a = std::max(s_lo, s_cut), b = s_hi;
    if (!(b > a)) return;
    for (size_t i = 0; i < table_->n; ++i) {
      double s = 0.0, w = 0.0;
      gsl_integration_glfixed_point(a, b, i, &s, &w, table_);
      AeroStation st;
      st.xi = (s - s_mid) / h;
      st.weight = w;
      st.owner = owner;
      st.radius = radius(s);
      section_at(s, st);
      out.push_back(st);
    }
  }

 private:
  void section_at(double s, AeroStation& st) const {
    const std::vector<AeroSectionSpec>& secs = a_.sections;
    if (secs.size() == 1) {
      st.chord = secs[0].chord;
      st.ac_offset = secs[0].ac_offset;
      st.airfoil = tables_[0];
      return;
    }
    size_t i = 0;
    while (i + 2 < secs.size() && s > secs[i + 1].r) ++i;
    const double t = std::clamp((s - secs[i].r) / (secs[i + 1].r - secs[i].r), 0.0, 1.0);
    st.chord = (1.0 - t) * secs[i].chord + t * secs[i + 1].chord;
    st.ac_offset = (1.0 - t) * secs[i].ac_offset + t * secs[i + 1].ac_offset;
    st.airfoil = tables_[i];
    if (tables_[i + 1] != tables_[i]) {
      st.airfoil_outboard = tables_[i + 1];
      st.blend = t;
    }
  }

  const CaseSpec& spec_;
  const Reference& ref_;
  const AeroSpec& a_;
  std::vector<std::string> files_;
  std::vector<const AirfoilTable*> tables_;
  gsl_integration_glfixed_table* table_ = nullptr;
};

}  // namespace

// Strip aerodynamics on rigid blades (no hub; inflow none or uniform momentum): Gauss
// stations over the aerodynamic span from the hinge (aerodynamics.stations of them),
// chord linear between the sections, the airfoil of the section inboard of the station.
void add_rigid_blade_aerodynamics(const CaseSpec& spec, RotorModel& rotor) {
  const AeroSpec& a = spec.aero;
  const RigidBladeSpec& rb = spec.rotor.rigid_blade;
  auto env = std::make_shared<RotorAeroEnvironment>();
  env->density = a.density;
  env->speed_of_sound = a.speed_of_sound;
  env->blades = spec.rotor.blades;
  env->tip_radius = rb.hinge_offset + rb.length;
  env->inflow = a.inflow == "none" ? InflowModel::none : InflowModel::uniform;
  rotor.aero = env;
  std::vector<const AirfoilTable*> tables;
  std::vector<std::string> files;
  for (const AeroSectionSpec& sec : a.sections) {
    size_t i = 0;
    while (i < files.size() && files[i] != sec.airfoil) ++i;
    if (i == files.size()) {
      rotor.airfoils.push_back(load_airfoil(sec.airfoil));
      files.push_back(sec.airfoil);
    }
    tables.push_back(rotor.airfoils[i].get());
  }
  // Stations over [s_cut, L] (s from the hinge).
  const double s_cut = std::clamp(a.root_cutout - rb.hinge_offset, 0.0, rb.length);
  std::vector<RigidBladeStation> stations;
  gsl_integration_glfixed_table* gauss =
      gsl_integration_glfixed_table_alloc(static_cast<size_t>(a.stations));
  for (size_t i = 0; i < gauss->n; ++i) {
    RigidBladeStation st;
    gsl_integration_glfixed_point(s_cut, rb.length, i, &st.s, &st.weight, gauss);
    size_t k = 0;
    while (k + 1 < a.sections.size() && st.s > a.sections[k + 1].r) ++k;
    if (a.sections.size() == 1) {
      st.chord = a.sections[0].chord;
    } else {
      const size_t j = std::min(k, a.sections.size() - 2);
      const double t = std::clamp((st.s - a.sections[j].r) /
                                      (a.sections[j + 1].r - a.sections[j].r), 0.0, 1.0);
      st.chord = (1.0 - t) * a.sections[j].chord + t * a.sections[j + 1].chord;
    }
    st.airfoil = tables[k];
    stations.push_back(st);
  }
  gsl_integration_glfixed_table_free(gauss);
  if (env->inflow == InflowModel::uniform) {
    // Starting guess: hover momentum and blade-element theory with a = 2 pi (Leishman 3.3).
    const double R = env->tip_radius, omega = spec.omega;
    double chord = 0.0;
    for (const AeroSectionSpec& sec : a.sections) chord += sec.chord / a.sections.size();
    const double sa = spec.rotor.blades * chord / (M_PI * R) * 2.0 * M_PI;
    const double theta = std::max(0.0, spec.rotor.collective);
    rotor.inflow_guess.omega = omega;
    rotor.inflow_guess.solidity_slope = sa;
    rotor.inflow_guess.tip_radius = R;
    Scalar v0;
    v0.label = "rotor.inflow";
    v0.unit = "m/s";
    v0.scale = std::max(1.0, 0.05 * omega * R);
    v0.initial = sa / 16.0 * (std::sqrt(1.0 + 32.0 * theta / (3.0 * sa)) - 1.0) * omega * R;
    v0.algebraic = true;
    rotor.inflow_state = rotor.model.add_scalar(v0);
    rotor.inflow_states.push_back(rotor.inflow_state);
    rotor.model.add_element(
        std::make_unique<MomentumInflow>("rotor.momentum_inflow", rotor.inflow_state, env));
  }
  const int nb = spec.rotor.blades;
  for (int k = 0; k < nb; ++k) {
    auto element = std::make_unique<RigidBladeAerodynamics>(
        "blade" + std::to_string(k + 1) + ".aero", rotor.blades[static_cast<size_t>(k)].coordinate,
        2.0 * M_PI * k / nb,
        rb.hinge == "flap" ? RigidBladeAerodynamics::Hinge::flap : RigidBladeAerodynamics::Hinge::lag,
        rb.hinge_offset, stations, env, rotor.inflow_state);
    rotor.rigid_strips.push_back(element.get());
    rotor.model.add_element(std::move(element));
  }
}

// N rigid blades on hinges, optionally on a hub with in-plane degrees of freedom.
std::unique_ptr<RotorModel> build_rigid_rotor(const CaseSpec& spec) {
  auto rotor = std::make_unique<RotorModel>();
  const RigidBladeSpec& rb = spec.rotor.rigid_blade;
  int hx = -1, hy = -1;
  if (spec.rotor.hub.enabled) {
    Scalar hub;
    hub.second_order = true;
    hub.unit = "m";
    hub.scale = 0.1;
    hub.label = "hub.x";
    hx = rotor->model.add_scalar(hub);
    hub.label = "hub.y";
    hy = rotor->model.add_scalar(hub);
  }
  // The hub's coordinates in the fixed frame for the multiblade route and for anisotropic
  // hubs, in the rotating frame otherwise (isotropic hubs: time-invariant there).
  const HubFrame hub_frame = spec.eigen.frame == "multiblade" || !spec.rotor.hub.isotropic()
                                ? HubFrame::fixed
                                : HubFrame::rotating;
  RigidBladeProperties p;
  p.mass = rb.mass;
  p.first_moment = rb.first_moment;
  p.second_moment = rb.second_moment;
  p.hinge_offset = rb.hinge_offset;
  p.piecewise = rb.damper_law == "piecewise_linear";
  p.knee_rate = rb.damper_knee_rate;
  p.post_knee = rb.damper_post_knee;
  const int nb = spec.rotor.blades;
  for (int k = 0; k < nb; ++k) {
    p.spring = rb.spring;
    p.damper = rb.damper;
    p.piecewise = rb.damper_law == "piecewise_linear";
    for (const BladeChangeSpec& change : spec.rotor.blade_changes)
      if (change.blade == k + 1) {
        if (change.has_spring) p.spring = change.spring;
        if (change.has_damper) {  // a changed damper is linear: 0 is an inoperative one
          p.damper = change.damper;
          p.piecewise = false;
        }
      }
    Scalar angle;
    angle.second_order = true;
    angle.unit = "rad";
    angle.label = "blade" + std::to_string(k + 1) + "." + rb.hinge;
    const int q = rotor->model.add_scalar(angle);
    rotor->model.add_element(std::make_unique<HingedRigidBlade>(
        angle.label, q, 2.0 * M_PI * k / nb,
        rb.hinge == "flap" ? HingedRigidBlade::Hinge::flap : HingedRigidBlade::Hinge::lag, p, hx,
        hy, hub_frame));
    BladeNodes bn;
    bn.root_frame = exp_so3(2.0 * M_PI * k / nb * Vec3::UnitZ());
    bn.coordinate = q;
    bn.r_hat = bn.root_frame.col(0);
    bn.hinge_axis = rb.hinge == "flap" ? Vec3(bn.r_hat.cross(Vec3::UnitZ())) : Vec3::UnitZ();
    bn.hinge_offset = rb.hinge_offset;
    bn.length = rb.length > 0.0 ? rb.length : 1.5 * rb.second_moment / rb.first_moment;
    rotor->blades.push_back(std::move(bn));
  }
  if (spec.rotor.hub.enabled) {
    const HubSpec& h = spec.rotor.hub;
    HubSupportProperties hp;
    hp.mass_x = h.mass_x;
    hp.mass_y = h.mass_y;
    hp.stiffness_x = h.stiffness_x;
    hp.stiffness_y = h.stiffness_y;
    hp.damping_x = h.damping_x;
    hp.damping_y = h.damping_y;
    rotor->model.add_element(std::make_unique<HubSupport>("hub", hx, hy, hp, hub_frame));
    rotor->hub_coordinates = {hx, hy};
    rotor->hub_frame_fixed = hub_frame == HubFrame::fixed;
  }
  if (spec.aero.enabled) add_rigid_blade_aerodynamics(spec, *rotor);
  rotor->model.finalize();
  return rotor;
}

namespace {

// The stiffest section's EA [N]: reactions count in Newton's tests relative to the force of
// 1e-6 strain of it (at least 1 N).
double reaction_scale(const CaseSpec& spec) {
  double ea = 0.0;
  for (const SectionSpec& sec : spec.rotor.blade.sections) ea = std::max(ea, sec.stiffness(0, 0));
  return std::max(1.0, 1e-6 * ea);
}

// The multipliers of a joint: multiplier model scalars `name.reaction1..m` in N.
std::array<int, 6> add_multipliers(RotorModel& rotor, const std::string& name, JointKind kind,
                                   double scale) {
  std::array<int, 6> lambda{};
  for (int i = 0; i < Joint::equations(kind); ++i) {
    Scalar sc;
    sc.label = name + ".reaction" + std::to_string(i + 1);
    sc.scale = scale;
    sc.unit = "N";
    sc.multiplier = true;
    lambda[static_cast<size_t>(i)] = rotor.model.add_scalar(sc);
  }
  return lambda;
}

// Joins node `parent` to its coincident copy `child` by the joint of a blade hinge (revolute;
// prescribed for a rigidly controlled pitch bearing; spherical, its spring the pitch link)
// (multipliers: algebraic scalars in N) and returns the child. Axes in the blade's unpitched
// line frame F_L at the station: flap about -y (flap up positive), lag about +z (lead
// positive), pitch about the span axis x (nose up positive).
int add_hinge(const CaseSpec& spec, const HingeSpec& hinge, int k, double azimuth,
              const Mat3& F_L, const Vec3& x0, const Mat3& R0, int parent, int child,
              RotorModel& rotor, BladeNodes& bn, bool listed = true) {
  JointProperties p;
  p.kind = hinge.type == "pitch" && hinge.control == "prescribed" ? JointKind::prescribed
           : hinge.type == "spherical"                            ? JointKind::spherical
                                                                  : JointKind::revolute;
  p.point = x0;
  p.axis = hinge.type == "flap"  ? Vec3(-F_L.col(1))
           : hinge.type == "lag" ? Vec3(F_L.col(2))
                                 : Vec3(F_L.col(0));
  p.length = std::max(0.1 * spec.rotor.blade.length, 1e-3);
  p.spring = hinge.spring;
  p.damper = hinge.damper;
  p.damper_piecewise = hinge.damper_law == "piecewise_linear";
  p.damper_knee_rate = hinge.damper_knee_rate;
  p.damper_post_knee = hinge.damper_post_knee;
  p.spring_piecewise = hinge.spring_law == "piecewise_linear";
  p.spring_knee = hinge.spring_knee;
  p.spring_post_knee = hinge.spring_post_knee;
  for (const BladeChangeSpec& change : spec.rotor.blade_changes)  // a damper-failure study
    if (change.blade == k + 1 && change.hinge == hinge.type) {
      // A changed spring or damper is linear (damper 0: an inoperative damper).
      if (change.has_spring) {
        p.spring = change.spring;
        p.spring_piecewise = false;
      }
      if (change.has_damper) {
        p.damper = change.damper;
        p.damper_piecewise = false;
      }
    }
  const bool pitch = hinge.type == "pitch" || hinge.type == "spherical";
  if (pitch) {  // the pitch bearing follows the swashplate (the state's controls)
    p.follows_controls = true;
    p.command_azimuth = azimuth;
  }
  const std::string name = "blade" + std::to_string(k + 1) + "." + hinge.type + "_hinge";
  const std::array<int, 6> lambda = add_multipliers(rotor, name, p.kind, reaction_scale(spec));
  auto joint = std::make_unique<Joint>(name, parent, child, x0, R0, x0, R0, p, lambda);
  if (pitch) {
    bn.pitch_joint = joint.get();
    bn.pitched_from = child;
    bn.pitch_point = x0;
    bn.pitch_axis = p.axis;
  }
  if (listed) {  // (the implicit pitch bearing of a hinged blade is not a listed hinge)
    bn.hinges.push_back(joint.get());
    bn.hinge_types.push_back(hinge.type);
  }
  rotor.model.add_element(std::move(joint));
  return child;
}

// Welds node `child` to node `parent` (a prescribed joint: all six relative motions fixed
// as in the reference, or turned about the child's span axis by the controls at blade
// azimuth `pitch_azimuth` when that is given: the root of a blade on a hub with no pitch
// bearing), at the child's reference position. Returns the joint.
const Joint* add_weld(const CaseSpec& spec, const std::string& name, int parent, int child,
                      const Node& parent_node, const Node& child_node, RotorModel& rotor,
                      const double* pitch_azimuth = nullptr) {
  JointProperties p;
  p.kind = JointKind::prescribed;
  p.point = child_node.x0;
  p.axis = child_node.R0.col(0);
  p.length = std::max(0.1 * spec.rotor.blade.length, 1e-3);
  if (pitch_azimuth) {
    p.follows_controls = true;
    p.command_azimuth = *pitch_azimuth;
  }
  const std::array<int, 6> lambda = add_multipliers(rotor, name, p.kind, reaction_scale(spec));
  auto joint = std::make_unique<Joint>(name, parent, child, parent_node.x0, parent_node.R0,
                                       child_node.x0, child_node.R0, p, lambda);
  const Joint* weld = joint.get();
  rotor.model.add_element(std::move(joint));
  return weld;
}

}  // namespace

namespace {
std::atomic<int> builds{0};
}  // namespace

int rotor_model_builds() { return builds.load(); }

std::unique_ptr<RotorModel> build_rotor_model(const CaseSpec& spec) {
  ++builds;
  if (spec.rotor.rigid_blade.enabled) {
    std::unique_ptr<RotorModel> rigid = build_rigid_rotor(spec);
    rigid->case_point = case_operating_point(spec);
    return rigid;
  }
  auto rotor = std::make_unique<RotorModel>();
  rotor->case_point = case_operating_point(spec);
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
  if (blade.kink_station >= 0.0) {
    // Sweep aft (towards -y) about z, then droop (towards -z) about y, in the blade frame.
    ref.kink = blade.kink_station;
    ref.K = exp_so3(-blade.sweep * Vec3::UnitZ()) * exp_so3(blade.droop * Vec3::UnitY());
  }
  const int nb = spec.rotor.blades;
  std::unique_ptr<AeroBuilder> aero;
  if (spec.aero.enabled) aero = std::make_unique<AeroBuilder>(spec, ref, *rotor);

  // A hub on in-plane springs (isotropic, in H): a node kept in the hub plane, unturned, by
  // an in_plane joint to the ground point (a tilting joint when the airframe rolls and
  // pitches: structure/hub_node.hpp); the blade roots are welded to it.
  int hub = -1;
  if (spec.rotor.hub.enabled) {
    const HubSpec& h = spec.rotor.hub;
    Node ground;
    ground.label = "ground";
    ground.clamped = true;
    const int g = rotor->model.add_node(ground);
    Node node;
    node.label = "hub";
    hub = rotor->model.add_node(node);
    JointProperties p;
    p.kind = h.tilts ? JointKind::tilting : JointKind::in_plane;
    p.axis = Vec3::UnitZ();
    p.length = std::max(0.1 * blade.length, 1e-3);
    const std::array<int, 6> lambda =
        add_multipliers(*rotor, "hub.plane", p.kind, std::max(1.0, h.mass_x * 9.81));
    rotor->model.add_element(std::make_unique<Joint>("hub.plane", g, hub, Vec3::Zero(),
                                                     Mat3::Identity(), Vec3::Zero(),
                                                     Mat3::Identity(), p, lambda));
    HubNodeProperties hp;
    hp.mass = h.mass_x;
    hp.stiffness = h.stiffness_x;
    hp.damping = h.damping_x;
    hp.tilts = h.tilts;
    hp.tilt_inertia = h.tilt_inertia;
    hp.tilt_stiffness = h.tilt_stiffness;
    hp.tilt_damping = h.tilt_damping;
    hp.centre_below_hub = h.centre_below_hub;
    rotor->model.add_element(std::make_unique<HubNode>("hub", hub, hp, Vec3::UnitZ()));
    rotor->hub_node = hub;
  }

  for (int k = 0; k < nb; ++k) {
    BladeNodes bn;
    const double azimuth = 2.0 * M_PI * k / nb;
    bn.azimuth = azimuth;
    bn.root_frame =
        exp_so3(azimuth * Vec3::UnitZ()) * exp_so3(-spec.rotor.precone * Vec3::UnitY());
    const Vec3 root = exp_so3(azimuth * Vec3::UnitZ()) * Vec3(spec.rotor.hub_radius, 0.0, 0.0);
    const Mat3& RB = bn.root_frame;
    std::vector<Vec3> x_B;
    std::vector<Mat3> R_B;
    // A hinge splits the blade at its station: the inboard part ends on node_in[i], then
    // one coincident node per hinge, each joined to the previous one; the outboard part
    // starts on node_out[i].
    std::vector<int> node_in, node_out;
    // Where the controls pitch the blade: through its pitch bearing; with neither a bearing
    // nor hinges, at its root. A blade on hinges with no pitch bearing has its collective
    // built into its geometry (outboard of the hinge axes, which stay in the hub's plane):
    // the case's collective, fixed (RotorModel::fixed_pitch).
    bool pitch_bearing = false;
    for (const HingeSpec& hinge : blade.hinges)
      pitch_bearing = pitch_bearing || hinge.type == "pitch" || hinge.type == "spherical";
    const bool root_pitch = !pitch_bearing && blade.hinges.empty();
    const Mat3 R_unpitched = RB;
    if (!pitch_bearing && !root_pitch) {
      bn.built_in_pitch = spec.rotor.collective;
      bn.root_frame = RB * exp_so3(spec.rotor.collective * Vec3::UnitX());
      rotor->fixed_pitch = true;
    }
    for (int i = 0; i <= 2 * ne; ++i) {
      const double s = i * h;
      x_B.push_back(ref.position(s));
      R_B.push_back(ref.line_frame(s) * twist_frame(sections.at(s).twist));
      Node node;
      node.label = "blade" + std::to_string(k + 1) + ".node" + std::to_string(i);
      node.x0 = root + bn.root_frame * x_B.back();
      node.R0 = bn.root_frame * R_B.back();
      node.clamped = (i == 0 && blade.root == "clamped");
      if (i == 0 && hub >= 0) node.clamped = false;  // welded to the hub below
      node_in.push_back(rotor->model.add_node(node));
      if (i == 0) {
        bn.root_node = node_in.back();
        if (root_pitch) {  // the controls pitch the whole blade at its root
          bn.pitched_from = bn.root_node;
          bn.pitch_point = node.x0;
          bn.pitch_axis = RB.col(0);
          if (node.clamped) bn.driven_root = bn.root_node;
        }
      }
      if (i == 0 && hub >= 0) {
        const Joint* weld =
            add_weld(spec, "blade" + std::to_string(k + 1) + ".root", hub, node_in.back(),
                     rotor->model.nodes()[static_cast<size_t>(hub)], node, *rotor,
                     root_pitch ? &azimuth : nullptr);
        if (root_pitch) bn.pitch_joint = weld;
      }
      int last = node_in.back();
      for (const HingeSpec& hinge : blade.hinges) {
        if (std::lround(hinge.station / h) != i) continue;
        Node child = node;
        child.label += "." + hinge.type;
        child.clamped = false;
        const int next = rotor->model.add_node(child);
        last = add_hinge(spec, hinge, k, azimuth, R_unpitched * ref.line_frame(s), node.x0,
                         node.R0, last, next, *rotor, bn);
      }
      if (ref.kink >= 0.0 && std::lround(ref.kink / h) == i) {
        // The kink: a coincident node in the outboard frame, welded to the inboard one.
        Node child = node;
        child.label += ".kink";
        child.clamped = false;
        child.R0 = bn.root_frame * (ref.line_frame(s, true) * twist_frame(sections.at(s).twist));
        const int next = rotor->model.add_node(child);
        add_weld(spec, "blade" + std::to_string(k + 1) + ".kink", last, next,
                 rotor->model.nodes()[static_cast<size_t>(last)], child, *rotor);
        last = next;
      }
      node_out.push_back(last);
      bn.nodes.push_back(last);
      bn.span.push_back(s);
    }
    // Rigid bodies on nodes (at a hinge or kink: on the outboard copy), about the node in
    // its frame: the body's inertia about its centre of mass plus the parallel-axis term.
    for (size_t j = 0; j < blade.masses.size(); ++j) {
      const BladeMassSpec& lump = blade.masses[j];
      RigidInertia body;
      body.mass = lump.mass;
      body.offset = lump.offset;
      const Mat3 c = skew(lump.offset);
      body.inertia = Mat3(lump.inertia.asDiagonal()) - lump.mass * c * c;
      const int node = bn.nodes[static_cast<size_t>(std::lround(lump.station / h))];
      if (rotor->model.nodes()[static_cast<size_t>(node)].clamped)
        throw InputError(spec.path, "rotor.blade.masses",
                         "mass " + std::to_string(j + 1) + " at station " +
                             std::to_string(lump.station) +
                             " m sits on the clamped root node, which does not move; expected "
                             "a station outboard of the root (or a hinge at the root)");
      rotor->model.add_element(std::make_unique<RigidBody>(
          "blade" + std::to_string(k + 1) + ".mass" + std::to_string(j + 1), node, body));
    }
    for (int e = 0; e < ne; ++e) {
      const int i0 = 2 * e;
      std::array<int, 3> nodes;
      std::array<Vec3, 3> x0;
      std::array<Mat3, 3> R0;
      for (int j = 0; j < 3; ++j) {
        nodes[j] = j == 0 ? node_out[i0] : node_in[i0 + j];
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
      // About each node's own reference (at a kink or hinge: the copy of its side), in B.
      const Mat3 RBt = bn.root_frame.transpose();
      for (int j = 0; j < 3; ++j)
        inertia[j] = volume_inertia(sections, ref, bounds[j], bounds[j + 1],
                                    RBt * (x0[j] - root), RBt * R0[j]);
      rotor->model.add_element(std::make_unique<FiniteVolumeBeam>(
          "blade" + std::to_string(k + 1) + ".beam" + std::to_string(e + 1), nodes, x0, R0, D,
          inertia));
      if (aero) {
        std::vector<AeroStation> stations;
        for (int j = 0; j < 3; ++j)
          aero->add_stations(bounds[j], bounds[j + 1], j, s_mid, h, stations);
        if (stations.empty()) continue;
        auto strip = std::make_unique<StripAerodynamics>(
            "blade" + std::to_string(k + 1) + ".aero" + std::to_string(e + 1), nodes, h,
            std::move(stations), rotor->aero, rotor->inflow_states);
        rotor->strips.push_back(strip.get());
        rotor->model.add_element(std::move(strip));
      }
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
          bn.root_frame * load.force, bn.root_frame * load.moment, history));
    }
    bn.pitched_to = static_cast<int>(rotor->model.nodes().size()) - 1;
    rotor->blades.push_back(std::move(bn));
  }
  if (aero && rotor->aero->inflow == InflowModel::pitt_peters)
    rotor->model.add_element(std::make_unique<PittPetersInflow>(
        "rotor.inflow",
        std::array<int, 3>{rotor->inflow_states[0], rotor->inflow_states[1],
                           rotor->inflow_states[2]},
        rotor->aero));
  else if (aero && rotor->inflow_state >= 0)
    rotor->model.add_element(
        std::make_unique<MomentumInflow>("rotor.inflow", rotor->inflow_state, rotor->aero));
  rotor->model.finalize();
  return rotor;
}

}  // namespace colibri
