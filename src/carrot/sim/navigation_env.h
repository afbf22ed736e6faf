#pragma once
// The navigation MDP (SPEC 8): one environment step is one walking step. At the step start the
// env observes {O, p, v, theta, i_l, d_g, dtheta_g, d_o, G}; the high level commands a subgoal;
// the footstep controller re-solves at 20 Hz during the step; the walker moves; the step ends
// in a touchdown, a collision, success or a fall, and the reward of rl/reward.h is paid.
//
// Every planner drives the same env: a policy steps it with an action a = (d_c, phi_c); a
// model-based planner with a full SubgoalCommand whose `action` field is what the reward sees.
#include <array>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "carrot/core/outcome.h"
#include "carrot/mpc/footstep_controller.h"
#include "carrot/perception/occupancy_grid.h"
#include "carrot/planners/subgoal_planner.h"
#include "carrot/rl/reward.h"
#include "carrot/sim/walker.h"
#include "carrot/world/generator.h"

namespace carrot {

// What the robot perceives wrongly (`carrot evaluate --disturbances`, docs/evaluation.md); all
// off by default. A localisation error is one rigid offset of the robot's pose estimate, drawn at
// each step start and held for the step: the planner, its observation and the footstep controller
// all work from the estimate, the walker and the collision test from the true pose.
struct PerceptionNoise {
  double grid_dropout = 0.0;   // chance that an occupied grid cell reads free
  double grid_spurious = 0.0;  // chance that a free grid cell reads occupied
  double position_std = 0.0;   // std of the position estimate's error, m, per axis
  double heading_std = 0.0;    // std of the heading estimate's error, rad
  bool grid_noisy() const { return grid_dropout > 0.0 || grid_spurious > 0.0; }
  bool mislocalised() const { return position_std > 0.0 || heading_std > 0.0; }
};

// What a walker whose falls are physical (Walker::falls_physically) does in a step where the
// footstep controller finds no usable plan (docs/mujoco.md, "Recovery"). The LIP walker falls
// there under either (SPEC 7).
enum class Recovery {
  kLastPlan,  // walk the last usable plan's next footstep
  // The controller's capture step (FootstepController::Recover), re-solved at every period from
  // the measured state; the last usable plan where the controller has none.
  kCapture,
};
const char* RecoveryName(Recovery recovery);  // "last-plan", "capture"

struct EpisodeParams {
  int max_steps = 150;            // T_max: 150 steps = 60 s (SPEC 7)
  double goal_tolerance = 0.3;    // success when the CoM is this close to the goal, m
  double robot_radius = 0.25;     // collision when the CoM path comes closer to an obstacle, m
  double mpc_rate_hz = 20.0;      // re-solve rate during a step (>= 20 Hz, SPEC 5)
  int collision_substeps = 5;     // CoM path samples per control period (every 0.01 s at 20 Hz)
  bool record_trace = false;      // keep the full trajectory (for --out)
  double discount = 0.99;         // gamma of EpisodeDiagnostics::discounted_return (SAC's gamma, SPEC 10)
  PerceptionNoise perception;     // off by default
  // Walking steps between a planner's command and the step that walks it (0: the same step). Until
  // the first command is that old, the first one is walked.
  int action_latency = 0;
  Recovery recovery = Recovery::kCapture;  // full-body walkers only
  // Under a localisation error, the footstep controller keeps this many of the estimate's
  // reported position std (PerceptionNoise::position_std, taken as a calibrated estimator's)
  // as extra clearance from every obstacle (FootstepInput::extra_clearance); 0 trusts the estimate.
  double uncertainty_clearance = 2.0;
};

// The scalar part of the state, in this order (SI units, world frame).
enum ScalarIndex : int {
  kPositionX = 0,       // p_x, m
  kPositionY,           // p_y, m
  kVelocityX,           // v_x, m/s (world frame)
  kVelocityY,           // v_y, m/s
  kHeading,             // theta, rad in (-pi, pi]
  kStanceFoot,          // i_l: -1 left stance, +1 right stance
  kGoalDistance,        // d_g, m
  kGoalBearing,         // dtheta_g = wrap(atan2(G - p) - theta), rad
  kObstacleDistance,    // d_o, m (capped at 4.5 m)
  kGoalX,               // G_x, m
  kGoalY,               // G_y, m
  // Observation version 2 (docs/mdp.md): what the robot itself knows about its last command and
  // its turning, so that the smoothness reward r_s (which compares a[t] with a[t-1]) is a
  // function of the observed state and the policy can damp its own turning.
  kTurnRate,            // omega of the step in progress, rad/s (a yaw-rate gyro)
  kPreviousDistance,    // d_c of the last command, m (0 before the first step)
  kPreviousDirection,   // phi_c of the last command, rad (0 before the first step)
  // Observation version 3 (docs/mdp.md): a memory of the robot's own progress (ProgressMemory in
  // planners/subgoal_planner.h) and the steps walked, so a policy stalled against an obstacle does
  // not see the same state at every step, and the time-out is a function of the state.
  kStallSteps,          // steps since the memory's best d_g last fell (by >= 5 cm), capped at 50
  kGoalRetreat,         // d_g minus the memory's best d_g, m (>= -0.05)
  kElapsedSteps,        // walking steps taken in this episode
  // Observation version 4, the guided policy (docs/mdp.md, "State", version 4): the action a
  // guide planner with the policy's own information (the RRT expert with view local,
  // GuideRrtParams in planners/rrt_expert.h) commands at this step. A version-4 policy's action is
  // a correction of it (GuidedAction in planners/subgoal_planner.h). 0 when no guide runs.
  kGuideDistance,       // d_c of the guide's action, m
  kGuideDirection,      // phi_c of the guide's action, rad
  kScalarCount
};
// Version 1 observed the first 11 scalars (kGoalY and before), version 2 the first 14
// (kPreviousDirection and before), version 3 the first 17 (kElapsedSteps and before): networks
// trained on them read only those.
inline constexpr int kScalarCountV1 = kGoalY + 1;
inline constexpr int kScalarCountV2 = kPreviousDirection + 1;
inline constexpr int kScalarCountV3 = kElapsedSteps + 1;
inline constexpr int kGuidedObservationVersion = 4;
// The observation version whose networks read `scalar_inputs` scalars (1 to 4), or 0 if none.
int ObservationVersion(int scalar_inputs);
// The scalar count of observation version 1 to 4 (0 for any other version).
int ObservationScalarCount(int observation_version);
const std::array<const char*, kScalarCount>& ScalarNames();

struct Observation {
  OccupancyGrid grid;                          // layout: perception/occupancy_grid.h
  std::array<double, kScalarCount> scalars{};  // raw values, see ScalarIndex
};

// Network inputs (documented in docs/mdp.md): positions and goal / 10 m, velocities / 1 m/s,
// angles / pi, i_l as is, d_g / 15 m, d_o / 4.5 m; omega / 0.5 rad/s, the last command as the
// action is normalised (2 d_c / 3 - 1, phi_c / (pi / 4)), and so is the guide's action. Grid cells
// stay 0/1.
std::array<float, kScalarCount> NormalisedScalars(const std::array<double, kScalarCount>& scalars);
inline std::array<float, kScalarCount> NormalisedScalars(const Observation& observation) {
  return NormalisedScalars(observation.scalars);
}

// The walker-state fields of a footstep controller's input (everything but target, turns, obstacles).
void SetWalkerState(const WalkerState& state, FootstepInput* input);

// The observation of `state` in `scenario`, given its already computed local map, the last
// command's action (zero before the first step), the progress memory at this step's start and
// the walking steps taken. The guide's scalars are left 0 (SetGuideScalars fills them).
void FillObservation(const Scenario& scenario, const WalkerState& state, const LocalMap& map,
                     const SubgoalAction& previous_action, const ProgressMemory& progress, int steps,
                     Observation* out);
// Observation version 4: the guide's action at this step start.
void SetGuideScalars(const SubgoalAction& guide, Observation* out);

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
  int relaxed_obstacles = 0;               // of them, those whose CBF rows used slack
  std::vector<Eigen::Vector2d> footsteps;  // the plan over the horizon (empty when not usable)
  std::vector<CbfHalfPlane> half_planes;   // the obstacle constraints of this solve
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
  OccupancyGrid grid;                    // what the planner saw at the step start
};

struct EpisodeTrace {
  std::vector<StepRecord> steps;
  std::vector<PathSample> path;
  std::vector<SolveRecord> solves;
  JointTrace joints;  // full-body walkers only
};

// Why one method scores more than another: the reward split into its terms, the discounted
// objective a learner maximises, how far it walked and how much it steered.
struct EpisodeDiagnostics {
  RewardTerms term_sums;            // each term summed over the steps (terminal: R_F; total: the episode reward)
  double discounted_return = 0.0;   // sum_t gamma^t r_t, t = 0 for the first step's reward
  double path_length = 0.0;         // CoM distance walked, m (summed over the collision samples)
  double straight_line = 0.0;       // |goal - start|, m
  double turn_rate_change_sum = 0.0;  // sum over consecutive steps of |omega[t] - omega[t-1]|, rad/s
  double direction_change_sum = 0.0;  // sum over consecutive steps of |phi_c[t] - phi_c[t-1]|, rad
  int steering_changes = 0;           // consecutive step pairs in the two sums (steps - 1)
};

// Running totals of an episode; complete once the env reports terminated or truncated.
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
  int solves_not_converged = 0;  // feasible, re-checked, but the QP stopped at its iteration limit
  // Walkers whose falls are physical (Walker::falls_physically): steps in which the walker
  // recovered (a capture step at some re-solve, or, with Recovery::kLastPlan, a swing begun toward
  // the last usable plan's footstep because the first re-solve found none), and touchdowns
  // without a usable plan at the last re-solve.
  int fallback_steps = 0;
  int fallback_touchdowns = 0;
  double solve_us_mean = 0.0;
  double solve_us_max = 0.0;
  double solve_us_squares = 0.0;  // sum of squared solve times, us^2 (per-call std over many episodes)
  int plan_calls = 0;             // subgoal planner calls (one per walking step), timed by RunEpisode
  double plan_us_sum = 0.0;
  double plan_us_squares = 0.0;
  EpisodeDiagnostics diagnostics;
  EpisodeTrace trace;           // filled when EpisodeParams::record_trace
};

struct StepResult {
  RewardTerms reward;            // reward.total is r of this transition
  bool terminated = false;       // success, collision or fall: no bootstrapping past this step
  bool truncated = false;        // time-out at T_max
  Outcome outcome = Outcome::kRunning;
  double clearance = 0.0;        // smallest CoM clearance during the step, m
  Eigen::Vector2d footstep = Eigen::Vector2d::Zero();
};

class NavigationEnv {
 public:
  // The env borrows the controller and walker: they must outlive it.
  NavigationEnv(FootstepController& controller, Walker& walker,
                const EpisodeParams& episode = {}, const RewardParams& reward = {},
                const OccupancyGridParams& grid = {}, const SubgoalParams& subgoal = {});

  // Starts an episode (the scenario is copied). Returns the first observation.
  const Observation& Reset(const Scenario& scenario, uint64_t seed);

  // One walking step driven by a policy action (clipped to the action bounds). With a guide, the
  // action is a version-4 policy's correction of the guide's: GuidedAction(guide_action(), action, share).
  const StepResult& Step(const SubgoalAction& action);
  // One walking step driven by any planner's command; command.action is what the reward sees.
  const StepResult& Step(const SubgoalCommand& command);

  // Makes every observation from the next Reset on carry `guide`'s action (kGuideDistance,
  // kGuideDirection), planned on this env's planner_observation(), and Step(SubgoalAction) take
  // corrections of it over `share` of the half action range (observation version 4, GuidedAction).
  // The guide is reset with each episode's seed.
  void SetGuide(std::unique_ptr<SubgoalPlanner> guide, double share = 1.0);
  bool guided() const { return guide_ != nullptr; }
  // The guide's action at this step start (zero without a guide).
  const SubgoalAction& guide_action() const { return guide_action_; }

  bool done() const { return result_.outcome != Outcome::kRunning; }
  const Observation& observation() const { return observation_; }
  // What a SubgoalPlanner sees now (points into this env: valid until the next Step or Reset).
  PlannerObservation planner_observation() const;
  // The uncertainty clearance: K x the reported localisation error when the pose is
  // mislocalised, else 0 (EpisodeParams::uncertainty_clearance), m.
  double extra_clearance() const;
  const Scenario& scenario() const { return scenario_; }
  const WalkerState& walker_state() const { return walker_.state(); }
  const EpisodeResult& result() const { return result_; }
  const EpisodeParams& params() const { return episode_; }
  const SubgoalParams& subgoal_params() const { return subgoal_; }

 private:
  void Observe();
  // The pose estimate: `state` moved by this step's localisation error (`state` itself when none).
  WalkerState Perceived(const WalkerState& state) const;
  // A point of the estimate's frame back in the world (the inverse of Perceived's move).
  Eigen::Vector2d Actual(const Eigen::Vector2d& perceived) const;
  const SubgoalCommand& Delayed(const SubgoalCommand& command);

  FootstepController& controller_;
  Walker& walker_;
  EpisodeParams episode_;
  RewardParams reward_;
  OccupancyGridParams grid_;
  SubgoalParams subgoal_;
  int periods_ = 8;
  double substep_ = 0.01;

  Scenario scenario_;
  LocalMap local_map_;
  Observation observation_;
  StepResult last_;
  EpisodeResult result_;
  SubgoalAction previous_action_;
  ProgressMemory progress_;
  std::unique_ptr<SubgoalPlanner> guide_;  // observation version 4 only
  double guide_share_ = 1.0;
  SubgoalAction guide_action_;
  double previous_turn_rate_ = 0.0;
  double discount_power_ = 1.0;  // gamma^t of the next reward
  bool first_step_ = true;
  double solve_us_sum_ = 0.0;
  PlanFallback fallback_;  // walkers whose falls are physical only
  FootstepPlan recovery_;  // the controller's last capture step (Recovery::kCapture)

  // Disturbances of perception and timing (EpisodeParams::perception, action_latency).
  DeterministicRng noise_rng_{0};
  WalkerState perceived_;                        // the estimate at the step start
  Eigen::Vector2d error_centre_ = Eigen::Vector2d::Zero();  // true CoM the error rotates about
  Eigen::Vector2d position_error_ = Eigen::Vector2d::Zero();
  double heading_error_ = 0.0;
  std::deque<SubgoalCommand> pending_;           // commands not walked yet (action latency)
  SubgoalCommand executed_;
};

}  // namespace carrot
