#pragma once
// Soft Actor-Critic (SPEC 10): twin critics with target networks, automatic entropy tuning.
#include <torch/torch.h>

#include <array>
#include <string>
#include <utility>
#include <vector>

#include <filesystem>

#include "carrot/core/status.h"
#include "carrot/learn/config.h"
#include "carrot/learn/networks.h"
#include "carrot/learn/replay.h"

namespace carrot::learn {

struct SacLosses {
  double critic = 0.0;   // sum of the two critics' mean squared TD errors
  double actor = 0.0;
  double alpha_loss = 0.0;
  double alpha = 0.0;
  double q_mean = 0.0;   // mean Q of the batch actions
  double log_prob = 0.0; // mean log-probability of fresh actions (minus the entropy estimate)
  double conservative = 0.0;  // CQL: mean of the two critics' conservative gaps (0 without CQL)
};

// The CQL(H) gap of one critic: mean over the batch of T logsumexp_j(proposal_q[:, j] / T) -
// data_q, where proposal_q [B, M] already has each proposal's log-density subtracted
// (importance sampling) and data_q [B, 1] is Q of the dataset's actions.
torch::Tensor ConservativeGap(const torch::Tensor& proposal_q, const torch::Tensor& data_q, double temperature);

class SacAgent {
 public:
  SacAgent(const SacConfig& config, uint64_t seed);

  // A normalised action in (-1, 1)^2 for one observation: the squashed mean when
  // `deterministic`, else a sample.
  std::array<float, 2> Act(const torch::Tensor& grid, const torch::Tensor& scalars, bool deterministic);
  SacLosses Update(const Batch& batch);

  // Everything needed to continue training bit for bit: networks, targets, optimisers,
  // entropy coefficient and the sampling generator.
  void Save(torch::serialize::OutputArchive& archive);
  void Load(torch::serialize::InputArchive& archive);

  Actor& actor() { return actor_; }
  Critic& q1() { return q1_; }
  const SacConfig& config() const { return config_; }
  double alpha() const;

 private:
  // Critic loss of CQL: Bellman errors of both critics plus the weighted conservative gaps.
  torch::Tensor ConservativeCriticLoss(const Batch& batch, const torch::Tensor& target, SacLosses* losses);

  // The parts a checkpoint holds, by archive key.
  std::vector<std::pair<const char*, torch::nn::Module*>> Modules();
  std::vector<std::pair<const char*, torch::optim::Optimizer*>> Optimizers();

  SacConfig config_;
  Actor actor_{nullptr};
  Critic q1_{nullptr}, q2_{nullptr}, q1_target_{nullptr}, q2_target_{nullptr};
  torch::Tensor log_alpha_;
  std::unique_ptr<torch::optim::Adam> actor_optimizer_, critic_optimizer_, alpha_optimizer_;
  at::Generator generator_;
};

// Writes the actor as a policy file (policy.h), atomically.
Status WritePolicyFile(const std::filesystem::path& path, SacAgent& agent, const std::string& metadata_json);
// Any algorithm's actor (PPO's too).
Status WritePolicyFile(const std::filesystem::path& path, Actor& policy, const NetworkConfig& network,
                       const std::string& metadata_json);

}  // namespace carrot::learn
