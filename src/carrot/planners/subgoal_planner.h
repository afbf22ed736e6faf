#pragma once
// The high level (SPEC 1, 8): once per walking step, a subgoal for the footstep controller.
#include <array>
#include <cstdint>
#include <string>

#include "carrot/mpc/footstep_controller.h"
#include "carrot/perception/occupancy_grid.h"
#include "carrot/rl/reward.h"
#include "carrot/sim/walker.h"
#include "carrot/world/scenario.h"

namespace carrot {

// What the robot remembers of its own progress towards the goal (observation version 3,
// docs/mdp.md): a best goal distance, which falls only to a step-start goal distance at least
// `kProgressStep` below it, and how many steps ago it last fell. A robot knows
// both from its odometry. A memoryless policy that stands pressed against an obstacle sees the
// same state at every step, so it commands the same blocked subgoal until the time-out; this
// memory changes while it stands.
struct ProgressMemory {
  static constexpr double kProgressStep = 0.05;  // m
  static constexpr int kStallCap = 50;           // steps; the count saturates there

  double best_goal_distance = 0.0;
  int steps_since_progress = 0;

  // The first step start of an episode.
  void Reset(double goal_distance);
  // Every later step start.
  void Update(double goal_distance);
};

// What a planner sees at the start of a step.
struct PlannerObservation {
  const Scenario* scenario = nullptr;
  WalkerState walker;
  const LocalMap* local_map = nullptr;
  int step = 0;
  SubgoalAction previous_action;  // the last command's action (zero before the first step)
  ProgressMemory progress;        // updated at this step's start
  // How much farther than usual the footstep controller keeps from every obstacle this episode
  // (the uncertainty clearance under a reported localisation error, else 0), m. A path planner
  // plans with it too, so that it does not route through gaps the controller will not enter.
  double extra_clearance = 0.0;
  // The extents of local_map's window (a planner that looks at the world through the same
  // window, such as the expert's local view, uses them).
  OccupancyGridParams grid;
};

// What it commands: a target for the MPC cost and the N turning rates, plus the same command
// expressed as a polar action (d_c, phi_c) so every method's reward is comparable.
struct SubgoalCommand {
  Eigen::Vector2d target = Eigen::Vector2d::Zero();
  std::array<double, kMaxHorizon> turn_rates{};
  SubgoalAction action;
};

class SubgoalPlanner {
 public:
  virtual ~SubgoalPlanner() = default;
  virtual std::string name() const = 0;
  virtual void Reset(const Scenario& scenario, uint64_t seed) = 0;
  virtual SubgoalCommand Plan(const PlannerObservation& observation) = 0;
};

struct SubgoalParams {
  int horizon = 3;                        // N of the MPC the turning rates are spread over
  double step_duration = 0.4;             // T, s
  double max_distance = 3.0;              // d_c in [0, 3] m
  double max_direction = 0.78539816339744831;  // phi_c in [-pi/4, pi/4] rad
};

// Subgoal-following mode (SPEC 1): c = p + d_c [cos(theta + phi_c), sin(theta + phi_c)] and
// omega_k = phi_c / (N T), for any action (clipped to the action bounds).
SubgoalCommand CommandFromAction(const SubgoalAction& action, const WalkerState& walker, const SubgoalParams& params);

// A guided (observation version 4) policy's action applied to its guide's (docs/mdp.md): the
// policy's action a = (d_c, phi_c) read as a correction `share` x (d_c - d_max / 2, phi_c), so the
// centre of its range (d_max / 2, 0), where an untrained squashed-Gaussian actor starts, walks the
// guide's action unchanged; the sum clipped to the action bounds. `share` in (0, 1] narrows the
// correction to that part of the half range.
SubgoalAction GuidedAction(const SubgoalAction& guide, const SubgoalAction& correction, const SubgoalParams& params,
                           double share = 1.0);
// The correction that GuidedAction turns into `action` (both inside the action bounds), clipped to
// the policy's range ([0, d_max] x [-phi_max, phi_max]): (d_max / 2 + (d - d_guide) / share,
// (phi - phi_guide) / share). When the clip bites, GuidedAction of the result is not `action`;
// `clipped`, when given, says so. How a guided demonstration records the expert's action.
SubgoalAction GuideCorrection(const SubgoalAction& guide, const SubgoalAction& action, const SubgoalParams& params,
                              double share = 1.0, bool* clipped = nullptr);

// The polar action that points at a world target, clipped to the action bounds.
SubgoalAction ActionTowards(const Eigen::Vector2d& target, const WalkerState& walker, const SubgoalParams& params);

}  // namespace carrot
