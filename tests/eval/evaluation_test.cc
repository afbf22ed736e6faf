#include "carrot/eval/evaluation.h"

#include <gtest/gtest.h>

#include "test_episodes.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "carrot/eval/run_json.h"

namespace carrot {
namespace {

namespace fs = std::filesystem;

using testing_episodes::Episode;

MethodResult Result(const std::string& method, const std::string& error, std::vector<EpisodeResult> episodes) {
  MethodResult result;
  result.method = method;
  result.suite = "train";
  result.error = error;
  result.episodes = std::move(episodes);
  if (result.ok()) result.summary = Summarise(result.episodes, method, "train");
  return result;
}

fs::path PoliciesFolder() {
  const fs::path folder = fs::path(testing::TempDir()) / "evaluation_test_policies";
  fs::create_directories(folder / "sac-demo");
  std::ofstream(folder / "sac-demo" / "policy.pt") << "x";
  std::ofstream(folder / "sac-demo" / "episodes.jsonl") << "";
  return folder;
}

TEST(Evaluation, ResolvesPlannersAlgorithmsFoldersFilesAndNames) {
  const fs::path policies = PoliciesFolder();
  const MethodSpec lmpc = ResolveMethod("lmpc", policies.string());
  EXPECT_EQ(lmpc.planner, "lmpc");
  EXPECT_TRUE(lmpc.error.empty());

  const MethodSpec committed = ResolveMethod("sac-demo", policies.string());
  EXPECT_EQ(committed.planner, "policy");
  EXPECT_EQ(committed.policy_path, (policies / "sac-demo" / "policy.pt").string());
  EXPECT_TRUE(committed.error.empty());

  const MethodSpec missing = ResolveMethod("ppo", policies.string());
  EXPECT_NE(missing.error.find("no committed policy"), std::string::npos) << missing.error;

  const MethodSpec folder = ResolveMethod("mine=" + (policies / "sac-demo").string(), policies.string());
  EXPECT_EQ(folder.name, "mine");
  EXPECT_EQ(folder.run_folder, (policies / "sac-demo").string());
  EXPECT_TRUE(folder.error.empty());

  const MethodSpec file = ResolveMethod((policies / "sac-demo" / "policy.pt").string(), policies.string());
  EXPECT_EQ(file.name, "sac-demo");  // a file named policy.pt takes its folder's name
  EXPECT_EQ(file.run_folder, (policies / "sac-demo").string());

  const MethodSpec unknown = ResolveMethod("teleport", policies.string());
  EXPECT_NE(unknown.error.find("unknown method 'teleport'"), std::string::npos) << unknown.error;

  const auto defaults = DefaultMethods(policies.string());
  EXPECT_EQ(defaults, (std::vector<std::string>{"lmpc", "rrt-lmpc", "nmpc", "sac-demo"}));
}

TEST(Evaluation, RunJsonRoundTripsTheEpisodes) {
  std::vector<EpisodeResult> episodes = {Episode("a", 0, Outcome::kSuccess, 10, 120),
                                         Episode("b", 1, Outcome::kCollision, 4, -70)};
  episodes[0].plan_calls = 25;
  episodes[0].plan_us_sum = 100;
  episodes[1].min_clearance = std::numeric_limits<double>::infinity();
  episodes[1].fallback_steps = 3;
  episodes[1].fallback_touchdowns = 2;
  episodes[0].diagnostics.term_sums.obstacle = 7.5;
  episodes[0].diagnostics.term_sums.terminal = 91.0;
  episodes[0].diagnostics.discounted_return = 80.5;
  episodes[0].diagnostics.path_length = 12.25;
  episodes[0].diagnostics.straight_line = 10.0;
  episodes[0].diagnostics.turn_rate_change_sum = 1.5;
  episodes[0].diagnostics.steering_changes = 24;
  const Summary summary = Summarise(episodes, "lmpc", "s");
  auto parsed = ParseRunJson(RunJson(summary, episodes), "run.json");
  ASSERT_TRUE(parsed.ok()) << parsed.status().message();
  ASSERT_EQ(parsed->size(), 2u);
  EXPECT_EQ(parsed.value()[1].outcome, Outcome::kCollision);
  EXPECT_EQ(parsed.value()[1].trial, 1);
  EXPECT_DOUBLE_EQ(parsed.value()[0].reward, 120);
  EXPECT_EQ(parsed.value()[0].plan_calls, 25);
  EXPECT_TRUE(std::isinf(parsed.value()[1].min_clearance));
  EXPECT_EQ(parsed.value()[1].fallback_steps, 3);
  EXPECT_EQ(parsed.value()[1].fallback_touchdowns, 2);
  const EpisodeDiagnostics& d = parsed.value()[0].diagnostics;
  EXPECT_DOUBLE_EQ(d.term_sums.obstacle, 7.5);
  EXPECT_DOUBLE_EQ(d.term_sums.terminal, 91.0);
  EXPECT_DOUBLE_EQ(d.discounted_return, 80.5);
  EXPECT_DOUBLE_EQ(d.path_length, 12.25);
  EXPECT_DOUBLE_EQ(d.straight_line, 10.0);
  EXPECT_DOUBLE_EQ(d.turn_rate_change_sum, 1.5);
  EXPECT_EQ(d.steering_changes, 24);
  EXPECT_DOUBLE_EQ(Summarise(parsed.value(), "lmpc", "s").path_ratio, 1.225);

  const auto bad = ParseRunJson(R"({"episodes": [{"scenario": "a", "trial": 0, "outcome": "flew", "steps": 1,
                                     "time_s": 1, "reward": 0}]})", "run.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("run.json: episodes[0]: field 'outcome'"), std::string::npos);
  EXPECT_FALSE(ParseRunJson("not json", "run.json").ok());
}

// Fuzz findings (fuzz/fuzz_run_json.cc): a seed of 1.37572e+20 was converted to uint64_t and a
// trial of 1e300 to int (undefined behaviour), a non-text planner threw out of ParseRunJson,
// and negative steps, times and counts were accepted. Each is now refused, naming the field.
TEST(Evaluation, RunJsonRefusesFieldsNoRunWrites) {
  auto message = [](const std::string& text) {
    const auto parsed = ParseRunJson(text, "run.json");
    EXPECT_FALSE(parsed.ok()) << text;
    return parsed.ok() ? std::string() : parsed.status().message();
  };
  auto episode = [](const std::string& field, const std::string& value) {
    nlohmann::json item = nlohmann::json::parse(
        R"({"scenario": "a", "trial": 0, "outcome": "success", "steps": 3, "time_s": 1.2, "reward": 5})");
    item[field] = nlohmann::json::parse(value);
    return nlohmann::json{{"episodes", {item}}}.dump();
  };
  EXPECT_EQ(message(R"({"planner": 5, "episodes": []})"), "run.json: field 'planner' is not a text");
  EXPECT_EQ(message(episode("trial", "1e300")), "run.json: episodes[0]: field 'trial' must be an integer >= 0");
  EXPECT_EQ(message(episode("steps", "-3")), "run.json: episodes[0]: field 'steps' must be an integer >= 0");
  EXPECT_EQ(message(episode("steps", "2147483648")), "run.json: episodes[0]: field 'steps' must be an integer >= 0");
  EXPECT_EQ(message(episode("time_s", "-1.5")), "run.json: episodes[0]: field 'time_s' must be a finite number >= 0");
  EXPECT_EQ(message(episode("mpc_solves", "-1")), "run.json: episodes[0]: field 'mpc_solves' must be an integer >= 0");
  EXPECT_EQ(message(episode("seed", "-7")), "run.json: episodes[0]: field 'seed' must be an integer >= 0");
  EXPECT_EQ(message(episode("seed", "1.37572e+20")), "run.json: episodes[0]: field 'seed' must be an integer >= 0");
  EXPECT_EQ(message(episode("reward", "\"x\"")), "run.json: episodes[0]: field 'reward' must be a finite number");
  EXPECT_EQ(message(episode("reward_terms", "[1]")),
            "run.json: episodes[0]: field 'reward_terms' must be an object");
  EXPECT_EQ(message(episode("scenario", "{}")), "run.json: episodes[0]: field 'scenario' must be a text");
  EXPECT_TRUE(ParseRunJson(episode("min_clearance_m", "null"), "run.json").ok());
  EXPECT_TRUE(ParseRunJson(episode("min_clearance_m", "-0.2"), "run.json").ok());  // inside an obstacle
}

TEST(Evaluation, TablesShowRatiosAgainstTheReferenceAndFailedMethods) {
  Evaluation e;
  e.date = "2026-12-13 00:00 UTC";
  e.machine = "test machine";
  e.trials = 1;
  e.methods = {ResolveMethod("lmpc"), ResolveMethod("rrt-lmpc")};
  e.methods[1].name = "broken";
  e.reference = "lmpc";
  Scenario a, b;
  a.name = "a";
  b.name = "b";
  e.suites = {{"train", "train", {a, b}}};
  e.results = {Result("lmpc", "", {Episode("a", 0, Outcome::kSuccess, 10, 100), Episode("b", 0, Outcome::kSuccess, 20, 90)}),
               Result("other", "", {Episode("a", 0, Outcome::kSuccess, 15, 80), Episode("b", 0, Outcome::kTimeout, 60, 10)}),
               Result("broken", "carrot run crashed: signal 11 (Segmentation fault)", {})};
  e.methods.push_back(ResolveMethod("lmpc"));
  e.methods.back().name = "other";
  ComputeTimeRatios(e);
  EXPECT_EQ(e.Find("other", "train")->time_ratio.pairs, 1);
  EXPECT_NEAR(e.Find("other", "train")->time_ratio.ratio, 1.5, 1e-12);
  EXPECT_EQ(e.Find("broken", "train")->time_ratio.pairs, 0);

  const std::string markdown = EvaluationMarkdown(e);
  EXPECT_NE(markdown.find("| lmpc | 100.0 +- 0.0 | 95.00 +- 0.00 | 1 (reference) |"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("| other | 50.0 +- 0.0 | 45.00 +- 0.00 | 1.500 (1) | 0 | 0 | 1 |"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("| broken | failed |"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("broken on train: carrot run crashed: signal 11"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("| 84 +- 0.0 | 91.06 |"), std::string::npos) << "paper column for lmpc on train";
  EXPECT_EQ(markdown.find("LMPC misses"), std::string::npos) << "the LIP walker has no fallback";
  EXPECT_NE(markdown.find("| method | r_g | r_theta | r_a | r_v | r_o | step reward | R_F | discounted return |"),
            std::string::npos) << markdown;
  EXPECT_NE(markdown.find("| other | 0.000 | 0.000 |"), std::string::npos) << markdown;

  e.walker = "mujoco";
  e.results[1].episodes[1].solves_infeasible = 5;
  e.results[1].episodes[1].fallback_steps = 1;
  e.results[1].episodes[1].fallback_touchdowns = 2;
  e.results[1].summary = Summarise(e.results[1].episodes, "other", "train");
  const std::string full_body = EvaluationMarkdown(e);
  EXPECT_NE(full_body.find("| other | train | 5 | 1 | 2 | 0 |"), std::string::npos) << full_body;
  EXPECT_NE(full_body.find("takes the LMPC's capture step"), std::string::npos) << full_body;
  EXPECT_EQ(nlohmann::json::parse(EvaluationJson(e))["recovery"], "capture");
  e.recovery = Recovery::kLastPlan;
  EXPECT_NE(EvaluationMarkdown(e).find("`--recovery last-plan`"), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(EvaluationJson(e))["recovery"], "last-plan");

  const nlohmann::json json = nlohmann::json::parse(EvaluationJson(e));
  EXPECT_EQ(json["format"], "carrot-evaluation");
  ASSERT_EQ(json["results"].size(), 3u);
  EXPECT_EQ(json["results"][1]["time_ratio_pairs"], 1);
  EXPECT_NEAR(json["results"][1]["success_rate"].get<double>(), 0.5, 1e-12);
  EXPECT_EQ(json["results"][1]["episodes"].size(), 2u);
  EXPECT_EQ(json["results"][2]["status"], "failed");
  EXPECT_EQ(json["suites"][0]["scenarios"].size(), 2u);
}

}  // namespace
}  // namespace carrot
