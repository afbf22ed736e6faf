#include "carrot/eval/metrics.h"

#include <gtest/gtest.h>

namespace carrot {
namespace {

EpisodeResult Episode(const std::string& scenario, int trial, Outcome outcome, double time, double reward) {
  EpisodeResult e;
  e.scenario = scenario;
  e.trial = trial;
  e.outcome = outcome;
  e.time_s = time;
  e.reward = reward;
  e.steps = static_cast<int>(time / 0.4);
  return e;
}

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

TEST(Metrics, MeanStd) {
  const MeanStd ms = ComputeMeanStd({1.0, 2.0, 3.0, 4.0});
  EXPECT_NEAR(ms.mean, 2.5, 1e-12);
  EXPECT_NEAR(ms.std, std::sqrt(1.25), 1e-12);
  EXPECT_EQ(ComputeMeanStd({}).mean, 0.0);
}

}  // namespace
}  // namespace carrot
