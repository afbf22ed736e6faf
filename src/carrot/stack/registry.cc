#include "carrot/stack/registry.h"

#include "carrot/learn/policy.h"
#include "carrot/mpc/nmpc.h"
#include "carrot/planners/goal_direct.h"

namespace carrot {
namespace {

std::string JoinNames(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

}  // namespace

SubgoalParams SubgoalParamsFor(const StackOptions& options) {
  SubgoalParams subgoal;
  subgoal.horizon = options.lmpc.horizon;
  subgoal.step_duration = options.lip.step_duration;
  return subgoal;
}

std::vector<std::string> WalkerNames() { return {"lip", "mujoco"}; }

StatusOr<std::unique_ptr<SubgoalPlanner>> MakePlanner(const std::string& name, const StackOptions& options) {
  if (name == "lmpc" || name == "nmpc") {  // both drive toward the goal; the NMPC picks its own turns
    GoalDirectParams params;
    params.name = name;
    params.subgoal = SubgoalParamsFor(options);
    return std::unique_ptr<SubgoalPlanner>(std::make_unique<GoalDirectPlanner>(params));
  }
  if (name == "rrt-lmpc") {
    RrtParams params = options.rrt;
    params.subgoal = SubgoalParamsFor(options);
    if (Status valid = ValidateRrtParams(params); !valid.ok()) return valid;
    return std::unique_ptr<SubgoalPlanner>(std::make_unique<RrtExpertPlanner>(params));
  }
  if (name == "policy") {
    if (options.policy_path.empty()) return Status::Error("--planner policy needs --policy FILE");
    return learn::MakePolicyPlanner(options.policy_path, options.stochastic, SubgoalParamsFor(options));
  }
  return Status::Error("unknown planner '" + name + "' (available: " + JoinNames(PlannerNames()) + ")");
}

StatusOr<std::unique_ptr<FootstepController>> MakeController(const std::string& planner, const StackOptions& options) {
  if (planner == "nmpc") return std::unique_ptr<FootstepController>(std::make_unique<Nmpc>(options.nmpc, options.lip));
  return std::unique_ptr<FootstepController>(std::make_unique<Lmpc>(options.lmpc, options.lip));
}

StatusOr<std::unique_ptr<Walker>> MakeWalker(const std::string& name, const StackOptions& options) {
  if (name == "lip") return std::unique_ptr<Walker>(std::make_unique<LipWalker>(options.lip, options.disturbances));
  if (name == "mujoco") {
    MujocoWalkerParams params = options.mujoco;
    params.lip = options.lip;
    params.disturbances = options.disturbances;
    auto walker = MujocoWalker::Create(params);
    if (!walker.ok()) return walker.status();
    return std::unique_ptr<Walker>(std::move(walker).value());
  }
  return Status::Error("unknown walker '" + name + "' (available: " + JoinNames(WalkerNames()) + ")");
}

StatusOr<WalkingStack> MakeStack(const std::string& planner, const std::string& walker, const StackOptions& options) {
  WalkingStack stack;
  auto made_planner = MakePlanner(planner, options);
  if (!made_planner.ok()) return made_planner.status();
  stack.planner = std::move(made_planner).value();
  auto made_controller = MakeController(planner, options);
  if (!made_controller.ok()) return made_controller.status();
  stack.controller = std::move(made_controller).value();
  auto made_walker = MakeWalker(walker, options);
  if (!made_walker.ok()) return made_walker.status();
  stack.walker = std::move(made_walker).value();
  return stack;
}

StackFactory MakeStackFactory(const StackOptions& options) {
  return [options](const std::string& planner, const std::string& walker) { return MakeStack(planner, walker, options); };
}

}  // namespace carrot
