#include "aero/rigid_blade_aerodynamics.hpp"

#include <cmath>

#include "aero/section_airloads.hpp"
#include "math/rotation.hpp"

namespace colibri {

namespace {

// One station's force per unit span in H and its derivatives with respect to the hinge
// angle beta, its rate and v_0.
struct StationForce {
  Vec3 f = Vec3::Zero();
  Vec3 d_beta = Vec3::Zero(), d_rate = Vec3::Zero(), d_inflow = Vec3::Zero();
};

}  // namespace

RigidBladeAerodynamics::RigidBladeAerodynamics(std::string label, int coordinate, double azimuth,
                                               Hinge hinge, double hinge_offset,
                                               std::vector<RigidBladeStation> stations,
                                               std::shared_ptr<const RotorAeroEnvironment> environment,
                                               int inflow_state)
    : label_(std::move(label)),
      coordinate_(coordinate),
      inflow_state_(inflow_state),
      hinge_(hinge),
      azimuth_(azimuth),
      e_(hinge_offset),
      stations_(std::move(stations)),
      env_(std::move(environment)) {
  r_hat_ = Vec3(std::cos(azimuth), std::sin(azimuth), 0.0);
  axis_ = hinge == Hinge::lag ? Vec3::UnitZ() : Vec3(r_hat_.cross(Vec3::UnitZ()));
}

double RigidBladeAerodynamics::pitch(const State& state) const {
  return state.controls.pitch(state.frame.azimuth + azimuth_);
}

RigidBladeAerodynamics::Sums RigidBladeAerodynamics::evaluate(const State& state) const {
  const ScalarState& q = state.scalars[static_cast<size_t>(coordinate_)];
  const double v0 = inflow_state_ >= 0 ? state.scalars[static_cast<size_t>(inflow_state_)].q : 0.0;
  const HubFrameMotion& fr = state.frame;
  const Vec3 z = Vec3::UnitZ();
  const Vec3 u = exp_so3(q.q * axis_) * r_hat_;
  const Vec3 du = axis_.cross(u), ddu = axis_.cross(du);
  // Section axes and their beta derivatives.
  Vec3 t, dt, n, dn;
  if (hinge_ == Hinge::flap) {
    t = z.cross(r_hat_);
    dt.setZero();
    n = u.cross(t);
    dn = du.cross(t);
  } else {
    t = du;
    dt = ddu;
    n = z;
    dn.setZero();
  }
  const double theta = pitch(state), ct = std::cos(theta), st_ = std::sin(theta);
  const Vec3 ch = ct * t + st_ * n, dch = ct * dt + st_ * dn;
  const Vec3 m = -st_ * t + ct * n, dm = -st_ * dt + ct * dn;
  const double rho = env_->density, a_sound = env_->speed_of_sound;

  Sums sum;
  for (const RigidBladeStation& st : stations_) {
    const double s = st.s;
    const Vec3 p = e_ * r_hat_ + s * u;
    const Vec3 V = fr.omega.cross(p) + s * q.v * du;
    const Vec3 w = fr.air_velocity - v0 * z - V;
    const Vec3 dw_beta = -(fr.omega.cross(s * du) + s * q.v * ddu);
    const Vec3 dw_rate = -s * du;
    const Vec3 dw_inflow = -z;
    const double u2 = ch.dot(w), u3 = m.dot(w);
    const double U = std::sqrt(u2 * u2 + u3 * u3);
    if (!(U > 1e-9)) continue;
    const double alpha = std::atan2(u3, -u2);
    const AirfoilCoefficients k =
        blended_coefficients(*st.airfoil, st.airfoil_outboard, st.blend, alpha, U / a_sound);
    const double half = 0.5 * rho * st.chord;
    const SectionAirloads L = section_airloads(k, u2, u3, half, st.chord, a_sound, true);
    StationForce sf;
    sf.f = L.f2 * ch + L.f3 * m;
    const double f2_2 = L.f2_2, f2_3 = L.f2_3, f3_2 = L.f3_2, f3_3 = L.f3_3;
    const double f2 = L.f2, f3 = L.f3;
    auto chain = [&](const Vec3& dw, double du2_axes, double du3_axes) {
      const double du2 = ch.dot(dw) + du2_axes, du3 = m.dot(dw) + du3_axes;
      return Vec3((f2_2 * du2 + f2_3 * du3) * ch + (f3_2 * du2 + f3_3 * du3) * m);
    };
    sf.d_beta = chain(dw_beta, dch.dot(w), dm.dot(w)) + f2 * dch + f3 * dm;
    sf.d_rate = chain(dw_rate, 0.0, 0.0);
    sf.d_inflow = chain(dw_inflow, 0.0, 0.0);
    // The pitch turns the section axes: d ch / d theta = m, d m / d theta = -ch.
    const Vec3 d_pitch = chain(Vec3::Zero(), u3, -u2) + f2 * m - f3 * ch;
    const double ws = st.weight * s;
    sum.Q += ws * du.dot(sf.f);
    sum.dQ_beta += ws * (ddu.dot(sf.f) + du.dot(sf.d_beta));
    sum.dQ_rate += ws * du.dot(sf.d_rate);
    sum.dQ_inflow += ws * du.dot(sf.d_inflow);
    sum.dQ_pitch += ws * du.dot(d_pitch);
    sum.T += st.weight * z.dot(sf.f);
    sum.dT_beta += st.weight * z.dot(sf.d_beta);
    sum.dT_rate += st.weight * z.dot(sf.d_rate);
    sum.dT_inflow += st.weight * z.dot(sf.d_inflow);
    sum.dT_pitch += st.weight * z.dot(d_pitch);
  }
  return sum;
}

void RigidBladeAerodynamics::add(const State& state, Eigen::Ref<Eigen::VectorXd> r,
                                 Eigen::Ref<Eigen::MatrixXd>* J,
                                 const JacobianCoefficients& c) const {
  const Sums sum = evaluate(state);
  const double Q = sum.Q, dQ_beta = sum.dQ_beta, dQ_rate = sum.dQ_rate, dQ_inflow = sum.dQ_inflow;
  const double T = sum.T, dT_beta = sum.dT_beta, dT_rate = sum.dT_rate, dT_inflow = sum.dT_inflow;
  // Aerodynamic loads are applied loads: they scale with the load factor (continuation).
  const double lf = state.load_factor;
  r[0] -= lf * Q;
  if (inflow_state_ >= 0) r[1] -= lf * T;
  if (!J) return;
  (*J)(0, 0) -= lf * (c.stiffness * dQ_beta + c.damping * dQ_rate);
  if (inflow_state_ < 0) return;
  (*J)(0, 1) -= lf * c.scalar_value() * dQ_inflow;
  (*J)(1, 0) -= lf * (c.stiffness * dT_beta + c.damping * dT_rate);
  (*J)(1, 1) -= lf * c.scalar_value() * dT_inflow;
}

void RigidBladeAerodynamics::add_pitch_derivative(const State& state, double scale,
                                                  Eigen::Ref<Eigen::VectorXd> column) const {
  const Sums sum = evaluate(state);
  column[0] -= scale * state.load_factor * sum.dQ_pitch;
  if (inflow_state_ >= 0) column[1] -= scale * state.load_factor * sum.dT_pitch;
}

BladeAirloads RigidBladeAerodynamics::loads(const State& state) const {
  const ScalarState& q = state.scalars[static_cast<size_t>(coordinate_)];
  const double v0 = inflow_state_ >= 0 ? state.scalars[static_cast<size_t>(inflow_state_)].q : 0.0;
  const HubFrameMotion& fr = state.frame;
  const Vec3 z = Vec3::UnitZ();
  const Vec3 u = exp_so3(q.q * axis_) * r_hat_;
  const Vec3 du = axis_.cross(u);
  const Vec3 t = hinge_ == Hinge::flap ? Vec3(z.cross(r_hat_)) : du;
  const Vec3 n = hinge_ == Hinge::flap ? Vec3(u.cross(t)) : z;
  const double theta = pitch(state), ct = std::cos(theta), st_ = std::sin(theta);
  const Vec3 ch = ct * t + st_ * n, m = -st_ * t + ct * n;
  BladeAirloads out;
  for (const RigidBladeStation& st : stations_) {
    const Vec3 p = e_ * r_hat_ + st.s * u;
    const Vec3 w = fr.air_velocity - v0 * z - (fr.omega.cross(p) + st.s * q.v * du);
    const double u2 = ch.dot(w), u3 = m.dot(w), U = std::hypot(u2, u3);
    if (!(U > 1e-9)) continue;
    const AirfoilCoefficients k =
        blended_coefficients(*st.airfoil, st.airfoil_outboard, st.blend, std::atan2(u3, -u2),
                             U / env_->speed_of_sound);
    const SectionAirloads L = section_airloads(k, u2, u3, 0.5 * env_->density * st.chord,
                                               st.chord, env_->speed_of_sound, false);
    const Vec3 f = st.weight * (L.f2 * ch + L.f3 * m);
    out.force += f;
    out.moment += p.cross(f);
    out.induced_power += v0 * z.dot(f);
    out.parasite_power -= f.dot(fr.air_velocity);
    out.profile_power += f.dot(w);
  }
  return out;
}

}  // namespace colibri
