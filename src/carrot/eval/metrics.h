#pragma once
// Metrics of SPEC 11 over a list of episodes.
#include <map>
#include <string>
#include <vector>

#include "carrot/sim/episode.h"

namespace carrot {

struct MeanStd {
  double mean = 0.0;
  double std = 0.0;  // population std (over trials for the rates)
};
MeanStd ComputeMeanStd(const std::vector<double>& values);

struct Summary {
  std::string planner;
  std::string suite;
  int trials = 0;
  int episodes = 0;
  MeanStd success_rate;        // fraction 0..1, mean and std over trials
  MeanStd accumulated_reward;  // mean over episodes; std over the trials' means
  double reward_episode_std = 0.0;
  int successes = 0;
  int collisions = 0;
  int falls = 0;
  int timeouts = 0;
  double mean_steps = 0.0;
  double mean_time_s = 0.0;          // all episodes
  double mean_success_time_s = 0.0;  // successful episodes only
  MeanStd solve_us;                  // per MPC solve over the whole run
  int solves = 0;
  int solves_relaxed = 0;
  int solves_infeasible = 0;
};

Summary Summarise(const std::vector<EpisodeResult>& episodes, const std::string& planner, const std::string& suite);

// Mean over scenarios solved by both (in every trial pair that both solved) of T_method / T_reference.
// Returns a negative value when no scenario was solved by both.
double TimeRatio(const std::vector<EpisodeResult>& method, const std::vector<EpisodeResult>& reference);

}  // namespace carrot
