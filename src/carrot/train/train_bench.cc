#include "carrot/train/train_bench.h"

#include <torch/torch.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "carrot/learn/policy.h"
#include "carrot/learn/ppo.h"
#include "carrot/learn/replay.h"
#include "carrot/learn/sac.h"
#include "carrot/learn/squashed_gaussian.h"
#include "carrot/mpc/lmpc.h"
#include "carrot/sim/lip_walker.h"
#include "carrot/sim/navigation_env.h"
#include "carrot/train/trainer.h"
#include "carrot/world/generator.h"

namespace carrot::train {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

struct PathSettings {
  const char* name;
  const char* description;
  const char* update;
  const char* encoder;
  bool asynchronous;
};

constexpr PathSettings kPaths[] = {
    {"reference", "reference update, separate encoders, one thread", "reference", "separate", false},
    {"fast", "fast update, separate encoders, one thread", "fast", "separate", false},
    {"fast_async", "fast update, separate encoders, env and learner on two threads", "fast", "separate", true},
    {"fast_critics", "fast update, the critics on one encoder, one thread", "fast", "critics", false},
    {"fast_shared", "fast update, one shared encoder, one thread", "fast", "shared", false},
};

}  // namespace

TrainBenchReport RunTrainBenchmark(const TrainBenchOptions& options) {
  TrainBenchReport report;
  learn::SetTorchThreads(1);
  const std::vector<Scenario> scenarios = EmbeddedSuite("train").value();

  // The same batches for every path: online transitions of random-action episodes.
  learn::ReplayBuffer buffer(20000);
  {
    Lmpc lmpc;
    LipWalker walker;
    EpisodeParams params;
    params.max_steps = options.max_steps;
    NavigationEnv env(lmpc, walker, params);
    DeterministicRng rng(options.seed);
    int index = 0;
    env.Reset(scenarios[0], options.seed);
    while (buffer.size() < 4 * report.batch * options.batches) {
      if (env.done()) {
        index = rng.UniformInt(0, static_cast<int>(scenarios.size()) - 1);
        env.Reset(scenarios[index], rng.NextU64());
      }
      learn::OnlineTransition t;
      t.scenario = index;
      t.scalars = env.observation().scalars;
      t.action = {static_cast<float>(rng.Uniform(-1, 1)), static_cast<float>(rng.Uniform(-1, 1))};
      const StepResult& r = env.Step(learn::ActionFromNormalised(t.action[0], t.action[1]));
      t.next_scalars = env.observation().scalars;
      t.reward = static_cast<float>(r.reward.total);
      t.terminal = r.terminated ? 1 : 0;
      buffer.Add(t);
    }
  }
  std::vector<learn::Batch> batches;
  DeterministicRng batch_rng(options.seed + 1);
  const auto drawn = Clock::now();
  for (int i = 0; i < options.batches; ++i) {
    batches.push_back(learn::SampleBatch(buffer, nullptr, 0.0, report.batch, scenarios, batch_rng));
  }
  report.batch_draw_ms = 1000.0 * Seconds(drawn) / options.batches;
  {
    // The same rows again: their grids are now kept as bits (learn/replay.h).
    DeterministicRng again_rng(options.seed + 1);
    const auto again = Clock::now();
    for (int i = 0; i < options.batches; ++i) learn::SampleBatch(buffer, nullptr, 0.0, report.batch, scenarios, again_rng);
    report.batch_redraw_ms = 1000.0 * Seconds(again) / options.batches;
  }

  // CQL: the same batches (all treated as demonstrations), reference against fast update.
  {
    TrainBenchPair cql{"cql", "one update, batch 64, 30 sampled actions per state"};
    learn::SacConfig config;
    config.cql_weight = 5.0;
    const int count = std::max(5, options.updates / 4);
    for (const char* update : {"reference", "fast"}) {
      config.update = update;
      auto learner = learn::MakeSacLearner(config, options.seed);
      learner.value()->Update(batches[0]);
      const auto started = Clock::now();
      for (int i = 0; i < count; ++i) learner.value()->Update(batches[i % batches.size()]);
      (config.update == "reference" ? cql.reference_ms : cql.fast_ms) = 1000.0 * Seconds(started) / count;
    }
    report.others.push_back(cql);
  }
  // PPO: one epoch over a rollout of the batches' rows; its networks with LibTorch's pooling
  // (as first written) against the carrot kernel.
  {
    learn::Rollout rollout;
    DeterministicRng rng(options.seed + 2);
    for (const learn::Batch& b : batches) {
      const float* grid = b.grid.data_ptr<float>();
      const float* scalars = b.scalars.data_ptr<float>();
      rollout.grids.insert(rollout.grids.end(), grid, grid + b.grid.numel());
      rollout.scalars.insert(rollout.scalars.end(), scalars, scalars + b.scalars.numel());
      for (int64_t row = 0; row < b.grid.size(0); ++row) {
        rollout.pre_tanh.push_back(static_cast<float>(rng.Normal(0, 1)));
        rollout.pre_tanh.push_back(static_cast<float>(rng.Normal(0, 1)));
        rollout.log_prob.push_back(-2.0);
        rollout.value.push_back(rng.Normal(0, 1));
        rollout.next_value.push_back(rng.Normal(0, 1));
        rollout.reward.push_back(b.reward[row][0].item<double>());
        rollout.terminal.push_back(0);
        rollout.end.push_back(rollout.reward.size() % 100 == 0 ? 1 : 0);
      }
    }
    learn::PpoConfig config;
    config.epochs = 1;
    TrainBenchPair ppo{"ppo", "one minibatch update of 256"};
    for (const learn::PoolKernel pool : {learn::PoolKernel::kTorch, learn::PoolKernel::kCarrot}) {
      learn::PpoAgent agent(config, options.seed, pool);
      agent.Update(rollout);  // warm-up
      const auto started = Clock::now();
      const learn::PpoLosses losses = agent.Update(rollout);
      const double ms = 1000.0 * Seconds(started) / std::max(1, losses.minibatches);
      (pool == learn::PoolKernel::kTorch ? ppo.reference_ms : ppo.fast_ms) = ms;
    }
    report.others.push_back(ppo);
  }

  const fs::path folder = fs::temp_directory_path() / ("carrot-bench-train-" + std::to_string(::getpid()));
  for (const PathSettings& settings : kPaths) {
    TrainBenchPath path;
    path.name = settings.name;
    path.description = settings.description;
    learn::SacConfig config;
    config.update = settings.update;
    config.encoder = settings.encoder;
    if (!settings.asynchronous) {  // the update alone is the same code for both loop modes
      auto learner = learn::MakeSacLearner(config, options.seed);
      for (int i = 0; i < 5; ++i) learner.value()->Update(batches[i % batches.size()]);  // warm-up
      const auto started = Clock::now();
      for (int i = 0; i < options.updates; ++i) learner.value()->Update(batches[i % batches.size()]);
      path.update_ms = 1000.0 * Seconds(started) / options.updates;
      path.updates_per_s = 1000.0 / path.update_ms;
    } else {
      const TrainBenchPath& sync = report.paths.back();
      path.update_ms = sync.update_ms;
      path.updates_per_s = sync.updates_per_s;
    }

    TrainOptions train;
    train.algo = "sac";
    train.out = folder / settings.name;
    fs::remove_all(train.out);
    train.episodes = options.episodes;
    train.seed = options.seed;
    train.max_steps = options.max_steps;
    train.quiet = true;
    train.checkpoint_every = 1000000;  // only the final one, as a real run's every 100 episodes
    train.asynchronous = settings.asynchronous;
    train.sac = config;
    const auto started = Clock::now();
    TrainProgress last;
    const Status status = Train(train, [&](const TrainProgress& p) { last = p; });
    const double wall = Seconds(started);
    if (status.ok() && wall > 0.0) {
      path.loop_env_steps = last.env_steps;
      path.loop_env_steps_per_s = last.env_steps / wall;
      path.loop_updates_per_s = last.updates / wall;
    }
    report.paths.push_back(path);
  }
  std::error_code error;
  fs::remove_all(folder, error);
  return report;
}

std::string TrainBenchJson(const TrainBenchReport& report) {
  nlohmann::json json, updates, steps, paths = nlohmann::json::array();
  for (const TrainBenchPath& p : report.paths) {
    updates[p.name] = p.updates_per_s;
    steps[p.name] = p.loop_env_steps_per_s;
    paths.push_back({{"name", p.name},
                     {"description", p.description},
                     {"update_ms", p.update_ms},
                     {"updates_per_s", p.updates_per_s},
                     {"loop_env_steps_per_s", p.loop_env_steps_per_s},
                     {"loop_updates_per_s", p.loop_updates_per_s},
                     {"loop_env_steps", p.loop_env_steps}});
  }
  json["train_updates_per_s"] = updates;
  json["train_env_steps_per_s"] = steps;
  json["train_paths"] = paths;
  for (const TrainBenchPair& other : report.others) {
    json["train_" + other.name + "_update_ms"] = {{"reference", other.reference_ms}, {"fast", other.fast_ms}, {"unit", other.unit}};
  }
  json["train_batch"] = report.batch;
  json["train_batch_draw_ms"] = report.batch_draw_ms;
  json["train_batch_redraw_ms"] = report.batch_redraw_ms;
  return json.dump(2);
}

std::string TrainBenchText(const TrainBenchReport& report) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(2);
  out << "SAC training, batch " << report.batch << ", " << report.updates_per_step
      << " updates per env step (the training loop: sac, random train scenarios)\n";
  out << "  path           update [ms]  updates/s (x ref)  loop env steps/s (x ref)  loop updates/s\n";
  const TrainBenchPath* reference = report.paths.empty() ? nullptr : &report.paths.front();
  auto times = [](double value, double base) { return base > 0.0 ? value / base : 0.0; };
  for (const TrainBenchPath& p : report.paths) {
    char line[240];
    std::snprintf(line, sizeof(line), "  %-13s %12.2f %10.1f (%4.2fx) %17.0f (%4.2fx) %15.1f   %s\n", p.name.c_str(),
                  p.update_ms, p.updates_per_s, times(p.updates_per_s, reference->updates_per_s),
                  p.loop_env_steps_per_s, times(p.loop_env_steps_per_s, reference->loop_env_steps_per_s),
                  p.loop_updates_per_s, p.description.c_str());
    out << line;
  }
  for (const TrainBenchPair& other : report.others) {
    char line[200];
    std::snprintf(line, sizeof(line), "  %s, %s: reference %.2f ms, fast %.2f ms (%.2fx)\n", other.name.c_str(),
                  other.unit.c_str(), other.reference_ms, other.fast_ms,
                  other.fast_ms > 0 ? other.reference_ms / other.fast_ms : 0.0);
    out << line;
  }
  out.precision(2);
  out << "  drawing one batch, first draw of its rows (grids rendered): " << report.batch_draw_ms << " ms\n";
  out << "  drawing the same rows again (grids kept as bits): " << report.batch_redraw_ms << " ms\n";
  return out.str();
}

}  // namespace carrot::train
