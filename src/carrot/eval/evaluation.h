#pragma once
// `carrot evaluate` (SPEC 11): which methods take part, what each produced on each suite, and
// the report tables (results.json, results.md). Running the methods is the CLI's job.
#include <string>
#include <vector>

#include "carrot/eval/metrics.h"
#include "carrot/sim/navigation_env.h"
#include "carrot/world/scenario.h"

namespace carrot {

inline constexpr const char* kPoliciesFolder = "policies";  // committed policies: policies/<algo>/policy.pt
inline constexpr int kEvaluationFormatVersion = 1;

struct MethodSpec {
  std::string name;         // as shown in the tables
  std::string planner;      // a `carrot run --planner` name
  std::string policy_path;  // for planner "policy"
  std::string run_folder;   // training run with episodes.jsonl (for the training curves); may be empty
  std::string error;        // why the method cannot run (it is reported as failed); empty when fine
};

// The algorithms whose committed policies have a short name (sac-demo, sac, ppo, cql).
std::vector<std::string> LearningAlgorithms();

// A model-based planner name (lmpc, rrt-lmpc, ...), a learning algorithm's name (its committed
// policy), a run folder or policy file, or "NAME=folder-or-file". Never fails: a method that cannot
// run comes back with `error` set.
// policies_folder empty: kPoliciesFolder, found from any working directory (core/data_path.h).
MethodSpec ResolveMethod(const std::string& token, const std::string& policies_folder = "");

// The model-based planners, then every learning algorithm with a committed policy.
std::vector<std::string> DefaultMethods(const std::string& policies_folder = "");

struct EvaluatedSuite {
  std::string name;    // "train", "unseen" or the file / folder name
  std::string source;  // what --suite named
  std::vector<Scenario> scenarios;
};

struct MethodResult {
  std::string method;
  std::string suite;
  std::string error;  // empty: the run finished
  std::vector<EpisodeResult> episodes;
  Summary summary;
  TimeRatioResult time_ratio;  // against the reference method on the same suite
  double wall_s = 0.0;
  bool ok() const { return error.empty(); }
};

struct TrainingRun {
  std::string name;
  std::string folder;  // holds episodes.jsonl
};

struct Evaluation {
  std::string date;
  std::string machine;
  std::string walker = "lip";
  Recovery recovery = EpisodeParams().recovery;  // full-body walkers without a feasible footstep
  RewardVariant reward = RewardVariant::kNormalised;  // the variant every method is scored with
  std::string reference = "sac-demo";  // time ratios are T_method / T_reference
  std::string command;
  std::string figure_scenario;         // empty: the plotting script picks one
  int trials = 4;
  uint64_t seed = 1;
  double wall_s = 0.0;
  std::vector<MethodSpec> methods;
  std::vector<EvaluatedSuite> suites;
  std::vector<MethodResult> results;  // one per (method, suite)
  std::vector<TrainingRun> training_runs;

  const MethodResult* Find(const std::string& method, const std::string& suite) const;
};

// Fills every result's time ratio against `evaluation.reference` on the same suite.
void ComputeTimeRatios(Evaluation& evaluation);

std::string EvaluationJson(const Evaluation& evaluation);
std::string EvaluationMarkdown(const Evaluation& evaluation);

}  // namespace carrot
