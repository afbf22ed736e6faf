#include "carrot/lip/lip_model.h"

#include <cmath>

namespace carrot {

LipModel::LipModel(const LipParams& params) : params_(params) {
  beta_ = std::sqrt(params_.gravity / params_.com_height);
  const double bt = beta_ * params_.step_duration;
  cosh_step_ = std::cosh(bt);
  sinh_step_ = std::sinh(bt);
  const double c = cosh_step_, s = sinh_step_, b = beta_;
  a_.setZero();
  b_.setZero();
  for (int axis = 0; axis < 2; ++axis) {
    const int p = 2 * axis, v = 2 * axis + 1;
    a_(p, p) = c;
    a_(p, v) = s / b;
    a_(v, p) = b * s;
    a_(v, v) = c;
    b_(p, axis) = 1.0 - c;
    b_(v, axis) = -b * s;
  }
  a_(4, 4) = 1.0;
  b_(4, 2) = params_.step_duration;
}

ComState LipModel::Evolve(const ComState& state, const Eigen::Vector2d& foot, double t) const {
  return EvolveWith(state, foot, std::cosh(beta_ * t), std::sinh(beta_ * t));
}

ComState LipModel::EvolveWith(const ComState& state, const Eigen::Vector2d& foot, double cosh_bt,
                              double sinh_bt) const {
  const Eigen::Vector2d offset = state.position - foot;
  ComState next;
  next.position = foot + offset * cosh_bt + state.velocity * (sinh_bt / beta_);
  next.velocity = offset * (beta_ * sinh_bt) + state.velocity * cosh_bt;
  return next;
}

}  // namespace carrot
