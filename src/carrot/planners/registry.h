#pragma once
// The one place that maps CLI names to classes (STYLE 1).
#include <memory>
#include <string>
#include <vector>

#include "carrot/body/mujoco_walker.h"
#include "carrot/core/status.h"
#include "carrot/mpc/lmpc.h"
#include "carrot/mpc/nmpc.h"
#include "carrot/planners/rrt_expert.h"
#include "carrot/planners/subgoal_planner.h"
#include "carrot/sim/lip_walker.h"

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

std::vector<std::string> PlannerNames();
std::vector<std::string> WalkerNames();

StatusOr<std::unique_ptr<SubgoalPlanner>> MakePlanner(const std::string& name, const StackOptions& options);
// The footstep controller a planner runs on (the LMPC for every planner so far).
StatusOr<std::unique_ptr<FootstepController>> MakeController(const std::string& planner, const StackOptions& options);
StatusOr<std::unique_ptr<Walker>> MakeWalker(const std::string& name, const StackOptions& options);

// One episode's walking stack: the subgoal planner, its footstep controller and the walker.
struct WalkingStack {
  std::unique_ptr<SubgoalPlanner> planner;
  std::unique_ptr<FootstepController> controller;
  std::unique_ptr<Walker> walker;
};
// The three above at once; the first that cannot be built gives the error.
StatusOr<WalkingStack> MakeStack(const std::string& planner, const std::string& walker, const StackOptions& options);

}  // namespace carrot
