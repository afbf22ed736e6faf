#include "carrot/sim/navigation_env.h"

#include "carrot/sim/scalar_scaling.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "carrot/core/angles.h"

namespace carrot {
namespace {

constexpr double kExactClearanceBelow = 1.0;  // m: clearances above this are only bounded

// Network-input scales (docs/mdp.md).
constexpr double kPositionScale = 10.0;   // m: the obstacle area is 10 x 10 m
constexpr double kVelocityScale = 1.0;    // m/s: walking speeds stay below 1 m/s
constexpr double kGoalDistanceScale = 15.0;  // m: the area's diagonal is 14.1 m
constexpr double kTurnRateScale = 0.5;       // rad/s: the LMPC turns at most pi/16 per 0.4 s step (0.49 rad/s)
constexpr double kRetreatScale = 5.0;        // m: backing out of a trap seldom takes more
constexpr double kStepsScale = 75.0;         // steps: half of T_max = 150 (so 0..150 maps to [-1, 1])
constexpr uint64_t kNoiseStream = 0x6e6f697365ULL;  // the perception noise's own seed stream

}  // namespace

const char* RecoveryName(Recovery recovery) {
  switch (recovery) {
    case Recovery::kLastPlan: return "last-plan";
    case Recovery::kCapture: return "capture";
  }
  return "unknown";
}

void SetWalkerState(const WalkerState& state, FootstepInput* input) {
  input->com = state.com;
  input->heading = state.heading;
  input->current_turn_rate = state.turn_rate;
  input->stance = state.stance;
  input->stance_foot = state.stance_foot;
  input->time_in_step = state.time_in_step;
}

const std::array<const char*, kScalarCount>& ScalarNames() {
  static const std::array<const char*, kScalarCount> names = {
      "p_x", "p_y", "v_x", "v_y", "theta", "i_l", "d_g", "dtheta_g", "d_o", "G_x", "G_y", "omega", "d_c_prev", "phi_c_prev",
      "stall_steps", "d_g_retreat", "steps", "d_c_guide", "phi_c_guide"};
  return names;
}

int ObservationVersion(int scalar_inputs) {
  switch (scalar_inputs) {
    case kScalarCountV1: return 1;
    case kScalarCountV2: return 2;
    case kScalarCountV3: return 3;
    case kScalarCount: return kGuidedObservationVersion;
    default: return 0;
  }
}

int ObservationScalarCount(int observation_version) {
  switch (observation_version) {
    case 1: return kScalarCountV1;
    case 2: return kScalarCountV2;
    case 3: return kScalarCountV3;
    case kGuidedObservationVersion: return kScalarCount;
    default: return 0;
  }
}

std::array<float, kScalarCount> NormalisedScalars(const std::array<double, kScalarCount>& s) {
  const OccupancyGridParams grid;
  std::array<float, kScalarCount> out{};
  out[kPositionX] = static_cast<float>(s[kPositionX] / kPositionScale);
  out[kPositionY] = static_cast<float>(s[kPositionY] / kPositionScale);
  out[kVelocityX] = static_cast<float>(s[kVelocityX] / kVelocityScale);
  out[kVelocityY] = static_cast<float>(s[kVelocityY] / kVelocityScale);
  out[kHeading] = static_cast<float>(s[kHeading] / kPi);
  out[kStanceFoot] = static_cast<float>(s[kStanceFoot]);
  out[kGoalDistance] = static_cast<float>(s[kGoalDistance] / kGoalDistanceScale);
  out[kGoalBearing] = static_cast<float>(s[kGoalBearing] / kPi);
  out[kObstacleDistance] = static_cast<float>(s[kObstacleDistance] / grid.obstacle_distance_cap);
  out[kGoalX] = static_cast<float>(s[kGoalX] / kPositionScale);
  out[kGoalY] = static_cast<float>(s[kGoalY] / kPositionScale);
  out[kTurnRate] = static_cast<float>(s[kTurnRate] / kTurnRateScale);
  const Eigen::Vector2d previous = NormaliseAction({s[kPreviousDistance], s[kPreviousDirection]}, RewardParams{});
  out[kPreviousDistance] = static_cast<float>(previous.x());
  out[kPreviousDirection] = static_cast<float>(previous.y());
  const double stall_half = 0.5 * ProgressMemory::kStallCap;
  out[kStallSteps] = static_cast<float>((s[kStallSteps] - stall_half) / stall_half);
  out[kGoalRetreat] = static_cast<float>(s[kGoalRetreat] / kRetreatScale);
  out[kElapsedSteps] = static_cast<float>((s[kElapsedSteps] - kStepsScale) / kStepsScale);
  const Eigen::Vector2d guide = NormaliseAction({s[kGuideDistance], s[kGuideDirection]}, RewardParams{});
  out[kGuideDistance] = static_cast<float>(guide.x());
  out[kGuideDirection] = static_cast<float>(guide.y());
  return out;
}

const ScalarScaling& NetworkScalarScaling() {
  static const ScalarScaling scaling = [] {
    const OccupancyGridParams grid;
    const RewardParams bounds;
    ScalarScaling s;
    s.scale.fill(1.0);
    s.scale[kPositionX] = s.scale[kPositionY] = s.scale[kGoalX] = s.scale[kGoalY] = kPositionScale;
    s.scale[kVelocityX] = s.scale[kVelocityY] = kVelocityScale;
    s.scale[kHeading] = s.scale[kGoalBearing] = kPi;
    s.scale[kGoalDistance] = kGoalDistanceScale;
    s.scale[kObstacleDistance] = grid.obstacle_distance_cap;
    s.scale[kTurnRate] = kTurnRateScale;
    // NormaliseAction: 2 d_c / d_max - 1 and phi_c / phi_max.
    s.offset[kPreviousDistance] = s.scale[kPreviousDistance] = 0.5 * bounds.max_subgoal_distance;
    s.scale[kPreviousDirection] = bounds.max_subgoal_direction;
    s.offset[kStallSteps] = s.scale[kStallSteps] = 0.5 * ProgressMemory::kStallCap;
    s.scale[kGoalRetreat] = kRetreatScale;
    s.offset[kElapsedSteps] = s.scale[kElapsedSteps] = kStepsScale;
    s.offset[kGuideDistance] = s.scale[kGuideDistance] = 0.5 * bounds.max_subgoal_distance;
    s.scale[kGuideDirection] = bounds.max_subgoal_direction;
    return s;
  }();
  return scaling;
}

NavigationEnv::NavigationEnv(FootstepController& controller, Walker& walker, const EpisodeParams& episode,
                             const RewardParams& reward, const OccupancyGridParams& grid,
                             const SubgoalParams& subgoal)
    : controller_(controller), walker_(walker), episode_(episode), reward_(reward), grid_(grid), subgoal_(subgoal) {
  reward_.max_steps = episode_.max_steps;
  periods_ = std::max(1, static_cast<int>(std::lround(subgoal_.step_duration * episode_.mpc_rate_hz)));
  substep_ = subgoal_.step_duration / periods_ / std::max(1, episode_.collision_substeps);
}

const Observation& NavigationEnv::Reset(const Scenario& scenario, uint64_t seed) {
  scenario_ = scenario;
  walker_.set_recording(episode_.record_trace);
  walker_.Reset(RestingState(scenario_.start, scenario_.InitialHeading()), seed);
  controller_.Reset();
  result_ = EpisodeResult{};
  result_.scenario = scenario_.name;
  result_.seed = seed;
  result_.min_clearance = std::numeric_limits<double>::infinity();
  last_ = StepResult{};
  previous_action_ = SubgoalAction{};
  previous_turn_rate_ = 0.0;
  discount_power_ = 1.0;
  result_.diagnostics.straight_line = (scenario_.goal - scenario_.start).norm();
  first_step_ = true;
  solve_us_sum_ = 0.0;
  fallback_.Reset();
  noise_rng_ = DeterministicRng(MixSeed(seed, kNoiseStream));
  pending_.clear();
  guide_action_ = SubgoalAction{};
  if (guide_) guide_->Reset(scenario_, seed);
  Observe();
  return observation_;
}

void NavigationEnv::SetGuide(std::unique_ptr<SubgoalPlanner> guide, double share) {
  guide_ = std::move(guide);
  guide_share_ = share;
}

void NavigationEnv::Observe() {
  const WalkerState& state = walker_.state();
  const PerceptionNoise& noise = episode_.perception;
  if (noise.mislocalised()) {
    error_centre_ = state.com.position;
    const double ex = noise_rng_.Normal(0.0, noise.position_std);  // x, then y, then the heading
    const double ey = noise_rng_.Normal(0.0, noise.position_std);
    position_error_ = Eigen::Vector2d(ex, ey);
    heading_error_ = noise_rng_.Normal(0.0, noise.heading_std);
  }
  perceived_ = Perceived(state);
  ComputeLocalMap(scenario_.obstacles, perceived_.com.position, perceived_.heading, grid_, &local_map_);
  if (noise.grid_noisy()) {
    for (int row = 0; row < OccupancyGrid::kCells; ++row) {
      for (int col = 0; col < OccupancyGrid::kCells; ++col) {
        uint8_t& cell = local_map_.grid.at(row, col);
        const double u = noise_rng_.Uniform(0.0, 1.0);
        if (cell != 0 && u < noise.grid_dropout) cell = 0;
        else if (cell == 0 && u < noise.grid_spurious) cell = 1;
      }
    }
  }
  const double goal_distance = (scenario_.goal - perceived_.com.position).norm();
  if (result_.steps == 0) progress_.Reset(goal_distance);
  else progress_.Update(goal_distance);
  FillObservation(scenario_, perceived_, local_map_, first_step_ ? SubgoalAction{} : previous_action_, progress_,
                  result_.steps, &observation_);
  if (guide_) {
    guide_action_ = guide_->Plan(planner_observation()).action;
    SetGuideScalars(guide_action_, &observation_);
  }
}

WalkerState NavigationEnv::Perceived(const WalkerState& state) const {
  if (!episode_.perception.mislocalised()) return state;
  auto moved = [&](const Eigen::Vector2d& p) {
    return Eigen::Vector2d(error_centre_ + position_error_ + Rotate(p - error_centre_, heading_error_));
  };
  WalkerState perceived = state;
  perceived.com.position = moved(state.com.position);
  perceived.com.velocity = Rotate(state.com.velocity, heading_error_);
  perceived.stance_foot = moved(state.stance_foot);
  perceived.heading = WrapAngle(state.heading + heading_error_);
  return perceived;
}

Eigen::Vector2d NavigationEnv::Actual(const Eigen::Vector2d& perceived) const {
  if (!episode_.perception.mislocalised()) return perceived;
  return error_centre_ + Rotate(perceived - error_centre_ - position_error_, -heading_error_);
}

const SubgoalCommand& NavigationEnv::Delayed(const SubgoalCommand& command) {
  if (episode_.action_latency <= 0) return command;
  pending_.push_back(command);
  executed_ = pending_.front();  // the first command stays until it is action_latency steps old
  if (static_cast<int>(pending_.size()) > episode_.action_latency) pending_.pop_front();
  return executed_;
}

void FillObservation(const Scenario& scenario, const WalkerState& state, const LocalMap& map,
                     const SubgoalAction& previous_action, const ProgressMemory& progress, int steps,
                     Observation* out) {
  out->grid = map.grid;
  const Eigen::Vector2d to_goal = scenario.goal - state.com.position;
  auto& s = out->scalars;
  s[kPositionX] = state.com.position.x();
  s[kPositionY] = state.com.position.y();
  s[kVelocityX] = state.com.velocity.x();
  s[kVelocityY] = state.com.velocity.y();
  s[kHeading] = WrapAngle(state.heading);
  s[kStanceFoot] = state.stance == Stance::kLeft ? -1.0 : 1.0;
  s[kGoalDistance] = to_goal.norm();
  s[kGoalBearing] = WrapAngle(std::atan2(to_goal.y(), to_goal.x()) - state.heading);
  s[kObstacleDistance] = map.nearest_obstacle_distance;
  s[kGoalX] = scenario.goal.x();
  s[kGoalY] = scenario.goal.y();
  s[kTurnRate] = state.turn_rate;
  s[kPreviousDistance] = previous_action.distance;
  s[kPreviousDirection] = previous_action.direction;
  s[kStallSteps] = progress.steps_since_progress;
  s[kGoalRetreat] = s[kGoalDistance] - progress.best_goal_distance;
  s[kElapsedSteps] = steps;
  s[kGuideDistance] = s[kGuideDirection] = 0.0;
}

void SetGuideScalars(const SubgoalAction& guide, Observation* out) {
  out->scalars[kGuideDistance] = guide.distance;
  out->scalars[kGuideDirection] = guide.direction;
}

double NavigationEnv::extra_clearance() const {
  return episode_.perception.mislocalised() ? episode_.uncertainty_clearance * episode_.perception.position_std : 0.0;
}

PlannerObservation NavigationEnv::planner_observation() const {
  return PlannerObservation{&scenario_, perceived_, &local_map_, result_.steps,
                            first_step_ ? SubgoalAction{} : previous_action_, progress_, extra_clearance(), grid_};
}

const StepResult& NavigationEnv::Step(const SubgoalAction& action) {
  const SubgoalAction walked = guide_ ? GuidedAction(guide_action_, action, subgoal_, guide_share_) : action;
  return Step(CommandFromAction(walked, perceived_, subgoal_));
}

const StepResult& NavigationEnv::Step(const SubgoalCommand& planned_command) {
  if (done()) return last_;  // an ended episode stays ended until Reset
  const SubgoalCommand& command = Delayed(planned_command);
  const bool mislocalised = episode_.perception.mislocalised();
  const int step = result_.steps;
  const WalkerState start = walker_.state();

  FootstepInput input;
  input.target = command.target;
  input.turn_rates = command.turn_rates;
  input.obstacles = &scenario_.obstacles;
  input.extra_clearance = extra_clearance();

  FootstepStatus last_status = FootstepStatus::kSolverFailure;
  Eigen::Vector2d footstep = start.stance_foot;
  double next_turn_rate = 0.0;
  double step_clearance = std::numeric_limits<double>::infinity();
  bool collided = false, reached = false, planned = false;
  const bool physical = walker_.falls_physically();
  const bool has_fallback = physical && fallback_.available();
  const bool captures = physical && episode_.recovery == Recovery::kCapture;
  bool recovered = false;  // a capture step was walked in this step

  for (int p = 0; p < periods_ && !collided && !reached; ++p) {
    const WalkerState& now = walker_.state();
    SetWalkerState(Perceived(now), &input);
    const FootstepPlan& plan = controller_.Solve(input);
    last_status = plan.status;
    ++result_.solves;
    solve_us_sum_ += plan.solve_time_us;
    result_.solve_us_squares += plan.solve_time_us * plan.solve_time_us;
    result_.solve_us_max = std::max(result_.solve_us_max, plan.solve_time_us);
    if (plan.status == FootstepStatus::kObstacleRelaxed) ++result_.solves_relaxed;
    if (plan.status == FootstepStatus::kInfeasible) ++result_.solves_infeasible;
    if (plan.status == FootstepStatus::kSolverFailure) ++result_.solves_failed;
    if (plan.status == FootstepStatus::kNotConverged) ++result_.solves_not_converged;
    FootstepPlan actual_plan;  // the plan in the world frame, when the controller worked on an estimate
    if (mislocalised && IsUsable(plan.status)) {
      actual_plan = plan;
      for (int k = 0; k < plan.horizon; ++k) actual_plan.footsteps[k] = Actual(plan.footsteps[k]);
    }
    const FootstepPlan& walked = mislocalised ? actual_plan : plan;
    if (IsUsable(plan.status)) {
      planned = true;
      footstep = walked.footsteps[0];
      next_turn_rate = plan.turn_rates[0];
      walker_.Plan(footstep, next_turn_rate);
      if (physical) fallback_.Remember(walked);
    } else if (captures && controller_.Recover(input, &recovery_)) {
      footstep = mislocalised ? Actual(recovery_.footsteps[0]) : recovery_.footsteps[0];
      next_turn_rate = recovery_.turn_rates[0];
      walker_.Plan(footstep, next_turn_rate);
      if (!recovered) ++result_.fallback_steps;
      recovered = true;
    } else if (p == 0 && has_fallback) {
      footstep = fallback_.footstep();
      next_turn_rate = fallback_.turn_rate();
      walker_.Plan(footstep, next_turn_rate);
      ++result_.fallback_steps;
    }
    if (episode_.record_trace) {
      SolveRecord record{step, now.time, plan.solve_time_us, plan.status, plan.obstacle_constraints,
                         plan.relaxed_obstacles, {}, {}};
      if (IsUsable(plan.status)) record.footsteps.assign(walked.footsteps.begin(), walked.footsteps.begin() + plan.horizon);
      controller_.LastHalfPlanes(&record.half_planes);
      if (mislocalised) {
        for (auto& half_plane : record.half_planes) {
          half_plane.point = Actual(half_plane.point);
          half_plane.normal = Rotate(half_plane.normal, -heading_error_);
        }
      }
      result_.trace.solves.push_back(std::move(record));
    }
    for (int s = 0; s < episode_.collision_substeps; ++s) {
      const Eigen::Vector2d before = walker_.state().com.position;
      walker_.Advance(substep_);
      const WalkerState& moved = walker_.state();
      result_.diagnostics.path_length += (moved.com.position - before).norm();
      const double clearance = scenario_.BoundedClearance(moved.com.position, kExactClearanceBelow);
      step_clearance = std::min(step_clearance, clearance);
      if (episode_.record_trace) {
        result_.trace.path.push_back({moved.time, moved.com.position, moved.com.velocity, moved.heading});
      }
      if (clearance < episode_.robot_radius) {
        collided = true;
        break;
      }
      if ((moved.com.position - scenario_.goal).norm() <= episode_.goal_tolerance) {
        reached = true;
        break;
      }
    }
  }
  result_.min_clearance = std::min(result_.min_clearance, step_clearance);

  Outcome outcome = Outcome::kRunning;
  if (collided) {
    outcome = Outcome::kCollision;
  } else if (reached) {
    outcome = Outcome::kSuccess;
  } else if (!IsUsable(last_status) && !(physical && (planned || has_fallback || recovered))) {
    outcome = Outcome::kFall;  // at touchdown no footstep satisfies the kinematic constraints
  } else if (!walker_.Touchdown(footstep, next_turn_rate)) {
    outcome = Outcome::kFall;  // the walker's own fall (a full body: torso height or tilt)
  } else {
    if (physical) {
      fallback_.Advance();
      if (!IsUsable(last_status)) ++result_.fallback_touchdowns;
    }
    if (step + 1 >= episode_.max_steps) outcome = Outcome::kTimeout;
  }

  const WalkerState& end = walker_.state();
  RewardInput reward_input;
  reward_input.previous_position = start.com.position;
  reward_input.position = end.com.position;
  reward_input.velocity = end.com.velocity;
  reward_input.heading = end.heading;
  reward_input.goal = scenario_.goal;
  reward_input.action = command.action;
  reward_input.previous_action = first_step_ ? command.action : previous_action_;
  reward_input.outcome = outcome;
  reward_input.steps = step + 1;
  last_.reward = ComputeReward(reward_input, scenario_.obstacles, reward_);
  last_.outcome = outcome;
  last_.terminated = outcome == Outcome::kSuccess || outcome == Outcome::kCollision || outcome == Outcome::kFall;
  last_.truncated = outcome == Outcome::kTimeout;
  last_.clearance = step_clearance;
  last_.footstep = footstep;

  EpisodeDiagnostics& d = result_.diagnostics;
  AddTerms(last_.reward, &d.term_sums);
  d.discounted_return += discount_power_ * last_.reward.total;
  discount_power_ *= episode_.discount;
  if (!first_step_) {
    d.turn_rate_change_sum += std::abs(next_turn_rate - previous_turn_rate_);
    d.direction_change_sum += std::abs(command.action.direction - previous_action_.direction);
    ++d.steering_changes;
  }
  previous_turn_rate_ = next_turn_rate;
  previous_action_ = command.action;
  first_step_ = false;

  if (episode_.record_trace) {
    StepRecord record;
    record.step = step;
    record.time = start.time;
    record.walker = start;
    record.command = command;
    record.footstep = footstep;
    record.turn_rate = next_turn_rate;
    record.reward = last_.reward;
    record.clearance = step_clearance;
    record.nearest_obstacle_distance = local_map_.nearest_obstacle_distance;
    record.grid = local_map_.grid;
    result_.trace.steps.push_back(record);
  }
  result_.reward += last_.reward.total;
  result_.steps = step + 1;
  result_.outcome = outcome;
  result_.time_s = end.time;
  result_.solve_us_mean = result_.solves ? solve_us_sum_ / result_.solves : 0.0;
  if (episode_.record_trace && done() && walker_.joint_trace() != nullptr) result_.trace.joints = *walker_.joint_trace();
  Observe();
  return last_;
}

}  // namespace carrot
