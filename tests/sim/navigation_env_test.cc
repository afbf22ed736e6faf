#include "carrot/sim/navigation_env.h"

#include <gtest/gtest.h>

#include <cmath>

#include "carrot/core/angles.h"
#include "carrot/mpc/lmpc.h"
#include "carrot/planners/rrt_expert.h"
#include "carrot/sim/env_batch.h"
#include "carrot/sim/lip_walker.h"
#include "carrot/world/generator.h"

namespace carrot {
namespace {

Scenario OneDisc() {
  Scenario scenario;
  scenario.name = "one-disc";
  scenario.goal = {8.0, 0.0};
  scenario.obstacles.push_back(Obstacle::MakeCircle({{3.0, 0.0}, 0.5}).value());
  return scenario;
}

// The LMPC without any obstacle information: walks straight into whatever is in the way.
class BlindLmpc final : public FootstepController {
 public:
  std::string name() const override { return "blind"; }
  void Reset() override { lmpc_.Reset(); }
  int horizon() const override { return lmpc_.horizon(); }
  const FootstepPlan& Solve(const FootstepInput& input) override {
    FootstepInput blind = input;
    blind.obstacles = nullptr;
    return lmpc_.Solve(blind);
  }

 private:
  Lmpc lmpc_;
};

// A controller that never finds a footstep.
class NoFootstep final : public FootstepController {
 public:
  std::string name() const override { return "none"; }
  void Reset() override {}
  int horizon() const override { return 3; }
  const FootstepPlan& Solve(const FootstepInput&) override {
    plan_.status = FootstepStatus::kInfeasible;
    return plan_;
  }

 private:
  FootstepPlan plan_;
};

// The LMPC until `feasible_steps` walking steps have passed (8 solves per step), then no footstep.
class FootstepsRunOut final : public FootstepController {
 public:
  explicit FootstepsRunOut(int feasible_steps) : feasible_solves_(8 * feasible_steps) {}
  std::string name() const override { return "runs-out"; }
  void Reset() override {
    lmpc_.Reset();
    solves_ = 0;
  }
  int horizon() const override { return lmpc_.horizon(); }
  const FootstepPlan& Solve(const FootstepInput& input) override {
    if (solves_++ < feasible_solves_) return last_ = lmpc_.Solve(input);
    none_.status = FootstepStatus::kInfeasible;
    return none_;
  }
  const FootstepPlan& last_feasible() const { return last_; }
  bool Recover(const FootstepInput& input, FootstepPlan* out) override {
    ++recoveries_;
    return lmpc_.Recover(input, out);
  }
  int recoveries() const { return recoveries_; }

 private:
  Lmpc lmpc_;
  int feasible_solves_ = 0;
  int solves_ = 0;
  int recoveries_ = 0;
  FootstepPlan last_, none_;
};

// The LIP walker reporting, as a full body does, that it detects its falls itself.
class FallsPhysically final : public Walker {
 public:
  std::string name() const override { return "lip-physical"; }
  void Reset(const WalkerState& initial, uint64_t seed) override { lip_.Reset(initial, seed); }
  const WalkerState& state() const override { return lip_.state(); }
  void Advance(double dt) override { lip_.Advance(dt); }
  bool Touchdown(const Eigen::Vector2d& foot, double turn_rate) override { return lip_.Touchdown(foot, turn_rate); }
  bool falls_physically() const override { return true; }

 private:
  LipWalker lip_;
};

const SubgoalAction kStraight{3.0, 0.0};

TEST(NavigationEnv, FirstObservationOfAKnownScenario) {
  Lmpc lmpc;
  LipWalker walker;
  NavigationEnv env(lmpc, walker);
  const Observation& o = env.Reset(OneDisc(), 1);
  const auto& s = o.scalars;
  EXPECT_DOUBLE_EQ(s[kPositionX], 0.0);
  EXPECT_DOUBLE_EQ(s[kPositionY], 0.0);
  EXPECT_DOUBLE_EQ(s[kVelocityX], 0.0);
  EXPECT_DOUBLE_EQ(s[kVelocityY], 0.0);
  EXPECT_DOUBLE_EQ(s[kHeading], 0.0);  // facing the goal
  EXPECT_DOUBLE_EQ(s[kStanceFoot], -1.0);  // left stance first
  EXPECT_DOUBLE_EQ(s[kGoalDistance], 8.0);
  EXPECT_DOUBLE_EQ(s[kGoalBearing], 0.0);
  EXPECT_NEAR(s[kObstacleDistance], 2.5, 1e-9);
  EXPECT_DOUBLE_EQ(s[kGoalX], 8.0);
  EXPECT_DOUBLE_EQ(s[kGoalY], 0.0);

  // The disc covers robot-frame x in [2.5, 3.5], y in [-0.5, 0.5]: rows 10..21, columns 26..37.
  EXPECT_EQ(o.grid.at(16, 31), 1);
  EXPECT_EQ(o.grid.at(16, 32), 1);
  EXPECT_EQ(o.grid.at(10, 31), 1);
  EXPECT_EQ(o.grid.at(21, 32), 1);
  EXPECT_EQ(o.grid.at(9, 31), 0);
  EXPECT_EQ(o.grid.at(22, 31), 0);
  EXPECT_EQ(o.grid.at(16, 25), 0);
  EXPECT_EQ(o.grid.at(16, 38), 0);
  const int occupied = o.grid.CountOccupied();
  EXPECT_GE(occupied, 89);   // the disc's area is 89 cells
  EXPECT_LE(occupied, 130);  // plus the partly covered boundary cells

  const auto n = NormalisedScalars(o);
  EXPECT_FLOAT_EQ(n[kGoalDistance], 8.0f / 15.0f);
  EXPECT_FLOAT_EQ(n[kObstacleDistance], 2.5f / 4.5f);
  EXPECT_FLOAT_EQ(n[kGoalX], 0.8f);
  EXPECT_FLOAT_EQ(n[kStanceFoot], -1.0f);
}

TEST(NavigationEnv, TurningLeftPutsTheDiscInTheRightColumns) {
  Scenario scenario = OneDisc();
  scenario.start_heading = kPi / 2;  // facing +y: the disc at (3, 0) is on the robot's right
  Lmpc lmpc;
  LipWalker walker;
  NavigationEnv env(lmpc, walker);
  const Observation& o = env.Reset(scenario, 1);
  // Robot frame: x = 0, y = -3 -> column 63 edge; the disc spans y in [-3.5, -2.5]: columns >= 58.
  int right = 0, left = 0;
  for (int row = 0; row < 64; ++row) {
    for (int col = 0; col < 64; ++col) (col >= 32 ? right : left) += o.grid.at(row, col);
  }
  EXPECT_GT(right, 0);
  EXPECT_EQ(left, 0);
  EXPECT_NEAR(o.scalars[kGoalBearing], -kPi / 2, 1e-12);
}

TEST(NavigationEnv, SuccessPaysTheGoalRewardAndTerminates) {
  Scenario scenario;
  scenario.name = "near";
  scenario.goal = {1.0, 0.0};
  Lmpc lmpc;
  LipWalker walker;
  NavigationEnv env(lmpc, walker);
  env.Reset(scenario, 1);
  StepResult last;
  int steps = 0;
  while (!env.done()) {
    last = env.Step(kStraight);
    ++steps;
  }
  EXPECT_EQ(last.outcome, Outcome::kSuccess);
  EXPECT_TRUE(last.terminated);
  EXPECT_FALSE(last.truncated);
  EXPECT_NEAR(last.reward.terminal, 60.0 * std::exp(-0.4 * steps / 150.0) + 40.0, 1e-9);
  EXPECT_LE(env.observation().scalars[kGoalDistance], 0.3 + 1e-9);
}

TEST(NavigationEnv, WalkingBlindIntoADiscIsACollision) {
  BlindLmpc blind;
  LipWalker walker;
  NavigationEnv env(blind, walker);
  env.Reset(OneDisc(), 1);
  StepResult last;
  while (!env.done()) last = env.Step(kStraight);
  EXPECT_EQ(last.outcome, Outcome::kCollision);
  EXPECT_TRUE(last.terminated);
  EXPECT_DOUBLE_EQ(last.reward.terminal, -80.0);
  EXPECT_LT(last.clearance, 0.25);
  EXPECT_LT(env.walker_state().com.position.x(), 2.75);  // stopped at the disc, not past it
}

TEST(NavigationEnv, NoFootstepIsAFall) {
  NoFootstep none;
  LipWalker walker;
  NavigationEnv env(none, walker);
  env.Reset(OneDisc(), 1);
  const StepResult last = env.Step(kStraight);
  EXPECT_EQ(last.outcome, Outcome::kFall);
  EXPECT_TRUE(last.terminated);
  EXPECT_DOUBLE_EQ(last.reward.terminal, -80.0);
  EXPECT_EQ(env.result().steps, 1);
}

TEST(NavigationEnv, LosingTheFootstepMidEpisodeIsAFallForTheLipWalker) {
  FootstepsRunOut controller(2);
  LipWalker walker;
  NavigationEnv env(controller, walker);
  env.Reset(OneDisc(), 1);
  while (!env.done()) env.Step(kStraight);
  EXPECT_EQ(env.result().outcome, Outcome::kFall);
  EXPECT_EQ(env.result().steps, 3);
  EXPECT_EQ(env.result().fallback_touchdowns, 0);
  EXPECT_EQ(controller.recoveries(), 0);  // no capture step either (Recovery is for physical walkers)
}

TEST(NavigationEnv, APhysicalWalkerWalksTheLastFeasiblePlanUntilItRunsOut) {
  FootstepsRunOut controller(2);
  FallsPhysically walker;
  EpisodeParams episode;
  episode.record_trace = true;
  episode.recovery = Recovery::kLastPlan;
  NavigationEnv env(controller, walker, episode);
  env.Reset(OneDisc(), 1);
  env.Step(kStraight);
  env.Step(kStraight);
  const FootstepPlan plan = controller.last_feasible();
  ASSERT_TRUE(IsUsable(plan.status));
  ASSERT_EQ(plan.horizon, 3);
  // Steps 2 and 3 land on the plan's second and third footsteps; step 4 has none left.
  for (int k = 1; k < 3; ++k) {
    const StepResult& result = env.Step(kStraight);
    EXPECT_EQ(result.outcome, Outcome::kRunning);
    EXPECT_TRUE(result.footstep.isApprox(plan.footsteps[k])) << k;
    EXPECT_TRUE(env.walker_state().stance_foot.isApprox(plan.footsteps[k])) << k;
  }
  EXPECT_EQ(env.result().fallback_touchdowns, 2);
  EXPECT_EQ(env.Step(kStraight).outcome, Outcome::kFall);
  EXPECT_EQ(env.result().steps, 5);
  ASSERT_EQ(env.result().trace.steps.size(), 5u);
  EXPECT_DOUBLE_EQ(env.result().trace.steps[3].turn_rate, plan.turn_rates[2]);
}

// Recovery::kCapture (the default): with no usable plan, a physical walker takes the
// controller's capture step, re-solved at every period, and walks on past the last plan (the
// LIP walker falls there: LosingTheFootstepMidEpisodeIsAFallForTheLipWalker).
TEST(NavigationEnv, APhysicalWalkerTakesCaptureStepsWhereNoPlanIsFeasible) {
  ASSERT_EQ(EpisodeParams().recovery, Recovery::kCapture);
  FootstepsRunOut controller(2);
  FallsPhysically walker;
  NavigationEnv env(controller, walker);
  env.Reset(OneDisc(), 1);
  for (int step = 0; step < 8; ++step) {
    const Eigen::Vector2d stance = env.walker_state().stance_foot;
    const StepResult& result = env.Step(kStraight);
    ASSERT_EQ(result.outcome, Outcome::kRunning) << step;
    EXPECT_GT((env.walker_state().stance_foot - stance).norm(), 0.05) << step;  // a new footstep each step
  }
  EXPECT_EQ(env.result().fallback_steps, 6);
  EXPECT_EQ(env.result().fallback_touchdowns, 6);
  EXPECT_EQ(controller.recoveries(), 6 * 8);  // every period of the six steps without a plan
  EXPECT_GT(env.walker_state().com.position.x(), 1.5);  // still walking toward the goal
}

TEST(NavigationEnv, TimeOutTruncatesWithItsPenaltyAndAnEndedEpisodeStaysEnded) {
  Lmpc lmpc;
  LipWalker walker;
  EpisodeParams params;
  params.max_steps = 3;
  NavigationEnv env(lmpc, walker, params);
  env.Reset(OneDisc(), 1);
  env.Step(kStraight);
  env.Step(kStraight);
  EXPECT_FALSE(env.done());
  const StepResult last = env.Step(kStraight);
  EXPECT_EQ(last.outcome, Outcome::kTimeout);
  EXPECT_TRUE(last.truncated);
  EXPECT_FALSE(last.terminated);
  EXPECT_DOUBLE_EQ(last.reward.terminal, -70.0);
  const double time = env.walker_state().time;
  const StepResult again = env.Step(kStraight);
  EXPECT_EQ(again.outcome, Outcome::kTimeout);
  EXPECT_EQ(env.result().steps, 3);
  EXPECT_DOUBLE_EQ(env.walker_state().time, time);
}

TEST(NavigationEnv, RewardAddsUpToTheEpisodeTotalAndStepsAdvanceTheObservation) {
  Lmpc lmpc;
  LipWalker walker;
  NavigationEnv env(lmpc, walker);
  env.Reset(OneDisc(), 1);
  double total = 0.0;
  double previous_x = env.observation().scalars[kPositionX];
  for (int i = 0; i < 5; ++i) {
    const StepResult& r = env.Step(SubgoalAction{2.0, 0.3});
    total += r.reward.total;
    EXPECT_GE(r.reward.total, 0.0);
    EXPECT_LE(r.reward.total, 1.0);  // no terminal: the weighted terms lie in [0, 1]
    EXPECT_DOUBLE_EQ(env.observation().scalars[kStanceFoot], i % 2 == 0 ? 1.0 : -1.0);
    EXPECT_GE(env.observation().scalars[kPositionX], previous_x);  // the first step starts at rest
    previous_x = env.observation().scalars[kPositionX];
  }
  EXPECT_GT(previous_x, 0.5);
  EXPECT_NEAR(env.result().reward, total, 1e-12);
  EXPECT_EQ(env.result().steps, 5);
  EXPECT_NEAR(env.walker_state().time, 2.0, 1e-9);
}

// Observation version 2: the last command and the turning rate in progress.
TEST(NavigationEnv, ObservationCarriesTheLastCommandAndTheTurnRate) {
  Lmpc lmpc;
  LipWalker walker;
  NavigationEnv env(lmpc, walker);
  const Observation& first = env.Reset(OneDisc(), 1);
  EXPECT_DOUBLE_EQ(first.scalars[kTurnRate], 0.0);
  EXPECT_DOUBLE_EQ(first.scalars[kPreviousDistance], 0.0);
  EXPECT_DOUBLE_EQ(first.scalars[kPreviousDirection], 0.0);
  EXPECT_EQ(env.planner_observation().previous_action.distance, 0.0);
  env.Step(SubgoalAction{2.4, 2.0});  // phi_c is clipped to pi/4
  const Observation& o = env.observation();
  EXPECT_DOUBLE_EQ(o.scalars[kPreviousDistance], 2.4);
  EXPECT_DOUBLE_EQ(o.scalars[kPreviousDirection], kPi / 4);
  EXPECT_DOUBLE_EQ(o.scalars[kTurnRate], env.walker_state().turn_rate);
  EXPECT_GT(o.scalars[kTurnRate], 0.05);  // turning left toward the clipped subgoal
  EXPECT_DOUBLE_EQ(env.planner_observation().previous_action.direction, kPi / 4);
  const auto n = NormalisedScalars(o);
  EXPECT_FLOAT_EQ(n[kPreviousDistance], static_cast<float>(2.0 * 2.4 / 3.0 - 1.0));
  EXPECT_FLOAT_EQ(n[kPreviousDirection], 1.0f);
  EXPECT_FLOAT_EQ(n[kTurnRate], static_cast<float>(o.scalars[kTurnRate] / 0.5));
  EXPECT_EQ(kScalarCountV1, 11);
  EXPECT_STREQ(ScalarNames()[kPreviousDirection], "phi_c_prev");
}

TEST(ProgressMemory, CountsStepsWithoutFiveCentimetresOfProgressAndSaturates) {
  ProgressMemory memory;
  memory.Reset(5.0);
  memory.Update(4.97);  // 3 cm closer: not progress
  EXPECT_EQ(memory.steps_since_progress, 1);
  EXPECT_DOUBLE_EQ(memory.best_goal_distance, 5.0);
  memory.Update(4.95);  // 5 cm below the best: progress
  EXPECT_EQ(memory.steps_since_progress, 0);
  EXPECT_DOUBLE_EQ(memory.best_goal_distance, 4.95);
  memory.Update(6.0);  // backing away keeps the best
  EXPECT_EQ(memory.steps_since_progress, 1);
  EXPECT_DOUBLE_EQ(memory.best_goal_distance, 4.95);
  for (int i = 0; i < 80; ++i) memory.Update(6.0);
  EXPECT_EQ(memory.steps_since_progress, ProgressMemory::kStallCap);
}

// Observation version 3: standing still counts up the stall, walking to the goal resets it, and
// the planner sees the same memory as the observation.
TEST(NavigationEnv, ObservationRemembersProgressAndTheStepsWalked) {
  Lmpc lmpc;
  LipWalker walker;
  NavigationEnv env(lmpc, walker);
  const Observation& first = env.Reset(OneDisc(), 1);
  EXPECT_EQ(first.scalars[kStallSteps], 0.0);
  EXPECT_EQ(first.scalars[kGoalRetreat], 0.0);
  EXPECT_EQ(first.scalars[kElapsedSteps], 0.0);
  for (int t = 1; t <= 3; ++t) {
    env.Step(SubgoalAction{0.0, 0.0});  // the subgoal is where the CoM is: step in place
    const Observation& o = env.observation();
    EXPECT_EQ(o.scalars[kStallSteps], t);
    EXPECT_EQ(o.scalars[kElapsedSteps], t);
    EXPECT_NEAR(o.scalars[kGoalRetreat], 0.0, ProgressMemory::kProgressStep);
    EXPECT_EQ(env.planner_observation().progress.steps_since_progress, t);
    EXPECT_DOUBLE_EQ(o.scalars[kGoalDistance] - env.planner_observation().progress.best_goal_distance,
                     o.scalars[kGoalRetreat]);
  }
  bool progressed = false;
  for (int t = 4; t <= 10 && !env.done(); ++t) {
    env.Step(SubgoalAction{3.0, std::clamp(env.observation().scalars[kGoalBearing], -0.78, 0.78)});
    progressed = progressed || env.observation().scalars[kStallSteps] == 0.0;
    EXPECT_EQ(env.observation().scalars[kElapsedSteps], t);
  }
  EXPECT_TRUE(progressed);
  const auto n = NormalisedScalars(env.observation());
  EXPECT_FLOAT_EQ(n[kElapsedSteps], static_cast<float>(env.observation().scalars[kElapsedSteps] / 75.0 - 1.0));
  EXPECT_FLOAT_EQ(n[kStallSteps], static_cast<float>(env.observation().scalars[kStallSteps] / 25.0 - 1.0));
  EXPECT_EQ(ObservationVersion(kScalarCountV2), 2);
  EXPECT_EQ(ObservationScalarCount(3), 17);
  EXPECT_EQ(ObservationScalarCount(4), 19);
  EXPECT_EQ(ObservationVersion(19), 4);
  EXPECT_EQ(ObservationScalarCount(5), 0);
  EXPECT_STREQ(ScalarNames()[kElapsedSteps], "steps");
  // No guide: its scalars stay 0.
  EXPECT_FALSE(env.guided());
  EXPECT_EQ(env.observation().scalars[kGuideDistance], 0.0);
  EXPECT_EQ(env.observation().scalars[kGuideDirection], 0.0);
}

// Observation version 4: each observation carries the action of the guide (the expert with view
// local), planned on the env's own planner observation; a policy action is walked as a correction of
// it (GuidedAction), and the next observation's last command is the corrected action.
TEST(NavigationEnv, AGuidedEnvObservesItsGuideAndWalksCorrectionsOfIt) {
  Lmpc lmpc;
  LipWalker walker;
  EpisodeParams episode;
  episode.max_steps = 14;
  NavigationEnv env(lmpc, walker, episode);
  env.SetGuide(std::make_unique<RrtExpertPlanner>(GuideRrtParams(env.subgoal_params())));
  ASSERT_TRUE(env.guided());
  RrtExpertPlanner replica(GuideRrtParams(env.subgoal_params()));  // the same guide, run beside the env
  env.Reset(OneDisc(), 5);
  replica.Reset(OneDisc(), 5);
  const SubgoalAction corrections[] = {{1.5, 0.0}, {2.5, -0.2}, {0.0, 0.78}, {3.0, -0.78}};
  bool turned = false;
  for (int t = 0; !env.done(); ++t) {
    const SubgoalAction guide = replica.Plan(env.planner_observation()).action;
    const Observation& o = env.observation();
    EXPECT_EQ(o.scalars[kGuideDistance], guide.distance) << t;
    EXPECT_EQ(o.scalars[kGuideDirection], guide.direction) << t;
    EXPECT_EQ(env.guide_action().distance, guide.distance) << t;
    const auto n = NormalisedScalars(o);
    EXPECT_FLOAT_EQ(n[kGuideDistance], static_cast<float>(guide.distance / 1.5 - 1.0)) << t;
    EXPECT_FLOAT_EQ(n[kGuideDirection], static_cast<float>(guide.direction / (kPi / 4))) << t;
    turned = turned || std::abs(guide.direction) > 0.05;
    const SubgoalAction correction = corrections[t % 4];
    const SubgoalAction walked = GuidedAction(guide, correction, env.subgoal_params());
    env.Step(correction);
    EXPECT_DOUBLE_EQ(env.observation().scalars[kPreviousDistance], walked.distance) << t;
    EXPECT_DOUBLE_EQ(env.observation().scalars[kPreviousDirection], walked.direction) << t;
  }
  EXPECT_TRUE(turned);  // the guide walks round the disc: its action is not the goal-direct one
}

// The centre of the policy's range walks the guide's action; a correction adds to it, clipped to the bounds.
TEST(NavigationEnv, GuidedActionAddsTheCorrectionWithinTheActionBounds) {
  const SubgoalParams p;
  const SubgoalAction guide{2.0, 0.3};
  const SubgoalAction centre = GuidedAction(guide, {1.5, 0.0}, p);
  EXPECT_DOUBLE_EQ(centre.distance, 2.0);
  EXPECT_DOUBLE_EQ(centre.direction, 0.3);
  const SubgoalAction moved = GuidedAction(guide, {1.0, -0.5}, p);
  EXPECT_DOUBLE_EQ(moved.distance, 1.5);
  EXPECT_DOUBLE_EQ(moved.direction, -0.2);
  const SubgoalAction clipped = GuidedAction(guide, {3.0, 0.7}, p);
  EXPECT_DOUBLE_EQ(clipped.distance, 3.0);
  EXPECT_DOUBLE_EQ(clipped.direction, p.max_direction);
  const SubgoalAction low = GuidedAction({0.5, -0.6}, {0.0, -0.7}, p);
  EXPECT_DOUBLE_EQ(low.distance, 0.0);
  EXPECT_DOUBLE_EQ(low.direction, -p.max_direction);
  // A share of the range: half of each correction.
  const SubgoalAction half = GuidedAction(guide, {1.0, -0.5}, p, 0.5);
  EXPECT_DOUBLE_EQ(half.distance, 1.75);
  EXPECT_DOUBLE_EQ(half.direction, 0.05);
  EXPECT_DOUBLE_EQ(GuidedAction(guide, {3.0, 0.78}, p, 0.25).distance, 2.375);
}

// GuideCorrection inverts GuidedAction inside the policy's range and says when it had to clip.
TEST(NavigationEnv, GuideCorrectionIsTheCorrectionThatWalksAnAction) {
  const SubgoalParams p;
  const SubgoalAction guide{2.0, 0.3};
  bool clipped = true;
  const SubgoalAction c = GuideCorrection(guide, {1.2, -0.1}, p, 1.0, &clipped);
  EXPECT_FALSE(clipped);
  EXPECT_DOUBLE_EQ(c.distance, 0.7);  // 1.5 + (1.2 - 2.0)
  EXPECT_DOUBLE_EQ(c.direction, -0.4);
  const SubgoalAction walked = GuidedAction(guide, c, p);
  EXPECT_DOUBLE_EQ(walked.distance, 1.2);
  EXPECT_DOUBLE_EQ(walked.direction, -0.1);
  // The guide's own action is the centre of the range.
  const SubgoalAction same = GuideCorrection(guide, guide, p, 1.0, &clipped);
  EXPECT_FALSE(clipped);
  EXPECT_DOUBLE_EQ(same.distance, 1.5);
  EXPECT_DOUBLE_EQ(same.direction, 0.0);
  // A share of the range scales the correction up: half a share needs twice the correction.
  const SubgoalAction half = GuideCorrection(guide, {2.5, 0.2}, p, 0.5, &clipped);
  EXPECT_FALSE(clipped);
  EXPECT_DOUBLE_EQ(half.distance, 2.5);
  EXPECT_DOUBLE_EQ(half.direction, -0.2);
  EXPECT_DOUBLE_EQ(GuidedAction(guide, half, p, 0.5).distance, 2.5);
  // Farther than the range reaches: clipped, and the walked action falls short of the asked one.
  const SubgoalAction far = GuideCorrection({3.0, 0.7}, {0.5, -0.7}, p, 1.0, &clipped);
  EXPECT_TRUE(clipped);
  EXPECT_DOUBLE_EQ(far.distance, 0.0);
  EXPECT_DOUBLE_EQ(far.direction, -p.max_direction);
  EXPECT_DOUBLE_EQ(GuidedAction({3.0, 0.7}, far, p).distance, 1.5);
}

// The diagnostics an episode accumulates, recomputed by hand from its recorded trace.
TEST(NavigationEnv, DiagnosticsMatchTheRecordedTrace) {
  Lmpc lmpc;
  LipWalker walker;
  EpisodeParams episode;
  episode.record_trace = true;
  episode.max_steps = 12;
  episode.discount = 0.9;
  NavigationEnv env(lmpc, walker, episode);
  env.Reset(OneDisc(), 3);
  const SubgoalAction actions[] = {{3.0, 0.0}, {2.0, 0.5}, {2.5, -0.3}, {1.0, 0.7}};
  for (int t = 0; !env.done(); ++t) env.Step(actions[t % 4]);
  const EpisodeResult& r = env.result();
  const EpisodeDiagnostics& d = r.diagnostics;
  ASSERT_EQ(r.trace.steps.size(), 12u);

  double goal = 0, velocity = 0, total = 0, discounted = 0, power = 1, turn = 0, direction = 0;
  for (size_t t = 0; t < r.trace.steps.size(); ++t) {
    const StepRecord& step = r.trace.steps[t];
    goal += step.reward.goal;
    velocity += step.reward.velocity;
    total += step.reward.total;
    discounted += power * step.reward.total;
    power *= 0.9;
    if (t > 0) {
      turn += std::abs(step.turn_rate - r.trace.steps[t - 1].turn_rate);
      direction += std::abs(step.command.action.direction - r.trace.steps[t - 1].command.action.direction);
    }
  }
  EXPECT_NEAR(d.term_sums.goal, goal, 1e-12);
  EXPECT_NEAR(d.term_sums.velocity, velocity, 1e-12);
  EXPECT_NEAR(d.term_sums.total, r.reward, 1e-9);
  EXPECT_NEAR(d.term_sums.total, total, 1e-9);
  EXPECT_NEAR(d.term_sums.terminal, -70.0, 1e-12);  // 12 steps are not enough for 8 m: a time-out
  EXPECT_NEAR(d.discounted_return, discounted, 1e-9);
  EXPECT_GT(d.discounted_return, r.reward);  // the time-out penalty, paid last, is discounted most
  EXPECT_EQ(d.steering_changes, 11);
  EXPECT_NEAR(d.turn_rate_change_sum, turn, 1e-12);
  EXPECT_GT(d.turn_rate_change_sum, 0.1);
  // phi_c alternates 0, 0.5, -0.3, 0.7: changes 0.5, 0.8, 1.0 (clipped to pi/4), 0.7, ...
  EXPECT_NEAR(direction, 0.5 + 0.8 + 1.0 + (0.7 + 0.5 + 0.8 + 1.0) * 2, 1e-9);
  EXPECT_NEAR(d.direction_change_sum, direction, 1e-12);
  EXPECT_DOUBLE_EQ(d.straight_line, 8.0);

  double path = 0.0;
  Eigen::Vector2d previous = OneDisc().start;
  for (const PathSample& sample : r.trace.path) {
    path += (sample.position - previous).norm();
    previous = sample.position;
  }
  EXPECT_NEAR(d.path_length, path, 1e-9);
  EXPECT_GT(d.path_length, (previous - OneDisc().start).norm());
}

TEST(EnvBatch, ParallelStepsEqualSequentialOnes) {
  const auto scenarios = EmbeddedSuite("unseen").value();
  auto factory = [] { return EnvParts{std::make_unique<Lmpc>(), std::make_unique<LipWalker>()}; };
  EnvBatch parallel(4, factory, 2), sequential(4, factory, 1);
  for (int i = 0; i < 4; ++i) {
    parallel.Reset(i, scenarios[i], 10 + i);
    sequential.Reset(i, scenarios[i], 10 + i);
  }
  std::vector<SubgoalAction> actions(4);
  for (int t = 0; t < 20; ++t) {
    for (int i = 0; i < 4; ++i) actions[i] = {1.0 + 0.1 * i, 0.2 * std::sin(t + i)};
    parallel.Step(actions);
    sequential.Step(actions);
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(parallel.env(i).observation().scalars, sequential.env(i).observation().scalars);
      EXPECT_EQ(parallel.last(i).reward.total, sequential.last(i).reward.total);
    }
  }
}


// The LMPC, keeping what it was given and what it returned at its last solve.
class RecordingLmpc final : public FootstepController {
 public:
  std::string name() const override { return "recording"; }
  void Reset() override { lmpc_.Reset(); }
  int horizon() const override { return lmpc_.horizon(); }
  const FootstepPlan& Solve(const FootstepInput& input) override {
    last_input = input;
    last_plan = lmpc_.Solve(input);
    return last_plan;
  }
  FootstepInput last_input;
  FootstepPlan last_plan;

 private:
  Lmpc lmpc_;
};

TEST(Disturbances, LocalisationErrorMovesWhatThePlannerSeesNotTheWalker) {
  RecordingLmpc lmpc;
  LipWalker walker;
  EpisodeParams params;
  params.perception.position_std = 0.1;
  params.perception.heading_std = 0.05;
  NavigationEnv env(lmpc, walker, params);
  const Observation& o = env.Reset(OneDisc(), 3);
  const WalkerState truth = env.walker_state();
  const WalkerState seen = env.planner_observation().walker;
  const Eigen::Vector2d position_error = seen.com.position - truth.com.position;
  const double heading_error = seen.heading - truth.heading;
  EXPECT_GT(position_error.norm(), 1e-4);
  EXPECT_GT(std::abs(heading_error), 1e-5);
  EXPECT_DOUBLE_EQ(o.scalars[kPositionX], seen.com.position.x());
  EXPECT_DOUBLE_EQ(o.scalars[kHeading], seen.heading);
  EXPECT_DOUBLE_EQ(truth.com.position.x(), 0.0);  // the walker itself is where it is

  // The controller works on the estimate; the walker lands where that plan's footstep is in the world.
  const StepResult& step = env.Step(kStraight);
  ASSERT_TRUE(IsUsable(lmpc.last_plan.status));
  const Eigen::Vector2d planned = lmpc.last_plan.footsteps[0];
  const Eigen::Vector2d expected =
      truth.com.position + Rotate(planned - truth.com.position - position_error, -heading_error);
  EXPECT_NEAR((step.footstep - expected).norm(), 0.0, 1e-9);
  EXPECT_GT((step.footstep - planned).norm(), 1e-4);

  // The controller keeps 2 of the estimate's 0.1 m std as extra clearance (the default).
  EXPECT_DOUBLE_EQ(lmpc.last_input.extra_clearance, 2.0 * 0.1);

  // A new error is drawn at the next step start.
  const Eigen::Vector2d next_error = env.planner_observation().walker.com.position - env.walker_state().com.position;
  EXPECT_GT((next_error - position_error).norm(), 1e-6);
}

TEST(Disturbances, TheUncertaintyClearanceScalesWithTheReportedErrorAndIsOffWithoutOne) {
  for (const double sigmas : {0.0, 1.0, 3.0}) {
    RecordingLmpc lmpc;
    LipWalker walker;
    EpisodeParams params;
    params.perception.position_std = 0.05;
    params.uncertainty_clearance = sigmas;
    NavigationEnv env(lmpc, walker, params);
    env.Reset(OneDisc(), 3);
    env.Step(kStraight);
    EXPECT_DOUBLE_EQ(lmpc.last_input.extra_clearance, sigmas * 0.05) << sigmas;
    EXPECT_DOUBLE_EQ(env.planner_observation().extra_clearance, sigmas * 0.05) << sigmas;  // for the RRT
  }
  RecordingLmpc lmpc;  // a heading error alone, or no error: the estimate's position is trusted
  LipWalker walker;
  EpisodeParams params;
  params.perception.heading_std = 0.05;
  NavigationEnv env(lmpc, walker, params);
  env.Reset(OneDisc(), 3);
  env.Step(kStraight);
  EXPECT_EQ(lmpc.last_input.extra_clearance, 0.0);
  EXPECT_EQ(env.planner_observation().extra_clearance, 0.0);
}

TEST(Disturbances, WithoutNoiseTheEstimateIsTheTruthBitForBit) {
  Lmpc lmpc;
  LipWalker walker;
  NavigationEnv env(lmpc, walker);
  env.Reset(OneDisc(), 3);
  for (int i = 0; i < 5; ++i) {
    env.Step(kStraight);
    EXPECT_EQ(env.planner_observation().walker.com.position, env.walker_state().com.position);
    EXPECT_EQ(env.planner_observation().walker.heading, env.walker_state().heading);
  }
}

TEST(Disturbances, GridDropoutAndSpuriousCellsChangeOnlyTheGrid) {
  Lmpc lmpc;
  LipWalker walker;
  EpisodeParams dropped;
  dropped.perception.grid_dropout = 1.0;
  NavigationEnv blind(lmpc, walker, dropped);
  const Observation& none = blind.Reset(OneDisc(), 1);
  EXPECT_EQ(none.grid.CountOccupied(), 0);
  EXPECT_NEAR(none.scalars[kObstacleDistance], 2.5, 1e-9);  // d_o comes from the map

  EpisodeParams spurious;
  spurious.perception.grid_spurious = 0.5;
  Lmpc lmpc2;
  LipWalker walker2;
  NavigationEnv noisy(lmpc2, walker2, spurious);
  const Observation& full = noisy.Reset(OneDisc(), 1);
  const int clean = [] {
    Lmpc l;
    LipWalker w;
    NavigationEnv e(l, w);
    return e.Reset(OneDisc(), 1).grid.CountOccupied();
  }();
  const double free_cells = OccupancyGrid::kSize - clean;
  // Every obstacle cell stays; about half of the free ones turn occupied (4 std of a binomial).
  EXPECT_NEAR(full.grid.CountOccupied() - clean, 0.5 * free_cells, 4.0 * std::sqrt(0.25 * free_cells));
  EXPECT_EQ(full.grid.at(16, 31), 1);
}

TEST(Disturbances, ActionLatencyWalksEachCommandLater) {
  Lmpc lmpc;
  LipWalker walker;
  EpisodeParams params;
  params.action_latency = 1;
  params.record_trace = true;
  NavigationEnv env(lmpc, walker, params);
  env.Reset(OneDisc(), 1);
  const SubgoalAction a{3.0, 0.2}, b{2.0, -0.3}, c{1.0, 0.1};
  env.Step(a);
  env.Step(b);
  env.Step(c);
  const auto& steps = env.result().trace.steps;
  ASSERT_EQ(steps.size(), 3u);
  // The first command is walked until it is one step old, then each command one step late.
  EXPECT_DOUBLE_EQ(steps[0].command.action.direction, a.direction);
  EXPECT_DOUBLE_EQ(steps[1].command.action.direction, a.direction);
  EXPECT_DOUBLE_EQ(steps[2].command.action.direction, b.direction);
  EXPECT_DOUBLE_EQ(env.observation().scalars[kPreviousDirection], b.direction);  // what was walked last
}

}  // namespace
}  // namespace carrot
