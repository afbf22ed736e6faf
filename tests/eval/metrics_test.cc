#include "carrot/eval/metrics.h"

#include <gtest/gtest.h>

#include "test_episodes.h"

#include <cmath>

namespace carrot {
namespace {

using testing_episodes::Episode;

TEST(Metrics, SuccessRateAndStdOverTrials) {
  // Trial 0: 2 of 2 solved; trial 1: 1 of 2 -> rates 1.0 and 0.5: mean 0.75, population std 0.25.
  const std::vector<EpisodeResult> episodes = {
      Episode("a", 0, Outcome::kSuccess, 10, 100), Episode("b", 0, Outcome::kSuccess, 20, 80),
      Episode("a", 1, Outcome::kSuccess, 12, 90), Episode("b", 1, Outcome::kCollision, 5, -70)};
  const Summary s = Summarise(episodes, "x", "suite");
  EXPECT_EQ(s.trials, 2);
  EXPECT_NEAR(s.success_rate.mean, 0.75, 1e-12);
  EXPECT_NEAR(s.success_rate.std, 0.25, 1e-12);
  EXPECT_NEAR(s.accumulated_reward.mean, 50.0, 1e-12);
  EXPECT_NEAR(s.accumulated_reward.std, 40.0, 1e-12);  // trial means 90 and 10
  EXPECT_EQ(s.collisions, 1);
  EXPECT_EQ(s.falls, 0);
  EXPECT_EQ(s.timeouts, 0);
  EXPECT_NEAR(s.mean_success_time_s, 14.0, 1e-12);
}

// A full-body episode that succeeded only by landing on the last usable plan would have fallen
// under the LIP walker's rule (SPEC 7).
TEST(Metrics, SuccessUnderTheLipRuleLeavesOutRecoveredTouchdowns) {
  std::vector<EpisodeResult> episodes = {
      Episode("a", 0, Outcome::kSuccess, 10, 100), Episode("b", 0, Outcome::kSuccess, 20, 80),
      Episode("a", 1, Outcome::kSuccess, 12, 90), Episode("b", 1, Outcome::kFall, 5, -70)};
  episodes[1].fallback_touchdowns = 2;  // trial 0: 2 successes, one of them recovered
  episodes[3].fallback_touchdowns = 1;  // a fall with one recovered touchdown before it
  episodes[2].fallback_steps = 3;       // steps that recovered but landed on a fresh footstep: no fall
  const Summary s = Summarise(episodes, "x", "suite");
  EXPECT_NEAR(s.success_rate.mean, 0.75, 1e-12);
  EXPECT_EQ(s.successes_lip_rule, 2);
  EXPECT_NEAR(s.success_rate_lip_rule.mean, 0.5, 1e-12);  // trials: 1 of 2, 1 of 2
  EXPECT_NEAR(s.success_rate_lip_rule.std, 0.0, 1e-12);
  EXPECT_EQ(s.fallback_touchdowns, 3);
  EXPECT_NEAR(s.recovered_touchdowns_per_episode, 0.75, 1e-12);
  // Without recoveries (the LIP walker) the two rates agree.
  for (auto& e : episodes) e.fallback_touchdowns = 0;
  const Summary lip = Summarise(episodes, "x", "suite");
  EXPECT_NEAR(lip.success_rate_lip_rule.mean, lip.success_rate.mean, 1e-12);
}

TEST(Metrics, TimeRatioOnlyOverJointlySolvedScenarios) {
  const std::vector<EpisodeResult> method = {Episode("a", 0, Outcome::kSuccess, 12, 0),
                                             Episode("b", 0, Outcome::kSuccess, 30, 0),
                                             Episode("c", 0, Outcome::kTimeout, 60, 0)};
  const std::vector<EpisodeResult> reference = {Episode("a", 0, Outcome::kSuccess, 10, 0),
                                                Episode("b", 0, Outcome::kFall, 3, 0),
                                                Episode("c", 0, Outcome::kSuccess, 20, 0)};
  EXPECT_NEAR(TimeRatio(method, reference), 1.2, 1e-12);  // only "a" counts
  EXPECT_LT(TimeRatio({Episode("b", 0, Outcome::kSuccess, 1, 0)}, reference), 0.0);
}

TEST(Metrics, TimeRatioCountsPairsPerTrial) {
  // Scenario "a" solved by both in trial 0 (ratio 2) and trial 1 (ratio 1); trial 2 only by the method.
  const std::vector<EpisodeResult> method = {Episode("a", 0, Outcome::kSuccess, 20, 0),
                                             Episode("a", 1, Outcome::kSuccess, 10, 0),
                                             Episode("a", 2, Outcome::kSuccess, 10, 0)};
  const std::vector<EpisodeResult> reference = {Episode("a", 0, Outcome::kSuccess, 10, 0),
                                                Episode("a", 1, Outcome::kSuccess, 10, 0),
                                                Episode("a", 2, Outcome::kTimeout, 60, 0)};
  const TimeRatioResult ratio = TimeRatioOver(method, reference);
  EXPECT_EQ(ratio.pairs, 2);
  EXPECT_NEAR(ratio.ratio, 1.5, 1e-12);
  EXPECT_EQ(TimeRatioOver({}, reference).pairs, 0);
  EXPECT_LT(TimeRatioOver({}, reference).ratio, 0.0);
}

TEST(Metrics, RewardAggregatesOverEpisodesAndSpreadsOverTrials) {
  // Three trials of one scenario and one of another: the mean is over all episodes, the std over
  // the trials' means, the episode std over episodes.
  const std::vector<EpisodeResult> episodes = {
      Episode("a", 0, Outcome::kSuccess, 10, 120), Episode("b", 0, Outcome::kTimeout, 60, 20),
      Episode("a", 1, Outcome::kSuccess, 10, 110), Episode("b", 1, Outcome::kSuccess, 30, 90),
      Episode("a", 2, Outcome::kFall, 4, -60), Episode("b", 2, Outcome::kSuccess, 30, 100)};
  const Summary s = Summarise(episodes, "x", "suite");
  EXPECT_EQ(s.episodes, 6);
  EXPECT_EQ(s.trials, 3);
  EXPECT_NEAR(s.accumulated_reward.mean, 380.0 / 6.0, 1e-12);
  // Trial means 70, 100, 20: mean 63.33, population std sqrt(((6.67)^2 + (36.67)^2 + (43.33)^2) / 3).
  const double m = 190.0 / 3.0;
  EXPECT_NEAR(s.accumulated_reward.std, std::sqrt(((70 - m) * (70 - m) + (100 - m) * (100 - m) + (20 - m) * (20 - m)) / 3), 1e-9);
  EXPECT_NEAR(s.success_rate.mean, 4.0 / 6.0, 1e-12);
  EXPECT_NEAR(s.success_rate.std, std::sqrt(1.0 / 18.0), 1e-9);  // trial rates 0.5, 1, 0.5
  EXPECT_EQ(s.timeouts, 1);
  EXPECT_EQ(s.falls, 1);
  EXPECT_NEAR(s.mean_steps, (25 + 150 + 25 + 75 + 10 + 75) / 6.0, 1e-12);
}

TEST(Metrics, PerCallTimingFromEpisodeSums) {
  // Two episodes: solves {1, 3} us and {5} us; planner calls {2, 2} and {8} us.
  EpisodeResult a = Episode("a", 0, Outcome::kSuccess, 1, 0), b = Episode("b", 0, Outcome::kSuccess, 1, 0);
  a.solves = 2;
  a.solve_us_mean = 2.0;
  a.solve_us_squares = 1 + 9;
  b.solves = 1;
  b.solve_us_mean = 5.0;
  b.solve_us_squares = 25;
  a.plan_calls = 2;
  a.plan_us_sum = 4;
  a.plan_us_squares = 8;
  b.plan_calls = 1;
  b.plan_us_sum = 8;
  b.plan_us_squares = 64;
  const Summary s = Summarise({a, b}, "x", "suite");
  EXPECT_EQ(s.solves, 3);
  EXPECT_NEAR(s.solve_us.mean, 3.0, 1e-12);
  EXPECT_NEAR(s.solve_us.std, std::sqrt(8.0 / 3.0), 1e-12);  // values 1, 3, 5
  EXPECT_EQ(s.plan_calls, 3);
  EXPECT_NEAR(s.plan_us.mean, 4.0, 1e-12);
  EXPECT_NEAR(s.plan_us.std, std::sqrt(8.0), 1e-12);  // values 2, 2, 8
}

TEST(Metrics, DiagnosticsPerStepPerEpisodeAndOverSuccesses) {
  EpisodeResult a = Episode("a", 0, Outcome::kSuccess, 4.0, 100.0);  // 10 steps
  EpisodeResult b = Episode("b", 0, Outcome::kTimeout, 12.0, -40.0);  // 30 steps
  a.diagnostics.term_sums = {8.0, 9.0, 7.0, 6.0, 5.0, 95.0, 100.0};  // goal, heading, action, velocity, obstacle, R_F, total
  b.diagnostics.term_sums = {12.0, 21.0, 13.0, 14.0, 15.0, -70.0, -40.0};
  a.diagnostics.discounted_return = 90.0;
  b.diagnostics.discounted_return = -30.0;
  a.diagnostics.path_length = 6.0;
  a.diagnostics.straight_line = 4.0;
  b.diagnostics.path_length = 20.0;  // a time-out: not in the path ratio
  b.diagnostics.straight_line = 4.0;
  a.diagnostics.turn_rate_change_sum = 0.9;
  a.diagnostics.direction_change_sum = 1.8;
  a.diagnostics.steering_changes = 9;
  b.diagnostics.turn_rate_change_sum = 2.0;
  b.diagnostics.direction_change_sum = 0.2;
  b.diagnostics.steering_changes = 29;
  const Summary s = Summarise({a, b}, "m", "s");
  EXPECT_NEAR(s.step_terms.goal, 20.0 / 40.0, 1e-12);
  EXPECT_NEAR(s.step_terms.heading, 30.0 / 40.0, 1e-12);
  EXPECT_NEAR(s.step_terms.obstacle, 20.0 / 40.0, 1e-12);
  EXPECT_NEAR(s.step_terms.total, (100.0 - 95.0 - 40.0 + 70.0) / 40.0, 1e-12);  // without R_F
  EXPECT_NEAR(s.step_terms.terminal, 25.0 / 2.0, 1e-12);                        // R_F per episode
  EXPECT_NEAR(s.discounted_return.mean, 30.0, 1e-12);
  EXPECT_NEAR(s.discounted_return.std, 60.0, 1e-12);
  EXPECT_NEAR(s.path_ratio, 1.5, 1e-12);
  EXPECT_NEAR(s.mean_turn_rate_change, 2.9 / 38.0, 1e-12);
  EXPECT_NEAR(s.mean_direction_change, 2.0 / 38.0, 1e-12);
}

TEST(Metrics, MeanStd) {
  const MeanStd ms = ComputeMeanStd({1.0, 2.0, 3.0, 4.0});
  EXPECT_NEAR(ms.mean, 2.5, 1e-12);
  EXPECT_NEAR(ms.std, std::sqrt(1.25), 1e-12);
  EXPECT_EQ(ComputeMeanStd({}).mean, 0.0);
}

}  // namespace
}  // namespace carrot
