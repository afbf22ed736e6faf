#include "carrot/train/trainer.h"

#include "carrot/train/run_common.h"
#include "carrot/train/async_learner.h"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "carrot/core/atomic_file.h"
#include "carrot/core/version.h"
#include "carrot/data/demonstrations.h"
#include "carrot/learn/policy.h"
#include "carrot/learn/replay.h"
#include "carrot/learn/sac.h"
#include "carrot/learn/squashed_gaussian.h"
#include "carrot/mpc/lmpc.h"
#include "carrot/sim/lip_walker.h"
#include "carrot/planners/rrt_expert.h"
#include "carrot/sim/navigation_env.h"
#include "carrot/world/generator.h"
#include "carrot/world/scenario_io.h"

namespace carrot::train {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Everything a run carries from one episode to the next.
struct RunState : RunCounters {
  double update_credit = 0.0;
};

Status SaveCheckpoint(const fs::path& path, const std::string& config, const RunState& state, learn::SacLearner& agent,
                      const learn::ReplayBuffer& buffer, const DeterministicRng& rng) {
  return SaveRunCheckpoint(path, kCheckpoint, config, state, rng, [&](torch::serialize::OutputArchive& archive) {
    archive.write("update_credit", c10::IValue(state.update_credit));
    torch::serialize::OutputArchive sac;
    agent.Save(sac);
    archive.write("sac", sac);
    WriteReplayBuffer(archive, buffer);
  });
}

Status LoadCheckpoint(const fs::path& path, const std::string& config, RunState* state, learn::SacLearner& agent,
                      learn::ReplayBuffer* buffer, int scenarios, DeterministicRng* rng) {
  const std::string name = path.string();
  return LoadRunCheckpoint(path, kCheckpoint, config, state, rng, [&](torch::serialize::InputArchive& archive) {
    c10::IValue value;
    archive.read("update_credit", value);
    state->update_credit = value.toDouble();
    torch::serialize::InputArchive sac;
    archive.read("sac", sac);
    agent.Load(sac);
    return ReadReplayBuffer(archive, name, scenarios, buffer);
  });
}

}  // namespace

std::string TrainOptions::ToJson() const {
  nlohmann::json json;
  json["algo"] = algo;
  json["episodes"] = episodes;
  json["seed"] = seed;
  json["suite"] = suite;
  json["rho_start"] = rho_start;
  json["rho_end"] = rho_end;
  json["rho_decay_fraction"] = rho_decay_fraction;
  json["replay_capacity"] = replay_capacity;
  json["batch"] = batch;
  json["updates_per_step"] = updates_per_step;
  json["random_steps"] = random_steps;
  json["max_steps"] = max_steps;
  // Absent for the default, so checkpoints from before the variants resume.
  if (reward.variant != RewardVariant::kNormalised) json["reward"] = RewardVariantName(reward.variant);
  if (algo == "cql") json["updates_per_episode"] = updates_per_episode;  // absent for SAC: old checkpoints resume
  if (algo == "ppo") {
    json["ppo"] = nlohmann::json::parse(ppo.ToJson());
  } else {
    json["sac"] = nlohmann::json::parse(sac.ToJson());
  }
  json["demos"] = demos.filename().string();
  return json.dump();
}

std::vector<std::string> TrainAlgorithms() { return {"sac-demo", "sac", "cql", "ppo"}; }

double DemoFraction(int episode, const TrainOptions& options) {
  if (options.algo == "cql") return 1.0;  // offline: demonstrations only
  if (options.algo != "sac-demo") return 0.0;
  const double horizon = options.rho_decay_fraction * options.episodes;
  if (horizon <= 0.0) return options.rho_end;
  const double t = std::min(1.0, episode / horizon);
  return options.rho_start + t * (options.rho_end - options.rho_start);
}

Status Train(const TrainOptions& options, const TrainCallback& progress) {
  const auto algorithms = TrainAlgorithms();
  if (std::find(algorithms.begin(), algorithms.end(), options.algo) == algorithms.end()) {
    return Status::Error("train: --algo '" + options.algo + "' is not built yet (available: sac-demo, sac, cql, ppo)");
  }
  const bool offline = options.algo == "cql";
  if (offline && options.sac.cql_weight <= 0.0) return Status::Error("train: --algo cql needs --cql-weight > 0");
  if (offline && options.updates_per_episode < 1) return Status::Error("train: --updates-per-episode must be at least 1");
  if (options.out.empty()) return Status::Error("train: --out is required");
  if (options.episodes < 1) return Status::Error("train: --episodes must be at least 1");
  if (options.batch < 1 || options.replay_capacity < options.batch) {
    return Status::Error("train: the replay capacity must hold at least one batch");
  }
  const bool guided = ObservationVersion(options.sac.network.scalar_inputs) == kGuidedObservationVersion;
  const double share = options.sac.network.guide_correction;
  if (!(share > 0.0 && share <= 1.0)) return Status::Error("train: --guide-correction must be in (0, 1]");
  if (!guided && share != 1.0) return Status::Error("train: --guide-correction needs --observation-version 4");
  const std::string& view = options.sac.network.guide_view;
  if (!IsGuideView(view))
    return Status::Error("train: --guide-view must be " + GuideViewList() + ", is '" + view + "'");
  if (!guided && view != "local") return Status::Error("train: --guide-view needs --observation-version 4");
  auto scenarios = LoadSuite(options.suite);
  if (!scenarios.ok()) return scenarios.status();

  std::unique_ptr<DemoDataset> demos;
  if (options.algo == "sac-demo" || offline) {
    if (options.demos.empty())
      return Status::Error("train: --algo " + options.algo + " needs --demos FILE (make one with carrot collect)");
    auto read = ReadDemonstrations(options.demos);
    if (!read.ok()) return read.status();
    demos = std::make_unique<DemoDataset>(std::move(read).value());
    if (demos->size() == 0) return Status::Error(options.demos.string() + ": no transitions");
    auto demo_reward = DemoRewardVariant(*demos, options.demos);
    if (!demo_reward.ok()) return demo_reward.status();
    if (Status s = CheckDemoGuide(*demos, options.demos, guided ? view : std::string(), share); !s.ok()) return s;
    if (demo_reward.value() != options.reward.variant) {
      const char* run = RewardVariantName(options.reward.variant);
      return Status::Error(options.demos.string() + ": its rewards are '" + RewardVariantName(demo_reward.value()) +
                           "' and this run's are '" + run + "': collect them again with carrot collect --reward " + run);
    }
  }

  if (options.ppo.kl_stop != "all" && options.ppo.kl_stop != "policy")
    return Status::Error("train: --kl-stop must be all or policy, is '" + options.ppo.kl_stop + "'");
  if (options.asynchronous && (offline || options.algo == "ppo")) {
    return Status::Error("train: --async is for the online SAC trainers (sac-demo, sac)");
  }
  if (Status prepared = PrepareRunFolder(options); !prepared.ok()) return prepared;
  if (options.algo == "ppo") {
    if (!guided) return TrainPpo(options, scenarios.value(), progress);
    TrainOptions ppo = options;  // the guide options live in the SAC networks; PPO's policy file carries them too
    ppo.ppo.network.guide_view = view;
    ppo.ppo.network.guide_correction = share;
    return TrainPpo(ppo, scenarios.value(), progress);
  }
  const fs::path checkpoint = options.out / "checkpoint.pt";
  std::error_code error;

  learn::SetTorchThreads(options.threads);
  const std::string config = options.ToJson();
  auto learner = learn::MakeSacLearner(options.sac, options.seed);
  if (!learner.ok()) return learner.status();
  learn::SacLearner& agent = *learner.value();
  learn::ReplayBuffer buffer(options.replay_capacity);
  DeterministicRng rng(MixSeed(options.seed, 0x5ac));
  RunState state;
  const fs::path episodes_log = options.out / "episodes.jsonl", losses_log = options.out / "losses.jsonl";
  if (options.resume) {
    if (Status loaded = LoadCheckpoint(checkpoint, config, &state, agent, &buffer, static_cast<int>(scenarios->size()), &rng); !loaded.ok()) return loaded;
    if (Status s = TruncateLog(episodes_log, "episode", state.episode); !s.ok()) return s;
    if (Status s = TruncateLog(losses_log, "update", state.updates + 1); !s.ok()) return s;
  } else {
    for (const fs::path& log : {episodes_log, losses_log}) fs::remove(log, error);
  }
  if (Status s = WriteRunConfig(options, config); !s.ok()) return s;
  std::ofstream episode_out(episodes_log, std::ios::app), loss_out(losses_log, std::ios::app);

  Lmpc lmpc;
  LipWalker walker;
  EpisodeParams episode_params;
  episode_params.max_steps = options.max_steps;
  NavigationEnv env(lmpc, walker, episode_params, options.reward);
  if (guided) {
    env.SetGuide(std::make_unique<RrtExpertPlanner>(GuideRrtParams(env.subgoal_params(), view)),
                 options.sac.network.guide_correction);
  }

  const auto started = Clock::now();
  const int64_t first_episode = state.episode;
  const int64_t first_steps = state.env_steps, first_updates = state.updates;
  learn::SacLosses sum{};
  int summed = 0;

  auto write_policy = [&]() {
    nlohmann::json meta;
    meta["algo"] = options.algo;
    meta["episodes"] = state.episode;
    meta["env_steps"] = state.env_steps;
    meta["updates"] = state.updates;
    meta["seed"] = options.seed;
    meta["reward"] = RewardVariantName(options.reward.variant);
    meta["carrot_version"] = kVersion;
    return learn::WritePolicyFile(options.out / "policy.pt", agent, meta.dump());
  };

  // With --async the learner thread draws batches from its own generator (seeded by the episode
  // it starts at) and takes `shared` for what the env thread also touches.
  std::mutex* shared = nullptr;
  double last_alpha = agent.alpha();
  DeterministicRng learner_rng(MixSeed(options.seed, 0x1ea4e400000ULL + static_cast<uint64_t>(state.episode)));
  DeterministicRng& batch_rng = options.asynchronous ? learner_rng : rng;
  auto guard = [&]() { return shared ? std::unique_lock<std::mutex>(*shared) : std::unique_lock<std::mutex>(); };

  // One gradient step on a batch with demonstration share rho, logged every log_every_updates.
  auto update = [&](double rho) {
    learn::Batch batch;
    {
      const auto lock = guard();
      batch = learn::SampleBatch(buffer, demos.get(), rho, options.batch, *scenarios, batch_rng);
    }
    const learn::SacLosses l = agent.Update(batch);
    const auto lock = guard();
    ++state.updates;
    last_alpha = l.alpha;
    sum.critic += l.critic;
    sum.actor += l.actor;
    sum.alpha_loss += l.alpha_loss;
    sum.q_mean += l.q_mean;
    sum.log_prob += l.log_prob;
    sum.conservative += l.conservative;
    ++summed;
    if (state.updates % options.log_every_updates != 0) return;
    nlohmann::json line;
    line["update"] = state.updates;
    line["episode"] = state.episode;
    line["critic_loss"] = sum.critic / summed;
    line["actor_loss"] = sum.actor / summed;
    line["alpha_loss"] = sum.alpha_loss / summed;
    line["alpha"] = l.alpha;
    line["q_mean"] = sum.q_mean / summed;
    line["log_prob"] = sum.log_prob / summed;
    if (offline) line["conservative_gap"] = sum.conservative / summed;
    line["rho"] = rho;
    line["demo_rows"] = batch.demonstrations;
    loss_out << line.dump() << "\n";
    sum = {};
    summed = 0;
  };

  std::unique_ptr<AsyncLearner> async;
  if (options.asynchronous) {
    async = std::make_unique<AsyncLearner>(agent, options.max_policy_lag,
                                           MixSeed(options.seed, 0xac7000000ULL + static_cast<uint64_t>(state.episode)),
                                           update);
    shared = &async->mutex();
  }
  auto act = [&](const Observation& observation, bool deterministic) {
    const torch::Tensor grid = learn::GridTensor(observation.grid), scalars = learn::ScalarTensor(observation.scalars);
    return async ? async->Act(grid, scalars, deterministic) : agent.Act(grid, scalars, deterministic);
  };

  while (state.episode < options.episodes) {
    const int index = rng.UniformInt(0, static_cast<int>(scenarios->size()) - 1);
    const uint64_t episode_seed = MixSeed(options.seed, static_cast<uint64_t>(state.episode));
    const double rho = DemoFraction(static_cast<int>(state.episode), options);
    if (offline) {
      for (int u = 0; u < options.updates_per_episode; ++u) update(rho);
    }
    env.Reset((*scenarios)[index], episode_seed);
    while (offline && !env.done()) {  // evaluation only: nothing is stored or learned
      const Observation& observation = env.observation();
      const auto a = act(observation, true);
      env.Step(learn::ActionFromNormalised(a[0], a[1]));
      ++state.env_steps;
    }
    while (!env.done()) {
      const Observation& observation = env.observation();
      std::array<float, 2> a;
      if (state.env_steps < options.random_steps) {
        a = {static_cast<float>(rng.Uniform(-1.0, 1.0)), static_cast<float>(rng.Uniform(-1.0, 1.0))};
      } else {
        a = act(observation, false);
      }
      learn::OnlineTransition t;
      t.scenario = index;
      t.scalars = observation.scalars;  // before the step replaces the observation
      const StepResult& result = env.Step(learn::ActionFromNormalised(a[0], a[1]));
      t.next_scalars = env.observation().scalars;
      t.action = a;
      t.reward = static_cast<float>(result.reward.total);
      t.terminal = result.terminated ? 1 : 0;
      int available = 0;
      {
        const auto lock = guard();
        buffer.Add(t);
        ++state.env_steps;
        available = buffer.size() + (demos ? demos->size() : 0);
      }

      state.update_credit += options.updates_per_step;
      int earned = 0;
      while (state.update_credit >= 1.0 && available >= options.batch) {
        state.update_credit -= 1.0;
        if (async) {
          ++earned;
        } else {
          update(rho);
        }
      }
      if (state.update_credit >= 1.0) state.update_credit = 1.0;  // no backlog while the buffer fills
      if (async && earned > 0) {
        if (Status s = async->Earn(earned, rho); !s.ok()) return async->Drain();
      }
    }

    const EpisodeResult& r = env.result();
    state.window.Add(r.outcome == Outcome::kSuccess, r.reward);
    const double success_rate = state.window.SuccessRate(), mean_reward = state.window.MeanReward();
    const double elapsed = std::chrono::duration<double>(Clock::now() - started).count();

    nlohmann::json line;
    line["episode"] = state.episode;
    line["scenario"] = (*scenarios)[index].name;
    line["seed"] = episode_seed;
    line["outcome"] = OutcomeName(r.outcome);
    line["steps"] = r.steps;
    line["time_s"] = r.time_s;
    line["reward"] = r.reward;
    line["success_rate_100"] = success_rate;
    line["mean_reward_100"] = mean_reward;
    line["rho"] = rho;
    {
      const auto lock = guard();
      line["env_steps"] = state.env_steps;
      line["updates"] = state.updates;
      line["alpha"] = last_alpha;
      if (async) line["max_policy_lag"] = async->max_observed_lag();
      line["wall_s"] = elapsed;
      episode_out << line.dump() << "\n";
      ++state.episode;
    }

    const bool stopping = options.stop_after > 0 && state.episode - first_episode >= options.stop_after;
    if (state.episode % options.checkpoint_every == 0 || state.episode == options.episodes || stopping) {
      if (async) {
        if (Status s = async->Drain(); !s.ok()) return s;
      }
      episode_out.flush();
      loss_out.flush();
      if (Status s = SaveCheckpoint(checkpoint, config, state, agent, buffer, rng); !s.ok()) return s;
      if (Status s = write_policy(); !s.ok()) return s;
    }
    if (progress) {
      TrainProgress p;
      p.episode = static_cast<int>(state.episode);
      p.episodes = options.episodes;
      p.reward = r.reward;
      p.mean_reward = mean_reward;
      p.success_rate = success_rate;
      p.rho = rho;
      p.env_steps = state.env_steps;
      {
        const auto lock = guard();
        p.updates = state.updates;
      }
      p.env_steps_per_second = elapsed > 0 ? (state.env_steps - first_steps) / elapsed : 0.0;
      p.updates_per_second = elapsed > 0 ? (state.updates - first_updates) / elapsed : 0.0;
      const double done = static_cast<double>(state.episode - first_episode);
      p.eta_seconds = done > 0 ? elapsed / done * (options.episodes - state.episode) : 0.0;
      progress(p);
    }
    if (stopping) break;
  }
  return Status::Ok();
}

}  // namespace carrot::train
