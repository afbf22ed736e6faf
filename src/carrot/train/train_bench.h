#pragma once
// `carrot bench --train`: the SAC update paths side by side in one run (docs/training.md,
// "Update speed"). LibTorch stays behind this header.
#include <string>
#include <vector>

namespace carrot::train {

struct TrainBenchOptions {
  int updates = 200;       // timed updates per path, on the same batches
  int batches = 16;        // distinct batches, drawn once from random-action env steps
  int episodes = 8;        // episodes of the real training loop per path (sac, no demonstrations)
  int max_steps = 150;
  uint64_t seed = 1;
};

struct TrainBenchPath {
  std::string name;            // reference | fast_separate | fast | fast_async
  std::string description;
  double update_ms = 0.0;      // mean time of one update on one thread
  double updates_per_s = 0.0;  // 1000 / update_ms
  double loop_env_steps_per_s = 0.0;  // the training loop: env steps, actions and updates
  double loop_updates_per_s = 0.0;
  long long loop_env_steps = 0;
};

// One other learner's update, first-written and fast, on the same data.
struct TrainBenchPair {
  std::string name;        // cql | ppo
  std::string unit;        // what one timed call is
  double reference_ms = 0.0, fast_ms = 0.0;
};

struct TrainBenchReport {
  std::vector<TrainBenchPath> paths;
  std::vector<TrainBenchPair> others;
  double batch_draw_ms = 0.0;    // drawing one batch of 64, first draw of its rows (grids rendered), one thread
  double batch_redraw_ms = 0.0;  // the same rows again (grids kept as bits)
  int batch = 64;
  double updates_per_step = 0.25;
};

TrainBenchReport RunTrainBenchmark(const TrainBenchOptions& options);
// One JSON object: train_updates_per_s and train_env_steps_per_s, each {reference, fast_separate,
// fast, fast_async}, and every path's figures under train_paths; or the same as a text table.
std::string TrainBenchJson(const TrainBenchReport& report);
std::string TrainBenchText(const TrainBenchReport& report);

}  // namespace carrot::train
