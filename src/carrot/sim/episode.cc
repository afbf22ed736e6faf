#include "carrot/sim/episode.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace carrot {

EpisodeRunner::EpisodeRunner(const EpisodeParams& episode, const RewardParams& reward, const OccupancyGridParams& grid)
    : episode_(episode), reward_(reward), grid_(grid) {
  reward_.max_steps = episode_.max_steps;
}

double EpisodeRunner::Clearance(const Scenario& scenario, const Eigen::Vector2d& point, double exact_below) const {
  double clearance = std::numeric_limits<double>::infinity();
  for (const auto& obstacle : scenario.obstacles) {
    const double bound = (obstacle.bounding_center() - point).norm() - obstacle.bounding_radius();
    if (bound > exact_below || bound > clearance) {
      clearance = std::min(clearance, std::max(bound, exact_below));
      continue;
    }
    clearance = std::min(clearance, obstacle.SignedDistance(point));
  }
  return clearance;
}

EpisodeResult EpisodeRunner::Run(const Scenario& scenario, SubgoalPlanner& planner, FootstepController& controller,
                                 Walker& walker, uint64_t seed, int trial) {
  EpisodeResult result;
  result.scenario = scenario.name;
  result.planner = planner.name();
  result.trial = trial;
  result.seed = seed;
  result.min_clearance = std::numeric_limits<double>::infinity();

  walker.Reset(RestingState(scenario.start, scenario.InitialHeading()), seed);
  planner.Reset(scenario, seed);
  controller.Reset();

  const LipModel lip;
  const double step_duration = lip.step_duration();
  const int periods = std::max(1, static_cast<int>(std::lround(step_duration * episode_.mpc_rate_hz)));
  const double period = step_duration / periods;
  const double substep = period / episode_.collision_substeps;
  constexpr double kExactClearanceBelow = 1.0;  // m

  SubgoalAction previous_action;
  bool first_step = true;
  double solve_us_sum = 0.0;

  for (int step = 0; step < episode_.max_steps && result.outcome == Outcome::kRunning; ++step) {
    const WalkerState start = walker.state();
    ComputeLocalMap(scenario.obstacles, start.com.position, start.heading, grid_, &local_map_);
    PlannerObservation observation{&scenario, start, &local_map_, step};
    const SubgoalCommand command = planner.Plan(observation);

    FootstepInput input;
    input.target = command.target;
    input.turn_rates = command.turn_rates;
    input.obstacles = &scenario.obstacles;

    FootstepStatus last_status = FootstepStatus::kSolverFailure;
    Eigen::Vector2d footstep = start.stance_foot;
    double next_turn_rate = 0.0;
    double step_clearance = std::numeric_limits<double>::infinity();
    bool collided = false, reached = false;

    for (int p = 0; p < periods && !collided && !reached; ++p) {
      const WalkerState& now = walker.state();
      input.com = now.com;
      input.heading = now.heading;
      input.current_turn_rate = now.turn_rate;
      input.stance = now.stance;
      input.stance_foot = now.stance_foot;
      input.time_in_step = now.time_in_step;
      const FootstepPlan& plan = controller.Solve(input);
      last_status = plan.status;
      ++result.solves;
      solve_us_sum += plan.solve_time_us;
      result.solve_us_max = std::max(result.solve_us_max, plan.solve_time_us);
      if (plan.status == FootstepStatus::kObstacleRelaxed) ++result.solves_relaxed;
      if (plan.status == FootstepStatus::kInfeasible) ++result.solves_infeasible;
      if (plan.status == FootstepStatus::kSolverFailure) ++result.solves_failed;
      if (IsUsable(plan.status)) {
        footstep = plan.footsteps[0];
        next_turn_rate = plan.turn_rates[0];
      }
      if (episode_.record_trace) {
        result.trace.solves.push_back(
            {step, now.time, plan.solve_time_us, plan.status, plan.obstacle_constraints});
      }
      for (int s = 0; s < episode_.collision_substeps; ++s) {
        walker.Advance(substep);
        const WalkerState& moved = walker.state();
        const double clearance = Clearance(scenario, moved.com.position, kExactClearanceBelow);
        step_clearance = std::min(step_clearance, clearance);
        if (episode_.record_trace)
          result.trace.path.push_back({moved.time, moved.com.position, moved.com.velocity, moved.heading});
        if (clearance < episode_.robot_radius) {
          collided = true;
          break;
        }
        if ((moved.com.position - scenario.goal).norm() <= episode_.goal_tolerance) {
          reached = true;
          break;
        }
      }
    }
    result.min_clearance = std::min(result.min_clearance, step_clearance);

    Outcome outcome = Outcome::kRunning;
    if (collided) {
      outcome = Outcome::kCollision;
    } else if (reached) {
      outcome = Outcome::kSuccess;
    } else if (!IsUsable(last_status) || !walker.Touchdown(footstep, next_turn_rate)) {
      outcome = Outcome::kFall;  // at touchdown no footstep satisfies the kinematic constraints
    } else if (step + 1 >= episode_.max_steps) {
      outcome = Outcome::kTimeout;
    }

    const WalkerState& end = walker.state();
    RewardInput reward_input;
    reward_input.previous_position = start.com.position;
    reward_input.position = end.com.position;
    reward_input.velocity = end.com.velocity;
    reward_input.heading = end.heading;
    reward_input.goal = scenario.goal;
    reward_input.action = command.action;
    reward_input.previous_action = first_step ? command.action : previous_action;
    reward_input.outcome = outcome;
    reward_input.steps = step + 1;
    const RewardTerms reward = ComputeReward(reward_input, scenario.obstacles, reward_);
    result.reward += reward.total;
    previous_action = command.action;
    first_step = false;

    if (episode_.record_trace) {
      StepRecord record;
      record.step = step;
      record.time = start.time;
      record.walker = start;
      record.command = command;
      record.footstep = footstep;
      record.turn_rate = next_turn_rate;
      record.reward = reward;
      record.clearance = step_clearance;
      record.nearest_obstacle_distance = local_map_.nearest_obstacle_distance;
      result.trace.steps.push_back(record);
    }
    result.steps = step + 1;
    result.outcome = outcome;
  }
  result.time_s = walker.state().time;
  result.solve_us_mean = result.solves ? solve_us_sum / result.solves : 0.0;
  return result;
}

}  // namespace carrot
