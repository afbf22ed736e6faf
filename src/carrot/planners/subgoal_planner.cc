#include "carrot/planners/subgoal_planner.h"

#include <algorithm>
#include <cmath>

#include "carrot/core/angles.h"

namespace carrot {

SubgoalCommand CommandFromAction(const SubgoalAction& action, const WalkerState& walker, const SubgoalParams& params) {
  SubgoalCommand command;
  command.action.distance = std::clamp(action.distance, 0.0, params.max_distance);
  command.action.direction = std::clamp(action.direction, -params.max_direction, params.max_direction);
  const double direction = walker.heading + command.action.direction;
  command.target = walker.com.position + command.action.distance * Eigen::Vector2d(std::cos(direction), std::sin(direction));
  const double omega = command.action.direction / (params.horizon * params.step_duration);
  command.turn_rates.fill(0.0);
  for (int k = 0; k < params.horizon; ++k) command.turn_rates[k] = omega;
  return command;
}

SubgoalAction GuidedAction(const SubgoalAction& guide, const SubgoalAction& correction, const SubgoalParams& params,
                           double share) {
  SubgoalAction action;
  action.distance =
      std::clamp(guide.distance + share * (correction.distance - 0.5 * params.max_distance), 0.0, params.max_distance);
  action.direction =
      std::clamp(guide.direction + share * correction.direction, -params.max_direction, params.max_direction);
  return action;
}

SubgoalAction GuideCorrection(const SubgoalAction& guide, const SubgoalAction& action, const SubgoalParams& params,
                              double share, bool* clipped) {
  const double distance = 0.5 * params.max_distance + (action.distance - guide.distance) / share;
  const double direction = (action.direction - guide.direction) / share;
  SubgoalAction correction;
  correction.distance = std::clamp(distance, 0.0, params.max_distance);
  correction.direction = std::clamp(direction, -params.max_direction, params.max_direction);
  if (clipped) *clipped = correction.distance != distance || correction.direction != direction;
  return correction;
}

SubgoalAction ActionTowards(const Eigen::Vector2d& target, const WalkerState& walker, const SubgoalParams& params) {
  const Eigen::Vector2d offset = target - walker.com.position;
  SubgoalAction action;
  action.distance = std::min(offset.norm(), params.max_distance);
  action.direction = std::clamp(WrapAngle(std::atan2(offset.y(), offset.x()) - walker.heading), -params.max_direction,
                                params.max_direction);
  return action;
}

void ProgressMemory::Reset(double goal_distance) {
  best_goal_distance = goal_distance;
  steps_since_progress = 0;
}

void ProgressMemory::Update(double goal_distance) {
  if (goal_distance <= best_goal_distance - kProgressStep) {
    best_goal_distance = goal_distance;
    steps_since_progress = 0;
  } else {
    steps_since_progress = std::min(steps_since_progress + 1, kStallCap);
  }
}

}  // namespace carrot
