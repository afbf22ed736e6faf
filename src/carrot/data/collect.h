#pragma once
// `carrot collect`: runs the RRT-LMPC expert over a suite and records its transitions (SPEC 9).
#include <functional>
#include <string>
#include <vector>

#include "carrot/data/demonstrations.h"
#include "carrot/lip/lip_model.h"
#include "carrot/mpc/lmpc.h"
#include "carrot/planners/rrt_expert.h"

namespace carrot {

struct CollectOptions {
  int transitions = 10000;    // exactly this many; the episode in progress at the end is cut
  uint64_t seed = 1;          // episode e runs scenario e mod |suite| with seed MixSeed(seed, e)
  std::string suite_name = "train";
  RrtParams rrt;              // the expert (its subgoal settings follow lmpc and lip)
  LmpcParams lmpc;
  LipParams lip;              // the LIP walker's model (no disturbances)
  EpisodeParams episode;
  RewardParams reward;
  // Perturbed demonstrations (docs/dataset.md, "Perturbed demonstrations"). Every perturbed action
  // is walked and recorded, so each row stays a real transition, and the expert plans from
  // wherever the perturbation took the robot. Both draw from a stream seeded by the episode seed.
  // action_noise: the std of a Gaussian noise added to each expert action (DART-style), as a share
  // of each action's half range (d_c: 1.5 m, phi_c: pi/4 rad), clipped to the bounds.
  double action_noise = 0.0;
  // greedy_chance: at each step outside a segment, the chance that a goal-direct segment begins:
  // for greedy_steps steps the action points straight at the goal (the goal-direct LMPC's
  // subgoal), which ends pressed against any obstacle in the way; the expert then takes over.
  double greedy_chance = 0.0;
  int greedy_steps = 20;
  // Guided demonstrations, for a guided (observation version 4) SAC+demo: a guide with this view
  // (local, memory or seen; empty: none) plans at every step start as in a guided training
  // (NavigationEnv::SetGuide), its action fills the observation's guide scalars, and the expert's
  // action is recorded as the correction of the guide's that walks it (GuideCorrection, over
  // guide_correction of the half range). A correction the range cannot reach is clipped, and the
  // clipped one is walked and recorded, so each row stays a real transition.
  std::string guide_view;
  double guide_correction = 1.0;
};

struct CollectStats {
  int episodes = 0;           // started
  int complete_episodes = 0;  // ended by the env (not by the cut)
  int successes = 0;          // among complete episodes
  int collisions = 0;
  int falls = 0;
  int timeouts = 0;
  int terminal_transitions = 0;
  int timeout_transitions = 0;  // time-outs plus the cut
  int greedy_transitions = 0;   // walked in a goal-direct segment (CollectOptions::greedy_chance)
  int clipped_corrections = 0;  // guided: expert actions the correction range could not reach
  double seconds = 0.0;
  double success_rate() const { return complete_episodes ? static_cast<double>(successes) / complete_episodes : 0.0; }
};

using CollectProgress = std::function<void(const CollectStats&, int transitions)>;

// Collects the dataset in episode order (single-threaded, so the file is the same on every
// machine); provenance attributes are filled in.
StatusOr<DemoDataset> CollectDemonstrations(const std::vector<Scenario>& suite, const CollectOptions& options,
                                            CollectStats* stats, const CollectProgress& progress = nullptr);

}  // namespace carrot
