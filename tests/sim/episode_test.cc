#include "carrot/sim/episode.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "carrot/core/angles.h"
#include "carrot/core/base64.h"
#include "carrot/mpc/lmpc.h"
#include "carrot/planners/goal_direct.h"
#include "carrot/sim/lip_walker.h"
#include "carrot/sim/trajectory_io.h"
#include "carrot/world/generator.h"
#include "carrot/world/scenario_io.h"

namespace carrot {
namespace {

Scenario EmptyScenario(const Eigen::Vector2d& goal) {
  Scenario scenario;
  scenario.name = "empty";
  scenario.goal = goal;
  return scenario;
}

// A planner that always commands the same polar action (subgoal-following mode).
class FixedActionPlanner final : public SubgoalPlanner {
 public:
  explicit FixedActionPlanner(SubgoalAction action) : action_(action) {}
  std::string name() const override { return "fixed"; }
  void Reset(const Scenario&, uint64_t) override {}
  SubgoalCommand Plan(const PlannerObservation& observation) override {
    return CommandFromAction(action_, observation.walker, SubgoalParams{});
  }

 private:
  SubgoalAction action_;
};

// Smallest distance from the continuous LIP CoM path to any obstacle, re-simulated at 1 ms from
// each recorded step start with its stance foot (independent of the episode's own sampling).
double ContinuousClearance(const Scenario& scenario, const EpisodeResult& result) {
  const LipModel lip;
  double clearance = std::numeric_limits<double>::infinity();
  for (const auto& step : result.trace.steps) {
    for (int ms = 0; ms <= 400; ++ms) {
      const ComState s = lip.Evolve(step.walker.com, step.walker.stance_foot, ms * 1e-3);
      clearance = std::min(clearance, scenario.Clearance(s.position));
    }
  }
  return clearance;
}

// One goal-direct LMPC episode on the undisturbed LIP walker.
EpisodeResult RunGoalDirect(const Scenario& scenario, uint64_t seed, bool record_trace) {
  GoalDirectPlanner planner;
  Lmpc lmpc;
  LipWalker walker;
  EpisodeParams params;
  params.record_trace = record_trace;
  return EpisodeRunner(params).Run(scenario, planner, lmpc, walker, seed);
}

TEST(Episode, ObstacleFreeWalkReachesTheGoal) {
  const Scenario scenario = EmptyScenario({6.0, 0.0});
  const EpisodeResult result = RunGoalDirect(scenario, 1, /*record_trace=*/false);
  EXPECT_EQ(result.outcome, Outcome::kSuccess);
  // 5.7 m at no more than 0.8 m/s takes at least 7.1 s; a sane gait needs well under 30 s.
  EXPECT_GT(result.time_s, 5.7 / 0.8);
  EXPECT_LT(result.time_s, 30.0);
  EXPECT_EQ(result.solves_infeasible, 0);
  EXPECT_LE(result.solves, result.steps * 8);  // 20 Hz re-solves: 8 per 0.4 s step
  EXPECT_GT(result.solves, (result.steps - 1) * 8);
  EXPECT_GT(result.reward, 40.0);  // the goal bonus is at least 40
}

TEST(Episode, WallOfObstaclesStopsOrDetoursWithoutCollision) {
  Scenario scenario = EmptyScenario({8.0, 0.0});
  scenario.name = "wall";
  for (double y = -3.0; y <= 3.0; y += 0.75)
    scenario.obstacles.push_back(Obstacle::MakeCircle({{4.0, y}, 0.45}).value());
  const EpisodeResult result = RunGoalDirect(scenario, 1, /*record_trace=*/true);
  EXPECT_NE(result.outcome, Outcome::kCollision);
  EXPECT_TRUE(result.outcome == Outcome::kTimeout || result.outcome == Outcome::kSuccess);
  EXPECT_GE(ContinuousClearance(scenario, result), 0.25);
  // It got close to the wall and was held there, not beyond it.
  double max_x = -1.0;
  for (const auto& s : result.trace.path) max_x = std::max(max_x, s.position.x());
  if (result.outcome == Outcome::kTimeout) {
    EXPECT_GT(max_x, 2.5);
    EXPECT_LT(max_x, 4.0);
  }
}

TEST(Episode, CbfKeepsTheContinuousPathClearWheneverTheQpWasFeasible) {
  std::vector<Scenario> scenarios = *EmbeddedSuite("unseen");
  const auto train = *EmbeddedSuite("train");
  scenarios.insert(scenarios.end(), train.begin() + 20, train.end());  // the 2-, 6- and 8-obstacle ones
  GoalDirectPlanner planner;
  Lmpc lmpc;
  LipWalker walker;
  EpisodeParams params;
  params.record_trace = true;
  EpisodeRunner runner(params);
  int feasible_episodes = 0;
  for (size_t i = 0; i < scenarios.size(); ++i) {
    const EpisodeResult result = runner.Run(scenarios[i], planner, lmpc, walker, MixSeed(5, i));
    if (result.solves_relaxed || result.solves_infeasible || result.solves_failed) continue;
    ++feasible_episodes;
    EXPECT_NE(result.outcome, Outcome::kCollision) << scenarios[i].name;
    EXPECT_GE(ContinuousClearance(scenarios[i], result), 0.25) << scenarios[i].name;
  }
  EXPECT_GE(feasible_episodes, 40);
}

TEST(Episode, SubgoalModeTurnsAtPhiOverNT) {
  const Scenario scenario = EmptyScenario({100.0, 100.0});
  for (const SubgoalAction action : {SubgoalAction{2.0, kPi / 8}, SubgoalAction{1.0, -kPi / 4}, SubgoalAction{3.0, 0.0},
                                     SubgoalAction{0.5, kPi / 10}}) {
    FixedActionPlanner planner(action);
    Lmpc lmpc;
    LipWalker walker;
    EpisodeParams params;
    params.max_steps = 10;
    params.record_trace = true;
    EpisodeRunner runner(params);
    const EpisodeResult result = runner.Run(scenario, planner, lmpc, walker, 1);
    ASSERT_EQ(result.outcome, Outcome::kTimeout) << action.distance << " " << action.direction;
    const double omega = action.direction / (3 * 0.4);
    for (const auto& step : result.trace.steps) EXPECT_NEAR(step.turn_rate, omega, 1e-12);
    // The heading integrates omega over every step after the first.
    const double turned = WrapAngle(walker.state().heading - scenario.InitialHeading());
    EXPECT_NEAR(turned, WrapAngle(9 * 0.4 * omega), 1e-9);
    EXPECT_EQ(result.solves_infeasible, 0);
  }
}

TEST(Episode, SameSeedSameEpisodeAndDisturbancesOffByDefault) {
  const Scenario scenario = EmbeddedSuite("unseen")->at(3);
  GoalDirectPlanner planner;
  Lmpc lmpc;
  LipWalker walker;
  EpisodeRunner runner;
  const EpisodeResult a = runner.Run(scenario, planner, lmpc, walker, 11);
  const EpisodeResult b = runner.Run(scenario, planner, lmpc, walker, 11);
  const EpisodeResult c = runner.Run(scenario, planner, lmpc, walker, 12);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.reward, b.reward);
  EXPECT_EQ(a.reward, c.reward);  // the LMPC and the undisturbed walker are deterministic

  LipWalker noisy(LipParams{}, DisturbanceParams{0.05, 0.3, 0.2});
  const EpisodeResult d = runner.Run(scenario, planner, lmpc, noisy, 11);
  const EpisodeResult e = runner.Run(scenario, planner, lmpc, noisy, 12);
  EXPECT_NE(d.reward, a.reward);
  EXPECT_NE(d.reward, e.reward);
}

TEST(Episode, TrajectoryFileHasTheDocumentedFields) {
  const Scenario scenario = EmbeddedSuite("train")->at(12);
  const EpisodeResult result = RunGoalDirect(scenario, 1, /*record_trace=*/true);
  const auto folder = std::filesystem::path(testing::TempDir()) / "carrot_trace_test";
  ASSERT_TRUE(WriteEpisodeTrace(result, scenario, folder).ok());
  std::ifstream in(folder / (scenario.name + "-trial0.json"));
  ASSERT_TRUE(in);
  const nlohmann::json json = nlohmann::json::parse(in);
  EXPECT_EQ(json["format"], "carrot-trajectory");
  EXPECT_EQ(json["outcome"], OutcomeName(result.outcome));
  EXPECT_EQ(json["steps_detail"].size(), static_cast<size_t>(result.steps));
  EXPECT_EQ(json["path"]["x"].size(), result.trace.path.size());
  EXPECT_EQ(json["solves"]["solve_us"].size(), static_cast<size_t>(result.solves));
  for (const char* key : {"footstep", "heading", "velocity", "turn_rate", "stance", "reward", "action"})
    EXPECT_TRUE(json["steps_detail"][0].contains(key)) << key;
}

// Trajectory format 2: what the viewer draws. The grid of each step is the one the planner saw,
// packed one bit per cell; each solve keeps its planned footsteps and its CBF half-planes.
TEST(Episode, TrajectoryFileKeepsGridsPlansAndHalfPlanes) {
  const auto parsed = ParseScenarios(
      "{name: ahead, start: {x: 0, y: 0}, goal: {x: 6, y: 0}, obstacles: "
      "[{type: circle, center: [3, 0.9], radius: 0.4}, {type: polygon, vertices: [[2, -2], [3, -1.5], [2.5, -1]]}]}",
      "test");
  ASSERT_TRUE(parsed.ok()) << parsed.status().message();
  const Scenario scenario = parsed->front();
  const EpisodeResult result = RunGoalDirect(scenario, 1, /*record_trace=*/true);
  const nlohmann::json json = nlohmann::json::parse(EpisodeTraceJson(result, scenario));
  EXPECT_EQ(json["format_version"], 2);
  const auto& steps = json["steps_detail"];
  int occupied_steps = 0;
  for (size_t i = 0; i < steps.size(); ++i) {
    const auto bytes = DecodeBase64(steps[i]["grid"].get<std::string>());
    ASSERT_TRUE(bytes.has_value());
    ASSERT_EQ(bytes->size(), 512u);
    const auto& cells = result.trace.steps[i].grid.cells();
    for (size_t c = 0; c < cells.size(); ++c) ASSERT_EQ(((*bytes)[c / 8] >> (c % 8)) & 1, cells[c]) << i << " " << c;
    occupied_steps += result.trace.steps[i].grid.CountOccupied() > 0;
  }
  EXPECT_GT(occupied_steps, 0);  // the obstacles were seen

  const auto& solves = json["solves"];
  ASSERT_EQ(solves["footsteps"].size(), static_cast<size_t>(result.solves));
  ASSERT_EQ(solves["half_planes"].size(), static_cast<size_t>(result.solves));
  const LmpcParams lmpc;
  int planes = 0;
  for (size_t j = 0; j < solves["footsteps"].size(); ++j) {
    const bool usable = solves["status"][j] != "infeasible" && solves["status"][j] != "solver_failure";
    EXPECT_EQ(solves["footsteps"][j].size(), usable ? static_cast<size_t>(lmpc.horizon) : 0u);
    EXPECT_EQ(solves["half_planes"][j].size(), static_cast<size_t>(solves["obstacles"][j].get<int>()));
    const int relaxed = solves["relaxed_obstacles"][j].get<int>();
    EXPECT_LE(relaxed, solves["obstacles"][j].get<int>());
    if (solves["status"][j] == "optimal") {
      EXPECT_EQ(relaxed, 0) << j;
    }
    if (solves["status"][j] == "obstacle_relaxed") {
      EXPECT_GT(relaxed, 0) << j;
    }
    for (const auto& plane : solves["half_planes"][j]) {
      const Eigen::Vector2d point(plane[0], plane[1]), normal(plane[2], plane[3]);
      EXPECT_NEAR(normal.norm(), 1.0, 2e-4);
      EXPECT_NEAR(plane[4].get<double>(), lmpc.robot_radius + lmpc.cbf_margin, 1e-9);
      EXPECT_NEAR(scenario.Clearance(point), 0.0, 2e-4);  // on an obstacle's boundary
      ++planes;
    }
  }
  EXPECT_GT(planes, 0);
  // The first solve's plan starts with the footstep the first step landed on (LIP walker).
  EXPECT_NEAR(solves["footsteps"][0][0][0].get<double>(), result.trace.steps[0].footstep.x(), 0.05);
}

}  // namespace
}  // namespace carrot
