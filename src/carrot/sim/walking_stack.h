#pragma once
// One episode's walking stack and a factory for it. The factory is made by the composition
// root (stack/registry.h); the episode runners below it (eval/runner.h) only call it, so they
// do not depend on the planners, the learned policy or the full-body walker.
#include <functional>
#include <memory>
#include <string>

#include "carrot/core/status.h"
#include "carrot/mpc/footstep_controller.h"
#include "carrot/planners/subgoal_planner.h"
#include "carrot/sim/walker.h"

namespace carrot {

// The subgoal planner, its footstep controller and the walker.
struct WalkingStack {
  std::unique_ptr<SubgoalPlanner> planner;
  std::unique_ptr<FootstepController> controller;
  std::unique_ptr<Walker> walker;
};

// Builds a fresh stack for a planner name and a walker name, or says why it cannot.
using StackFactory = std::function<StatusOr<WalkingStack>(const std::string& planner, const std::string& walker)>;

}  // namespace carrot
