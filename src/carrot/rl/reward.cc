#include "carrot/rl/reward.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace carrot {

const char* RewardVariantName(RewardVariant variant) {
  switch (variant) {
    case RewardVariant::kPaperLiteral: return "paper-literal";
    case RewardVariant::kNearBarrier: return "near-barrier";
    case RewardVariant::kNormalised: break;
  }
  return "normalised";
}

namespace {
constexpr RewardVariant kRewardVariants[] = {RewardVariant::kNormalised, RewardVariant::kPaperLiteral,
                                             RewardVariant::kNearBarrier};
}  // namespace

std::optional<RewardVariant> ParseRewardVariant(const std::string& name) {
  for (RewardVariant v : kRewardVariants) {
    if (name == RewardVariantName(v)) return v;
  }
  return std::nullopt;
}

std::vector<std::string> RewardVariantNames() {
  std::vector<std::string> names;
  for (RewardVariant v : kRewardVariants) names.push_back(RewardVariantName(v));
  return names;
}

std::string RewardVariantList() {
  std::string list;
  for (const std::string& name : RewardVariantNames()) list += (list.empty() ? "" : ", ") + name;
  return list;
}

Eigen::Vector2d NormaliseAction(const SubgoalAction& action, const RewardParams& params) {
  return {2.0 * action.distance / params.max_subgoal_distance - 1.0, action.direction / params.max_subgoal_direction};
}

double GoalProximityReward(double previous_goal_distance, double goal_distance, const RewardParams& params) {
  const double progress = previous_goal_distance - goal_distance;  // dd_g (eq. reward_goal)
  if (progress < 0.0) return 0.0;
  const double reward = params.goal_base + params.goal_gain * progress;
  return params.variant == RewardVariant::kPaperLiteral ? reward : std::min(1.0, reward);
}

double HeadingReward(double heading_error, const RewardParams& params) {
  const double error = std::abs(WrapAngle(heading_error));  // (eq. reward_heading), a_theta = 1.39
  if (error > params.heading_window) return 0.0;
  return std::clamp(1.0 - params.heading_gain * error * error * error, 0.0, 1.0);
}

double ActionReward(const SubgoalAction& action, const SubgoalAction& previous_action, const RewardParams& params) {
  const double distance_norm = std::clamp(action.distance / params.max_subgoal_distance, 0.0, 1.0);
  const double direction_norm = std::clamp(std::abs(action.direction) / params.max_subgoal_direction, 0.0, 1.0);
  if (params.variant == RewardVariant::kPaperLiteral) {
    const Eigen::Vector2d change((action.distance - previous_action.distance) / params.max_subgoal_distance,
                                 (action.direction - previous_action.direction) / params.max_subgoal_direction);
    return params.action_mix * (distance_norm - direction_norm) + (1.0 - params.action_mix) * (1.0 - change.norm());
  }
  const double progress_part = 0.5 * (distance_norm - direction_norm + 1.0);  // r_p in [0, 1]
  const Eigen::Vector2d change = NormaliseAction(action, params) - NormaliseAction(previous_action, params);
  const double smooth_part = std::clamp(1.0 - 0.5 * change.cwiseAbs().mean(), 0.0, 1.0);  // r_s in [0, 1]
  return params.action_mix * progress_part + (1.0 - params.action_mix) * smooth_part;  // (eq. reward_action)
}

double VelocityReward(double forward_velocity, double lateral_velocity, const RewardParams& params) {
  const double forward_part =
      1.0 / (1.0 + std::exp(-params.velocity_slope * (forward_velocity - params.velocity_midpoint)));
  const double lateral_part = std::abs(lateral_velocity) <= params.lateral_limit ? 1.0 : 0.0;
  return params.velocity_mix * forward_part + (1.0 - params.velocity_mix) * lateral_part;  // (eq. reward_vel)
}

double BarrierScale(const RewardParams& params) {
  return params.variant == RewardVariant::kNearBarrier ? params.near_barrier_scale : params.barrier_scale;
}

double NormalisedBarrier(const Eigen::Vector2d& normal, const Eigen::Vector2d& boundary_point,
                         const Eigen::Vector2d& position, const RewardParams& params) {
  const double clearance = normal.dot(position - boundary_point) - params.robot_radius;
  return std::clamp(clearance / BarrierScale(params), 0.0, 1.0);
}

double ObstacleReward(double barrier_now, double barrier_previous, const RewardParams& params) {
  const double condition = barrier_now + (params.barrier_zeta - 1.0) * barrier_previous;  // (eq. reward_cbf)
  if (params.variant == RewardVariant::kPaperLiteral) return condition;
  return std::clamp(condition / params.barrier_zeta, 0.0, 1.0);
}

double TerminalReward(Outcome outcome, int steps, const RewardParams& params) {
  switch (outcome) {
    case Outcome::kSuccess:  // (eq. reward_terminal)
      return params.goal_reward_scale * std::exp(-params.goal_reward_decay * steps / params.max_steps) +
             params.goal_reward_base;
    case Outcome::kCollision:
    case Outcome::kFall: return params.failure_penalty;
    case Outcome::kTimeout: return params.timeout_penalty;
    case Outcome::kRunning: return 0.0;
  }
  return 0.0;
}

void AddTerms(const RewardTerms& terms, RewardTerms* sum) {
  for (const RewardTermField& field : kRewardTermFields) (*sum).*field.value += terms.*field.value;
}

RewardTerms ComputeReward(const RewardInput& input, const std::vector<Obstacle>& obstacles,
                          const RewardParams& params) {
  RewardTerms terms;
  terms.goal = GoalProximityReward((input.goal - input.previous_position).norm(), (input.goal - input.position).norm(),
                                   params);
  const Eigen::Vector2d to_goal = input.goal - input.position;
  terms.heading = HeadingReward(std::atan2(to_goal.y(), to_goal.x()) - input.heading, params);
  terms.action = ActionReward(input.action, input.previous_action, params);
  const Eigen::Vector2d local_velocity = ToLocal(input.velocity, input.heading);
  terms.velocity = VelocityReward(local_velocity.x(), local_velocity.y(), params);

  double barrier_now = 1.0, barrier_previous = 1.0;
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& obstacle : obstacles) {
    if ((obstacle.bounding_center() - input.previous_position).norm() - obstacle.bounding_radius() >
        params.robot_radius + BarrierScale(params) + nearest)
      continue;
    const BoundaryPoint boundary = obstacle.HullQuery(input.previous_position);
    if (boundary.signed_distance < nearest) {
      nearest = boundary.signed_distance;
      barrier_previous = NormalisedBarrier(boundary.normal, boundary.closest, input.previous_position, params);
      barrier_now = NormalisedBarrier(boundary.normal, boundary.closest, input.position, params);
    }
  }
  terms.obstacle = ObstacleReward(barrier_now, barrier_previous, params);
  terms.terminal = TerminalReward(input.outcome, input.steps, params);
  terms.total = params.weight_goal * terms.goal + params.weight_heading * terms.heading +
                params.weight_action * terms.action + params.weight_velocity * terms.velocity +
                params.weight_obstacle * terms.obstacle + terms.terminal;
  return terms;
}

}  // namespace carrot
