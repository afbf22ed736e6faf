#include "carrot/sim/lip_walker.h"

#include <cmath>

#include "carrot/core/angles.h"

namespace carrot {

WalkerState RestingState(const Eigen::Vector2d& position, double heading) {
  WalkerState state;
  state.com.position = position;
  state.heading = heading;
  state.stance_foot = position;
  state.stance = Stance::kLeft;  // the first planned footstep is the right foot
  return state;
}

LipWalker::LipWalker(const LipParams& lip, const DisturbanceParams& disturbances)
    : model_(lip), disturbances_(disturbances) {}

void LipWalker::Reset(const WalkerState& initial, uint64_t seed) {
  state_ = initial;
  rng_ = DeterministicRng(seed);
  SchedulePush();
}

void LipWalker::SchedulePush() {
  push_time_ = -1.0;
  if (disturbances_.push_probability <= 0.0 || disturbances_.push_magnitude <= 0.0) return;
  if (rng_.Uniform(0.0, 1.0) >= disturbances_.push_probability) return;
  push_time_ = rng_.Uniform(0.0, model_.step_duration());
  const double angle = rng_.Uniform(-kPi, kPi);
  push_ = disturbances_.push_magnitude * Eigen::Vector2d(std::cos(angle), std::sin(angle));
}

void LipWalker::Advance(double dt) {
  const double end = state_.time_in_step + dt;
  if (push_time_ >= state_.time_in_step && push_time_ < end) {
    const double before = push_time_ - state_.time_in_step;
    state_.com = model_.Evolve(state_.com, state_.stance_foot, before);
    state_.com.velocity += push_;
    state_.com = model_.Evolve(state_.com, state_.stance_foot, dt - before);
    push_time_ = -1.0;
  } else {
    state_.com = model_.Evolve(state_.com, state_.stance_foot, dt);
  }
  state_.heading = WrapAngle(state_.heading + dt * state_.turn_rate);
  state_.time_in_step = end;
  state_.time += dt;
}

bool LipWalker::Touchdown(const Eigen::Vector2d& foot, double turn_rate) {
  if (!std::isfinite(foot.x()) || !std::isfinite(foot.y())) return false;
  state_.stance_foot = foot;
  state_.stance = Opposite(state_.stance);
  state_.turn_rate = turn_rate;
  state_.time_in_step = 0.0;
  ++state_.steps;
  if (disturbances_.velocity_noise > 0.0) {
    const double noise_x = rng_.Normal(0.0, disturbances_.velocity_noise);  // x first, then y
    const double noise_y = rng_.Normal(0.0, disturbances_.velocity_noise);
    state_.com.velocity += Eigen::Vector2d(noise_x, noise_y);
  }
  SchedulePush();
  return true;
}

}  // namespace carrot
