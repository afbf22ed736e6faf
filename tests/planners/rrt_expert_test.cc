#include "carrot/planners/rrt_expert.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>
#include <stdexcept>
#include <string>
#include <vector>

#include "carrot/core/angles.h"
#include "carrot/mpc/lmpc.h"
#include "carrot/sim/episode.h"
#include "carrot/sim/lip_walker.h"

namespace carrot {
namespace {

// Two discs sit across the straight line from the start to the goal.
Scenario TwoObstacles() {
  Scenario scenario;
  scenario.name = "two-obstacles";
  scenario.goal = {7.0, 0.0};
  scenario.obstacles.push_back(Obstacle::MakeCircle({{2.5, 0.1}, 0.7}).value());
  scenario.obstacles.push_back(Obstacle::MakeCircle({{5.0, -0.2}, 0.8}).value());
  return scenario;
}

// What the expert sees standing at the origin with `heading` (map: an empty local map).
PlannerObservation AtOrigin(const Scenario& scenario, const LocalMap& map, double heading = 0.0) {
  PlannerObservation observation;
  observation.scenario = &scenario;
  observation.walker = RestingState({0.0, 0.0}, heading);
  observation.local_map = &map;
  return observation;
}

EpisodeResult RunExpert(const Scenario& scenario, uint64_t seed, const RrtParams& params = {}) {
  RrtExpertPlanner planner(params);
  Lmpc lmpc;
  LipWalker walker;
  return EpisodeRunner().Run(scenario, planner, lmpc, walker, seed);
}

TEST(RrtExpert, SolvesTheTwoObstacleScenarioInEveryOfTenSeeds) {
  const Scenario scenario = TwoObstacles();
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const EpisodeResult result = RunExpert(scenario, seed);
    EXPECT_EQ(result.outcome, Outcome::kSuccess) << "seed " << seed;
    EXPECT_GE(result.min_clearance, 0.25) << "seed " << seed;
  }
}

TEST(RrtExpert, EveryAlgorithmSolvesIt) {
  const Scenario scenario = TwoObstacles();
  for (const std::string& algorithm : RrtAlgorithmNames()) {
    RrtParams params;
    params.algorithm = algorithm;
    params.iterations = algorithm == "rrtstar" ? 1500 : 20000;  // RRT* refines until its budget
    EXPECT_EQ(RunExpert(scenario, 3, params).outcome, Outcome::kSuccess) << algorithm;
  }
}

TEST(RrtExpert, SameSeedSameEpisodeOtherSeedOtherPath) {
  const Scenario scenario = TwoObstacles();
  const EpisodeResult a = RunExpert(scenario, 21), b = RunExpert(scenario, 21);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_DOUBLE_EQ(a.reward, b.reward);
  EXPECT_DOUBLE_EQ(a.time_s, b.time_s);

  RrtParams one;
  one.candidates = 1;
  PathPlanner planner(one);
  const auto p1 = planner.Plan(scenario, Eigen::Vector2d::Zero(), 1);
  const auto p1_again = planner.Plan(scenario, Eigen::Vector2d::Zero(), 1);
  ASSERT_TRUE(p1.ok() && p1_again.ok());
  ASSERT_EQ(p1->size(), p1_again->size());
  for (std::size_t i = 0; i < p1->size(); ++i) EXPECT_EQ((*p1)[i], (*p1_again)[i]);
  bool differs = false;
  for (uint32_t seed = 2; seed < 12 && !differs; ++seed) {
    const auto other = planner.Plan(scenario, Eigen::Vector2d::Zero(), seed);
    ASSERT_TRUE(other.ok());
    differs = other->size() != p1->size() || ((*other)[1] - (*p1)[1]).norm() > 1e-9;
  }
  EXPECT_TRUE(differs) << "RRT ignored its seed";
}

TEST(RrtExpert, PathKeepsTheInflatedClearanceAndEndsAtTheGoal) {
  const Scenario scenario = TwoObstacles();
  const RrtParams params;
  PathPlanner planner(params);
  const auto path = planner.Plan(scenario, Eigen::Vector2d::Zero(), 5);
  ASSERT_TRUE(path.ok()) << path.status().message();
  EXPECT_EQ(path->front(), Eigen::Vector2d(0.0, 0.0));
  EXPECT_EQ(path->back(), scenario.goal);
  const double inflation = params.robot_radius + params.inflation_margin;
  for (std::size_t i = 0; i + 1 < path->size(); ++i) {
    for (int s = 0; s <= 100; ++s) {
      const Eigen::Vector2d p = (*path)[i] + ((*path)[i + 1] - (*path)[i]) * (s / 100.0);
      EXPECT_GT(scenario.Clearance(p), inflation - 1e-9);
    }
  }
  // Shortcut: two discs need no more than a few corners.
  EXPECT_LE(path->size(), 5u);
}

TEST(RrtExpert, TheObservationsExtraClearanceInflatesEveryPlan) {
  const Scenario scenario = TwoObstacles();
  const RrtParams params;
  const double extra = 0.4;  // K = 2 at 0.2 m of localisation error
  const double inflation = params.robot_radius + params.inflation_margin + extra;
  const auto closest = [&](const std::vector<Eigen::Vector2d>& path) {
    double least = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
      for (int s = 0; s <= 100; ++s) least = std::min(least, scenario.Clearance(path[i] + (path[i + 1] - path[i]) * (s / 100.0)));
    return least;
  };
  PathPlanner planner(params);
  const auto plain = planner.Plan(scenario, Eigen::Vector2d::Zero(), 5);
  const auto wide = planner.Plan(scenario, Eigen::Vector2d::Zero(), 5, extra);
  ASSERT_TRUE(plain.ok() && wide.ok());
  EXPECT_LT(closest(plain.value()), inflation);  // the usual path passes closer than the wider margin
  EXPECT_GT(closest(wide.value()), inflation - 1e-9);

  // The expert takes the margin from what it observes.
  RrtExpertPlanner expert(params);
  expert.Reset(scenario, 5);
  const LocalMap map;
  PlannerObservation observation = AtOrigin(scenario, map);
  observation.extra_clearance = extra;
  expert.Plan(observation);
  ASSERT_FALSE(expert.path().empty());
  EXPECT_GT(closest(expert.path()), inflation - 1e-9);
}

TEST(RrtExpert, CommandsStayInsideTheActionBounds) {
  const Scenario scenario = TwoObstacles();
  RrtExpertPlanner planner;
  planner.Reset(scenario, 4);
  const LocalMap map;
  for (double heading : {-3.0, -1.0, 0.0, 1.5, 3.1}) {
    const SubgoalCommand command = planner.Plan(AtOrigin(scenario, map, heading));
    EXPECT_GE(command.action.distance, 0.0);
    EXPECT_LE(command.action.distance, 3.0 + 1e-12);
    EXPECT_LE(std::abs(command.action.direction), kPi / 4 + 1e-12);
  }
}

TEST(RrtExpert, UnreachableGoalFallsBackToGoalDirectAndReportsFailures) {
  Scenario scenario;
  scenario.name = "boxed-in";
  scenario.goal = {5.0, 0.0};
  // A ring of discs around the goal closes every gap wider than the inflated robot.
  for (int i = 0; i < 16; ++i) {
    const double a = 2 * kPi * i / 16;
    scenario.obstacles.push_back(Obstacle::MakeCircle({{5.0 + 1.5 * std::cos(a), 1.5 * std::sin(a)}, 0.4}).value());
  }
  RrtParams params;
  params.iterations = 2000;
  params.candidates = 2;
  RrtExpertPlanner planner(params);
  planner.Reset(scenario, 1);
  const LocalMap map;
  const SubgoalCommand command = planner.Plan(AtOrigin(scenario, map));
  EXPECT_TRUE(planner.path().empty());
  EXPECT_EQ(planner.stats().failures, 1);
  EXPECT_NEAR(command.action.direction, 0.0, 1e-12);  // straight at the goal
  EXPECT_NEAR(command.action.distance, 3.0, 1e-12);
}

// A disc 2.5 m ahead, inside the local map at the start, and one 9 m ahead, outside it.
Scenario NearAndFar() {
  Scenario scenario;
  scenario.name = "near-and-far";
  scenario.goal = {12.0, 0.0};
  scenario.obstacles.push_back(Obstacle::MakeCircle({{2.5, 0.1}, 0.7}).value());
  scenario.obstacles.push_back(Obstacle::MakeCircle({{9.0, -0.2}, 0.8}).value());
  return scenario;
}

TEST(RrtExpert, TheMemoryAndLocalViewsPlanOnlyOnWhatTheLocalMapHasShown) {
  const Scenario scenario = NearAndFar();
  const LocalMap map;
  for (const std::string view : {"global", "memory", "local", "seen"}) {
    RrtParams params;
    params.view = view;
    RrtExpertPlanner expert(params);
    expert.Reset(scenario, 2);
    expert.Plan(AtOrigin(scenario, map));
    // At the start the window (4.5 m ahead) holds the near disc only.
    const std::size_t known_at_start = view == "global" ? 2 : 1;
    EXPECT_EQ(expert.known_map().obstacles.size(), known_at_start) << view;
    EXPECT_EQ(expert.stats().known_obstacles, view == "global" ? 0 : 1) << view;

    // The whole walk: the far disc comes into view and the expert replans around it.
    Lmpc lmpc;
    LipWalker walker;
    const EpisodeResult result = EpisodeRunner().Run(scenario, expert, lmpc, walker, 2);
    EXPECT_EQ(result.outcome, Outcome::kSuccess) << view;
    EXPECT_GE(result.min_clearance, 0.25) << view;
    if (view == "global") {
      EXPECT_EQ(expert.known_map().obstacles.size(), 2u);
      EXPECT_EQ(expert.stats().view_replans, 0);
    } else {
      EXPECT_GE(expert.stats().view_replans, 1) << view;
      // Near the goal the window (1.5 m behind) no longer holds the far disc, which ends 9.8 m
      // along: memory and seen keep both (a disc is known whole), local neither.
      EXPECT_EQ(expert.known_map().obstacles.size(), view == "local" ? 0u : 2u) << view;
    }
  }
}

TEST(RrtExpert, TheViewUsesTheObservedWindowsExtents) {
  // With the window grown to 10 m ahead, the far disc (9 m ahead) is in view from the start.
  const Scenario scenario = NearAndFar();
  const LocalMap map;
  for (const std::string view : {"memory", "local"}) {
    RrtParams params;
    params.view = view;
    RrtExpertPlanner expert(params);
    expert.Reset(scenario, 2);
    PlannerObservation observation = AtOrigin(scenario, map);
    observation.grid.ahead = 10.0;
    expert.Plan(observation);
    EXPECT_EQ(expert.known_map().obstacles.size(), 2u) << view;
    // Shrunk to 1 m ahead, the near disc (from 1.8 m ahead) is out of it too.
    RrtExpertPlanner near_sighted(params);
    near_sighted.Reset(scenario, 2);
    observation.grid.ahead = 1.0;
    near_sighted.Plan(observation);
    EXPECT_EQ(near_sighted.known_map().obstacles.size(), 0u) << view;
  }
}

TEST(RrtExpert, TheLocalViewKnowsOnlyThePartOfAWallInItsWindow) {
  // A wall 10 m long, 3 m ahead, across the way; the window spans 3 m to each side.
  Scenario scenario;
  scenario.name = "long-wall";
  scenario.goal = {8.0, 0.0};
  scenario.obstacles.push_back(Obstacle::MakePolygon({{{3.0, -5.0}, {3.3, -5.0}, {3.3, 5.0}, {3.0, 5.0}}}).value());
  const LocalMap map;
  for (const std::string view : {"memory", "local"}) {
    RrtParams params;
    params.view = view;
    RrtExpertPlanner expert(params);
    expert.Reset(scenario, 3);
    expert.Plan(AtOrigin(scenario, map));
    ASSERT_EQ(expert.known_map().obstacles.size(), 1u) << view;
    const Obstacle& known = expert.known_map().obstacles[0];
    ASSERT_EQ(known.type(), ShapeType::kPolygon);
    double reach = 0.0;
    for (const Eigen::Vector2d& v : known.polygon().vertices) reach = std::max(reach, std::abs(v.y()));
    EXPECT_NEAR(reach, view == "memory" ? 5.0 : 3.0, 1e-9) << view;  // memory knows it whole
    // Its first plan passes the known end of the wall, inside the window.
    double widest = 0.0;
    for (const Eigen::Vector2d& v : expert.path()) widest = std::max(widest, std::abs(v.y()));
    if (view == "local") {
      EXPECT_LT(widest, 5.0);
    } else {
      EXPECT_GT(widest, 5.0);
    }
  }
}

Polygon Box(double x0, double y0, double x1, double y1) {
  return Polygon{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

// A seen polygon's parts grow by the union with each cut; a union that comes out invalid (here
// from a self-crossing cut, which Boost.Geometry unites into a self-crossing ring) keeps the
// known parts, and the cut's valid pieces are known for this step only.
TEST(RrtExpert, ASeenUnionThatFailsKeepsTheKnownPartsAndTheCutForOneStep) {
  const std::vector<Obstacle> known = {Obstacle::MakePolygon(Box(0, 0, 1, 1)).value()};
  const SeenUpdate grown = UniteSeenParts(known, {Box(0.5, 0, 2, 1)});
  EXPECT_TRUE(grown.united);
  ASSERT_EQ(grown.parts.size(), 1u);
  EXPECT_NEAR(std::abs(SignedArea(grown.parts[0].polygon().vertices)), 2.0, 1e-9);
  EXPECT_TRUE(grown.this_step.empty());
  const SeenUpdate apart = UniteSeenParts(known, {Box(5, 5, 6, 6)});
  EXPECT_TRUE(apart.united);
  EXPECT_EQ(apart.parts.size(), 2u);

  const Polygon bow_tie{{{0.5, 0.5}, {2, 2}, {2, 0.5}, {0.5, 2}}};
  ASSERT_FALSE(Obstacle::MakePolygon(bow_tie).ok());
  const SeenUpdate refused = UniteSeenParts(known, {bow_tie, Box(5, 5, 6, 6)});
  EXPECT_FALSE(refused.united);
  ASSERT_EQ(refused.parts.size(), 1u);
  EXPECT_EQ(refused.parts[0].polygon().vertices, known[0].polygon().vertices);
  ASSERT_EQ(refused.this_step.size(), 1u);  // the box; the self-crossing piece is no obstacle
  EXPECT_NEAR(std::abs(SignedArea(refused.this_step[0].polygon().vertices)), 1.0, 1e-9);
}

// The seen view keeps of a wall what its windows have shown: the union of the cuts, which grows
// as the robot moves and never shrinks, between local (this window's cut) and memory (whole).
TEST(RrtExpert, TheSeenViewKeepsThePartsOfAWallItsWindowsHaveShown) {
  Scenario scenario;
  scenario.name = "long-wall";
  scenario.goal = {8.0, 0.0};
  scenario.obstacles.push_back(Obstacle::MakePolygon({{{3.0, -5.0}, {3.3, -5.0}, {3.3, 5.0}, {3.0, 5.0}}}).value());
  const LocalMap map;
  const auto extent = [](const RrtExpertPlanner& expert) {  // (lowest y, highest y) of what it knows
    double low = std::numeric_limits<double>::infinity(), high = -low;
    for (const Obstacle& o : expert.known_map().obstacles) {
      for (const Eigen::Vector2d& v : o.polygon().vertices) {
        low = std::min(low, v.y());
        high = std::max(high, v.y());
      }
    }
    return std::pair<double, double>(low, high);
  };
  std::map<std::string, std::vector<std::pair<double, double>>> seen_extents;
  for (const std::string view : {"local", "seen", "memory"}) {
    RrtParams params;
    params.view = view;
    RrtExpertPlanner expert(params);
    expert.Reset(scenario, 3);
    // At the origin the window spans y in [-3, 3]; then the robot stands at y = 1.5 and y = -1.
    for (const double y : {0.0, 1.5, -1.0}) {
      PlannerObservation observation = AtOrigin(scenario, map);
      observation.walker = RestingState({0.0, y}, 0.0);
      observation.step = y == 0.0 ? 0 : 1;
      expert.Plan(observation);
      ASSERT_FALSE(expert.known_map().obstacles.empty()) << view;
      seen_extents[view].push_back(extent(expert));
    }
  }
  const auto near = [](std::pair<double, double> a, double low, double high) {
    return std::abs(a.first - low) < 1e-6 && std::abs(a.second - high) < 1e-6;
  };
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(near(seen_extents["memory"][i], -5.0, 5.0)) << i;
  EXPECT_TRUE(near(seen_extents["local"][0], -3.0, 3.0));
  EXPECT_TRUE(near(seen_extents["local"][1], -1.5, 4.5));
  EXPECT_TRUE(near(seen_extents["local"][2], -4.0, 2.0));
  EXPECT_TRUE(near(seen_extents["seen"][0], -3.0, 3.0));
  EXPECT_TRUE(near(seen_extents["seen"][1], -3.0, 4.5));
  EXPECT_TRUE(near(seen_extents["seen"][2], -4.0, 4.5));
}

TEST(RrtExpert, TheGuideOfAGuidedPolicyIsTheExpertWithTheLocalView) {
  SubgoalParams subgoal;
  subgoal.max_distance = 2.5;
  const RrtParams guide = GuideRrtParams(subgoal);
  EXPECT_EQ(guide.view, "local");
  EXPECT_EQ(guide.subgoal.max_distance, 2.5);
  EXPECT_EQ(guide.iterations, RrtParams{}.iterations);
  EXPECT_TRUE(ValidateRrtParams(guide).ok());
  // It may also remember what its window has shown, but never plan on the whole map.
  EXPECT_EQ(GuideRrtParams(subgoal, "memory").view, "memory");
  EXPECT_TRUE(ValidateRrtParams(GuideRrtParams(subgoal, "memory")).ok());
  EXPECT_THROW(GuideRrtParams(subgoal, "global"), std::invalid_argument);
  EXPECT_EQ(GuideRrtParams(subgoal, "seen").view, "seen");
  EXPECT_EQ(GuideViewNames(), (std::vector<std::string>{"local", "memory", "seen"}));
}

TEST(RrtExpert, AnUnknownViewIsRefusedWithTheNamesThereAre) {
  RrtParams params;
  params.view = "oracle";
  const Status status = ValidateRrtParams(params);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("unknown RRT view 'oracle' (available: global, memory, local, seen)"), std::string::npos);
  // Constructing an expert with it is a programmer error (the CLI and MakeStack validate first).
  EXPECT_THROW(RrtExpertPlanner{params}, std::invalid_argument);
  EXPECT_FALSE(ParseRrtView("oracle").ok());
  EXPECT_EQ(*ParseRrtView("local"), RrtView::kLocal);
}

}  // namespace
}  // namespace carrot
