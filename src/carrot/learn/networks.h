#pragma once
// The policy and value networks of SPEC 10 (LibTorch; include only inside the learn module).
//
// Encoder: the 64 x 64 occupancy grid through three 3x3 conv layers (padding 1), each followed by
// 2x2 max-pooling and ReLU (the two commute; pooling first is 4x cheaper), flattened, then two
// fully connected layers down to 64 features. The first conv has stride 2 (ours): on two CPU
// cores LibTorch 1.13 spends most of an update in the 64 x 64 layer's pooling and ReLU
// backward, and a stride-2 first layer cut a full SAC update from 110 ms to 38 ms
// (64 -> 32 -> 16 -> 8 -> 4 cells). The first NetworkConfig::scalar_inputs normalised scalars
// (sim/navigation_env.h: 14 for observation version 2, 17 for version 3, 19 for version 4, 11 for version 1) are concatenated to the
// features; the critic also concatenates the normalised action.
// Actor head: four FC layers -> mean and log-std of a 2-D Gaussian (tanh-squashed outside).
// Critic head: four FC layers -> scalar Q. SAC uses two critics and their target copies.
// The paper leaves the widths open; ours (NetworkConfig) keep a full training within a few
// hours on two CPU cores.
#include <torch/torch.h>

#include <array>
#include <string>

#include "carrot/learn/config.h"

namespace carrot::learn {

inline constexpr int kGridSide = 64;
inline constexpr int kActionDims = 2;

// Which 2x2 max-pooling the encoder runs. Both give the same values and gradients (tested);
// kCarrot (max_pool.h) is several times faster. kTorch is kept for the reference SAC update.
enum class PoolKernel { kCarrot, kTorch };

// The network's inputs among `scalars` ([B, kScalarCount] or already [B, scalar_inputs]): the first
// config.scalar_inputs columns (a view).
torch::Tensor ScalarInputs(const torch::Tensor& scalars, const NetworkConfig& config);

class EncoderImpl : public torch::nn::Module {
 public:
  explicit EncoderImpl(const NetworkConfig& config, PoolKernel pool = PoolKernel::kCarrot);
  // grid: [B, 1, 64, 64] float 0/1 -> [B, features]
  torch::Tensor forward(const torch::Tensor& grid);

 private:
  torch::Tensor Pool(const torch::Tensor& x) const;

  PoolKernel pool_;
  torch::nn::Conv2d conv1_{nullptr}, conv2_{nullptr}, conv3_{nullptr};
  torch::nn::Linear fc1_{nullptr}, fc2_{nullptr};
};
TORCH_MODULE(Encoder);

// Four FC layers: in -> hidden[0] -> hidden[1] -> hidden[2] -> out, ReLU between.
class HeadImpl : public torch::nn::Module {
 public:
  HeadImpl(int in, const NetworkConfig& config, int out);
  torch::Tensor forward(torch::Tensor x);

 private:
  torch::nn::Linear fc1_{nullptr}, fc2_{nullptr}, fc3_{nullptr}, fc4_{nullptr};
};
TORCH_MODULE(Head);

struct GaussianOutput {
  torch::Tensor mean;     // [B, 2], pre-tanh
  torch::Tensor log_std;  // [B, 2], clamped
};

class ActorImpl : public torch::nn::Module {
 public:
  explicit ActorImpl(const NetworkConfig& config, PoolKernel pool = PoolKernel::kCarrot);
  // With the encoder of another network (the shared-encoder SAC: the critics' encoder). It is
  // saved under "encoder" as usual, so the policy file does not change.
  ActorImpl(const NetworkConfig& config, Encoder shared_encoder);
  GaussianOutput forward(const torch::Tensor& grid, const torch::Tensor& scalars);
  // The head alone, on encoder features [B, features].
  GaussianOutput FromFeatures(const torch::Tensor& features, const torch::Tensor& scalars);
  Encoder& encoder() { return encoder_; }
  Head& head() { return head_; }

 private:
  NetworkConfig config_;
  Encoder encoder_{nullptr};
  Head head_{nullptr};
};
TORCH_MODULE(Actor);

class CriticImpl : public torch::nn::Module {
 public:
  explicit CriticImpl(const NetworkConfig& config, PoolKernel pool = PoolKernel::kCarrot);
  // On another critic's encoder (the shared-encoder SAC's second critic).
  CriticImpl(const NetworkConfig& config, Encoder shared_encoder);
  // action: normalised to [-1, 1]^2 -> Q [B, 1]
  torch::Tensor forward(const torch::Tensor& grid, const torch::Tensor& scalars, const torch::Tensor& action);
  // The state part once, then Q for many actions per state (CQL): features [B, F], actions
  // [B, M, 2] -> Q [B, M].
  torch::Tensor Features(const torch::Tensor& grid, const torch::Tensor& scalars);
  torch::Tensor Values(const torch::Tensor& features, const torch::Tensor& actions);
  // Q [B, 1] of one action per state from Features(...) [B, F].
  torch::Tensor Value(const torch::Tensor& features, const torch::Tensor& action);
  Encoder& encoder() { return encoder_; }

 private:
  NetworkConfig config_;
  Encoder encoder_{nullptr};
  Head head_{nullptr};
};
TORCH_MODULE(Critic);

// State value V(s) for PPO: the critic's structure without the action input.
class ValueNetImpl : public torch::nn::Module {
 public:
  explicit ValueNetImpl(const NetworkConfig& config, PoolKernel pool = PoolKernel::kCarrot);
  torch::Tensor forward(const torch::Tensor& grid, const torch::Tensor& scalars);  // [B, 1]

 private:
  NetworkConfig config_;
  Encoder encoder_{nullptr};
  Head head_{nullptr};
};
TORCH_MODULE(ValueNet);

// One flat buffer for the parameters of several modules, and one for their gradients: every
// parameter becomes a view into them, so an optimiser or a Polyak average is a few tensor ops,
// not a few per parameter. Gradients accumulate in place into the flat gradient (LibTorch's
// AccumulateGrad adds into a defined .grad outside grad mode).
class FlatParameters {
 public:
  FlatParameters() = default;
  explicit FlatParameters(const std::vector<torch::Tensor>& parameters);
  // The optimiser's handle: the flat values, with the flat gradient as its .grad.
  torch::Tensor& values() { return values_; }
  const torch::Tensor& values() const { return values_; }
  void ZeroGrad() { gradients_.zero_(); }

 private:
  torch::Tensor values_, gradients_;
};

// Copies parameters: target = tau * source + (1 - tau) * target (tau = 1: hard copy).
void SoftUpdate(torch::nn::Module& target, const torch::nn::Module& source, double tau);

int64_t ParameterCount(const torch::nn::Module& module);

}  // namespace carrot::learn
