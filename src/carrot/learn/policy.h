#pragma once
// A trained subgoal policy (the actor), loaded from a policy file for inference. LibTorch stays
// behind this header. Inference: batch 1, in c10::InferenceMode, on the calling thread.
#include <filesystem>
#include <memory>
#include <string>

#include "carrot/core/status.h"
#include "carrot/planners/subgoal_planner.h"
#include "carrot/sim/navigation_env.h"

namespace carrot::learn {

inline constexpr const char* kPolicyFormat = "carrot-policy";
inline constexpr int kPolicyFormatVersion = 1;
// The committed SAC+demo policy, relative to the repository root (default of run and bench).
inline constexpr const char* kDefaultPolicyPath = "policies/sac-demo/policy.pt";

class Policy {
 public:
  static StatusOr<std::unique_ptr<Policy>> Load(const std::filesystem::path& path);
  ~Policy();

  // The squashed mean action (deterministic) or a sample from `seed`'s stream.
  SubgoalAction Act(const Observation& observation, bool stochastic);
  void Seed(uint64_t seed);
  // Provenance stored in the file (algorithm, episodes, carrot version, ...), as JSON.
  const std::string& metadata() const;
  // Observation version 4: its action corrects a guide's (GuidedAction, planners/subgoal_planner.h)
  // over this share of the half action range.
  bool guided() const;
  double guide_correction() const;
  // Observation version 4: what its guide knows of the map, "local", "memory" or "seen" (GuideRrtParams).
  const std::string& guide_view() const;

  struct Impl;  // learn/policy_impl.h
  const Impl& impl() const { return *impl_; }

 private:
  explicit Policy(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// `--planner policy`: the policy's action at each step start (SPEC 1, 8). A guided policy's
// planner runs its guide (the expert with view local, GuideRrtParams) and walks the corrected action.
class PolicyPlanner final : public SubgoalPlanner {
 public:
  PolicyPlanner(std::unique_ptr<Policy> policy, bool stochastic, const SubgoalParams& subgoal);
  ~PolicyPlanner() override;
  std::string name() const override { return "policy"; }
  void Reset(const Scenario& scenario, uint64_t seed) override;
  SubgoalCommand Plan(const PlannerObservation& observation) override;

 private:
  std::unique_ptr<Policy> policy_;
  bool stochastic_;
  SubgoalParams subgoal_;
  Observation observation_;
  std::unique_ptr<SubgoalPlanner> guide_;  // guided policies only
};

// Builds the policy planner from a file (for the planner registry).
StatusOr<std::unique_ptr<SubgoalPlanner>> MakePolicyPlanner(const std::string& path, bool stochastic,
                                                            const SubgoalParams& subgoal);

// Sets LibTorch's intra-op threads for this process (inference: 1).
void SetTorchThreads(int threads);

}  // namespace carrot::learn
