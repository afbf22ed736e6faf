#pragma once
// Proximal Policy Optimization (the paper's PPO baseline, SPEC 10): clipped surrogate objective,
// generalised advantage estimation, tanh-squashed Gaussian actor and a state-value network of
// the same structure as SAC's networks. LibTorch: include only inside the learn/train modules.
#include <torch/torch.h>

#include <array>
#include <vector>

#include "carrot/learn/config.h"
#include "carrot/learn/networks.h"

namespace carrot::learn {

// GAE over transitions in time order, several episodes one after another (SPEC: gamma, lambda).
// delta_t = r_t + gamma * next_value_t * (1 - terminal_t) - value_t and
// A_t = delta_t + gamma * lambda * (1 - end_t) * A_{t+1}; `end` marks the last transition of an
// episode (terminal or time-out: a time-out bootstraps through next_value but ends the sum).
std::vector<double> ComputeGae(const std::vector<double>& rewards, const std::vector<double>& values,
                               const std::vector<double>& next_values, const std::vector<uint8_t>& terminal,
                               const std::vector<uint8_t>& end, double gamma, double lambda);

// The clipped surrogate loss -mean(min(r A, clip(r, 1 - eps, 1 + eps) A)), r = exp(log_ratio).
torch::Tensor ClippedPolicyLoss(const torch::Tensor& log_ratio, const torch::Tensor& advantages, double clip);

// One rollout: whole episodes, grids and normalised scalars as network rows.
struct Rollout {
  std::vector<float> grids;    // [n, 64 * 64]
  std::vector<float> scalars;  // [n, 11]
  std::vector<float> pre_tanh; // [n, 2] the sampled u (a = tanh u)
  std::vector<double> log_prob, value, next_value, reward;
  std::vector<uint8_t> terminal, end;
  int size() const { return static_cast<int>(reward.size()); }
  void Clear();
};

struct PpoLosses {
  double policy = 0.0, value = 0.0, entropy = 0.0, approx_kl = 0.0, clip_fraction = 0.0;
  int minibatches = 0;           // that stepped
  int epochs = 0;                // begun
  bool stopped_early = false;    // by PpoConfig::target_kl
  int value_minibatches = 0;     // that stepped the value network alone, after a stop with kl_stop "policy"
};

struct PpoAction {
  std::array<float, 2> action{};    // in (-1, 1)^2
  std::array<float, 2> pre_tanh{};
  double log_prob = 0.0;
  double value = 0.0;
};

class PpoAgent {
 public:
  // `pool`: PoolKernel::kTorch only to time the networks as first written (bench --train).
  PpoAgent(const PpoConfig& config, uint64_t seed, PoolKernel pool = PoolKernel::kCarrot);

  // Samples actions for a batch of observations (grid [B, 1, 64, 64], scalars [B, 11]).
  std::vector<PpoAction> Act(const torch::Tensor& grid, const torch::Tensor& scalars);
  double Value(const torch::Tensor& grid, const torch::Tensor& scalars);  // of one observation
  // GAE, then `epochs` passes of shuffled minibatches over the rollout (fewer with a target KL).
  PpoLosses Update(const Rollout& rollout);

  void Save(torch::serialize::OutputArchive& archive);
  void Load(torch::serialize::InputArchive& archive);
  Actor& actor() { return actor_; }
  const PpoConfig& config() const { return config_; }

 private:
  PpoConfig config_;
  Actor actor_{nullptr};
  ValueNet value_{nullptr};
  std::unique_ptr<torch::optim::Adam> optimizer_;
  at::Generator generator_;
};

}  // namespace carrot::learn
