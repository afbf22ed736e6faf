#include "carrot/planners/goal_direct.h"

#include <algorithm>
#include <cmath>

#include "carrot/core/angles.h"

namespace carrot {

SubgoalCommand GoalDirectPlanner::Plan(const PlannerObservation& observation) {
  const WalkerState& walker = observation.walker;
  const SubgoalParams& sub = params_.subgoal;
  SubgoalCommand command;
  command.target = goal_;
  command.action = ActionTowards(goal_, walker, sub);
  // Heading at the end of the step in progress, then turn toward the goal over N steps.
  const double remaining = std::max(0.0, sub.step_duration - walker.time_in_step);
  const double heading_end = walker.heading + remaining * walker.turn_rate;
  const Eigen::Vector2d to_goal = goal_ - walker.com.position;
  const double error = WrapAngle(std::atan2(to_goal.y(), to_goal.x()) - heading_end);
  const double omega = std::clamp(error / (sub.horizon * sub.step_duration), -params_.max_turn_rate, params_.max_turn_rate);
  command.turn_rates.fill(0.0);
  for (int k = 0; k < sub.horizon; ++k) command.turn_rates[k] = omega;
  return command;
}

}  // namespace carrot
