#include "carrot/learn/ppo.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "carrot/learn/squashed_gaussian.h"
#include "carrot/learn/stored_tensors.h"
#include "carrot/sim/navigation_env.h"

namespace carrot::learn {

std::string PpoConfig::ToJson() const {
  nlohmann::json json;
  json["gamma"] = gamma;
  json["gae_lambda"] = gae_lambda;
  json["clip"] = clip;
  json["learning_rate"] = learning_rate;
  json["envs"] = envs;
  json["rollout_steps"] = rollout_steps;
  json["epochs"] = epochs;
  json["minibatch"] = minibatch;
  json["value_coefficient"] = value_coefficient;
  json["entropy_coefficient"] = entropy_coefficient;
  json["max_grad_norm"] = max_grad_norm;
  if (target_kl > 0.0) json["target_kl"] = target_kl;  // absent: runs made before it resume with --target-kl 0
  if (kl_stop != "all") json["kl_stop"] = kl_stop;     // absent: runs made before it resume
  json["network"] = nlohmann::json::parse(network.ToJson());
  return json.dump();
}

std::vector<double> ComputeGae(const std::vector<double>& rewards, const std::vector<double>& values,
                               const std::vector<double>& next_values, const std::vector<uint8_t>& terminal,
                               const std::vector<uint8_t>& end, double gamma, double lambda) {
  const int n = static_cast<int>(rewards.size());
  std::vector<double> advantages(n, 0.0);
  double running = 0.0;
  for (int t = n - 1; t >= 0; --t) {
    const double delta = rewards[t] + gamma * next_values[t] * (terminal[t] ? 0.0 : 1.0) - values[t];
    running = delta + gamma * lambda * (end[t] ? 0.0 : 1.0) * running;
    advantages[t] = running;
  }
  return advantages;
}

torch::Tensor ClippedPolicyLoss(const torch::Tensor& log_ratio, const torch::Tensor& advantages, double clip) {
  const torch::Tensor ratio = torch::exp(log_ratio);
  const torch::Tensor clipped = torch::clamp(ratio, 1.0 - clip, 1.0 + clip);
  return -torch::min(ratio * advantages, clipped * advantages).mean();
}

void Rollout::Clear() {
  grids.clear();
  scalars.clear();
  pre_tanh.clear();
  log_prob.clear();
  value.clear();
  next_value.clear();
  reward.clear();
  terminal.clear();
  end.clear();
}

PpoAgent::PpoAgent(const PpoConfig& config, uint64_t seed, PoolKernel pool)
    : config_(config), generator_(at::detail::createCPUGenerator(seed)) {
  torch::manual_seed(seed);  // parameter initialisation
  actor_ = Actor(config.network, pool);
  value_ = ValueNet(config.network, pool);
  std::vector<torch::Tensor> parameters = actor_->parameters();
  for (const auto& p : value_->parameters()) parameters.push_back(p);
  optimizer_ = std::make_unique<torch::optim::Adam>(parameters, torch::optim::AdamOptions(config.learning_rate));
}

std::vector<PpoAction> PpoAgent::Act(const torch::Tensor& grid, const torch::Tensor& scalars) {
  c10::InferenceMode inference;
  const GaussianOutput g = actor_->forward(grid, scalars);
  const torch::Tensor eps = torch::randn(g.mean.sizes(), generator_, g.mean.options());
  const torch::Tensor u = g.mean + torch::exp(g.log_std) * eps;
  const torch::Tensor a = torch::tanh(u);
  const torch::Tensor log_prob = SquashedLogProb(g.mean, g.log_std, u);
  const torch::Tensor v = value_->forward(grid, scalars);
  std::vector<PpoAction> out(grid.size(0));
  for (int64_t i = 0; i < grid.size(0); ++i) {
    out[i].action = {a[i][0].item<float>(), a[i][1].item<float>()};
    out[i].pre_tanh = {u[i][0].item<float>(), u[i][1].item<float>()};
    out[i].log_prob = log_prob[i][0].item<double>();
    out[i].value = v[i][0].item<double>();
  }
  return out;
}

double PpoAgent::Value(const torch::Tensor& grid, const torch::Tensor& scalars) {
  c10::InferenceMode inference;
  return value_->forward(grid, scalars).item<double>();
}

PpoLosses PpoAgent::Update(const Rollout& r) {
  PpoLosses losses;
  const int64_t n = r.size();
  if (n == 0) return losses;
  const std::vector<double> advantages =
      ComputeGae(r.reward, r.value, r.next_value, r.terminal, r.end, config_.gamma, config_.gae_lambda);
  std::vector<float> returns(n), advantage_f(n), old_log_prob(n);
  for (int64_t i = 0; i < n; ++i) {
    returns[i] = static_cast<float>(advantages[i] + r.value[i]);
    advantage_f[i] = static_cast<float>(advantages[i]);
    old_log_prob[i] = static_cast<float>(r.log_prob[i]);
  }
  auto from = [](const std::vector<float>& v, std::vector<int64_t> shape) {
    return torch::from_blob(const_cast<float*>(v.data()), shape, torch::kFloat32);
  };
  const torch::Tensor grids = from(r.grids, {n, 1, kGridSide, kGridSide});
  const torch::Tensor scalars = from(r.scalars, {n, kScalarCount});
  const torch::Tensor pre_tanh = from(r.pre_tanh, {n, kActionDims});
  const torch::Tensor all_returns = from(returns, {n, 1});
  const torch::Tensor all_advantages = from(advantage_f, {n, 1});
  const torch::Tensor all_old = from(old_log_prob, {n, 1});
  // Each network's gradient is clipped on its own: the value loss (returns reach 100+) would
  // otherwise dominate a joint norm and shrink the policy's steps to nothing.
  const std::vector<torch::Tensor> actor_parameters = actor_->parameters(), value_parameters = value_->parameters();
  const double half_log_two_pi_e = 0.5 * std::log(2.0 * M_PI * M_E);
  // Past the KL stop with kl_stop "policy": a step of the value network alone. The actor's
  // gradients are left undefined, so Adam leaves its weights and moments as they are.
  const bool value_goes_on = config_.kl_stop == "policy";
  const auto value_step = [&](const torch::Tensor& g, const torch::Tensor& s, const torch::Tensor& index) {
    const torch::Tensor value_loss = torch::mse_loss(value_->forward(g, s), all_returns.index_select(0, index));
    optimizer_->zero_grad();
    (config_.value_coefficient * value_loss).backward();
    for (torch::Tensor p : actor_parameters) p.mutable_grad() = torch::Tensor();
    torch::nn::utils::clip_grad_norm_(value_parameters, config_.max_grad_norm);
    optimizer_->step();
    ++losses.value_minibatches;
  };
  for (int epoch = 0; epoch < config_.epochs && (!losses.stopped_early || value_goes_on); ++epoch) {
    if (!losses.stopped_early) ++losses.epochs;
    const torch::Tensor order = torch::randperm(n, generator_, torch::kInt64);
    for (int64_t start = 0; start < n; start += config_.minibatch) {
      const torch::Tensor index = order.slice(0, start, std::min(n, start + config_.minibatch));
      const torch::Tensor g = grids.index_select(0, index), s = scalars.index_select(0, index);
      if (losses.stopped_early) {
        value_step(g, s, index);
        continue;
      }
      const torch::Tensor u = pre_tanh.index_select(0, index), old = all_old.index_select(0, index);
      torch::Tensor adv = all_advantages.index_select(0, index);
      if (adv.size(0) > 1) adv = (adv - adv.mean()) / (adv.std() + 1e-8);  // per-minibatch normalisation
      const GaussianOutput out = actor_->forward(g, s);
      const torch::Tensor log_ratio = SquashedLogProb(out.mean, out.log_std, u) - old;
      const torch::Tensor ratio = log_ratio.detach().exp();  // for the KL estimate and clip fraction
      const double approx_kl = ((ratio - 1.0) - log_ratio.detach()).mean().item<double>();
      if (config_.target_kl > 0.0 && approx_kl > 1.5 * config_.target_kl) {
        losses.stopped_early = true;
        if (!value_goes_on) break;
        value_step(g, s, index);
        continue;
      }
      const torch::Tensor policy_loss = ClippedPolicyLoss(log_ratio, adv, config_.clip);
      const torch::Tensor value_loss = torch::mse_loss(value_->forward(g, s), all_returns.index_select(0, index));
      const torch::Tensor entropy = (out.log_std + half_log_two_pi_e).sum(1).mean();
      const torch::Tensor loss =
          policy_loss + config_.value_coefficient * value_loss - config_.entropy_coefficient * entropy;
      optimizer_->zero_grad();
      loss.backward();
      torch::nn::utils::clip_grad_norm_(actor_parameters, config_.max_grad_norm);
      torch::nn::utils::clip_grad_norm_(value_parameters, config_.max_grad_norm);
      optimizer_->step();
      torch::NoGradGuard no_grad;
      losses.policy += policy_loss.item<double>();
      losses.value += value_loss.item<double>();
      losses.entropy += entropy.item<double>();
      losses.approx_kl += approx_kl;
      losses.clip_fraction += (ratio - 1.0).abs().gt(config_.clip).to(torch::kFloat32).mean().item<double>();
      ++losses.minibatches;
    }
  }
  const double m = std::max(1, losses.minibatches);
  losses.policy /= m;
  losses.value /= m;
  losses.entropy /= m;
  losses.approx_kl /= m;
  losses.clip_fraction /= m;
  return losses;
}

void PpoAgent::Save(torch::serialize::OutputArchive& archive) {
  for (const auto& [name, module] : std::vector<std::pair<const char*, torch::nn::Module*>>{{"actor", actor_.get()},
                                                                                            {"value", value_.get()}}) {
    torch::serialize::OutputArchive sub;
    module->save(sub);
    archive.write(name, sub);
  }
  torch::serialize::OutputArchive optimizer;
  optimizer_->save(optimizer);
  archive.write("optimizer", optimizer);
  archive.write("generator_state", generator_.get_state());
}

void PpoAgent::Load(torch::serialize::InputArchive& archive) {
  // Loading takes each tensor as stored (stored_tensors.h): what was loaded is checked before any
  // update runs on it.
  LoadCheckedModule(archive, "actor", *actor_);
  LoadCheckedModule(archive, "value", *value_);
  LoadCheckedAdam(archive, "optimizer", *optimizer_);
  LoadCheckedGeneratorState(archive, "generator_state", generator_);
}

}  // namespace carrot::learn
