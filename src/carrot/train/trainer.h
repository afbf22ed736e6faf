#pragma once
// `carrot train --algo sac-demo|sac|cql` (SPEC 10): Soft Actor-Critic on the navigation env, with
// each batch drawing a fraction rho of demonstrations (sac-demo) or none (sac); or offline CQL on
// the demonstrations alone (cql), where each "episode" is `updates_per_episode` gradient steps
// followed by one evaluation episode of the deterministic policy that trains nothing. LibTorch
// stays behind this header.
//
// Run folder (--out):
//   checkpoint.pt   networks, optimisers, entropy coefficient, replay buffer, RNG states and
//                   counters; written atomically every `checkpoint_every` episodes; --resume
//                   continues from it to the same schedule
//   policy.pt       the actor as a policy file (carrot run --planner policy --policy FILE)
//   config.json     every setting of the run
//   episodes.jsonl  one JSON object per episode
//   losses.jsonl    mean losses every `log_every_updates` updates
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "carrot/core/status.h"
#include "carrot/learn/config.h"
#include "carrot/rl/reward.h"

namespace carrot::train {

struct TrainOptions {
  std::string algo = "sac-demo";        // sac-demo | sac | cql | ppo
  std::filesystem::path out;
  std::filesystem::path demos;          // demonstration file (sac-demo)
  int episodes = 10000;                 // SPEC 10
  bool resume = false;
  uint64_t seed = 1;
  std::string suite = "train";          // train, unseen, or a scenario file / folder
  double rho_start = 0.8;               // SPEC 10: demonstration share early in training ...
  double rho_end = 0.0;                 // ... decaying to this ...
  double rho_decay_fraction = 0.5;      // ... linearly over this share of the episodes (ours)
  int replay_capacity = 100000;         // SPEC 10
  int batch = 64;                       // SPEC 10
  double updates_per_step = 0.25;       // gradient updates per env step (ours; see docs/training.md)
  int updates_per_episode = 13;         // cql: gradient steps per logged episode (SAC+demo made 134 455 in 10 000)
  int random_steps = 0;                 // uniform random actions first (default: 0 with demos, 2000 without)
  int checkpoint_every = 100;           // episodes
  int log_every_updates = 100;
  int max_steps = 150;                  // T_max
  RewardParams reward;                  // the env's reward (its variant: --reward); demonstrations must match
  int threads = 1;                      // LibTorch intra-op threads (1 is fastest for these sizes)
  int stop_after = 0;                   // > 0: checkpoint and return after this many episodes in this call
  // sac-demo / sac: the env and the learner on two threads (async_learner.h). Not repeatable;
  // the acting policy lacks at most max_policy_lag + 1 earned updates.
  bool asynchronous = false;
  int max_policy_lag = 4;               // earned updates that may wait to start (--async)
  bool quiet = false;
  learn::SacConfig sac;
  learn::PpoConfig ppo;                 // --algo ppo

  std::string ToJson() const;           // the settings that must match on --resume
};

// The algorithms Train knows.
std::vector<std::string> TrainAlgorithms();

// Demonstration share of the batch at `episode`.
double DemoFraction(int episode, const TrainOptions& options);

struct TrainProgress {
  int episode = 0;            // episodes finished
  int episodes = 0;
  double reward = 0.0;        // of the last episode
  double mean_reward = 0.0;   // over the last 100
  double success_rate = 0.0;  // over the last 100
  double rho = 0.0;
  double env_steps_per_second = 0.0;
  double updates_per_second = 0.0;
  double eta_seconds = 0.0;
  long long env_steps = 0;
  long long updates = 0;
};
using TrainCallback = std::function<void(const TrainProgress&)>;

// Runs (or resumes) a training; returns when `options.episodes` are done.
Status Train(const TrainOptions& options, const TrainCallback& progress = nullptr);

}  // namespace carrot::train
