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
// Population mean and std from a running sum and sum of squares over `count` values.
MeanStd MeanStdFromSums(double sum, double squares, int count);

struct Summary {
  std::string planner;
  std::string suite;
  RewardVariant reward = RewardVariant::kNormalised;  // the variant the episodes were scored with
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
  MeanStd solve_us;                  // per MPC solve over the whole run (std over solves)
  int solves = 0;
  MeanStd plan_us;                   // per subgoal-planner call (policy inference, RRT replans), std over calls
  int plan_calls = 0;
  int solves_relaxed = 0;
  int solves_infeasible = 0;
  int fallback_steps = 0;            // full-body walkers: steps that recovered (EpisodeResult)
  int fallback_touchdowns = 0;       // and touchdowns on it (EpisodeResult): recovered touchdowns
  double recovered_touchdowns_per_episode = 0.0;  // fallback_touchdowns / episodes
  // The success the episodes would have under the LIP walker's rule (SPEC 7: a touchdown without
  // a usable footstep is a fall): successes with no recovered touchdown. Equal to success_rate
  // for the LIP walker, which never recovers one.
  int successes_lip_rule = 0;
  MeanStd success_rate_lip_rule;
  // Diagnostics (EpisodeDiagnostics): why one method scores more than another.
  // goal .. obstacle: per-step means over every step; total: the mean per-step reward without R_F
  // (w . terms); terminal: the mean R_F per episode.
  RewardTerms step_terms;
  MeanStd discounted_return;           // per episode, at EpisodeParams::discount
  double path_ratio = 0.0;             // mean of path length / straight line over successful episodes; 0 if none
  double mean_turn_rate_change = 0.0;  // mean |omega[t] - omega[t-1]| over consecutive steps, rad/s
  double mean_direction_change = 0.0;  // mean |phi_c[t] - phi_c[t-1]| over consecutive steps, rad
};

Summary Summarise(const std::vector<EpisodeResult>& episodes, const std::string& planner, const std::string& suite);

struct TimeRatioResult {
  double ratio = -1.0;  // mean of T_method / T_reference; negative when no pair was solved by both
  int pairs = 0;        // (scenario, trial) pairs solved by both
};
// Mean over the (scenario, trial) pairs that both solved of T_method / T_reference (SPEC 11).
TimeRatioResult TimeRatioOver(const std::vector<EpisodeResult>& method, const std::vector<EpisodeResult>& reference);
// The ratio alone (negative when no pair was solved by both).
double TimeRatio(const std::vector<EpisodeResult>& method, const std::vector<EpisodeResult>& reference);

}  // namespace carrot
