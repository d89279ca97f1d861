// Shared helpers for the tests: seeded random states, finite differences through retract.
#pragma once

#include <gtest/gtest.h>

#include <random>

#include "math/rotation.hpp"
#include "model/element.hpp"

namespace colibri::test {

inline Vec3 random_vec(std::mt19937& g, double scale) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return scale * Vec3(u(g), u(g), u(g));
}

// A node displaced by up to `dx`, turned by up to `dphi`, with rates and accelerations of up
// to 1 in every component: a generic state for Jacobian checks.
inline void randomize(NodeState& n, std::mt19937& g, double dx, double dphi) {
  n.x = random_vec(g, dx);
  n.R = exp_so3(random_vec(g, dphi));
  n.v = random_vec(g, 1.0);
  n.w = random_vec(g, 1.0);
  n.a = random_vec(g, 1.0);
  n.wd = random_vec(g, 1.0);
}

// A random symmetric positive definite 6x6 (coupled terms included).
inline Mat6 random_spd6(std::mt19937& g, double diag_scale) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Mat6 A;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) A(i, j) = u(g);
  Mat6 D = A * A.transpose() * 0.3 + 2.0 * Mat6::Identity();
  return diag_scale * D;
}

// Evaluates an element's local residual (no Jacobian) for a state.
inline Eigen::VectorXd local_residual(const Element& e, const State& s) {
  Eigen::VectorXd r = Eigen::VectorXd::Zero(e.local_dofs());
  e.add(s, r, nullptr, JacobianCoefficients{});
  return r;
}

inline Eigen::MatrixXd local_jacobian(const Element& e, const State& s,
                                      const JacobianCoefficients& c) {
  const int n = e.local_dofs();
  Eigen::VectorXd r = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, n);
  Eigen::Ref<Eigen::MatrixXd> Jr(J);
  e.add(s, r, &Jr, c);
  return J;
}

// Central finite differences of the residual with respect to block b:
// 0 = positions/orientations (through retract), 1 = velocities, 2 = accelerations.
// Scalar-state columns: their value, rate and (second-order coordinates) acceleration.
inline Eigen::MatrixXd fd_jacobian(const Element& e, const State& s, int block, double h) {
  const int n = e.local_dofs();
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, n);
  for (int a = 0; a < e.scalar_count(); ++a) {
    State sp = s, sm = s;
    ScalarState& p = sp.scalars[static_cast<size_t>(e.scalar(a))];
    ScalarState& m = sm.scalars[static_cast<size_t>(e.scalar(a))];
    (block == 0 ? p.q : block == 1 ? p.v : p.a) += h;
    (block == 0 ? m.q : block == 1 ? m.v : m.a) -= h;
    J.col(6 * e.node_count() + a) = (local_residual(e, sp) - local_residual(e, sm)) / (2.0 * h);
  }
  for (int a = 0; a < e.node_count(); ++a) {
    for (int j = 0; j < 6; ++j) {
      State sp = s, sm = s;
      NodeState& np = sp.nodes[static_cast<size_t>(e.node(a))];
      NodeState& nm = sm.nodes[static_cast<size_t>(e.node(a))];
      Vec3 d = Vec3::Zero();
      d[j % 3] = h;
      if (block == 0) {
        if (j < 3) {
          np.x += d;
          nm.x -= d;
        } else {
          np.R = retract(np.R, d);
          nm.R = retract(nm.R, -d);
        }
      } else if (block == 1) {
        if (j < 3) {
          np.v += d;
          nm.v -= d;
        } else {
          np.w += d;
          nm.w -= d;
        }
      } else {
        if (j < 3) {
          np.a += d;
          nm.a -= d;
        } else {
          np.wd += d;
          nm.wd -= d;
        }
      }
      J.col(6 * a + j) = (local_residual(e, sp) - local_residual(e, sm)) / (2.0 * h);
    }
  }
  return J;
}

// Every element of `model`: the stiffness, damping and mass blocks of its Jacobian against
// central differences (step h) at `s`, within tol of the block's size (at least 1).
template <class ModelT>
inline void expect_jacobians_match(const ModelT& model, const State& s, double h = 1e-6,
                                   double tol = 1e-6) {
  for (const auto& e : model.elements()) {
    for (int block = 0; block < 3; ++block) {
      const JacobianCoefficients c{block == 0 ? 1.0 : 0.0, block == 1 ? 1.0 : 0.0,
                                   block == 2 ? 1.0 : 0.0};
      const Eigen::MatrixXd J = local_jacobian(*e, s, c);
      const Eigen::MatrixXd J_fd = fd_jacobian(*e, s, block, h);
      EXPECT_LT((J - J_fd).cwiseAbs().maxCoeff(), tol * std::max(1.0, J_fd.cwiseAbs().maxCoeff()))
          << e->label() << " block " << block << "\n"
          << J << "\n"
          << J_fd;
    }
  }
}

}  // namespace colibri::test
