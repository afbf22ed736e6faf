#pragma once
// Soft Actor-Critic (SPEC 10): twin critics with target networks, automatic entropy tuning.
#include <torch/torch.h>

#include <array>
#include <memory>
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

// The squashed mean (deterministic) or a sample, for one observation, in inference mode.
std::array<float, 2> ActWith(Actor& actor, const torch::Tensor& grid, const torch::Tensor& scalars, bool deterministic,
                             at::Generator& generator);
// Critic loss of CQL: Bellman errors of both critics plus the weighted conservative gaps, with
// each critic's state features given (Critic::Features; the same tensor twice when shared).
torch::Tensor ConservativeCriticLoss(Actor& actor, const std::array<Critic*, 2>& critics,
                                     const std::array<torch::Tensor, 2>& features, const Batch& batch,
                                     const torch::Tensor& target, const SacConfig& config, at::Generator& generator,
                                     SacLosses* losses);

// A SAC learner: the networks, optimisers, entropy coefficient and sampling generator, and what
// the trainer needs of them. Two updates: SacAgent, the reference (one network per role, every
// pass as written), and FastSacAgent, the same losses computed with fewer passes, flat
// parameter buffers and the fast pooling kernel (docs/training.md, "Update speed"). With
// SacConfig::encoder "separate", both give the same update to float tolerance (tested).
class SacLearner {
 public:
  virtual ~SacLearner() = default;
  // A normalised action in (-1, 1)^2 for one observation: the squashed mean when
  // `deterministic`, else a sample.
  std::array<float, 2> Act(const torch::Tensor& grid, const torch::Tensor& scalars, bool deterministic);
  virtual SacLosses Update(const Batch& batch) = 0;
  // Everything needed to continue training bit for bit: networks, targets, optimisers,
  // entropy coefficient and the sampling generator.
  void Save(torch::serialize::OutputArchive& archive);
  void Load(torch::serialize::InputArchive& archive);
  double alpha() const;
  // The policy network (with its encoder: the critics' one when SacConfig::encoder is "shared").
  Actor& actor() { return actor_; }
  Critic& q1() { return q1_; }
  const SacConfig& config() const { return config_; }

 protected:
  SacLearner(const SacConfig& config, uint64_t seed);
  // Once the networks exist: targets copied from the critics, alpha and its optimiser.
  void InitialiseTargetsAndAlpha();
  // The end of every update: the entropy coefficient's step, then the reported losses.
  void FinishUpdate(const torch::Tensor& critic_loss, const torch::Tensor& actor_loss, const torch::Tensor& log_prob,
                    SacLosses* losses);
  // Called between loading the networks and loading the optimisers' state.
  virtual void NetworksLoaded() {}

  SacConfig config_;
  Actor actor_{nullptr};
  Critic q1_{nullptr}, q2_{nullptr}, q1_target_{nullptr}, q2_target_{nullptr};
  torch::Tensor log_alpha_;
  std::unique_ptr<torch::optim::Adam> actor_optimizer_, critic_optimizer_, alpha_optimizer_;
  at::Generator generator_;

 private:
  // The parts a checkpoint holds, by archive key.
  std::vector<std::pair<const char*, torch::nn::Module*>> Modules();
  std::vector<std::pair<const char*, torch::optim::Adam*>> Optimizers();
};

// SacConfig::update "reference" or "fast"; refuses "reference" with a shared encoder.
StatusOr<std::unique_ptr<SacLearner>> MakeSacLearner(const SacConfig& config, uint64_t seed);

class SacAgent final : public SacLearner {
 public:
  SacAgent(const SacConfig& config, uint64_t seed);
  SacLosses Update(const Batch& batch) override;
};

// The fast update. Encoder passes per update (forward / backward): separate encoders 8 / 3 (the
// reference: 8 / 5; the actor loss needs no gradient through the critics' encoders); the
// critics on one encoder 5 / 2; one shared encoder (SAC-AE / DrQ style) 4 / 1.
class FastSacAgent final : public SacLearner {
 public:
  FastSacAgent(const SacConfig& config, uint64_t seed);
  SacLosses Update(const Batch& batch) override;

 private:
  // Bellman (and CQL) loss of both critics; sets losses->q_mean (and conservative).
  torch::Tensor CriticLoss(const Batch& batch, const torch::Tensor& target, SacLosses* losses);
  // Loading replaced the parameter tensors' storage: rebuild the flat buffers.
  void NetworksLoaded() override { Flatten(); }
  // Flat buffers over the current parameter tensors, and optimisers over them.
  void Flatten();

  FlatParameters actor_parameters_, critic_parameters_, target_parameters_;
};

// Writes the actor as a policy file (policy.h), atomically.
Status WritePolicyFile(const std::filesystem::path& path, SacLearner& agent, const std::string& metadata_json);
// Any algorithm's actor (PPO's too).
Status WritePolicyFile(const std::filesystem::path& path, Actor& policy, const NetworkConfig& network,
                       const std::string& metadata_json);

}  // namespace carrot::learn
