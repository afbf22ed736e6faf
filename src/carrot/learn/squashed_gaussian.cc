#include "carrot/learn/squashed_gaussian.h"

#include <cmath>

namespace carrot::learn {

torch::Tensor SquashedLogProb(const torch::Tensor& mean, const torch::Tensor& log_std, const torch::Tensor& pre_tanh) {
  const double half_log_two_pi = 0.5 * std::log(2.0 * M_PI);
  const torch::Tensor z = (pre_tanh - mean) * torch::exp(-log_std);
  const torch::Tensor gaussian = -0.5 * z.pow(2) - log_std - half_log_two_pi;
  const torch::Tensor log_jacobian = 2.0 * (std::log(2.0) - pre_tanh - torch::softplus(-2.0 * pre_tanh));
  return (gaussian - log_jacobian).sum(1, /*keepdim=*/true);
}

SquashedSample SampleSquashed(const torch::Tensor& mean, const torch::Tensor& log_std, at::Generator generator) {
  const torch::Tensor eps = torch::randn(mean.sizes(), generator, mean.options());
  const torch::Tensor u = mean + torch::exp(log_std) * eps;
  return {torch::tanh(u), SquashedLogProb(mean, log_std, u)};
}

SubgoalAction ActionFromNormalised(float d, float phi, const RewardParams& bounds) {
  SubgoalAction action;
  action.distance = 0.5 * (static_cast<double>(d) + 1.0) * bounds.max_subgoal_distance;
  action.direction = static_cast<double>(phi) * bounds.max_subgoal_direction;
  return action;
}

}  // namespace carrot::learn
