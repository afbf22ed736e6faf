#pragma once
// The composition root: the one place that maps CLI names to classes (STYLE 1). It builds
// planners (including the learned policy), footstep controllers and walkers (including the
// MuJoCo one), so it sits above every module it builds from and below only the CLI and the
// Python bindings. Modules below it that run episodes take a StackFactory (sim/walking_stack.h).
#include <memory>
#include <string>
#include <vector>

#include "carrot/body/mujoco_walker.h"
#include "carrot/core/status.h"
#include "carrot/mpc/lmpc.h"
#include "carrot/mpc/nmpc.h"
#include "carrot/planners/planner_names.h"
#include "carrot/planners/rrt_expert.h"
#include "carrot/planners/subgoal_planner.h"
#include "carrot/sim/lip_walker.h"
#include "carrot/sim/walking_stack.h"

namespace carrot {

struct StackOptions {
  LmpcParams lmpc;
  NmpcParams nmpc;          // for --planner nmpc
  LipParams lip;
  DisturbanceParams disturbances;
  MujocoWalkerParams mujoco;  // for --walker mujoco (its lip and disturbances come from the two above)
  RrtParams rrt;            // for --planner rrt-lmpc
  std::string policy_path;  // for --planner policy
  bool stochastic = false;  // policy: sample instead of the mean action
};

// The subgoal-following settings that match the stack's LMPC horizon and step duration.
SubgoalParams SubgoalParamsFor(const StackOptions& options);

std::vector<std::string> WalkerNames();  // PlannerNames() is in planners/planner_names.h

StatusOr<std::unique_ptr<SubgoalPlanner>> MakePlanner(const std::string& name, const StackOptions& options);
// The footstep controller a planner runs on (the LMPC for every planner so far).
StatusOr<std::unique_ptr<FootstepController>> MakeController(const std::string& planner, const StackOptions& options);
StatusOr<std::unique_ptr<Walker>> MakeWalker(const std::string& name, const StackOptions& options);

// The three above at once; the first that cannot be built gives the error.
StatusOr<WalkingStack> MakeStack(const std::string& planner, const std::string& walker, const StackOptions& options);
// MakeStack with these options (copied), for the episode runners.
StackFactory MakeStackFactory(const StackOptions& options);

}  // namespace carrot
