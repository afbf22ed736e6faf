#pragma once
// The paper's "LMPC" baseline: the goal itself is the MPC target, and the heading turns smoothly
// toward the goal direction over the N steps with |omega| <= 0.156 pi rad/s (SPEC 5).
#include "carrot/planners/subgoal_planner.h"

namespace carrot {

struct GoalDirectParams {
  SubgoalParams subgoal;
  double max_turn_rate = 0.156 * 3.14159265358979323846;  // rad/s
  std::string name = "lmpc";  // reported name (the NMPC baseline drives toward the goal with it too)
};

class GoalDirectPlanner final : public SubgoalPlanner {
 public:
  explicit GoalDirectPlanner(const GoalDirectParams& params = {}) : params_(params) {}
  std::string name() const override { return params_.name; }
  void Reset(const Scenario& scenario, uint64_t) override { goal_ = scenario.goal; }
  SubgoalCommand Plan(const PlannerObservation& observation) override;

 private:
  GoalDirectParams params_;
  Eigen::Vector2d goal_ = Eigen::Vector2d::Zero();
};

}  // namespace carrot
