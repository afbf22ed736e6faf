#pragma once
// The embedded LIP simulator (SPEC 4): exact closed-form CoM motion on a point foot, with
// optional disturbances (off by default).
#include "carrot/sim/walker.h"
#include "carrot/world/generator.h"

namespace carrot {

struct DisturbanceParams {
  double velocity_noise = 0.0;     // std of Gaussian noise added to the CoM velocity at touchdown, m/s
  double push_probability = 0.0;   // chance of one push per step
  double push_magnitude = 0.0;     // velocity impulse of a push, m/s, random direction
};

class LipWalker final : public Walker {
 public:
  explicit LipWalker(const LipParams& lip = {}, const DisturbanceParams& disturbances = {});
  std::string name() const override { return "lip"; }
  void Reset(const WalkerState& initial, uint64_t seed) override;
  const WalkerState& state() const override { return state_; }
  void Advance(double dt) override;
  bool Touchdown(const Eigen::Vector2d& foot, double turn_rate) override;
  const LipModel& model() const { return model_; }

 private:
  void SchedulePush();

  LipModel model_;
  DisturbanceParams disturbances_;
  WalkerState state_;
  DeterministicRng rng_{0};
  double push_time_ = -1.0;  // time in step of the pending push, < 0 when none
  Eigen::Vector2d push_ = Eigen::Vector2d::Zero();
};

}  // namespace carrot
