#include "rotor/control_derivative.hpp"

#include <cmath>

#include "aero/rigid_blade_aerodynamics.hpp"
#include "structure/joint.hpp"

namespace colibri {

namespace {

// Adds the element-local column `local` times the weights (1, cos psi, sin psi) to B.
void scatter(const Model& model, const Element& e, const Eigen::VectorXd& local, double psi,
             Eigen::MatrixXd& B) {
  const Eigen::Vector3d w(1.0, std::cos(psi), std::sin(psi));
  for (int i = 0; i < e.node_count(); ++i) {
    const int k = model.first_dof(e.node(i));
    if (k < 0) continue;  // a clamped node: no rows
    B.middleRows(k, 6) += local.segment(6 * i, 6) * w.transpose();
  }
  for (int i = 0; i < e.scalar_count(); ++i)
    B.row(model.scalar_dof(e.scalar(i))) += local[6 * e.node_count() + i] * w.transpose();
}

}  // namespace

void control_derivative(const RotorModel& rotor, const State& state, Eigen::MatrixXd& B) {
  const Model& model = rotor.model;
  B.setZero(model.dof_count(), 3);
  const JacobianCoefficients stiffness{1.0, 0.0, 0.0};
  Eigen::VectorXd local;
  for (const BladeNodes& b : rotor.blades) {
    if (b.pitch_joint && b.pitch_joint->follows_controls()) {
      const Joint& j = *b.pitch_joint;
      local.setZero(j.local_dofs());
      j.add_command_derivative(state, 1.0, local);
      scatter(model, j, local, state.frame.azimuth + j.command_azimuth(), B);
    }
    if (b.driven_root < 0) continue;
    // The clamped root turns by dtheta about the pitch axis: dphi = e dtheta.
    for (const auto& element : model.elements()) {
      const Element& e = *element;
      for (int a = 0; a < e.node_count(); ++a) {
        if (e.node(a) != b.driven_root) continue;
        const int n = e.local_dofs();
        Eigen::VectorXd r = Eigen::VectorXd::Zero(n);
        Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, n);
        Eigen::Ref<Eigen::MatrixXd> Jr(J);
        e.add(state, r, &Jr, stiffness);
        local = J.middleCols<3>(6 * a + 3) * b.pitch_axis;
        scatter(model, e, local, state.frame.azimuth + b.azimuth, B);
      }
    }
  }
  for (const RigidBladeAerodynamics* aero : rotor.rigid_strips) {
    local.setZero(aero->local_dofs());
    aero->add_pitch_derivative(state, 1.0, local);
    scatter(model, *aero, local, state.frame.azimuth + aero->azimuth(), B);
  }
}

}  // namespace colibri
