// The fast SAC update (sac.h, FastSacAgent): the reference losses with fewer passes, one flat
// buffer per parameter group, and the carrot pooling kernel.
#include <cmath>
#include <unordered_set>

#include "carrot/learn/sac.h"
#include "carrot/learn/squashed_gaussian.h"

namespace carrot::learn {
namespace {

// The distinct parameter tensors of several modules, in order (a shared encoder once).
std::vector<torch::Tensor> DistinctParameters(std::initializer_list<const torch::nn::Module*> modules) {
  std::vector<torch::Tensor> parameters;
  std::unordered_set<const void*> seen;
  for (const torch::nn::Module* module : modules) {
    for (const torch::Tensor& p : module->parameters()) {
      if (seen.insert(p.unsafeGetTensorImpl()).second) parameters.push_back(p);
    }
  }
  return parameters;
}

}  // namespace

FastSacAgent::FastSacAgent(const SacConfig& config, uint64_t seed) : SacLearner(config, seed) {
  // Parameter initialisation in the reference's order (with separate encoders).
  const NetworkConfig& network = config.network;
  if (config.actor_shares_encoder()) {
    q1_ = Critic(network);
    q2_ = Critic(network, q1_->encoder());
    actor_ = Actor(network, q1_->encoder());
    q1_target_ = Critic(network);
    q2_target_ = Critic(network, q1_target_->encoder());
  } else if (config.critics_share_encoder()) {
    actor_ = Actor(network);
    q1_ = Critic(network);
    q2_ = Critic(network, q1_->encoder());
    q1_target_ = Critic(network);
    q2_target_ = Critic(network, q1_target_->encoder());
  } else {
    actor_ = Actor(network);
    q1_ = Critic(network);
    q2_ = Critic(network);
    q1_target_ = Critic(network);
    q2_target_ = Critic(network);
  }
  InitialiseTargetsAndAlpha();
  Flatten();
}

void FastSacAgent::Flatten() {
  // With a shared encoder the actor trains only its head; the encoder belongs to the critics.
  actor_parameters_ = FlatParameters(config_.actor_shares_encoder() ? actor_->head()->parameters() : actor_->parameters());
  critic_parameters_ = FlatParameters(DistinctParameters({q1_.get(), q2_.get()}));
  target_parameters_ = FlatParameters(DistinctParameters({q1_target_.get(), q2_target_.get()}));
  actor_optimizer_ = std::make_unique<torch::optim::Adam>(std::vector<torch::Tensor>{actor_parameters_.values()},
                                                          torch::optim::AdamOptions(config_.actor_lr));
  critic_optimizer_ = std::make_unique<torch::optim::Adam>(std::vector<torch::Tensor>{critic_parameters_.values()},
                                                           torch::optim::AdamOptions(config_.critic_lr));
}

torch::Tensor FastSacAgent::CriticLoss(const Batch& b, const torch::Tensor& target, SacLosses* losses) {
  const torch::Tensor features1 = q1_->Features(b.grid, b.scalars);
  const torch::Tensor features2 = config_.critics_share_encoder() ? features1 : q2_->Features(b.grid, b.scalars);
  if (config_.cql_weight > 0.0) {
    return ConservativeCriticLoss(actor_, {&q1_, &q2_}, {features1, features2}, b, target, config_, generator_, losses);
  }
  const torch::Tensor q1 = q1_->Value(features1, b.action);
  const torch::Tensor q2 = q2_->Value(features2, b.action);
  losses->q_mean = q1.mean().item<double>();
  return torch::mse_loss(q1, target) + torch::mse_loss(q2, target);
}

SacLosses FastSacAgent::Update(const Batch& b) {
  SacLosses losses;
  const double alpha = this->alpha();
  torch::Tensor target;
  {
    torch::NoGradGuard no_grad;
    const GaussianOutput next = actor_->forward(b.next_grid, b.next_scalars);
    const SquashedSample sample = SampleSquashed(next.mean, next.log_std, generator_);
    const torch::Tensor features1 = q1_target_->Features(b.next_grid, b.next_scalars);
    const torch::Tensor features2 =
        config_.critics_share_encoder() ? features1 : q2_target_->Features(b.next_grid, b.next_scalars);
    const torch::Tensor q_next =
        torch::min(q1_target_->Value(features1, sample.action), q2_target_->Value(features2, sample.action));
    target = b.reward + config_.gamma * b.not_done * (q_next - alpha * sample.log_prob);
  }
  const torch::Tensor critic_loss = CriticLoss(b, target, &losses);
  critic_parameters_.ZeroGrad();
  critic_loss.backward();
  critic_optimizer_->step();

  // The actor loss reaches the critics only through the action: their state features are
  // constants here, so no gradient runs back through their encoders.
  torch::Tensor features1, features2, encoded;
  {
    torch::NoGradGuard no_grad;
    if (config_.critics_share_encoder()) {
      encoded = q1_->encoder()->forward(b.grid);
      features1 = features2 = torch::cat({encoded, ScalarInputs(b.scalars, config_.network)}, 1);
    } else {
      features1 = q1_->Features(b.grid, b.scalars);
      features2 = q2_->Features(b.grid, b.scalars);
    }
  }
  const GaussianOutput now =
      config_.actor_shares_encoder() ? actor_->FromFeatures(encoded, b.scalars) : actor_->forward(b.grid, b.scalars);
  const SquashedSample sample = SampleSquashed(now.mean, now.log_std, generator_);
  const torch::Tensor q_new = torch::min(q1_->Value(features1, sample.action), q2_->Value(features2, sample.action));
  const torch::Tensor actor_loss = (alpha * sample.log_prob - q_new).mean();
  actor_parameters_.ZeroGrad();
  actor_loss.backward();
  actor_optimizer_->step();

  {
    torch::NoGradGuard no_grad;  // Polyak average of all target parameters at once
    target_parameters_.values().mul_(1.0 - config_.tau).add_(critic_parameters_.values(), config_.tau);
  }
  FinishUpdate(critic_loss, actor_loss, sample.log_prob, &losses);
  return losses;
}

}  // namespace carrot::learn
