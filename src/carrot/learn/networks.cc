#include "carrot/learn/networks.h"

#include <nlohmann/json.hpp>

#include "carrot/learn/max_pool.h"
#include "carrot/sim/navigation_env.h"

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
  if (scalar_inputs != kScalarCountV1) json["scalar_inputs"] = scalar_inputs;  // absent: observation version 1
  if (ObservationVersion(scalar_inputs) == kGuidedObservationVersion) {
    json["guide_correction"] = guide_correction;
    json["guide_view"] = guide_view;
  }
  return json.dump();
}

torch::Tensor ScalarInputs(const torch::Tensor& scalars, const NetworkConfig& config) {
  return scalars.size(1) == config.scalar_inputs ? scalars : scalars.narrow(1, 0, config.scalar_inputs);
}

EncoderImpl::EncoderImpl(const NetworkConfig& c, PoolKernel pool) : pool_(pool) {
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

torch::Tensor EncoderImpl::Pool(const torch::Tensor& x) const {
  return pool_ == PoolKernel::kCarrot ? MaxPool2x2(x) : torch::max_pool2d(x, 2);
}

torch::Tensor EncoderImpl::forward(const torch::Tensor& grid) {
  torch::Tensor x = torch::relu(Pool(conv1_(grid)));
  x = torch::relu(Pool(conv2_(x)));
  x = torch::relu(Pool(conv3_(x)));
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

ActorImpl::ActorImpl(const NetworkConfig& config, PoolKernel pool) : ActorImpl(config, Encoder(config, pool)) {}

ActorImpl::ActorImpl(const NetworkConfig& config, Encoder shared_encoder) : config_(config) {
  encoder_ = register_module("encoder", std::move(shared_encoder));
  head_ = register_module("head", Head(config.features + config.scalar_inputs, config, 2 * kActionDims));
}

GaussianOutput ActorImpl::forward(const torch::Tensor& grid, const torch::Tensor& scalars) {
  return FromFeatures(encoder_(grid), scalars);
}

GaussianOutput ActorImpl::FromFeatures(const torch::Tensor& features, const torch::Tensor& scalars) {
  const torch::Tensor out = head_(torch::cat({features, ScalarInputs(scalars, config_)}, 1));
  GaussianOutput g;
  g.mean = out.slice(1, 0, kActionDims);
  g.log_std = out.slice(1, kActionDims, 2 * kActionDims).clamp(config_.log_std_min, config_.log_std_max);
  return g;
}

CriticImpl::CriticImpl(const NetworkConfig& config, PoolKernel pool) : CriticImpl(config, Encoder(config, pool)) {}

CriticImpl::CriticImpl(const NetworkConfig& config, Encoder shared_encoder) : config_(config) {
  encoder_ = register_module("encoder", std::move(shared_encoder));
  head_ = register_module("head", Head(config.features + config.scalar_inputs + kActionDims, config, 1));
}

torch::Tensor CriticImpl::forward(const torch::Tensor& grid, const torch::Tensor& scalars, const torch::Tensor& action) {
  return head_(torch::cat({encoder_(grid), ScalarInputs(scalars, config_), action}, 1));
}

torch::Tensor CriticImpl::Features(const torch::Tensor& grid, const torch::Tensor& scalars) {
  return torch::cat({encoder_(grid), ScalarInputs(scalars, config_)}, 1);
}

torch::Tensor CriticImpl::Value(const torch::Tensor& features, const torch::Tensor& action) {
  return head_(torch::cat({features, action}, 1));
}

torch::Tensor CriticImpl::Values(const torch::Tensor& features, const torch::Tensor& actions) {
  const int64_t batch = actions.size(0), count = actions.size(1);
  const torch::Tensor repeated = features.unsqueeze(1).expand({batch, count, features.size(1)});
  return head_(torch::cat({repeated, actions}, 2).reshape({batch * count, -1})).reshape({batch, count});
}

ValueNetImpl::ValueNetImpl(const NetworkConfig& config, PoolKernel pool) : config_(config) {
  encoder_ = register_module("encoder", Encoder(config, pool));
  head_ = register_module("head", Head(config.features + config.scalar_inputs, config, 1));
}

torch::Tensor ValueNetImpl::forward(const torch::Tensor& grid, const torch::Tensor& scalars) {
  return head_(torch::cat({encoder_(grid), ScalarInputs(scalars, config_)}, 1));
}

FlatParameters::FlatParameters(const std::vector<torch::Tensor>& parameters) {
  int64_t total = 0;
  for (const auto& p : parameters) total += p.numel();
  values_ = torch::empty({total});
  gradients_ = torch::zeros({total});
  torch::NoGradGuard no_grad;
  int64_t offset = 0;
  for (torch::Tensor p : parameters) {
    const int64_t n = p.numel();
    torch::Tensor value = values_.narrow(0, offset, n).view(p.sizes());
    value.copy_(p);
    p.set_data(value);
    p.mutable_grad() = gradients_.narrow(0, offset, n).view(p.sizes());
    offset += n;
  }
  values_.mutable_grad() = gradients_;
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
