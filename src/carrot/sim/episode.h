#pragma once
// One navigation episode: the planner picks a subgoal at each step start, the footstep
// controller re-solves at 20 Hz during the step, the walker moves, and the step ends in a
// touchdown, a collision, success or a fall (SPEC 1, 7).
#include <string>
#include <vector>

#include "carrot/core/outcome.h"
#include "carrot/mpc/footstep_controller.h"
#include "carrot/perception/occupancy_grid.h"
#include "carrot/planners/subgoal_planner.h"
#include "carrot/rl/reward.h"
#include "carrot/sim/walker.h"

namespace carrot {

struct EpisodeParams {
  int max_steps = 150;            // T_max: 150 steps = 60 s (SPEC 7)
  double goal_tolerance = 0.3;    // success when the CoM is this close to the goal, m
  double robot_radius = 0.25;     // collision when the CoM path comes closer to an obstacle, m
  double mpc_rate_hz = 20.0;      // re-solve rate during a step (>= 20 Hz, SPEC 5)
  int collision_substeps = 5;     // CoM path samples per control period (every 0.01 s at 20 Hz)
  bool record_trace = false;      // keep the full trajectory (for --out)
};

struct PathSample {
  double time = 0.0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  double heading = 0.0;
};

struct SolveRecord {
  int step = 0;
  double time = 0.0;       // episode time of the solve, s
  double solve_us = 0.0;   // wall time, microseconds
  FootstepStatus status = FootstepStatus::kOptimal;
  int obstacle_constraints = 0;
};

struct StepRecord {
  int step = 0;
  double time = 0.0;                     // at the step start, s
  WalkerState walker;                    // at the step start
  SubgoalCommand command;                // what the planner chose
  Eigen::Vector2d footstep = Eigen::Vector2d::Zero();  // where the swing foot landed
  double turn_rate = 0.0;                // omega of the next step, rad/s
  RewardTerms reward;
  double clearance = 0.0;                // smallest CoM-obstacle distance during the step, m
  double nearest_obstacle_distance = 0.0;  // d_o at the step start, m
};

struct EpisodeTrace {
  std::vector<StepRecord> steps;
  std::vector<PathSample> path;
  std::vector<SolveRecord> solves;
};

struct EpisodeResult {
  std::string scenario;
  std::string planner;
  int trial = 0;
  uint64_t seed = 0;
  Outcome outcome = Outcome::kRunning;
  int steps = 0;
  double time_s = 0.0;
  double reward = 0.0;
  double min_clearance = 0.0;   // m (exact below 1 m)
  int solves = 0;
  int solves_relaxed = 0;       // an obstacle constraint used its slack
  int solves_infeasible = 0;
  int solves_failed = 0;
  double solve_us_mean = 0.0;
  double solve_us_max = 0.0;
  EpisodeTrace trace;           // filled when EpisodeParams::record_trace
};

class EpisodeRunner {
 public:
  EpisodeRunner(const EpisodeParams& episode = {}, const RewardParams& reward = {},
                const OccupancyGridParams& grid = {});

  EpisodeResult Run(const Scenario& scenario, SubgoalPlanner& planner, FootstepController& controller,
                    Walker& walker, uint64_t seed, int trial = 0);

  const EpisodeParams& params() const { return episode_; }

 private:
  // Smallest CoM clearance to any obstacle, exact when below `exact_below`.
  double Clearance(const Scenario& scenario, const Eigen::Vector2d& point, double exact_below) const;

  EpisodeParams episode_;
  RewardParams reward_;
  OccupancyGridParams grid_;
  LocalMap local_map_;
};

}  // namespace carrot
