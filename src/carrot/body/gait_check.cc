#include "carrot/body/gait_check.h"

#include <cmath>

#include "carrot/core/angles.h"
#include "carrot/sim/navigation_env.h"

namespace carrot {
namespace {

// Where the LMPC is sent at time t: the reference point two steps ahead of the schedule.
Eigen::Vector2d Reference(const std::string& mode, const GaitCheckParams& params, double t, double lead) {
  const double s = t + lead;
  if (mode == "straight") return Eigen::Vector2d(params.speed * s, 0.0);
  const double radius = params.turn_speed / params.turn_rate;  // a left circle from the start
  const double angle = params.turn_rate * s;
  return Eigen::Vector2d(radius * std::sin(angle), radius * (1.0 - std::cos(angle)));
}

}  // namespace

StatusOr<std::vector<GaitRun>> RunGaitCheck(const GaitCheckParams& params, const MujocoWalkerParams& walker_params,
                                            const LmpcParams& lmpc_params, const std::vector<std::string>& modes) {
  std::vector<GaitRun> runs;
  MujocoWalkerParams with_pushes = walker_params;
  with_pushes.disturbances.push_probability = params.push_probability;
  with_pushes.disturbances.push_magnitude = params.push_magnitude;
  auto created = MujocoWalker::Create(with_pushes);
  if (!created.ok()) return created.status();
  MujocoWalker& walker = *created.value();
  Lmpc lmpc(lmpc_params, walker_params.lip);
  const std::vector<Obstacle> no_obstacles;
  const double step_time = walker_params.lip.step_duration;
  const int periods = 8;  // 20 Hz re-solves in a 0.4 s step
  const int steps = static_cast<int>(std::lround(params.duration / step_time));

  for (const std::string& mode : modes) {
    if (mode != "straight" && mode != "turn") return Status::Error("gait check: unknown mode '" + mode + "' (straight, turn)");
    const double turn_rate = mode == "turn" ? params.turn_rate : 0.0;
    for (int seed = 1; seed <= params.seeds; ++seed) {
      walker.Reset(RestingState(Eigen::Vector2d::Zero(), 0.0), static_cast<uint64_t>(seed));
      lmpc.Reset();
      GaitRun run;
      run.mode = mode;
      run.seed = static_cast<uint64_t>(seed);
      double previous_heading = walker.state().heading;
      Eigen::Vector2d previous = walker.state().com.position;
      // Without a feasible re-solve the walker takes the LMPC's capture step or walks the last
      // usable plan on, as in a MuJoCo navigation episode (NavigationEnv, params.recovery); with
      // neither the run falls.
      PlanFallback fallback;
      FootstepPlan capture;
      for (int step = 0; step < steps && !run.fell; ++step) {
        Eigen::Vector2d footstep = walker.state().stance_foot;
        double next_turn_rate = turn_rate;
        const bool has_fallback = fallback.available();
        bool usable = false, planned = false, recovered = false;
        for (int p = 0; p < periods; ++p) {
          const WalkerState& now = walker.state();
          FootstepInput input;
          SetWalkerState(now, &input);
          input.target = Reference(mode, params, now.time, 2.0 * step_time);
          input.turn_rates.fill(turn_rate);
          input.obstacles = &no_obstacles;
          const FootstepPlan& plan = lmpc.Solve(input);
          usable = IsUsable(plan.status);
          if (usable) {
            planned = true;
            footstep = plan.footsteps[0];
            next_turn_rate = plan.turn_rates[0];
            walker.Plan(footstep, next_turn_rate);
            fallback.Remember(plan);
          } else if (params.recovery == Recovery::kCapture && lmpc.Recover(input, &capture)) {
            recovered = true;
            footstep = capture.footsteps[0];
            next_turn_rate = capture.turn_rates[0];
            walker.Plan(footstep, next_turn_rate);
          } else if (p == 0 && has_fallback) {
            footstep = fallback.footstep();
            next_turn_rate = fallback.turn_rate();
            walker.Plan(footstep, next_turn_rate);
          }
          for (int s = 0; s < 5; ++s) {
            walker.Advance(step_time / periods / 5);
            const Eigen::Vector2d position = walker.state().com.position;
            run.distance_m += (position - previous).norm();
            previous = position;
            run.turned_rad += WrapAngle(walker.state().heading - previous_heading);
            previous_heading = walker.state().heading;
          }
        }
        if (!usable) ++run.infeasible_touchdowns;
        if (!usable && !planned && !recovered && !has_fallback) run.fell = true;  // no footstep at all
        fallback.Advance();
        if (!run.fell && !walker.Touchdown(footstep, next_turn_rate)) run.fell = true;
      }
      run.fell = run.fell || walker.fallen();
      run.walked_s = walker.state().time;
      run.mean_speed = run.walked_s > 0.0 ? run.distance_m / run.walked_s : 0.0;
      run.pushes = walker.pushes();
      for (const Landing& landing : walker.landings()) {
        run.max_landing_error = std::max(run.max_landing_error, (landing.actual - landing.planned).norm());
      }
      run.real_time_factor = walker.physics_wall_s() > 0.0 ? run.walked_s / walker.physics_wall_s() : 0.0;
      runs.push_back(run);
    }
  }
  return runs;
}

}  // namespace carrot
