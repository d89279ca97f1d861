// A dead load (fixed direction in the hub frame) on one node, scaled by the state's load
// factor (continuation) and by its own time history.
#pragma once

#include <cmath>
#include <string>

#include "model/element.hpp"

namespace colibri {

// f(t) multiplying a load: 1 (constant), cos(frequency t + phase) (harmonic), or 1 for
// t_on <= t < t_off and 0 otherwise (pulse).
struct LoadHistory {
  enum class Type { constant, harmonic, pulse };
  Type type = Type::constant;
  double frequency = 0.0;          // [rad/s]
  double phase = 0.0;              // [rad]
  double t_on = 0.0, t_off = 0.0;  // [s]
  double operator()(double t) const {
    switch (type) {
      case Type::harmonic:
        return std::cos(frequency * t + phase);
      case Type::pulse:
        return (t >= t_on && t < t_off) ? 1.0 : 0.0;
      case Type::constant:
        break;
    }
    return 1.0;
  }
};

class PointLoad final : public Element {
 public:
  PointLoad(std::string label, int node, const Vec3& force_H, const Vec3& moment_H,
            const LoadHistory& history = LoadHistory{})
      : label_(std::move(label)),
        node_(node),
        force_(force_H),
        moment_(moment_H),
        history_(history) {}
  const std::string& label() const override { return label_; }
  int node_count() const override { return 1; }
  int node(int) const override { return node_; }
  void add(const State& state, Eigen::Ref<Eigen::VectorXd> r, Eigen::Ref<Eigen::MatrixXd>*,
           const JacobianCoefficients&) const override {
    const double f = state.load_factor * history_(state.time);
    r.head<3>() -= f * force_;
    r.segment<3>(3) -= f * moment_;
  }

 private:
  std::string label_;
  int node_;
  Vec3 force_, moment_;
  LoadHistory history_;
};

}  // namespace colibri
