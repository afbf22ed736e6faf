#pragma once
// The tanh-squashed Gaussian policy distribution (SPEC 8, 10). Actions live in [-1, 1]^2 and are
// scaled affinely to (d_c, phi_c) in [0, 3] m x [-pi/4, pi/4] rad; log-probabilities are of the
// normalised action (the constant Jacobian of the affine scaling is left out, so the target
// entropy -0.5 refers to the normalised action).
#include <torch/torch.h>

#include "carrot/rl/reward.h"

namespace carrot::learn {

struct SquashedSample {
  torch::Tensor action;    // [B, 2] in (-1, 1)
  torch::Tensor log_prob;  // [B, 1]
};

// Reparameterised sample a = tanh(mean + std * eps), eps ~ N(0, I) drawn from `generator`.
SquashedSample SampleSquashed(const torch::Tensor& mean, const torch::Tensor& log_std, at::Generator generator);

// log pi(tanh(u)) for pre-tanh values u: sum_i [log N(u_i; mean_i, std_i) - log(1 - tanh(u_i)^2)],
// with the numerically stable log(1 - tanh(u)^2) = 2 (log 2 - u - softplus(-2u)).
torch::Tensor SquashedLogProb(const torch::Tensor& mean, const torch::Tensor& log_std, const torch::Tensor& pre_tanh);

// [-1, 1]^2 <-> (d_c, phi_c).
SubgoalAction ActionFromNormalised(float d, float phi, const RewardParams& bounds = {});

}  // namespace carrot::learn
