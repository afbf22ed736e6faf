#pragma once
// Plain hyper-parameter structs of the learning module (no LibTorch here).
#include <array>
#include <string>

namespace carrot::learn {

// Network widths (SPEC 10 gives the layer structure, the widths are ours; see networks.h).
struct NetworkConfig {
  // The largest widths carrot trains (carrot train --channels, --features, --hidden) and loads
  // from a policy file (larger ones are refused as corrupt): well above every trained network
  // (channels 4-16, widths 64-128), well below what would exhaust memory building the actor.
  static constexpr int kMaxChannels = 64;
  static constexpr int kMaxWidth = 1024;
  std::array<int, 3> channels = {4, 8, 8};    // conv output channels
  int first_stride = 2;                       // stride of the first conv
  int encoder_hidden = 64;                    // first FC of the encoder (then `features`)
  int features = 64;                          // encoder output
  std::array<int, 3> hidden = {128, 128, 64}; // head FC widths (the fourth layer is the output)
  double log_std_min = -5.0;
  double log_std_max = 2.0;
  // Scalar inputs: the observation version's count (sim/navigation_env.h): 14 for version 2
  // (adds omega and the last command; the default), 17 for version 3 (adds the progress memory
  // and the steps walked), 19 for version 4 (adds a guide's action, which the policy corrects),
  // 11 for version 1 (policies trained before version 2).
  int scalar_inputs = 14;
  // Observation version 4 only: the share of the half action range (1.5 m, pi/4) that the
  // policy's correction of its guide's action spans (GuidedAction); 1 lets it command any action.
  double guide_correction = 1.0;
  // Observation version 4 only: what the guide knows of the map, "local" (the policy's window now),
  // "memory" (every obstacle the window has shown this episode, whole) or "seen" (what the window
  // has shown of each); GuideRrtParams.
  std::string guide_view = "local";

  std::string ToJson() const;
  bool operator==(const NetworkConfig& other) const = default;
};

struct SacConfig {
  double gamma = 0.99;            // SPEC 10
  double actor_lr = 5e-4;         // SPEC 10
  double critic_lr = 1e-3;        // SPEC 10
  double alpha_lr = 5e-4;         // ours (the actor's rate)
  double tau = 0.005;             // target smoothing, ours (the common SAC default)
  double target_entropy = -0.5;   // SPEC 10, of the normalised 2-D action
  double initial_alpha = 0.1;     // ours
  // Upper bound of the learned temperature; 0: unbounded (SAC as published). The committed CQL
  // run without a bound drove alpha from 0.1 to 836 and its critics to -11 500 (docs/training.md),
  // so --algo cql bounds it at its initial 0.1 (ours).
  double max_alpha = 0.0;
  // Conservative Q-learning (CQL(H), Kumar et al. 2020) on top of SAC: 0 is plain SAC. The
  // critics also minimise cql_weight * (T logsumexp(Q(s, a~mu) / T) - Q(s, a_data)), with
  // cql_samples actions each from the uniform, pi(.|s) and pi(.|s') proposals.
  double cql_weight = 0.0;        // ours: 5 for --algo cql (a common choice for continuous control)
  int cql_samples = 10;           // per proposal (ours, as in the CQL paper)
  double cql_temperature = 1.0;
  // How an update is computed (docs/training.md, "Update speed"): "fast" (FastSacAgent) or
  // "reference" (SacAgent, the update as first written). Both optimise the same losses.
  std::string update = "fast";
  // Grid encoders: "separate" (one per network, as SPEC 10 draws them), "critics" (both critics
  // on one encoder, the actor on its own) or "shared" (one encoder: the critics train it, the
  // actor's head reads its detached features, as in SAC-AE and DrQ). Fast update only, unless
  // separate.
  std::string encoder = "separate";
  bool critics_share_encoder() const { return encoder != "separate"; }
  bool actor_shares_encoder() const { return encoder == "shared"; }
  NetworkConfig network;

  std::string ToJson() const;
};

// PPO (SPEC 10 baseline): clipped surrogate, GAE, the same network structure, rollouts from a
// batch of envs. Values are ours (common PPO defaults) unless noted.
struct PpoConfig {
  double gamma = 0.99;              // as SAC (SPEC 10)
  double gae_lambda = 0.95;
  double clip = 0.2;                // epsilon of the clipped ratio
  double learning_rate = 3e-4;      // Adam, actor and value together
  int envs = 8;                     // envs of the rollout batch
  int rollout_steps = 2048;         // transitions per update (whole episodes: at least this many)
  int epochs = 10;                  // passes over a rollout
  int minibatch = 256;
  double value_coefficient = 0.5;
  double entropy_coefficient = 1e-3;  // on the pre-tanh Gaussian's entropy
  double max_grad_norm = 0.5;       // per network (actor and value clipped separately)
  // Stop a rollout's epochs at the first minibatch whose approximate KL divergence from the
  // rollout's policy passes 1.5 x this, before its step (0: every epoch runs). Ours: without it
  // PPO's updates grew to a KL of 0.04-1.6 and its success collapsed (docs/training.md, PPO).
  double target_kl = 0.02;
  // What that stop ends: "all" (the rollout's updates, value network's too) or "policy" (the
  // value network goes on through the remaining epochs alone, docs/training.md, "A guided PPO").
  std::string kl_stop = "all";
  NetworkConfig network;

  std::string ToJson() const;
};

}  // namespace carrot::learn
