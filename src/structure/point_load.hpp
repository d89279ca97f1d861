// A dead load (fixed direction in the hub frame) on one node, scaled by the load factor.
#pragma once

#include <string>

#include "model/element.hpp"

namespace colibri {

class PointLoad final : public Element {
public:
  PointLoad(std::string label, int node, const Vec3& force_H, const Vec3& moment_H)
      : label_(std::move(label)), node_(node), force_(force_H), moment_(moment_H) {}
  const std::string& label() const override { return label_; }
  int node_count() const override { return 1; }
  int node(int) const override { return node_; }
  void add(const State& state, Eigen::Ref<Eigen::VectorXd> r, Eigen::Ref<Eigen::MatrixXd>*,
           const JacobianCoefficients&) const override {
    r.head<3>() -= state.load_factor * force_;
    r.segment<3>(3) -= state.load_factor * moment_;
  }

private:
  std::string label_;
  int node_;
  Vec3 force_, moment_;
};

}  // namespace colibri
