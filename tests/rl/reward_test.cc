#include "carrot/rl/reward.h"

#include <gtest/gtest.h>

#include <cmath>

namespace carrot {
namespace {

const RewardParams kParams;

TEST(Reward, GoalProximity) {
  EXPECT_NEAR(GoalProximityReward(5.0, 4.9, kParams), 0.3 + 2.33 * 0.1, 1e-12);
  EXPECT_NEAR(GoalProximityReward(5.0, 5.0, kParams), 0.3, 1e-12);  // b_g when the distance holds
  EXPECT_EQ(GoalProximityReward(5.0, 5.01, kParams), 0.0);          // moving away
  EXPECT_EQ(GoalProximityReward(5.0, 4.5, kParams), 1.0);           // clipped to 1
}

TEST(Reward, Heading) {
  EXPECT_NEAR(HeadingReward(0.0, kParams), 1.0, 1e-12);
  EXPECT_NEAR(HeadingReward(0.3, kParams), 1.0 - 1.39 * 0.027, 1e-12);
  EXPECT_NEAR(HeadingReward(-0.3, kParams), 1.0 - 1.39 * 0.027, 1e-12);
  EXPECT_NEAR(HeadingReward(kPi / 6, kParams), 1.0 - 1.39 * std::pow(kPi / 6, 3), 1e-12);  // 0.8006
  EXPECT_EQ(HeadingReward(kPi / 6 + 1e-3, kParams), 0.0);
  EXPECT_NEAR(HeadingReward(2 * kPi + 0.3, kParams), HeadingReward(0.3, kParams), 1e-12);  // wrapped
}

TEST(Reward, Action) {
  // Straight, full-distance subgoal held constant: r_p = (1 - 0 + 1) / 2 = 1, r_s = 1.
  EXPECT_NEAR(ActionReward({3.0, 0.0}, {3.0, 0.0}, kParams), 1.0, 1e-12);
  // d_c = 1.5, phi_c = pi/8, unchanged: r_p = (0.5 - 0.5 + 1) / 2 = 0.5; r = 0.5 * 0.5 + 0.5 * 1 = 0.75.
  EXPECT_NEAR(ActionReward({1.5, kPi / 8}, {1.5, kPi / 8}, kParams), 0.75, 1e-12);
  // From (0, -pi/4) to (3, pi/4): normalised change (2, 2), r_s = 1 - 2/2 = 0; r_p = (1 - 1 + 1)/2 = 0.5.
  EXPECT_NEAR(ActionReward({3.0, kPi / 4}, {0.0, -kPi / 4}, kParams), 0.25, 1e-12);
  // Smoothness only: d from 3 to 1.5 is a normalised change of 1 on one component: r_s = 1 - 0.5 * 0.5.
  EXPECT_NEAR(ActionReward({3.0, 0.0}, {1.5, 0.0}, kParams), 0.5 * 1.0 + 0.5 * 0.75, 1e-12);
}

TEST(Reward, Velocity) {
  EXPECT_NEAR(VelocityReward(0.5, 0.2, kParams), 0.7 * 0.5 + 0.3, 1e-12);
  EXPECT_NEAR(VelocityReward(0.7, 0.0, kParams), 0.7 / (1 + std::exp(-15 * 0.2)) + 0.3, 1e-12);
  EXPECT_NEAR(VelocityReward(0.5, 0.5, kParams), 0.35, 1e-12);  // lateral part lost
  EXPECT_NEAR(VelocityReward(0.5, -0.4, kParams), 0.65, 1e-12);
  EXPECT_GE(VelocityReward(-1.0, 1.0, kParams), 0.0);
  EXPECT_LE(VelocityReward(5.0, 0.0, kParams), 1.0);
}

TEST(Reward, ObstacleBarrier) {
  const Eigen::Vector2d normal(1.0, 0.0), boundary(0.0, 0.0);
  // Clearance 1.25 m beyond r_robot = 0.25: h = 1.0 / 2.0 = 0.5.
  EXPECT_NEAR(NormalisedBarrier(normal, boundary, {1.25, 3.0}, kParams), 0.5, 1e-12);
  EXPECT_EQ(NormalisedBarrier(normal, boundary, {0.1, 0.0}, kParams), 0.0);
  EXPECT_EQ(NormalisedBarrier(normal, boundary, {9.0, 0.0}, kParams), 1.0);
  // Holding the distance: (h - 0.6 h) / 0.4 = h.
  EXPECT_NEAR(ObstacleReward(0.5, 0.5, kParams), 0.5, 1e-12);
  // Closing in: h from 0.5 to 0.3 gives (0.3 - 0.3) / 0.4 = 0.
  EXPECT_NEAR(ObstacleReward(0.3, 0.5, kParams), 0.0, 1e-12);
  // Backing off: clipped to 1.
  EXPECT_EQ(ObstacleReward(0.9, 0.2, kParams), 1.0);
  EXPECT_NEAR(ObstacleReward(0.2, 0.1, kParams), (0.2 - 0.06) / 0.4, 1e-12);
}

TEST(Reward, Terminal) {
  EXPECT_NEAR(TerminalReward(Outcome::kSuccess, 50, kParams), 60 * std::exp(-0.4 * 50 / 150.0) + 40, 1e-12);
  EXPECT_NEAR(TerminalReward(Outcome::kSuccess, 0, kParams), 100.0, 1e-12);
  EXPECT_EQ(TerminalReward(Outcome::kCollision, 10, kParams), -80.0);
  EXPECT_EQ(TerminalReward(Outcome::kFall, 10, kParams), -80.0);
  EXPECT_EQ(TerminalReward(Outcome::kTimeout, 150, kParams), -70.0);
  EXPECT_EQ(TerminalReward(Outcome::kRunning, 3, kParams), 0.0);
}

TEST(Reward, WeightedTotalOnAConstructedStep) {
  RewardInput input;
  input.previous_position = {0.0, 0.0};
  input.position = {0.2, 0.0};
  input.velocity = {0.5, 0.1};
  input.heading = 0.0;
  input.goal = {5.0, 0.0};
  input.action = {3.0, 0.0};
  input.previous_action = {3.0, 0.0};
  input.steps = 1;
  const std::vector<Obstacle> none;
  const RewardTerms terms = ComputeReward(input, none, kParams);
  EXPECT_NEAR(terms.goal, 0.3 + 2.33 * 0.2, 1e-12);
  EXPECT_NEAR(terms.heading, 1.0, 1e-12);
  EXPECT_NEAR(terms.action, 1.0, 1e-12);
  EXPECT_NEAR(terms.velocity, 0.65, 1e-12);
  EXPECT_NEAR(terms.obstacle, 1.0, 1e-12);  // no obstacle: h = 1 at both times
  EXPECT_NEAR(terms.total, 0.2 * 0.766 + 0.1 + 0.25 + 0.2 * 0.65 + 0.25, 1e-12);

  // An obstacle ahead: the half-plane of the closest obstacle to the previous position.
  const std::vector<Obstacle> wall = {Obstacle::MakeCircle({{2.0, 0.0}, 0.5}).value()};
  const RewardTerms near_wall = ComputeReward(input, wall, kParams);
  const double h_prev = (1.5 - 0.25) / 2.0, h_now = (1.3 - 0.25) / 2.0;
  EXPECT_NEAR(near_wall.obstacle, (h_now - 0.6 * h_prev) / 0.4, 1e-12);
}

TEST(Reward, EveryTermStaysInUnitInterval) {
  for (double a = -2.0; a <= 2.0; a += 0.37) {
    for (double b = -2.0; b <= 2.0; b += 0.41) {
      const double terms[] = {GoalProximityReward(5.0, 5.0 - a, kParams), HeadingReward(a, kParams),
                              ActionReward({1.5 + a, b}, {1.5 - b, a}, kParams), VelocityReward(a, b, kParams),
                              ObstacleReward(std::clamp(a, 0.0, 1.0), std::clamp(b, 0.0, 1.0), kParams)};
      for (double t : terms) {
        EXPECT_GE(t, 0.0);
        EXPECT_LE(t, 1.0);
      }
    }
  }
}

TEST(Reward, VariantsAreNamed) {
  EXPECT_EQ(ParseRewardVariant("normalised"), RewardVariant::kNormalised);
  EXPECT_EQ(ParseRewardVariant("paper-literal"), RewardVariant::kPaperLiteral);
  EXPECT_FALSE(ParseRewardVariant("literal").has_value());
  EXPECT_EQ(ParseRewardVariant("near-barrier"), RewardVariant::kNearBarrier);
  EXPECT_EQ(RewardVariantNames(), (std::vector<std::string>{"normalised", "paper-literal", "near-barrier"}));
  EXPECT_EQ(RewardVariantList(), "normalised, paper-literal, near-barrier");
  EXPECT_EQ(kParams.variant, RewardVariant::kNormalised);
}

TEST(Reward, PaperLiteralKeepsEachFormulaAsWritten) {
  RewardParams literal;
  literal.variant = RewardVariant::kPaperLiteral;
  // r_g unclipped: 0.5 m of progress earns 0.3 + 2.33 * 0.5, where the default clips it to 1.
  EXPECT_NEAR(GoalProximityReward(5.0, 4.5, literal), 0.3 + 2.33 * 0.5, 1e-12);
  EXPECT_EQ(GoalProximityReward(5.0, 5.01, literal), 0.0);
  // r_p = d_c/3 - |phi_c|/(pi/4) with no +1/2 mapping: d_c = 1.5, phi_c = pi/8 gives 0; unchanged r_s = 1.
  EXPECT_NEAR(ActionReward({1.5, kPi / 8}, {1.5, kPi / 8}, literal), 0.5 * 0.0 + 0.5 * 1.0, 1e-12);
  // A short, sharp subgoal: r_p = 0 - 1 = -1 (the default's floor is 0).
  EXPECT_NEAR(ActionReward({0.0, -kPi / 4}, {0.0, -kPi / 4}, literal), 0.5 * -1.0 + 0.5, 1e-12);
  // r_s = 1 - ||(3/3, (pi/2)/(pi/4))||_2 = 1 - sqrt(5); r_p = 1 - 1 = 0.
  EXPECT_NEAR(ActionReward({3.0, kPi / 4}, {0.0, -kPi / 4}, literal), 0.5 * (1.0 - std::sqrt(5.0)), 1e-12);
  // r_o = h[t] - 0.6 h[t-1]: holding earns zeta h, closing in goes negative, no clip at 1.
  EXPECT_NEAR(ObstacleReward(0.5, 0.5, literal), 0.2, 1e-12);
  EXPECT_NEAR(ObstacleReward(0.1, 0.5, literal), -0.2, 1e-12);
  EXPECT_NEAR(ObstacleReward(0.9, 0.2, literal), 0.78, 1e-12);
  // Unchanged by the variant: r_theta, r_v, R_F.
  EXPECT_EQ(HeadingReward(0.3, literal), HeadingReward(0.3, kParams));
  EXPECT_EQ(VelocityReward(0.7, 0.1, literal), VelocityReward(0.7, 0.1, kParams));
  EXPECT_EQ(TerminalReward(Outcome::kTimeout, 150, literal), -70.0);

  // The constructed step of WeightedTotalOnAConstructedStep, no obstacle: only r_o changes (h = 1
  // at both times earns zeta = 0.4 instead of 1).
  RewardInput input;
  input.position = {0.2, 0.0};
  input.velocity = {0.5, 0.1};
  input.goal = {5.0, 0.0};
  input.action = input.previous_action = {3.0, 0.0};
  input.steps = 1;
  const RewardTerms terms = ComputeReward(input, {}, literal);
  EXPECT_NEAR(terms.obstacle, 0.4, 1e-12);
  EXPECT_NEAR(terms.total, 0.2 * 0.766 + 0.1 + 0.25 + 0.2 * 0.65 + 0.25 * 0.4, 1e-12);
}

// near-barrier: h saturates at 0.5 m of clearance beyond r_robot instead of 2 m; every other
// term is the normalised variant's.
TEST(Reward, NearBarrierPaysClearanceOnlyUpToHalfAMetre) {
  RewardParams near;
  near.variant = RewardVariant::kNearBarrier;
  EXPECT_EQ(BarrierScale(near), 0.5);
  EXPECT_EQ(BarrierScale(kParams), 2.0);
  const Eigen::Vector2d normal(1.0, 0.0), boundary(0.0, 0.0);
  // 0.25 m beyond r_robot: half of the near scale, an eighth of the default one.
  EXPECT_NEAR(NormalisedBarrier(normal, boundary, {0.5, 0.0}, near), 0.5, 1e-12);
  EXPECT_NEAR(NormalisedBarrier(normal, boundary, {0.5, 0.0}, kParams), 0.125, 1e-12);
  // 1 m beyond: all of h in near-barrier, half of it by default.
  EXPECT_EQ(NormalisedBarrier(normal, boundary, {1.25, 0.0}, near), 1.0);
  EXPECT_NEAR(NormalisedBarrier(normal, boundary, {1.25, 0.0}, kParams), 0.5, 1e-12);

  // A step past a disc of radius 0.25 at (1, 1): its half-plane at p[t-1] = (1, 0) is y <= 0.75,
  // so the CoM keeps 0.75 - 0.25 = 0.5 m beyond r_robot at both times. Holding it earns h: all of
  // r_o in near-barrier, a quarter by default. The other terms are the same.
  const std::vector<Obstacle> disc = {Obstacle::MakeCircle({{1.0, 1.0}, 0.25}).value()};
  RewardInput input;
  input.previous_position = {1.0, 0.0};
  input.position = {1.2, 0.0};
  input.velocity = {0.6, 0.1};
  input.goal = {6.0, 0.0};
  input.action = input.previous_action = {3.0, 0.0};
  input.steps = 5;
  const RewardTerms a = ComputeReward(input, disc, near);
  const RewardTerms b = ComputeReward(input, disc, kParams);
  EXPECT_NEAR(a.obstacle, 1.0, 1e-12);
  EXPECT_NEAR(b.obstacle, 0.25, 1e-12);
  for (double RewardTerms::*term : {&RewardTerms::goal, &RewardTerms::heading, &RewardTerms::action,
                                    &RewardTerms::velocity, &RewardTerms::terminal})
    EXPECT_EQ(a.*term, b.*term);
  EXPECT_NEAR(a.total - b.total, 0.25 * (a.obstacle - b.obstacle), 1e-12);
}

}  // namespace
}  // namespace carrot
