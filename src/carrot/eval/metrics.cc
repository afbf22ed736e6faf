#include "carrot/eval/metrics.h"

#include <cmath>
#include <algorithm>
#include <numeric>

namespace carrot {

MeanStd ComputeMeanStd(const std::vector<double>& values) {
  MeanStd result;
  if (values.empty()) return result;
  result.mean = std::accumulate(values.begin(), values.end(), 0.0) / values.size();
  double squares = 0.0;
  for (double v : values) squares += (v - result.mean) * (v - result.mean);
  result.std = std::sqrt(squares / values.size());
  return result;
}

MeanStd MeanStdFromSums(double sum, double squares, int count) {
  MeanStd result;
  if (count <= 0) return result;
  result.mean = sum / count;
  result.std = std::sqrt(std::max(0.0, squares / count - result.mean * result.mean));
  return result;
}

Summary Summarise(const std::vector<EpisodeResult>& episodes, const std::string& planner, const std::string& suite) {
  Summary summary;
  summary.planner = planner;
  summary.suite = suite;
  summary.episodes = static_cast<int>(episodes.size());
  std::map<int, std::vector<const EpisodeResult*>> by_trial;
  std::vector<double> rewards;
  double steps = 0.0, time = 0.0, success_time = 0.0, solve_sum = 0.0, solve_squares = 0.0;
  double plan_sum = 0.0, plan_squares = 0.0;
  RewardTerms term_sums;
  std::vector<double> discounted;
  double path_ratio_sum = 0.0, turn_changes = 0.0, direction_changes = 0.0;
  int steering_pairs = 0;
  for (const auto& e : episodes) {
    const EpisodeDiagnostics& d = e.diagnostics;
    AddTerms(d.term_sums, &term_sums);
    discounted.push_back(d.discounted_return);
    turn_changes += d.turn_rate_change_sum;
    direction_changes += d.direction_change_sum;
    steering_pairs += d.steering_changes;
    if (e.outcome == Outcome::kSuccess && d.straight_line > 0.0) path_ratio_sum += d.path_length / d.straight_line;
    by_trial[e.trial].push_back(&e);
    rewards.push_back(e.reward);
    steps += e.steps;
    time += e.time_s;
    switch (e.outcome) {
      case Outcome::kSuccess:
        ++summary.successes;
        summary.successes_lip_rule += e.fallback_touchdowns == 0;
        success_time += e.time_s;
        break;
      case Outcome::kCollision: ++summary.collisions; break;
      case Outcome::kFall: ++summary.falls; break;
      case Outcome::kTimeout: ++summary.timeouts; break;
      case Outcome::kRunning: break;
    }
    summary.solves += e.solves;
    summary.solves_relaxed += e.solves_relaxed;
    summary.solves_infeasible += e.solves_infeasible;
    summary.fallback_steps += e.fallback_steps;
    summary.fallback_touchdowns += e.fallback_touchdowns;
    solve_sum += e.solve_us_mean * e.solves;
    solve_squares += e.solve_us_squares;
    summary.plan_calls += e.plan_calls;
    plan_sum += e.plan_us_sum;
    plan_squares += e.plan_us_squares;
  }
  summary.trials = static_cast<int>(by_trial.size());
  std::vector<double> trial_success, trial_success_lip_rule, trial_reward;
  for (const auto& [trial, list] : by_trial) {
    double successes = 0.0, successes_lip_rule = 0.0, reward = 0.0;
    for (const auto* e : list) {
      successes += e->outcome == Outcome::kSuccess ? 1.0 : 0.0;
      successes_lip_rule += e->outcome == Outcome::kSuccess && e->fallback_touchdowns == 0 ? 1.0 : 0.0;
      reward += e->reward;
    }
    trial_success.push_back(successes / list.size());
    trial_success_lip_rule.push_back(successes_lip_rule / list.size());
    trial_reward.push_back(reward / list.size());
  }
  summary.success_rate = ComputeMeanStd(trial_success);
  summary.success_rate_lip_rule = ComputeMeanStd(trial_success_lip_rule);
  summary.accumulated_reward.mean = ComputeMeanStd(rewards).mean;
  summary.accumulated_reward.std = ComputeMeanStd(trial_reward).std;
  summary.reward_episode_std = ComputeMeanStd(rewards).std;
  if (!episodes.empty()) {
    summary.recovered_touchdowns_per_episode = static_cast<double>(summary.fallback_touchdowns) / episodes.size();
    summary.mean_steps = steps / episodes.size();
    summary.mean_time_s = time / episodes.size();
  }
  if (summary.successes) {
    summary.mean_success_time_s = success_time / summary.successes;
    summary.path_ratio = path_ratio_sum / summary.successes;
  }
  if (steps > 0.0) {
    RewardTerms& t = summary.step_terms;
    t.goal = term_sums.goal / steps;
    t.heading = term_sums.heading / steps;
    t.action = term_sums.action / steps;
    t.velocity = term_sums.velocity / steps;
    t.obstacle = term_sums.obstacle / steps;
    t.total = (term_sums.total - term_sums.terminal) / steps;
    t.terminal = term_sums.terminal / episodes.size();
  }
  summary.discounted_return = ComputeMeanStd(discounted);
  if (steering_pairs) {
    summary.mean_turn_rate_change = turn_changes / steering_pairs;
    summary.mean_direction_change = direction_changes / steering_pairs;
  }
  summary.solve_us = MeanStdFromSums(solve_sum, solve_squares, summary.solves);
  summary.plan_us = MeanStdFromSums(plan_sum, plan_squares, summary.plan_calls);
  return summary;
}

TimeRatioResult TimeRatioOver(const std::vector<EpisodeResult>& method, const std::vector<EpisodeResult>& reference) {
  std::map<std::pair<std::string, int>, double> reference_time;
  for (const auto& e : reference)
    if (e.outcome == Outcome::kSuccess) reference_time[{e.scenario, e.trial}] = e.time_s;
  double sum = 0.0;
  int count = 0;
  for (const auto& e : method) {
    if (e.outcome != Outcome::kSuccess) continue;
    const auto it = reference_time.find({e.scenario, e.trial});
    if (it == reference_time.end() || it->second <= 0.0) continue;
    sum += e.time_s / it->second;
    ++count;
  }
  TimeRatioResult result;
  result.pairs = count;
  if (count) result.ratio = sum / count;
  return result;
}

double TimeRatio(const std::vector<EpisodeResult>& method, const std::vector<EpisodeResult>& reference) {
  return TimeRatioOver(method, reference).ratio;
}

}  // namespace carrot
