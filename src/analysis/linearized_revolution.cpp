#include "analysis/linearized_revolution.hpp"

namespace colibri {

void LinearizedRevolution::reset(int steps) {
  if (static_cast<int>(steps_.size()) != steps) steps_.resize(static_cast<size_t>(steps));
  captured_ = 0;
}

bool LinearizedRevolution::apply(const Eigen::MatrixXd& Y, Eigen::MatrixXd& PhiY,
                                 std::vector<Eigen::MatrixXd>* history) const {
  if (!complete() || &Y == &PhiY) return false;
  ++applications_;
  columns_ += Y.cols();
  if (history) {
    history->clear();
    history->push_back(Y);
  }
  // Alternate between PhiY and work_ so that the last product lands in PhiY.
  const Eigen::MatrixXd* in = &Y;
  const size_t N = steps_.size();
  for (size_t k = 0; k < N; ++k) {
    Eigen::MatrixXd& out = (N - k) % 2 == 1 ? PhiY : work_;
    if (!steps_[k].apply(*in, out, scratch_)) return false;
    if (history) history->push_back(out);
    in = &out;
  }
  return true;
}

}  // namespace colibri
