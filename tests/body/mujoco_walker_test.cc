#include "carrot/body/mujoco_walker.h"
#include "carrot/body/gait_check.h"

#include <gtest/gtest.h>

#include <lodepng.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "carrot/mpc/lmpc.h"
#include "carrot/planners/goal_direct.h"
#include "carrot/sim/navigation_env.h"
#include "carrot/world/generator.h"
#include "carrot/world/scenario.h"

namespace carrot {
namespace {

std::unique_ptr<MujocoWalker> MakeWalker(const MujocoWalkerParams& params = {}) {
  auto walker = MujocoWalker::Create(params);
  EXPECT_TRUE(walker.ok()) << walker.status().message();
  return std::move(walker).value();
}

TEST(MujocoWalker, ModelMatchesTheDocumentedTable) {
  auto walker = MakeWalker();
  const BodyFacts facts = walker->facts();
  EXPECT_NEAR(facts.total_mass, 48.2, 1e-9);  // docs/mujoco.md: 15 + 2 x 3.6 + 2 x 13.0 kg
  EXPECT_EQ(facts.joints, 12);
  double leg = 0.0, torso = 0.0, arm = 0.0;
  for (size_t i = 0; i < facts.body_names.size(); ++i) {
    const std::string& name = facts.body_names[i];
    if (name == "torso") torso = facts.body_masses[i];
    if (name == "left_arm") arm = facts.body_masses[i];
    if (name.rfind("left_", 0) == 0 && name != "left_arm") leg += facts.body_masses[i];
  }
  EXPECT_NEAR(torso, 15.0, 1e-9);
  EXPECT_NEAR(arm, 3.6, 1e-9);
  EXPECT_NEAR(leg, 13.0, 1e-9);
  // docs/mujoco.md: CoM 1.124 m with straight legs (torso frame at 1.16 m); the reset pose bends
  // the knees to 1.06 rad to bring it to H = 1.0 m (torso frame at 1.02 m).
  EXPECT_NEAR(facts.straight_com_height, 1.124, 0.001);
  EXPECT_NEAR(facts.straight_torso_height, 1.16, 1e-9);
  EXPECT_NEAR(facts.standing_com_height, 1.0, 1e-6);
  EXPECT_NEAR(facts.standing_knee, 1.06, 0.01);
  EXPECT_NEAR(facts.standing_torso_height, 1.022, 0.001);
}

TEST(MujocoWalker, BadModelFileIsReportedWithItsName) {
  MujocoWalkerParams params;
  params.model_path = "no/such/model.xml";
  auto walker = MujocoWalker::Create(params);
  ASSERT_FALSE(walker.ok());
  EXPECT_NE(walker.status().message().find("no/such/model.xml"), std::string::npos) << walker.status().message();
}

TEST(MujocoWalker, StandsFiveSeconds) {
  auto walker = MakeWalker();
  walker->Reset(RestingState(Eigen::Vector2d(1.0, 2.0), 0.3), 1);
  // A reset stands the left sole on the start and ends with the CoM 65 % of the way from the
  // feet's midpoint to it: 0.035 m to the right of the heading.
  const Eigen::Vector2d right(std::sin(0.3), -std::cos(0.3));
  EXPECT_LT((walker->state().stance_foot - Eigen::Vector2d(1.0, 2.0)).norm(), 0.005);
  EXPECT_LT((walker->state().com.position - (Eigen::Vector2d(1.0, 2.0) + 0.035 * right)).norm(), 0.005);
  EXPECT_LT(walker->state().com.velocity.norm(), 0.01);
  // Standing holds the CoM above the midpoint, 0.10 m right of the left sole.
  walker->Stand(5.0);
  EXPECT_FALSE(walker->fallen());
  EXPECT_LT((walker->state().com.position - (Eigen::Vector2d(1.0, 2.0) + 0.10 * right)).norm(), 0.005);
  EXPECT_LT(walker->state().com.velocity.norm(), 0.01);
  EXPECT_LT(walker->torso_tilt(), 0.02);
  EXPECT_NEAR(walker->state().heading, 0.3, 0.01);
  EXPECT_NEAR(walker->torso_height(), walker->facts().standing_torso_height, 0.01);
}

TEST(MujocoWalker, StraightWalkLandsEveryFootOnItsFootstep) {
  auto walker = MakeWalker();
  Lmpc lmpc;
  EpisodeParams episode;
  episode.record_trace = true;
  NavigationEnv env(lmpc, *walker, episode);
  Scenario scenario;
  scenario.name = "straight";
  scenario.start = Eigen::Vector2d(0.0, 0.0);
  scenario.goal = Eigen::Vector2d(20.0, 0.0);
  GoalDirectPlanner planner;
  env.Reset(scenario, 3);
  planner.Reset(scenario, 3);
  for (int step = 0; step < 11 && !env.done(); ++step) env.Step(planner.Plan(env.planner_observation()));
  ASSERT_FALSE(walker->fallen());
  ASSERT_GE(walker->landings().size(), 10u);
  for (const Landing& landing : walker->landings()) {
    EXPECT_LT((landing.actual - landing.planned).norm(), 0.05) << "step " << landing.step;
  }
  EXPECT_GT(walker->state().com.position.x(), 2.0);  // ~0.75 m/s once under way
  EXPECT_LT(walker->torso_tilt(), 0.05);
  EXPECT_NEAR(walker->state().heading, 0.0, 0.05);
  // The MPC sees the measured CoM: it differs from the LIP's exact prediction, but little.
  LipModel lip;
  const auto& steps = env.result().trace.steps;
  ASSERT_GE(steps.size(), 10u);
  for (size_t k = 1; k + 1 < steps.size(); ++k) {
    const ComState predicted = lip.Evolve(steps[k].walker.com, steps[k].walker.stance_foot, 0.4);
    const double error = (steps[k + 1].walker.com.position - predicted.position).norm();
    EXPECT_LT(error, k < 5 ? 0.05 : 0.02) << "step " << k;  // larger while accelerating from rest
  }
  // Joint trajectories are recorded with the trace.
  ASSERT_NE(walker->joint_trace(), nullptr);
  EXPECT_EQ(walker->joint_trace()->names.size(), 12u);
  EXPECT_GE(walker->joint_trace()->samples.size(), 400u);  // every 10 ms for > 4 s
}

// unseen-00: the measured full-body state leaves the LMPC's feasible set at the last re-solve of
// two steps (the LIP walker would end the episode at the first, SPEC 7); the walker lands on the
// last usable plan's footsteps (Recovery::kLastPlan) or its capture steps (kCapture, the default)
// instead and the goal is reached.
TEST(MujocoWalker, WalksThroughAnInfeasibleTouchdownToTheGoalUnderEitherRecovery) {
  for (const Recovery recovery : {Recovery::kLastPlan, Recovery::kCapture}) {
    auto walker = MakeWalker();
    Lmpc lmpc;
    EpisodeParams episode;
    episode.recovery = recovery;
    NavigationEnv env(lmpc, *walker, episode);
    const Scenario scenario = GenerateSuite(SuiteKind::kUnseen, kUnseenSeed).at(0);
    GoalDirectPlanner planner;
    env.Reset(scenario, 1);
    planner.Reset(scenario, 1);
    while (!env.done()) env.Step(planner.Plan(env.planner_observation()));
    EXPECT_EQ(env.result().outcome, Outcome::kSuccess) << RecoveryName(recovery);
    EXPECT_GE(env.result().fallback_steps, 1) << RecoveryName(recovery);
    EXPECT_GE(env.result().solves_infeasible, env.result().fallback_touchdowns) << RecoveryName(recovery);
    if (recovery == Recovery::kLastPlan) {
      EXPECT_GE(env.result().fallback_touchdowns, 1);
    }
    EXPECT_FALSE(walker->fallen()) << RecoveryName(recovery);
  }
}

TEST(MujocoWalker, TurnsAtTheMaximumRateAndWalksStraightUnderPushes) {
  GaitCheckParams gait;
  gait.duration = 12.0;
  gait.seeds = 2;
  auto runs = RunGaitCheck(gait, MujocoWalkerParams{}, LmpcParams{}, {"straight", "turn"});
  ASSERT_TRUE(runs.ok()) << runs.status().message();
  ASSERT_EQ(runs.value().size(), 4u);
  int pushes = 0;
  for (const GaitRun& run : runs.value()) {
    EXPECT_FALSE(run.fell) << run.mode << " seed " << run.seed;
    EXPECT_NEAR(run.walked_s, 12.0, 1e-6);
    EXPECT_LT(run.max_landing_error, 0.05);
    pushes += run.pushes;
    if (run.mode == "straight") {
      EXPECT_NEAR(run.mean_speed, 0.5, 0.1);
    } else {
      EXPECT_NEAR(run.turned_rad, gait.turn_rate * 12.0, 0.5);  // about 5.9 rad
    }
  }
  EXPECT_GT(pushes, 10);  // about one step in four
}

// Walks the goal-direct LMPC straight ahead for `steps` walking steps; returns the walker.
std::unique_ptr<MujocoWalker> WalkStraight(const MujocoWalkerParams& params, int steps) {
  auto walker = MakeWalker(params);
  Lmpc lmpc;
  NavigationEnv env(lmpc, *walker);
  Scenario scenario;
  scenario.name = "straight";
  scenario.goal = Eigen::Vector2d(20.0, 0.0);
  GoalDirectPlanner planner;
  env.Reset(scenario, 3);
  planner.Reset(scenario, 3);
  for (int step = 0; step < steps && !env.done(); ++step) env.Step(planner.Plan(env.planner_observation()));
  return walker;
}

TEST(MujocoWalker, AModelMismatchChangesTheSimulatedBodyNotTheControllersModel) {
  const auto nominal = WalkStraight({}, 11);
  MujocoWalkerParams heavy;
  heavy.torso_mass_scale = 1.2;
  const auto mismatched = WalkStraight(heavy, 11);
  const BodyFacts facts = nominal->facts(), heavy_facts = mismatched->facts();
  EXPECT_DOUBLE_EQ(heavy_facts.total_mass, facts.total_mass);  // the controller's model is the loaded one
  double torso = 0.0;
  for (size_t b = 0; b < facts.body_names.size(); ++b)
    if (facts.body_names[b] == "torso") torso = facts.body_masses[b];
  ASSERT_GT(torso, 0.0);
  EXPECT_NEAR(heavy_facts.simulated_total_mass, facts.total_mass + 0.2 * torso, 1e-9);
  EXPECT_DOUBLE_EQ(facts.simulated_total_mass, facts.total_mass);
  // A 20 % heavier torso still walks, on a path that differs from the nominal one.
  EXPECT_FALSE(mismatched->fallen());
  EXPECT_GT((mismatched->state().com.position - nominal->state().com.position).norm(), 1e-3);
  EXPECT_GT(mismatched->state().com.position.x(), 2.0);

  // On ice the same walk slips: landings stray from their footsteps, or the walker falls.
  MujocoWalkerParams ice;
  ice.floor_friction = 0.05;
  const auto slipping = WalkStraight(ice, 11);
  double worst = 0.0;
  for (const Landing& landing : slipping->landings()) worst = std::max(worst, (landing.actual - landing.planned).norm());
  EXPECT_TRUE(slipping->fallen() || worst > 0.05) << "largest landing error " << worst;
}

TEST(MujocoWalker, FallsAreDetectedPhysically) {
  MujocoWalkerParams params;
  params.disturbances.push_probability = 1.0;
  params.disturbances.push_magnitude = 3.0;  // a shove no footstep can catch
  auto walker = MakeWalker(params);
  walker->Reset(RestingState(Eigen::Vector2d::Zero(), 0.0), 5);
  for (int i = 0; i < 100 && !walker->fallen(); ++i) walker->Advance(0.01);
  EXPECT_TRUE(walker->fallen());
  EXPECT_FALSE(walker->Touchdown(Eigen::Vector2d(0.1, -0.2), 0.0));
}

TEST(MujocoWalker, RendersFramesOffscreen) {
  auto walker = MakeWalker();
  const std::string folder = ::testing::TempDir() + "/carrot-frames";
  const Status recording = walker->RecordFrames(folder, 0.1, 160, 120);
  ASSERT_TRUE(recording.ok()) << recording.message();
  walker->Advance(0.35);
  EXPECT_EQ(walker->frames_written(), 4);  // t = 0, 0.1, 0.2, 0.3
  std::ifstream frame(folder + "/frame-00003.png", std::ios::binary);
  char signature[8] = {};
  frame.read(signature, 8);
  EXPECT_EQ(std::string(signature + 1, 3), "PNG");

  // The scenario is drawn in: a disc obstacle beside the robot shows up as its colour.
  auto red_pixels = [](const std::string& path) {
    unsigned char* rgb = nullptr;
    unsigned width = 0, height = 0;
    EXPECT_EQ(lodepng_decode24_file(&rgb, &width, &height, path.c_str()), 0u) << path;
    int count = 0;
    for (unsigned i = 0; rgb != nullptr && i < width * height; ++i) {
      const int r = rgb[3 * i], g = rgb[3 * i + 1], b = rgb[3 * i + 2];
      count += (r > g + 60 && r > b + 60) ? 1 : 0;
    }
    std::free(rgb);
    return count;
  };
  const std::string drawn = ::testing::TempDir() + "/carrot-frames-drawn";
  auto scene = MakeWalker();
  ASSERT_TRUE(scene->RecordFrames(drawn, 0.1, 160, 120).ok());
  scene->ShowInFrames({Obstacle::MakeCircle({{0.0, -1.2}, 0.5}).value()}, Eigen::Vector2d(3.0, 0.0), 0.3);
  scene->Advance(0.05);
  ASSERT_EQ(scene->frames_written(), 1);
  EXPECT_EQ(red_pixels(folder + "/frame-00000.png"), 0);
  EXPECT_GT(red_pixels(drawn + "/frame-00000.png"), 200);  // of 19 200
}

}  // namespace
}  // namespace carrot
