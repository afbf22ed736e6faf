#pragma once
// Runs a planner over a suite for several trials, spread over worker threads.
#include <functional>
#include <string>
#include <vector>

#include "carrot/sim/episode.h"
#include "carrot/sim/walking_stack.h"

namespace carrot {

struct RunRequest {
  std::string planner = "lmpc";
  std::string walker = "lip";
  int trials = 1;
  uint64_t seed = 1;       // trial t of scenario i runs with MixSeed(seed, t * 100000 + i)
  int threads = 0;         // 0: one per hardware thread
  int trace_trials = 0;    // keep the full trajectory (EpisodeResult::trace) of trials below this
  StackFactory make_stack;  // builds one stack per worker thread (stack/registry.h: MakeStackFactory)
  EpisodeParams episode;
  RewardParams reward;
};

// Called after each finished episode (from worker threads, serialised).
using ProgressCallback = std::function<void(const EpisodeResult&, int done, int total)>;

// Results ordered by (trial, scenario).
StatusOr<std::vector<EpisodeResult>> RunSuite(const std::vector<Scenario>& scenarios, const RunRequest& request,
                                              const ProgressCallback& progress = nullptr);

}  // namespace carrot
