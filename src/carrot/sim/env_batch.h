#pragma once
// N independent navigation envs stepped together on a thread pool (for training). Each env has
// its own footstep controller and walker; env i only ever runs on one thread at a time, so the
// results do not depend on the thread count.
#include <functional>
#include <memory>
#include <vector>

#include "carrot/core/thread_pool.h"
#include "carrot/sim/navigation_env.h"

namespace carrot {

struct EnvParts {
  std::unique_ptr<FootstepController> controller;
  std::unique_ptr<Walker> walker;
};
using EnvPartsFactory = std::function<EnvParts()>;

class EnvBatch {
 public:
  EnvBatch(int size, const EnvPartsFactory& factory, int threads, const EpisodeParams& episode = {},
           const RewardParams& reward = {}, const SubgoalParams& subgoal = {});

  int size() const { return static_cast<int>(envs_.size()); }
  NavigationEnv& env(int i) { return *envs_[i]; }
  const NavigationEnv& env(int i) const { return *envs_[i]; }

  const Observation& Reset(int i, const Scenario& scenario, uint64_t seed) { return envs_[i]->Reset(scenario, seed); }
  // Steps every env that is still running with actions[i]; ended envs are left as they are.
  void Step(const std::vector<SubgoalAction>& actions);
  const StepResult& last(int i) const { return last_[i]; }

 private:
  std::vector<EnvParts> parts_;
  std::vector<std::unique_ptr<NavigationEnv>> envs_;
  std::vector<StepResult> last_;
  ThreadPool pool_;
};

}  // namespace carrot
