#include "carrot/eval/runner.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>

#include "carrot/world/generator.h"

namespace carrot {

StatusOr<std::vector<EpisodeResult>> RunSuite(const std::vector<Scenario>& scenarios, const RunRequest& request,
                                              const ProgressCallback& progress) {
  if (!request.make_stack) return Status::Error("RunSuite: the request has no stack factory");
  // Build once up front so a bad name or file fails before any thread starts.
  if (auto stack = request.make_stack(request.planner, request.walker); !stack.ok()) return stack.status();
  const int total = static_cast<int>(scenarios.size()) * request.trials;
  std::vector<EpisodeResult> results(total);
  const int hardware = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int threads = std::clamp(request.threads > 0 ? request.threads : hardware, 1, std::max(1, total));
  std::atomic<int> next{0};
  std::atomic<int> done{0};
  std::mutex progress_mutex;
  std::string error;

  auto worker = [&]() {
    auto made = request.make_stack(request.planner, request.walker);
    if (!made.ok()) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      error = made.status().message();
      return;
    }
    WalkingStack& stack = made.value();
    EpisodeParams traced = request.episode;
    traced.record_trace = true;
    const EpisodeRunner runner(request.episode, request.reward);
    const EpisodeRunner tracing_runner(traced, request.reward);
    for (int job = next++; job < total; job = next++) {
      const int trial = job / static_cast<int>(scenarios.size());
      const int index = job % static_cast<int>(scenarios.size());
      const uint64_t seed = MixSeed(request.seed, static_cast<uint64_t>(trial) * 100000 + index);
      const EpisodeRunner& chosen = trial < request.trace_trials ? tracing_runner : runner;
      results[job] = chosen.Run(scenarios[index], *stack.planner, *stack.controller, *stack.walker, seed, trial);
      const int finished = ++done;
      if (progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        progress(results[job], finished, total);
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (auto& thread : pool) thread.join();
  if (!error.empty()) return Status::Error(error);
  return results;
}

}  // namespace carrot
