#include "carrot/learn/sac.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "carrot/core/atomic_file.h"
#include "carrot/learn/policy.h"
#include "carrot/learn/squashed_gaussian.h"
#include "carrot/learn/stored_tensors.h"

namespace carrot::learn {

std::string SacConfig::ToJson() const {
  nlohmann::json json;
  json["gamma"] = gamma;
  json["actor_lr"] = actor_lr;
  json["critic_lr"] = critic_lr;
  json["alpha_lr"] = alpha_lr;
  json["tau"] = tau;
  json["target_entropy"] = target_entropy;
  json["initial_alpha"] = initial_alpha;
  // Only where they differ from the reference update, so that earlier checkpoints still resume
  // under --update reference.
  if (update != "reference") json["update"] = update;
  if (encoder != "separate") json["encoder"] = encoder;
  if (max_alpha > 0.0) json["max_alpha"] = max_alpha;
  if (cql_weight > 0.0) {  // only then, so that SAC checkpoints of earlier versions still resume
    json["cql_weight"] = cql_weight;
    json["cql_samples"] = cql_samples;
    json["cql_temperature"] = cql_temperature;
  }
  json["network"] = nlohmann::json::parse(network.ToJson());
  return json.dump();
}

SacLearner::SacLearner(const SacConfig& config, uint64_t seed)
    : config_(config), generator_(at::detail::createCPUGenerator(seed)) {
  torch::manual_seed(seed);  // parameter initialisation, by the networks the derived class makes
}

void SacLearner::InitialiseTargetsAndAlpha() {
  SoftUpdate(*q1_target_, *q1_, 1.0);
  SoftUpdate(*q2_target_, *q2_, 1.0);
  log_alpha_ = torch::full({1}, std::log(config_.initial_alpha), torch::requires_grad());
  alpha_optimizer_ = std::make_unique<torch::optim::Adam>(std::vector<torch::Tensor>{log_alpha_},
                                                          torch::optim::AdamOptions(config_.alpha_lr));
}

void SacLearner::FinishUpdate(const torch::Tensor& critic_loss, const torch::Tensor& actor_loss,
                              const torch::Tensor& log_prob, SacLosses* losses) {
  const torch::Tensor alpha_loss = -(log_alpha_ * (log_prob.detach() + config_.target_entropy)).mean();
  alpha_optimizer_->zero_grad();
  alpha_loss.backward();
  alpha_optimizer_->step();
  if (config_.max_alpha > 0.0) {
    torch::NoGradGuard no_grad;
    log_alpha_.clamp_max_(std::log(config_.max_alpha));
  }
  losses->critic = critic_loss.item<double>();
  losses->actor = actor_loss.item<double>();
  losses->alpha_loss = alpha_loss.item<double>();
  losses->alpha = alpha();
  losses->log_prob = log_prob.mean().item<double>();
}

SacAgent::SacAgent(const SacConfig& config, uint64_t seed) : SacLearner(config, seed) {
  actor_ = Actor(config.network, PoolKernel::kTorch);
  q1_ = Critic(config.network, PoolKernel::kTorch);
  q2_ = Critic(config.network, PoolKernel::kTorch);
  q1_target_ = Critic(config.network, PoolKernel::kTorch);
  q2_target_ = Critic(config.network, PoolKernel::kTorch);
  InitialiseTargetsAndAlpha();
  actor_optimizer_ = std::make_unique<torch::optim::Adam>(actor_->parameters(), torch::optim::AdamOptions(config.actor_lr));
  std::vector<torch::Tensor> critic_parameters = q1_->parameters();
  for (const auto& p : q2_->parameters()) critic_parameters.push_back(p);
  critic_optimizer_ = std::make_unique<torch::optim::Adam>(critic_parameters, torch::optim::AdamOptions(config.critic_lr));
}

StatusOr<std::unique_ptr<SacLearner>> MakeSacLearner(const SacConfig& config, uint64_t seed) {
  if (config.update == "reference") {
    if (config.encoder != "separate") {
      return Status::Error("train: the reference update has separate encoders (use --encoder separate)");
    }
    return std::unique_ptr<SacLearner>(std::make_unique<SacAgent>(config, seed));
  }
  if (config.encoder != "separate" && config.encoder != "critics" && config.encoder != "shared") {
    return Status::Error("train: --encoder '" + config.encoder + "' is unknown (expected separate, critics or shared)");
  }
  if (config.update == "fast") return std::unique_ptr<SacLearner>(std::make_unique<FastSacAgent>(config, seed));
  return Status::Error("train: --update '" + config.update + "' is unknown (expected fast or reference)");
}

double SacLearner::alpha() const { return std::exp(log_alpha_.item<double>()); }

std::array<float, 2> ActWith(Actor& actor, const torch::Tensor& grid, const torch::Tensor& scalars, bool deterministic,
                             at::Generator& generator) {
  c10::InferenceMode inference;
  const GaussianOutput g = actor->forward(grid, scalars);
  const torch::Tensor a = deterministic ? torch::tanh(g.mean) : SampleSquashed(g.mean, g.log_std, generator).action;
  const float* p = a.data_ptr<float>();
  return {p[0], p[1]};
}

std::array<float, 2> SacLearner::Act(const torch::Tensor& grid, const torch::Tensor& scalars, bool deterministic) {
  return ActWith(actor_, grid, scalars, deterministic, generator_);
}

SacLosses SacAgent::Update(const Batch& b) {
  SacLosses losses;
  const double alpha = this->alpha();
  torch::Tensor target;
  {
    torch::NoGradGuard no_grad;
    const GaussianOutput next = actor_->forward(b.next_grid, b.next_scalars);
    const SquashedSample sample = SampleSquashed(next.mean, next.log_std, generator_);
    const torch::Tensor q_next = torch::min(q1_target_->forward(b.next_grid, b.next_scalars, sample.action),
                                            q2_target_->forward(b.next_grid, b.next_scalars, sample.action));
    target = b.reward + config_.gamma * b.not_done * (q_next - alpha * sample.log_prob);
  }
  torch::Tensor critic_loss;
  if (config_.cql_weight > 0.0) {
    critic_loss = ConservativeCriticLoss(actor_, {&q1_, &q2_}, {q1_->Features(b.grid, b.scalars), q2_->Features(b.grid, b.scalars)},
                                         b, target, config_, generator_, &losses);
  } else {
    const torch::Tensor q1 = q1_->forward(b.grid, b.scalars, b.action);
    const torch::Tensor q2 = q2_->forward(b.grid, b.scalars, b.action);
    critic_loss = torch::mse_loss(q1, target) + torch::mse_loss(q2, target);
    losses.q_mean = q1.mean().item<double>();
  }
  critic_optimizer_->zero_grad();
  critic_loss.backward();
  critic_optimizer_->step();

  const GaussianOutput now = actor_->forward(b.grid, b.scalars);
  const SquashedSample sample = SampleSquashed(now.mean, now.log_std, generator_);
  const torch::Tensor q_new = torch::min(q1_->forward(b.grid, b.scalars, sample.action),
                                         q2_->forward(b.grid, b.scalars, sample.action));
  const torch::Tensor actor_loss = (alpha * sample.log_prob - q_new).mean();
  actor_optimizer_->zero_grad();
  actor_loss.backward();
  actor_optimizer_->step();

  SoftUpdate(*q1_target_, *q1_, config_.tau);
  SoftUpdate(*q2_target_, *q2_, config_.tau);
  FinishUpdate(critic_loss, actor_loss, sample.log_prob, &losses);
  return losses;
}

torch::Tensor ConservativeGap(const torch::Tensor& proposal_q, const torch::Tensor& data_q, double temperature) {
  return (temperature * torch::logsumexp(proposal_q / temperature, 1, /*keepdim=*/true) - data_q).mean();
}

torch::Tensor ConservativeCriticLoss(Actor& actor, const std::array<Critic*, 2>& critics,
                                     const std::array<torch::Tensor, 2>& features, const Batch& b,
                                     const torch::Tensor& target, const SacConfig& config, at::Generator& generator,
                                     SacLosses* losses) {
  const int64_t batch = b.action.size(0), n = config.cql_samples;
  torch::Tensor proposals, log_density;
  {
    torch::NoGradGuard no_grad;
    // Uniform on [-1, 1]^2 has density 1/4; the policy proposals carry their own log-probability.
    const torch::Tensor uniform = torch::rand({batch, n, kActionDims}, generator) * 2.0 - 1.0;
    const torch::Tensor uniform_log = torch::full({batch, n}, -std::log(4.0));
    auto policy_samples = [&](const torch::Tensor& grid, const torch::Tensor& scalars) {
      const GaussianOutput g = actor->forward(grid, scalars);
      const torch::Tensor mean = g.mean.unsqueeze(1).expand({batch, n, kActionDims}).reshape({batch * n, kActionDims});
      const torch::Tensor log_std = g.log_std.unsqueeze(1).expand({batch, n, kActionDims}).reshape({batch * n, kActionDims});
      const SquashedSample s = SampleSquashed(mean, log_std, generator);
      return std::make_pair(s.action.reshape({batch, n, kActionDims}), s.log_prob.reshape({batch, n}));
    };
    const auto [now, now_log] = policy_samples(b.grid, b.scalars);
    const auto [next, next_log] = policy_samples(b.next_grid, b.next_scalars);
    proposals = torch::cat({uniform, now, next}, 1);
    log_density = torch::cat({uniform_log, now_log, next_log}, 1);
  }
  torch::Tensor loss = torch::zeros({});
  double gaps = 0.0, q_mean = 0.0;
  for (int i = 0; i < 2; ++i) {
    Critic& critic = *critics[i];
    const torch::Tensor data_q = critic->Values(features[i], b.action.unsqueeze(1));
    const torch::Tensor proposal_q = critic->Values(features[i], proposals) - log_density;
    const torch::Tensor gap = ConservativeGap(proposal_q, data_q, config.cql_temperature);
    loss = loss + torch::mse_loss(data_q, target) + config.cql_weight * gap;
    gaps += gap.item<double>() / 2.0;
    if (i == 0) q_mean = data_q.mean().item<double>();
  }
  losses->conservative = gaps;
  losses->q_mean = q_mean;
  return loss;
}

std::vector<std::pair<const char*, torch::nn::Module*>> SacLearner::Modules() {
  return {{"actor", actor_.get()}, {"q1", q1_.get()}, {"q2", q2_.get()},
          {"q1_target", q1_target_.get()}, {"q2_target", q2_target_.get()}};
}

std::vector<std::pair<const char*, torch::optim::Adam*>> SacLearner::Optimizers() {
  return {{"actor_optimizer", actor_optimizer_.get()}, {"critic_optimizer", critic_optimizer_.get()},
          {"alpha_optimizer", alpha_optimizer_.get()}};
}

void SacLearner::Save(torch::serialize::OutputArchive& archive) {
  for (const auto& [name, module] : Modules()) {
    torch::serialize::OutputArchive sub;
    module->save(sub);
    archive.write(name, sub);
  }
  for (const auto& [name, optimizer] : Optimizers()) {
    torch::serialize::OutputArchive sub;
    optimizer->save(sub);
    archive.write(name, sub);
  }
  archive.write("log_alpha", log_alpha_.detach().clone());
  archive.write("generator_state", generator_.get_state());
}

void SacLearner::Load(torch::serialize::InputArchive& archive) {
  // Loading takes each tensor as stored (stored_tensors.h): what was loaded is checked before the
  // flat buffers are built over it and before any update runs on it.
  for (const auto& [name, module] : Modules()) LoadCheckedModule(archive, name, *module);
  NetworksLoaded();
  for (const auto& [name, optimizer] : Optimizers()) LoadCheckedAdam(archive, name, *optimizer);
  torch::Tensor log_alpha;
  archive.read("log_alpha", log_alpha);
  CheckLoadedTensor(log_alpha, log_alpha_.sizes().vec(), "'log_alpha'");
  {
    torch::NoGradGuard no_grad;
    log_alpha_.copy_(log_alpha);
  }
  LoadCheckedGeneratorState(archive, "generator_state", generator_);
}

Status WritePolicyFile(const std::filesystem::path& path, SacLearner& agent, const std::string& metadata_json) {
  return WritePolicyFile(path, agent.actor(), agent.config().network, metadata_json);
}

Status WritePolicyFile(const std::filesystem::path& path, Actor& policy, const NetworkConfig& network,
                       const std::string& metadata_json) {
  std::error_code error;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), error);
  const std::filesystem::path temporary = TemporarySibling(path);
  try {
    torch::serialize::OutputArchive archive;
    archive.write("format", c10::IValue(std::string(kPolicyFormat)));
    archive.write("format_version", c10::IValue(static_cast<int64_t>(kPolicyFormatVersion)));
    archive.write("network", c10::IValue(network.ToJson()));
    archive.write("metadata", c10::IValue(metadata_json));
    torch::serialize::OutputArchive actor;
    policy->save(actor);
    archive.write("actor", actor);
    archive.save_to(temporary.string());
  } catch (const std::exception& e) {
    std::filesystem::remove(temporary, error);
    return Status::Error(path.string() + ": cannot write the policy (" + std::string(e.what()).substr(0, 200) + ")");
  }
  return CommitTemporary(temporary, path);
}

}  // namespace carrot::learn
