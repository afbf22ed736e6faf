#pragma once
// The policy and value networks of SPEC 10 (LibTorch; include only inside the learn module).
//
// Encoder: the 64 x 64 occupancy grid through three 3x3 conv layers (padding 1), each followed by
// 2x2 max-pooling and ReLU (the two commute; pooling first is 4x cheaper), flattened, then two
// fully connected layers down to 64 features. The first conv has stride 2 (ours): on two CPU
// cores LibTorch 1.13 spends most of an update in the 64 x 64 layer's pooling and ReLU
// backward, and a stride-2 first layer cut a full SAC update from 110 ms to 38 ms
// (64 -> 32 -> 16 -> 8 -> 4 cells). The 11 normalised scalars (sim/navigation_env.h) are concatenated to the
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
inline constexpr int kScalarInputs = 11;
inline constexpr int kActionDims = 2;

class EncoderImpl : public torch::nn::Module {
 public:
  explicit EncoderImpl(const NetworkConfig& config);
  // grid: [B, 1, 64, 64] float 0/1 -> [B, features]
  torch::Tensor forward(const torch::Tensor& grid);

 private:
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
  explicit ActorImpl(const NetworkConfig& config);
  GaussianOutput forward(const torch::Tensor& grid, const torch::Tensor& scalars);

 private:
  NetworkConfig config_;
  Encoder encoder_{nullptr};
  Head head_{nullptr};
};
TORCH_MODULE(Actor);

class CriticImpl : public torch::nn::Module {
 public:
  explicit CriticImpl(const NetworkConfig& config);
  // action: normalised to [-1, 1]^2 -> Q [B, 1]
  torch::Tensor forward(const torch::Tensor& grid, const torch::Tensor& scalars, const torch::Tensor& action);
  // The state part once, then Q for many actions per state (CQL): features [B, F], actions
  // [B, M, 2] -> Q [B, M].
  torch::Tensor Features(const torch::Tensor& grid, const torch::Tensor& scalars);
  torch::Tensor Values(const torch::Tensor& features, const torch::Tensor& actions);

 private:
  Encoder encoder_{nullptr};
  Head head_{nullptr};
};
TORCH_MODULE(Critic);

// State value V(s) for PPO: the critic's structure without the action input.
class ValueNetImpl : public torch::nn::Module {
 public:
  explicit ValueNetImpl(const NetworkConfig& config);
  torch::Tensor forward(const torch::Tensor& grid, const torch::Tensor& scalars);  // [B, 1]

 private:
  Encoder encoder_{nullptr};
  Head head_{nullptr};
};
TORCH_MODULE(ValueNet);

// Copies parameters: target = tau * source + (1 - tau) * target (tau = 1: hard copy).
void SoftUpdate(torch::nn::Module& target, const torch::nn::Module& source, double tau);

int64_t ParameterCount(const torch::nn::Module& module);

}  // namespace carrot::learn
