#include "carrot/learn/networks.h"

#include <nlohmann/json.hpp>

namespace carrot::learn {

std::string NetworkConfig::ToJson() const {
  nlohmann::json json;
  json["channels"] = channels;
  json["first_stride"] = first_stride;
  json["encoder_hidden"] = encoder_hidden;
  json["features"] = features;
  json["hidden"] = hidden;
  json["log_std_min"] = log_std_min;
  json["log_std_max"] = log_std_max;
  return json.dump();
}

EncoderImpl::EncoderImpl(const NetworkConfig& c) {
  auto conv = [](int in, int out, int stride) {
    return torch::nn::Conv2d(torch::nn::Conv2dOptions(in, out, 3).padding(1).stride(stride));
  };
  conv1_ = register_module("conv1", conv(1, c.channels[0], c.first_stride));
  conv2_ = register_module("conv2", conv(c.channels[0], c.channels[1], 1));
  conv3_ = register_module("conv3", conv(c.channels[1], c.channels[2], 1));
  const int side = kGridSide / c.first_stride / 8;  // three 2x2 poolings
  fc1_ = register_module("fc1", torch::nn::Linear(c.channels[2] * side * side, c.encoder_hidden));
  fc2_ = register_module("fc2", torch::nn::Linear(c.encoder_hidden, c.features));
}

torch::Tensor EncoderImpl::forward(const torch::Tensor& grid) {
  torch::Tensor x = torch::relu(torch::max_pool2d(conv1_(grid), 2));
  x = torch::relu(torch::max_pool2d(conv2_(x), 2));
  x = torch::relu(torch::max_pool2d(conv3_(x), 2));
  x = torch::relu(fc1_(x.flatten(1)));
  return torch::relu(fc2_(x));
}

HeadImpl::HeadImpl(int in, const NetworkConfig& c, int out) {
  fc1_ = register_module("fc1", torch::nn::Linear(in, c.hidden[0]));
  fc2_ = register_module("fc2", torch::nn::Linear(c.hidden[0], c.hidden[1]));
  fc3_ = register_module("fc3", torch::nn::Linear(c.hidden[1], c.hidden[2]));
  fc4_ = register_module("fc4", torch::nn::Linear(c.hidden[2], out));
}

torch::Tensor HeadImpl::forward(torch::Tensor x) {
  x = torch::relu(fc1_(x));
  x = torch::relu(fc2_(x));
  x = torch::relu(fc3_(x));
  return fc4_(x);
}

ActorImpl::ActorImpl(const NetworkConfig& config) : config_(config) {
  encoder_ = register_module("encoder", Encoder(config));
  head_ = register_module("head", Head(config.features + kScalarInputs, config, 2 * kActionDims));
}

GaussianOutput ActorImpl::forward(const torch::Tensor& grid, const torch::Tensor& scalars) {
  const torch::Tensor out = head_(torch::cat({encoder_(grid), scalars}, 1));
  GaussianOutput g;
  g.mean = out.slice(1, 0, kActionDims);
  g.log_std = out.slice(1, kActionDims, 2 * kActionDims).clamp(config_.log_std_min, config_.log_std_max);
  return g;
}

CriticImpl::CriticImpl(const NetworkConfig& config) {
  encoder_ = register_module("encoder", Encoder(config));
  head_ = register_module("head", Head(config.features + kScalarInputs + kActionDims, config, 1));
}

torch::Tensor CriticImpl::forward(const torch::Tensor& grid, const torch::Tensor& scalars, const torch::Tensor& action) {
  return head_(torch::cat({encoder_(grid), scalars, action}, 1));
}

torch::Tensor CriticImpl::Features(const torch::Tensor& grid, const torch::Tensor& scalars) {
  return torch::cat({encoder_(grid), scalars}, 1);
}

torch::Tensor CriticImpl::Values(const torch::Tensor& features, const torch::Tensor& actions) {
  const int64_t batch = actions.size(0), count = actions.size(1);
  const torch::Tensor repeated = features.unsqueeze(1).expand({batch, count, features.size(1)});
  return head_(torch::cat({repeated, actions}, 2).reshape({batch * count, -1})).reshape({batch, count});
}

ValueNetImpl::ValueNetImpl(const NetworkConfig& config) {
  encoder_ = register_module("encoder", Encoder(config));
  head_ = register_module("head", Head(config.features + kScalarInputs, config, 1));
}

torch::Tensor ValueNetImpl::forward(const torch::Tensor& grid, const torch::Tensor& scalars) {
  return head_(torch::cat({encoder_(grid), scalars}, 1));
}

void SoftUpdate(torch::nn::Module& target, const torch::nn::Module& source, double tau) {
  torch::NoGradGuard no_grad;
  auto target_parameters = target.parameters();
  const auto source_parameters = source.parameters();
  for (std::size_t i = 0; i < target_parameters.size(); ++i) {
    target_parameters[i].mul_(1.0 - tau).add_(source_parameters[i], tau);
  }
}

int64_t ParameterCount(const torch::nn::Module& module) {
  int64_t count = 0;
  for (const auto& p : module.parameters()) count += p.numel();
  return count;
}

}  // namespace carrot::learn
