#include "carrot/eval/robustness.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "test_episodes.h"

namespace carrot {
namespace {

using testing_episodes::Episode;

TEST(Robustness, EveryDisturbanceHasItsNominalLevelAndRunArguments) {
  ASSERT_FALSE(DisturbanceSweeps().empty());
  for (const auto& sweep : DisturbanceSweeps()) {
    ASSERT_GE(sweep.levels.size(), 2u) << sweep.name;
    EXPECT_NE(std::find(sweep.levels.begin(), sweep.levels.end(), sweep.nominal), sweep.levels.end()) << sweep.name;
    EXPECT_TRUE(std::is_sorted(sweep.levels.begin(), sweep.levels.end())) << sweep.name;
    EXPECT_TRUE(DisturbanceRunArguments(sweep.name, sweep.nominal).empty()) << sweep.name;
    for (double level : sweep.levels) {
      if (level != sweep.nominal) {
        EXPECT_FALSE(DisturbanceRunArguments(sweep.name, level).empty()) << sweep.name;
      }
    }
  }
  const auto localisation = DisturbanceRunArguments("localisation", 0.05);
  ASSERT_EQ(localisation.size(), 4u);
  EXPECT_EQ(localisation[0], "--position-noise");
  EXPECT_EQ(localisation[1], "0.05");
  EXPECT_NEAR(std::stod(localisation[3]), 2.0 * 3.14159265358979 / 180.0, 1e-3);  // 5 cm with 2 degrees
  EXPECT_EQ(DisturbanceRunArguments("push", 0.1)[3], "0.1");
  EXPECT_EQ(FindDisturbance("no-such"), nullptr);
  EXPECT_EQ(DisturbanceRunArguments("torso-mass", 1.2)[0], "--torso-mass-scale");
  EXPECT_TRUE(FindDisturbance("torso-mass")->Has("mujoco"));
  EXPECT_FALSE(FindDisturbance("torso-mass")->Has("lip"));
  EXPECT_FALSE(FindDisturbance("velocity-noise")->Has("mujoco"));
  EXPECT_TRUE(FindDisturbance("push")->Has("lip") && FindDisturbance("push")->Has("mujoco"));
}

TEST(Robustness, CollisionsAreSplitByTheirCause) {
  EpisodeResult verified = Episode("a", 0, Outcome::kCollision, 4.0, -70.0);
  EpisodeResult slack = verified;
  slack.solves_relaxed = 2;
  EpisodeResult no_plan = verified;
  no_plan.solves_infeasible = 1;
  EpisodeResult walked_on = verified;
  walked_on.fallback_steps = 1;
  EXPECT_EQ(CauseOfCollision(verified), CollisionCause::kVerified);
  EXPECT_EQ(CauseOfCollision(slack), CollisionCause::kSlack);
  EXPECT_EQ(CauseOfCollision(no_plan), CollisionCause::kNoVerifiedPlan);
  EXPECT_EQ(CauseOfCollision(walked_on), CollisionCause::kNoVerifiedPlan);

  const std::vector<EpisodeResult> episodes = {Episode("a", 0, Outcome::kSuccess, 10.0, 120.0),
                                               Episode("b", 0, Outcome::kFall, 2.0, -80.0),
                                               Episode("c", 0, Outcome::kTimeout, 60.0, 5.0),
                                               verified, slack, no_plan,
                                               Episode("d", 0, Outcome::kSuccess, 12.0, 118.0),
                                               Episode("e", 0, Outcome::kSuccess, 8.0, 125.0)};
  const RobustnessRow row = SummariseRobustness("lmpc", "push", 0.1, episodes);
  EXPECT_EQ(row.episodes, 8);
  EXPECT_DOUBLE_EQ(row.success_rate, 3.0 / 8.0);
  EXPECT_EQ(row.collisions, 3);
  EXPECT_EQ(row.collisions_verified, 1);
  EXPECT_EQ(row.collisions_slack, 1);
  EXPECT_EQ(row.collisions_no_plan, 1);
  EXPECT_EQ(row.falls, 1);
  EXPECT_EQ(row.timeouts, 1);
}

Robustness Sweep() {
  Robustness r;
  r.suite = "unseen";
  r.methods = {"lmpc", "sac-demo"};
  r.disturbances = {"push"};
  const double rates[2][5] = {{0.9, 0.85, 0.7, 0.9, 0.2}, {0.6, 0.9, 0.9, 0.9, 0.9}};
  const auto& levels = FindDisturbance("push")->levels;
  for (int m = 0; m < 2; ++m) {
    for (size_t i = 0; i < levels.size(); ++i) {
      RobustnessRow row;
      row.method = r.methods[m];
      row.disturbance = "push";
      row.level = levels[i];
      row.episodes = 100;
      row.success_rate = rates[m][i];
      r.rows.push_back(row);
    }
  }
  return r;
}

TEST(Robustness, TheLevelsAboveARateStopAtTheFirstDrop) {
  Robustness r = Sweep();
  const LevelRange lmpc = LevelsAtOrAbove(r, "lmpc", "push", 0.8);
  EXPECT_TRUE(lmpc.held);
  EXPECT_DOUBLE_EQ(lmpc.low, 0.0);
  EXPECT_DOUBLE_EQ(lmpc.high, 0.05);  // 0.7 at 0.1, even though 0.2 is back at 0.9
  EXPECT_FALSE(LevelsAtOrAbove(r, "sac-demo", "push", 0.8).held);  // below undisturbed
  EXPECT_DOUBLE_EQ(LevelsAtOrAbove(r, "sac-demo", "push", 0.5).high, 0.3);

  // A two-sided sweep goes outward from its nominal level both ways.
  const double masses[5] = {0.5, 0.85, 0.95, 0.9, 0.6};  // levels 0.8 .. 1.2, nominal 1.0
  for (int i = 0; i < 5; ++i) {
    RobustnessRow row;
    row.method = "lmpc";
    row.disturbance = "torso-mass";
    row.level = FindDisturbance("torso-mass")->levels[i];
    row.success_rate = masses[i];
    r.rows.push_back(row);
  }
  const LevelRange mass = LevelsAtOrAbove(r, "lmpc", "torso-mass", 0.8);
  EXPECT_DOUBLE_EQ(mass.low, 0.9);
  EXPECT_DOUBLE_EQ(mass.high, 1.1);
}

TEST(Robustness, JsonHasOneRowPerMethodDisturbanceAndLevel) {
  Robustness r = Sweep();
  r.rows[1].collisions = 2;
  r.rows[1].collisions_slack = 2;
  r.rows[2].error = "carrot run exited with code 1";
  const auto json = nlohmann::json::parse(RobustnessJson(r));
  EXPECT_EQ(json["format"], "carrot-robustness");
  ASSERT_EQ(json["rows"].size(), 10u);
  const auto& row = json["rows"][1];
  for (const char* field : {"method", "disturbance", "level", "success_rate", "collisions", "falls"})
    EXPECT_TRUE(row.contains(field)) << field;
  EXPECT_EQ(row["collision_causes"]["obstacle_slack"], 2);
  EXPECT_EQ(json["rows"][2]["status"], "failed");
  EXPECT_EQ(json["disturbances"][0]["levels"].size(), 5u);
  const std::string md = RobustnessMarkdown(r);
  EXPECT_NE(md.find("| lmpc | 90.0 / 0 / 0 | 85.0 / 2 (0v 2s 0n) / 0 | failed |"), std::string::npos) << md;
  EXPECT_NE(md.find("| sac-demo | 60.0 / 0 / 0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("below undisturbed |"), std::string::npos) << md;
  EXPECT_NE(md.find("up to 0.05 |"), std::string::npos) << md;
  EXPECT_FALSE(json.contains("recovery"));  // the LIP walker has none
  r.walker = "mujoco";
  EXPECT_EQ(nlohmann::json::parse(RobustnessJson(r))["recovery"], "capture");

  // The uncertainty clearance is recorded, and said above the localisation table only.
  EXPECT_EQ(json["uncertainty_clearance"], 2.0);
  const std::string said = "keep 1.5 x the position std as extra clearance";
  r.uncertainty_clearance = 1.5;
  EXPECT_EQ(nlohmann::json::parse(RobustnessJson(r))["uncertainty_clearance"], 1.5);
  EXPECT_EQ(RobustnessMarkdown(r).find(said), std::string::npos);  // this sweep has no localisation
  r.disturbances.push_back("localisation");
  EXPECT_NE(RobustnessMarkdown(r).find(said), std::string::npos);
}

}  // namespace
}  // namespace carrot
