#include "analysis/time_record.hpp"

#include <cmath>
#include <limits>

#include "math/rotation.hpp"
#include "rotor/operating_point.hpp"
#include "rotor/rotor_performance.hpp"
#include "structure/joint.hpp"

namespace colibri {

RootLoads::RootLoads(const RotorModel& rotor) : rotor_(rotor) {
  for (const BladeNodes& b : rotor.blades) {
    std::vector<std::pair<int, int>> list;  // (element, local node)
    if (b.nodes.empty()) {  // a rigid blade: no root node
      touching_.push_back(list);
      continue;
    }
    const auto& elements = rotor.model.elements();
    for (size_t e = 0; e < elements.size(); ++e) {
      // On a hub the root node is welded to it: the weld's reaction is the support (the
      // blade's own elements on the root node give the load it exerts).
      const int weld = rotor.model.dof_map().constraint_of(static_cast<int>(e));
      if (weld >= 0 && rotor.model.dof_map().constraints()[static_cast<size_t>(weld)].child ==
                           b.root_node)
        continue;
      for (int a = 0; a < elements[e]->node_count(); ++a)
        if (elements[e]->node(a) == b.root_node) list.emplace_back(static_cast<int>(e), a);
    }
    touching_.push_back(list);
  }
  r_.resize(rotor.model.max_element_dofs());
}

Vec6 RootLoads::operator()(const State& state, size_t blade) {
  Vec6 load = in_hub_frame(state, blade);
  const Mat3 Bt = pitched_root_frame(rotor_.blades[blade], state.controls.theta0).transpose();
  load.head<3>() = Bt * load.head<3>();
  load.tail<3>() = Bt * load.tail<3>();
  return load;
}

Vec6 RootLoads::in_hub_frame(const State& state, size_t blade) {
  Vec6 load = Vec6::Zero();
  for (const auto& [e, a] : touching_[blade]) {
    const Element& el = *rotor_.model.elements()[static_cast<size_t>(e)];
    Eigen::Ref<Eigen::VectorXd> r = r_.head(el.local_dofs());
    r.setZero();
    el.add(state, r, nullptr, JacobianCoefficients{});
    load += r.segment<6>(6 * a);
  }
  return load;
}

namespace {

// Rigid blades: each drawn as a stick from its hinge to its tip (positions rows 2b, 2b + 1,
// in H, moved with the hub), the tip's displacement in B; no root loads (NaN: the hinge
// reaction is not computed).
void fill_rigid_record(const RotorModel& rotor, const State& state, TimeRecord& rec) {
  const size_t nb = rotor.blades.size();
  Vec3 hub = Vec3::Zero();
  if (!rotor.hub_coordinates.empty()) {
    hub = Vec3(state.scalars[static_cast<size_t>(rotor.hub_coordinates[0])].q,
               state.scalars[static_cast<size_t>(rotor.hub_coordinates[1])].q, 0.0);
    if (rotor.hub_frame_fixed) hub = exp_so3(-state.frame.azimuth * Vec3::UnitZ()) * hub;
  }
  rec.positions.resize(static_cast<Eigen::Index>(2 * nb), 3);
  for (size_t b = 0; b < nb; ++b) {
    const BladeNodes& bn = rotor.blades[b];
    const double angle = state.scalars[static_cast<size_t>(bn.coordinate)].q;
    const Vec3 hinge = bn.hinge_offset * bn.r_hat + hub;
    const Vec3 tip = hinge + bn.length * (exp_so3(angle * bn.hinge_axis) * bn.r_hat);
    const Vec3 tip0 = (bn.hinge_offset + bn.length) * bn.r_hat;
    const auto row = static_cast<Eigen::Index>(b);
    rec.positions.row(2 * row) = hinge.transpose();
    rec.positions.row(2 * row + 1) = tip.transpose();
    rec.tip_deflection.row(row) = (bn.root_frame.transpose() * (tip - tip0)).transpose();
    rec.root_loads.row(row).setConstant(std::numeric_limits<double>::quiet_NaN());
  }
}

}  // namespace

void fill_record(const RotorModel& rotor, const State& state, double omega, double azimuth,
                 RootLoads& root_loads, TimeRecord& rec) {
  const size_t nb = rotor.blades.size();
  rec.time = state.time;
  rec.omega = omega;
  rec.azimuth = azimuth;
  rec.tip_deflection.resize(static_cast<Eigen::Index>(nb), 3);
  rec.root_loads.resize(static_cast<Eigen::Index>(nb), 6);
  // The model's scalars, then the hinge angles of elastic blades (labels: run_march).
  Eigen::Index hinges = 0;
  for (const BladeNodes& bn : rotor.blades) hinges += static_cast<Eigen::Index>(bn.hinges.size());
  rec.coordinates.resize(static_cast<Eigen::Index>(state.scalars.size()) + hinges);
  Eigen::Index c = 0;
  for (size_t i = 0; i < state.scalars.size(); ++i) rec.coordinates[c++] = state.scalars[i].q;
  for (const BladeNodes& bn : rotor.blades)
    for (const Joint* j : bn.hinges) rec.coordinates[c++] = j->angle(state);
  // Rigid blades too (their strips are rotor.rigid_strips).
  if (rotor.aero) {
    const RotorPerformance p = rotor_performance(rotor, state);
    rec.thrust = p.thrust;
    rec.power = p.power;
    rec.inflow = p.inflow;
    rec.air_force = p.force;
    rec.air_moment = p.moment;
    rec.induced_power = p.induced_power;
    rec.parasite_power = p.parasite_power;
    rec.profile_power = p.profile_power;
    rec.mach_out_of_range = p.mach_out_of_range;
    Eigen::Index count = 0;
    for (const RotorPerformance::Station& st : p.stations) count += st.blade == 0 ? 1 : 0;
    rec.airload_radius.resize(count);
    rec.airload_m2cn.resize(count);
    rec.airload_m2cm.resize(count);
    Eigen::Index k = 0;
    for (const RotorPerformance::Station& st : p.stations) {
      if (st.blade != 0) continue;
      const double m2 = st.mach * st.mach;
      rec.airload_radius[k] = st.radius;
      rec.airload_m2cn[k] = m2 * (st.cl * std::cos(st.alpha) + st.cd * std::sin(st.alpha));
      rec.airload_m2cm[k++] = m2 * st.cm;
    }
    rec.bemt_unconverged = p.bemt_unconverged;
  }
  if (!rotor.blades.empty() && rotor.blades[0].nodes.empty()) {
    fill_rigid_record(rotor, state, rec);
    return;
  }
  for (size_t b = 0; b < nb; ++b) {
    const BladeNodes& bn = rotor.blades[b];
    const int tip = bn.nodes.back();
    const double theta0 = state.controls.theta0;
    const Vec3 d = pitched_root_frame(bn, theta0).transpose() *
                   (state.nodes[static_cast<size_t>(tip)].x - pitched_reference(rotor, bn, theta0, tip));
    rec.tip_deflection.row(static_cast<Eigen::Index>(b)) = d.transpose();
    rec.root_loads.row(static_cast<Eigen::Index>(b)) = root_loads(state, b).transpose();
  }
  rec.positions.resize(static_cast<Eigen::Index>(state.nodes.size()), 3);
  for (size_t i = 0; i < state.nodes.size(); ++i)
    rec.positions.row(static_cast<Eigen::Index>(i)) = state.nodes[i].x.transpose();
}


}  // namespace colibri
