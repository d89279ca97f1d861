#include "analysis/linearized_revolution.hpp"

namespace colibri {

void LinearizedRevolution::reset(int steps) {
  steps_ = steps;
  used_ = 0;
  step_end_.clear();
  step_end_.reserve(static_cast<size_t>(steps));
  if (pool_.size() < static_cast<size_t>(steps)) pool_.resize(static_cast<size_t>(steps));
}

StepTransition& LinearizedRevolution::next_transition() {
  if (static_cast<size_t>(used_) == pool_.size()) pool_.emplace_back();
  return pool_[static_cast<size_t>(used_++)];
}

bool LinearizedRevolution::apply(const Eigen::MatrixXd& Y, Eigen::MatrixXd& PhiY,
                                 std::vector<Eigen::MatrixXd>* history) const {
  return product(Y, PhiY, history, false);
}

bool LinearizedRevolution::apply_with_inputs(const Eigen::MatrixXd& Y, Eigen::MatrixXd& X,
                                             std::vector<Eigen::MatrixXd>* history) const {
  return product(Y, X, history, true);
}

bool LinearizedRevolution::product(const Eigen::MatrixXd& Y, Eigen::MatrixXd& PhiY,
                                   std::vector<Eigen::MatrixXd>* history, bool inputs) const {
  if (!complete() || &Y == &PhiY) return false;
  ++applications_;
  columns_ += Y.cols();
  if (history) {
    history->clear();
    history->push_back(Y);
  }
  // Alternate between two buffers, the last product copied into PhiY only when it did not
  // land there (with sub-steps the count of transitions may be either parity).
  const Eigen::MatrixXd* in = &Y;
  const size_t T = static_cast<size_t>(used_);
  size_t step = 0;
  for (size_t k = 0; k < T; ++k) {
    Eigen::MatrixXd& out = (T - k) % 2 == 1 ? PhiY : work_;
    if (!pool_[k].apply(*in, out, scratch_)) return false;
    if (inputs) {
      const Eigen::MatrixXd& G = pool_[k].input_columns();
      if (G.rows() != out.rows() || G.cols() != out.cols()) return false;
      out += G;
    }
    in = &out;
    while (history && step < step_end_.size() && static_cast<size_t>(step_end_[step]) == k + 1) {
      history->push_back(out);
      ++step;
    }
  }
  return true;
}

}  // namespace colibri
