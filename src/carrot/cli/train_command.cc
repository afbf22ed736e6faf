// `carrot train`: SAC with demonstration bootstrapping (SPEC 10, 12).
#include <algorithm>
#include <cstdio>
#include <vector>

#include "carrot/cli/commands.h"
#include "carrot/cli/common.h"
#include "carrot/sim/navigation_env.h"
#include "carrot/train/trainer.h"

namespace carrot::cli {
namespace {

std::string Duration(double seconds) {
  const long s = static_cast<long>(seconds);
  char text[32];
  std::snprintf(text, sizeof(text), "%ldh%02ldm%02lds", s / 3600, (s / 60) % 60, s % 60);
  return text;
}

}  // namespace

void AddTrainCommand(CLI::App& app) {
  auto* command = app.add_subcommand("train", "Train a subgoal policy: SAC with demonstrations (sac-demo), SAC (sac), offline CQL (cql) or PPO (ppo)");
  command->footer(R"(
Writes to --out: checkpoint.pt (every --checkpoint-every episodes, atomically), policy.pt (the
actor, for run --planner policy), config.json, episodes.jsonl (one line per episode) and
losses.jsonl. A killed run continues with the same command plus --resume.)");
  auto o = std::make_shared<train::TrainOptions>();
  auto random_steps = std::make_shared<int>(-1);
  command->add_option("--algo", o->algo, "sac-demo (default), sac, cql (offline on --demos) or ppo")
      ->check(CLI::IsMember(train::TrainAlgorithms()));
  command->add_option("--out", o->out, "run folder")->required();
  command->add_option("--demos", o->demos, "demonstration file from carrot collect (sac-demo)");
  command->add_option("--episodes", o->episodes, "training episodes (default 10000)")->check(CLI::Range(1, 100000000));
  command->add_flag("--resume", o->resume, "continue the run in --out from its checkpoint");
  command->add_option("--seed", o->seed, "seed of the run");
  command->add_option("--suite", o->suite, "training scenarios: train (default), walls, another suite, a file / folder, or several joined by + (train+walls)");
  command->add_option("--rho-start", o->rho_start, "demonstration share of a batch at the start (default 0.8)")
      ->check(CLI::Range(0.0, 1.0));
  command->add_option("--rho-end", o->rho_end, "demonstration share after the decay (default 0)")->check(CLI::Range(0.0, 1.0));
  command->add_option("--rho-decay", o->rho_decay_fraction, "share of the episodes over which rho decays linearly (default 0.5)")
      ->check(CLI::Range(0.0, 1.0));
  command->add_option("--updates-per-step", o->updates_per_step, "gradient updates per env step (default 0.25)")
      ->check(CLI::Range(0.0, 64.0));
  command->add_option("--gamma", o->sac.gamma, "discount of the critics' targets and of PPO's returns (default 0.99, SPEC 10)")
      ->check(CLI::Range(0.5, 0.9999));
  command->add_option("--target-entropy", o->sac.target_entropy,
                      "sac/cql: entropy target of the learned temperature (default -0.5, SPEC 10)")
      ->check(CLI::Range(-10.0, 2.0));
  command->add_option("--random-steps", *random_steps, "uniform random actions first (default 0 with demos, 2000 without)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--replay", o->replay_capacity, "replay buffer capacity (default 100000)")->check(CLI::Range(64, 100000000));
  command->add_option("--checkpoint-every", o->checkpoint_every, "episodes between checkpoints (default 100)")
      ->check(CLI::Range(1, 100000000));
  command->add_option("--max-steps", o->max_steps, "time-out in walking steps (default 150)")->check(CLI::Range(1, 100000));
  command->add_option("--threads", o->threads, "LibTorch threads (default 1: fastest for these network sizes)")
      ->check(CLI::Range(1, 256));
  command->add_option("--stop-after", o->stop_after, "checkpoint and stop after this many episodes (continue with --resume)")
      ->check(CLI::NonNegativeNumber);
  auto cql_weight = std::make_shared<double>(5.0);
  command->add_option("--cql-weight", *cql_weight, "cql: weight of the conservative gap (default 5)")->check(CLI::PositiveNumber);
  command->add_option("--cql-samples", o->sac.cql_samples, "cql: actions per proposal in the logsumexp (default 10)")
      ->check(CLI::Range(1, 1000));
  command->add_option("--updates-per-episode", o->updates_per_episode,
                      "cql: gradient steps per logged episode (default 13; 10 000 episodes then make about as many "
                      "steps as sac-demo)")
      ->check(CLI::Range(1, 100000));
  command->add_option("--target-kl", o->ppo.target_kl,
                      "ppo: stop a rollout's epochs once a minibatch's approximate KL passes 1.5 x this (default 0.02; 0: never)")
      ->check(CLI::Range(0.0, 10.0));
  command->add_option("--kl-stop", o->ppo.kl_stop,
                      "ppo: what --target-kl stops, all (default: the rollout's updates) or policy (the value "
                      "network goes on through the remaining epochs alone)")
      ->check(CLI::IsMember({"all", "policy"}));
  command->add_option("--ppo-envs", o->ppo.envs, "ppo: envs of the rollout batch (default 8)")->check(CLI::Range(1, 256));
  command->add_option("--rollout-steps", o->ppo.rollout_steps, "ppo: transitions per update, whole episodes (default 2048)")
      ->check(CLI::Range(1, 10000000));
  command->add_option("--update", o->sac.update,
                      "sac/cql: fast (default) or reference (the first implementation, for comparison)")
      ->check(CLI::IsMember({"fast", "reference"}));
  command->add_option("--encoder", o->sac.encoder,
                      "sac/cql: separate (default: one grid encoder per network), critics (both critics on one "
                      "encoder) or shared (one encoder, the actor on its detached features); fast update only")
      ->check(CLI::IsMember({"separate", "critics", "shared"}));
  command->add_flag("--async", o->asynchronous,
                    "sac-demo/sac: step the env on this thread and learn on a second one (not repeatable)");
  command->add_option("--max-policy-lag", o->max_policy_lag,
                      "--async: earned updates that may wait before the env blocks (default 4)")
      ->check(CLI::Range(0, 1000));
  // Network widths (docs/training.md, "Networks (our sizes)"); the policy file records them.
  auto channels = std::make_shared<std::vector<int>>();
  auto hidden = std::make_shared<std::vector<int>>();
  auto features = std::make_shared<int>(0);
  command->add_option("--channels", *channels, "output channels of the grid encoder's three convolutions (default 4,8,8)")
      ->expected(3)->delimiter(',')->check(CLI::Range(1, learn::NetworkConfig::kMaxChannels));
  command->add_option("--features", *features, "width of the grid encoder's output (default 64)")
      ->check(CLI::Range(1, learn::NetworkConfig::kMaxWidth));
  command->add_option("--hidden", *hidden, "widths of the three hidden layers of each head (default 128,128,64)")
      ->expected(3)->delimiter(',')->check(CLI::Range(1, learn::NetworkConfig::kMaxWidth));
  auto observation_version = std::make_shared<int>(2);
  command->add_option("--observation-version", *observation_version,
                      "networks' scalar inputs: 2 (default: 14 scalars), 3 (adds the progress memory and the steps "
                      "walked: 17) or 4 (adds a guide's action, which the policy corrects: 19; sac-demo and cql "
                      "need demonstrations from carrot collect --guide-view; "
                      "docs/mdp.md)")
      ->check(CLI::IsMember({2, 3, 4}));
  command->add_option("--guide-correction", o->sac.network.guide_correction,
                      "observation version 4: share of the half action range (1.5 m, pi/4) the policy's correction of "
                      "its guide spans (default 1: any action)")
      ->check(CLI::Range(0.0, 1.0));
  command->add_option("--guide-view", o->sac.network.guide_view,
                      "observation version 4: what the guide knows, local (default: the policy's window now), "
                      "memory (every obstacle the window has shown this episode, whole) or seen (what the window "
                      "has shown of each)")
      ->check(CLI::IsMember(GuideViewNames()));
  AddRewardOption(*command, &o->reward.variant, "reward of the env; --demos must be collected with the same");
  command->add_flag("--quiet", o->quiet, "no progress lines");
  auto max_alpha = std::make_shared<double>(0.1);
  command->add_option("--max-alpha", *max_alpha, "cql: upper bound of the learned temperature alpha (default 0.1, its start; 0: none)")
      ->check(CLI::NonNegativeNumber);
  command->callback([o, random_steps, cql_weight, max_alpha, observation_version, channels, hidden, features]() {
    o->ppo.gamma = o->sac.gamma;  // one discount for every algorithm (SPEC 10)
    for (learn::NetworkConfig* network : {&o->sac.network, &o->ppo.network}) {
      if (!channels->empty()) std::copy(channels->begin(), channels->end(), network->channels.begin());
      if (!hidden->empty()) std::copy(hidden->begin(), hidden->end(), network->hidden.begin());
      if (*features > 0) network->features = *features;
    }
    o->sac.network.scalar_inputs = o->ppo.network.scalar_inputs = ObservationScalarCount(*observation_version);
    o->random_steps = *random_steps >= 0 ? *random_steps : (o->algo == "sac" ? 2000 : 0);
    if (o->algo == "cql") {
      o->sac.cql_weight = *cql_weight;
      o->sac.max_alpha = *max_alpha;
    }
    if (!o->quiet) {
      if (o->algo == "cql") {
        std::fprintf(stderr, "carrot train: %s cql (offline on %s), %d episodes of %d updates, into %s\n",
                     o->resume ? "resuming" : "starting", o->demos.string().c_str(), o->episodes,
                     o->updates_per_episode, o->out.string().c_str());
      } else {
        std::fprintf(stderr, "carrot train: %s %s, %d episodes, updates per step %.2f, %s update, %s encoders, %s, into %s\n",
                     o->resume ? "resuming" : "starting", o->algo.c_str(), o->episodes, o->updates_per_step,
                     o->sac.update.c_str(), o->sac.encoder.c_str(),
                     o->asynchronous ? "asynchronous" : "synchronous", o->out.string().c_str());
      }
    }
    int last = 0;
    const Status status = train::Train(*o, [&](const train::TrainProgress& p) {
      if (o->quiet || (p.episode - last < 10 && p.episode < p.episodes)) return;
      last = p.episode;
      std::fprintf(stderr,
                   "carrot train: episode %6d/%d  reward %7.2f (mean100 %7.2f)  success100 %5.1f %%  rho %.3f  "
                   "%5.0f env steps/s  %5.1f updates/s  ETA %s\n",
                   p.episode, p.episodes, p.reward, p.mean_reward, 100.0 * p.success_rate, p.rho,
                   p.env_steps_per_second, p.updates_per_second, Duration(p.eta_seconds).c_str());
    });
    if (!status.ok()) Fail(status.message());
    if (!o->quiet) std::fprintf(stderr, "carrot train: done; policy in %s\n", (o->out / "policy.pt").string().c_str());
  });
}

}  // namespace carrot::cli
