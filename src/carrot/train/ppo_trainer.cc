// `carrot train --algo ppo`: PPO on a batch of navigation envs. Each rollout runs whole episodes
// (every env finishes the episode it is in once the rollout holds `rollout_steps` transitions),
// so a checkpoint after each update is an exact point to resume from.
#include <torch/torch.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>

#include "carrot/core/atomic_file.h"
#include "carrot/core/version.h"
#include "carrot/learn/policy.h"
#include "carrot/learn/ppo.h"
#include "carrot/learn/replay.h"
#include "carrot/learn/sac.h"
#include "carrot/learn/squashed_gaussian.h"
#include "carrot/mpc/lmpc.h"
#include "carrot/planners/rrt_expert.h"
#include "carrot/sim/env_batch.h"
#include "carrot/sim/lip_walker.h"
#include "carrot/train/run_common.h"
#include "carrot/world/generator.h"

namespace carrot::train {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr CheckpointKind kPpoCheckpoint{"carrot-ppo-checkpoint", 1, "carrot PPO checkpoint"};

struct PpoState : RunCounters {
  int64_t rollouts = 0;
};

Status SavePpoCheckpoint(const fs::path& path, const std::string& config, const PpoState& state,
                         learn::PpoAgent& agent, const DeterministicRng& rng) {
  return SaveRunCheckpoint(path, kPpoCheckpoint, config, state, rng, [&](torch::serialize::OutputArchive& archive) {
    archive.write("rollouts", c10::IValue(state.rollouts));
    torch::serialize::OutputArchive ppo;
    agent.Save(ppo);
    archive.write("ppo", ppo);
  });
}

Status LoadPpoCheckpoint(const fs::path& path, const std::string& config, PpoState* state, learn::PpoAgent& agent,
                         DeterministicRng* rng) {
  return LoadRunCheckpoint(path, kPpoCheckpoint, config, state, rng, [&](torch::serialize::InputArchive& archive) {
    c10::IValue value;
    archive.read("rollouts", value);
    state->rollouts = value.toInt();
    torch::serialize::InputArchive ppo;
    archive.read("ppo", ppo);
    agent.Load(ppo);
    return Status::Ok();
  });
}

void AppendObservation(const Observation& observation, learn::Rollout* rollout) {
  const auto& cells = observation.grid.cells();
  rollout->grids.insert(rollout->grids.end(), cells.begin(), cells.end());
  const auto scalars = NormalisedScalars(observation.scalars);
  rollout->scalars.insert(rollout->scalars.end(), scalars.begin(), scalars.end());
}

void AppendRollout(const learn::Rollout& from, learn::Rollout* to) {
  to->grids.insert(to->grids.end(), from.grids.begin(), from.grids.end());
  to->scalars.insert(to->scalars.end(), from.scalars.begin(), from.scalars.end());
  to->pre_tanh.insert(to->pre_tanh.end(), from.pre_tanh.begin(), from.pre_tanh.end());
  to->log_prob.insert(to->log_prob.end(), from.log_prob.begin(), from.log_prob.end());
  to->value.insert(to->value.end(), from.value.begin(), from.value.end());
  to->next_value.insert(to->next_value.end(), from.next_value.begin(), from.next_value.end());
  to->reward.insert(to->reward.end(), from.reward.begin(), from.reward.end());
  to->terminal.insert(to->terminal.end(), from.terminal.begin(), from.terminal.end());
  to->end.insert(to->end.end(), from.end.begin(), from.end.end());
}

}  // namespace

Status TrainPpo(const TrainOptions& options, const std::vector<Scenario>& scenarios, const TrainCallback& progress) {
  const learn::PpoConfig& ppo = options.ppo;
  if (ppo.envs < 1 || ppo.rollout_steps < 1 || ppo.minibatch < 1 || ppo.epochs < 1)
    return Status::Error("train: PPO needs at least one env, rollout step, minibatch row and epoch");
  learn::SetTorchThreads(options.threads);
  const std::string config = options.ToJson();
  learn::PpoAgent agent(ppo, options.seed);
  DeterministicRng rng(MixSeed(options.seed, 0x990));
  PpoState state;
  const fs::path checkpoint = options.out / "checkpoint.pt";
  const fs::path episodes_log = options.out / "episodes.jsonl", losses_log = options.out / "losses.jsonl";
  std::error_code error;
  if (options.resume) {
    if (Status loaded = LoadPpoCheckpoint(checkpoint, config, &state, agent, &rng); !loaded.ok()) return loaded;
    if (Status s = TruncateLog(episodes_log, "episode", state.episode); !s.ok()) return s;
    if (Status s = TruncateLog(losses_log, "rollout", state.rollouts); !s.ok()) return s;
  } else {
    for (const fs::path& log : {episodes_log, losses_log}) fs::remove(log, error);
  }
  if (Status s = WriteRunConfig(options, config); !s.ok()) return s;
  std::ofstream episode_out(episodes_log, std::ios::app), loss_out(losses_log, std::ios::app);

  EpisodeParams episode_params;
  episode_params.max_steps = options.max_steps;
  // One thread: the envs step in order, so a run does not depend on the machine.
  EnvBatch batch(ppo.envs, [] { return EnvParts{std::make_unique<Lmpc>(), std::make_unique<LipWalker>()}; }, 1,
                 episode_params, options.reward);
  const int envs = batch.size();
  if (ObservationVersion(ppo.network.scalar_inputs) == kGuidedObservationVersion) {
    for (int i = 0; i < envs; ++i) {
      NavigationEnv& env = batch.env(i);
      env.SetGuide(std::make_unique<RrtExpertPlanner>(GuideRrtParams(env.subgoal_params(), ppo.network.guide_view)),
                   ppo.network.guide_correction);
    }
  }

  const auto started_at = Clock::now();
  const int64_t first_episode = state.episode, first_steps = state.env_steps, first_updates = state.updates;
  learn::Rollout rollout;
  std::vector<learn::Rollout> local(envs);
  std::vector<int64_t> episode_id(envs, -1);
  std::vector<uint64_t> episode_seed(envs, 0);
  std::vector<int> scenario_index(envs, 0);
  std::vector<bool> active(envs, false), pending(envs, false);

  while (state.episode < options.episodes) {
    rollout.Clear();
    for (auto& l : local) l.Clear();
    int64_t started = state.episode;
    int collected = 0;
    auto start_episode = [&](int i) {
      active[i] = started < options.episodes && collected < ppo.rollout_steps;
      pending[i] = false;
      if (!active[i]) return;
      scenario_index[i] = rng.UniformInt(0, static_cast<int>(scenarios.size()) - 1);
      episode_seed[i] = MixSeed(options.seed, static_cast<uint64_t>(started));
      episode_id[i] = started++;
      batch.Reset(i, scenarios[scenario_index[i]], episode_seed[i]);
    };
    for (int i = 0; i < envs; ++i) start_episode(i);

    std::vector<int> running;
    std::vector<SubgoalAction> actions(envs);
    for (;;) {
      running.clear();
      for (int i = 0; i < envs; ++i)
        if (active[i]) running.push_back(i);
      if (running.empty()) break;
      std::vector<torch::Tensor> grids, scalars;
      for (int i : running) {
        const Observation& o = batch.env(i).observation();
        grids.push_back(learn::GridTensor(o.grid));
        scalars.push_back(learn::ScalarTensor(o.scalars));
      }
      const auto acted = agent.Act(torch::cat(grids, 0), torch::cat(scalars, 0));
      for (size_t j = 0; j < running.size(); ++j) {
        const int i = running[j];
        learn::Rollout& l = local[i];
        if (pending[i]) l.next_value.back() = acted[j].value;  // V(s_{t+1}) of the previous step
        AppendObservation(batch.env(i).observation(), &l);
        l.pre_tanh.insert(l.pre_tanh.end(), acted[j].pre_tanh.begin(), acted[j].pre_tanh.end());
        l.log_prob.push_back(acted[j].log_prob);
        l.value.push_back(acted[j].value);
        actions[i] = learn::ActionFromNormalised(acted[j].action[0], acted[j].action[1]);
      }
      batch.Step(actions);
      for (int i : running) {
        const StepResult& result = batch.last(i);
        learn::Rollout& l = local[i];
        const bool end = result.terminated || result.truncated;
        l.reward.push_back(result.reward.total);
        l.terminal.push_back(result.terminated ? 1 : 0);
        l.end.push_back(end ? 1 : 0);
        // A time-out bootstraps from the state it stopped in; a terminal state has no future.
        const Observation& next = batch.env(i).observation();
        l.next_value.push_back(result.truncated && !result.terminated
                                   ? agent.Value(learn::GridTensor(next.grid), learn::ScalarTensor(next.scalars))
                                   : 0.0);
        pending[i] = !end;
        ++collected;
        ++state.env_steps;
        if (!end) continue;
        const EpisodeResult& r = batch.env(i).result();
        state.window.Add(r.outcome == Outcome::kSuccess, r.reward);
        nlohmann::json line;
        line["episode"] = episode_id[i];
        line["scenario"] = scenarios[scenario_index[i]].name;
        line["seed"] = episode_seed[i];
        line["outcome"] = OutcomeName(r.outcome);
        line["steps"] = r.steps;
        line["time_s"] = r.time_s;
        line["reward"] = r.reward;
        line["success_rate_100"] = state.window.SuccessRate();
        line["mean_reward_100"] = state.window.MeanReward();
        line["rho"] = 0.0;
        line["env_steps"] = state.env_steps;
        line["updates"] = state.updates;
        line["wall_s"] = std::chrono::duration<double>(Clock::now() - started_at).count();
        episode_out << line.dump() << "\n";
        ++state.episode;
        start_episode(i);
      }
    }
    for (const auto& l : local) AppendRollout(l, &rollout);
    const learn::PpoLosses losses = agent.Update(rollout);
    state.updates += losses.minibatches;
    nlohmann::json line;
    line["rollout"] = state.rollouts;
    line["episode"] = state.episode;
    line["update"] = state.updates;
    line["transitions"] = rollout.size();
    line["policy_loss"] = losses.policy;
    line["value_loss"] = losses.value;
    line["entropy"] = losses.entropy;
    line["approx_kl"] = losses.approx_kl;
    line["clip_fraction"] = losses.clip_fraction;
    line["epochs"] = losses.epochs;
    line["stopped_early"] = losses.stopped_early;
    if (ppo.kl_stop != "all") line["value_minibatches"] = losses.value_minibatches;
    loss_out << line.dump() << "\n";
    ++state.rollouts;

    episode_out.flush();
    loss_out.flush();
    if (Status s = SavePpoCheckpoint(checkpoint, config, state, agent, rng); !s.ok()) return s;
    nlohmann::json meta;
    meta["algo"] = options.algo;
    meta["episodes"] = state.episode;
    meta["env_steps"] = state.env_steps;
    meta["updates"] = state.updates;
    meta["seed"] = options.seed;
    meta["carrot_version"] = kVersion;
    if (Status s = learn::WritePolicyFile(options.out / "policy.pt", agent.actor(), ppo.network, meta.dump()); !s.ok())
      return s;
    const double elapsed = std::chrono::duration<double>(Clock::now() - started_at).count();
    if (progress) {
      TrainProgress p;
      p.episode = static_cast<int>(state.episode);
      p.episodes = options.episodes;
      p.reward = state.window.reward.empty() ? 0.0 : state.window.reward.back();
      p.mean_reward = state.window.MeanReward();
      p.success_rate = state.window.SuccessRate();
      p.env_steps = state.env_steps;
      p.updates = state.updates;
      p.env_steps_per_second = elapsed > 0 ? (state.env_steps - first_steps) / elapsed : 0.0;
      p.updates_per_second = elapsed > 0 ? (state.updates - first_updates) / elapsed : 0.0;
      const double done = static_cast<double>(state.episode - first_episode);
      p.eta_seconds = done > 0 ? elapsed / done * (options.episodes - state.episode) : 0.0;
      progress(p);
    }
    if (options.stop_after > 0 && state.episode - first_episode >= options.stop_after) break;
  }
  return Status::Ok();
}

}  // namespace carrot::train
