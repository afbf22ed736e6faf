// End-to-end checks of the carrot binary: exit codes, one-line errors and JSON output.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

struct CommandResult {
  int exit_code = 0;
  std::string output;
};

CommandResult RunCarrot(const std::string& arguments, bool capture_stderr) {
  const std::string command =
      std::string(CARROT_BINARY) + " " + arguments + (capture_stderr ? " 2>&1 >/dev/null" : " 2>/dev/null");
  CommandResult result;
  FILE* pipe = popen(command.c_str(), "r");
  std::array<char, 4096> buffer;
  while (fgets(buffer.data(), buffer.size(), pipe)) result.output += buffer.data();
  const int status = pclose(pipe);
  result.exit_code = WEXITSTATUS(status);
  return result;
}

std::filesystem::path TempFile(const std::string& name, const std::string& contents) {
  const auto path = std::filesystem::path(testing::TempDir()) / name;
  std::ofstream(path) << contents;
  return path;
}

TEST(Cli, MalformedScenarioGivesOneLineNamingFileEntryAndProblem) {
  const auto path = TempFile("bad_type.yaml",
                             "name: bad\nstart: {x: 0, y: 0}\ngoal: {x: 5, y: 5}\n"
                             "obstacles:\n  - {type: circle, center: [2, 2], radius: 0.5}\n"
                             "  - {type: square, center: [3, 3]}\n");
  const CommandResult result = RunCarrot("run --planner lmpc --scenario " + path.string(), true);
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.output.find("bad_type.yaml"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("obstacles[1]"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("unknown type 'square'"), std::string::npos) << result.output;
  EXPECT_EQ(std::count(result.output.begin(), result.output.end(), '\n'), 1) << result.output;
}

TEST(Cli, DefaultPolicyIsFoundFromAnyWorkingDirectory) {
  // Once "policies/sac-demo/policy.pt: no such policy file" outside the repository root.
  const auto scenario = TempFile("anywhere.yaml", "name: anywhere\nstart: {x: 0, y: 0}\ngoal: {x: 2, y: 0}\n");
  const std::string command = "cd " + testing::TempDir() + " && " + std::string(CARROT_BINARY) +
                              " run --planner policy --scenario " + scenario.string() + " --max-steps 3 --json 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  std::array<char, 4096> buffer;
  while (fgets(buffer.data(), buffer.size(), pipe)) output += buffer.data();
  EXPECT_EQ(WEXITSTATUS(pclose(pipe)), 0) << output;
  EXPECT_NE(output.find("\"planner\""), std::string::npos) << output;
}

TEST(Cli, AGoalFarOutsideTheWorldIsAOneLineError) {
  const auto path = TempFile("far.yaml", "name: far\nstart: {x: 0, y: 0}\ngoal: {x: 1e308, y: 10}\n");
  for (const char* planner : {"lmpc", "rrt-lmpc"}) {
    const CommandResult result = RunCarrot(std::string("run --planner ") + planner + " --scenario " + path.string(), true);
    EXPECT_EQ(result.exit_code, 1) << planner;  // not an abort (134)
    EXPECT_NE(result.output.find("far.yaml"), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("outside the world"), std::string::npos) << result.output;
  }
}

TEST(Cli, BenchTrainReportsEveryUpdatePathSideBySide) {
  const CommandResult result = RunCarrot("bench --train --quick --json", false);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const auto json = nlohmann::json::parse(result.output);
  for (const char* path : {"reference", "fast", "fast_async", "fast_critics", "fast_shared"}) {
    EXPECT_GT(json["train_env_steps_per_s"][path].get<double>(), 0.0) << path;
    if (std::string(path) != "fast_async") {
      EXPECT_GT(json["train_updates_per_s"][path].get<double>(), 0.0) << path;
    }
  }
  EXPECT_GT(json["train_cql_update_ms"]["reference"].get<double>(), 0.0);
  EXPECT_GT(json["train_ppo_update_ms"]["fast"].get<double>(), 0.0);
}

TEST(Cli, TrainTakesTheDiscountAndEntropyTarget) {
  const auto out = std::filesystem::path(testing::TempDir()) / "train-gamma";
  std::filesystem::remove_all(out);
  const std::string run = "train --algo sac --max-steps 3 --random-steps 4 --quiet --out " + out.string();
  ASSERT_EQ(RunCarrot(run + " --episodes 2 --gamma 0.98 --target-entropy -1.5", true).exit_code, 0);
  std::ifstream file(out / "config.json");
  const nlohmann::json config = nlohmann::json::parse(file);
  EXPECT_DOUBLE_EQ(config["sac"]["gamma"].get<double>(), 0.98);
  EXPECT_DOUBLE_EQ(config["sac"]["target_entropy"].get<double>(), -1.5);
  // Resuming under another discount is refused, naming the setting.
  const CommandResult resumed = RunCarrot(run + " --episodes 3 --resume --gamma 0.99", true);
  EXPECT_NE(resumed.exit_code, 0);
  EXPECT_NE(resumed.output.find("gamma"), std::string::npos) << resumed.output;
  EXPECT_NE(RunCarrot(run + " --gamma 1.5", true).exit_code, 0);
}

// Observation version 4: a guided SAC run trains and its policy walks with its guide in `carrot
// run`; guided PPO trains too, and its policy file carries the guide; bad guide options are
// refused before a run folder is made.
TEST(Cli, TrainsGuidedPoliciesWithSacAndPpo) {
  const auto out = std::filesystem::path(testing::TempDir()) / "train-guided";
  std::filesystem::remove_all(out);
  const std::string run = "train --algo sac --observation-version 4 --max-steps 3 --random-steps 4 --quiet --out ";
  ASSERT_EQ(RunCarrot(run + out.string() + " --episodes 2 --guide-correction 0.5 --guide-view memory", true).exit_code, 0);
  std::ifstream file(out / "config.json");
  const nlohmann::json network = nlohmann::json::parse(file)["sac"]["network"];
  EXPECT_EQ(network["scalar_inputs"], 19);
  EXPECT_EQ(network["guide_correction"], 0.5);
  EXPECT_EQ(network["guide_view"], "memory");
  const auto scenario = TempFile("guided.yaml", "name: g\nstart: {x: 0, y: 0}\ngoal: {x: 2, y: 0}\n");
  const CommandResult walked = RunCarrot("run --planner policy --policy " + (out / "policy.pt").string() +
                                             " --scenario " + scenario.string() + " --max-steps 3 --json",
                                         false);
  ASSERT_EQ(walked.exit_code, 0) << walked.output;
  EXPECT_EQ(nlohmann::json::parse(walked.output)["episodes"].size(), 1u);
  // The exported contract says how to apply the correction, with its share.
  const auto exported = out / "guided.ts";
  ASSERT_EQ(RunCarrot("export " + (out / "policy.pt").string() + " --out " + exported.string() + " --quiet", true).exit_code, 0);
  std::ifstream contract_file(out / "policy_contract.json");
  const nlohmann::json contract = nlohmann::json::parse(contract_file);
  EXPECT_EQ(contract["observation_version"], 4);
  EXPECT_EQ(contract["network"]["guide_correction"], 0.5);
  EXPECT_EQ(contract["network"]["guide_view"], "memory");
  EXPECT_NE(contract["output"]["guided"].get<std::string>().find("F = network.guide_correction"), std::string::npos);
  // Guided PPO: every env of the rollout batch walks the guide's action corrected by the policy.
  // With a goal behind the start and corrections within a tenth of the range, the untrained policy
  // reaches it in every episode; without the guide it reaches it in none.
  const auto behind = TempFile("guided-behind.yaml", "name: b\nstart: {x: 0, y: 0}\ngoal: {x: -3, y: 0}\n");
  const auto ppo = std::filesystem::path(testing::TempDir()) / "train-guided-ppo";
  const auto ppo_plain = std::filesystem::path(testing::TempDir()) / "train-unguided-ppo";
  const std::string ppo_run = "train --algo ppo --suite " + behind.string() +
                              " --episodes 4 --max-steps 40 --ppo-envs 2 --rollout-steps 8 --quiet --out ";
  auto successes = [](const std::filesystem::path& folder) {
    std::ifstream log(folder / "episodes.jsonl");
    int lines = 0, reached = 0;
    for (std::string line; std::getline(log, line); ++lines)
      reached += nlohmann::json::parse(line)["outcome"] == "success" ? 1 : 0;
    EXPECT_EQ(lines, 4);
    return reached;
  };
  for (const auto& folder : {ppo, ppo_plain}) std::filesystem::remove_all(folder);
  const CommandResult ppo_trained =
      RunCarrot(ppo_run + ppo.string() + " --observation-version 4 --guide-view seen --guide-correction 0.1 --kl-stop policy",
                true);
  ASSERT_EQ(ppo_trained.exit_code, 0) << ppo_trained.output;
  ASSERT_EQ(RunCarrot(ppo_run + ppo_plain.string(), true).exit_code, 0);
  EXPECT_EQ(successes(ppo), 4);
  EXPECT_EQ(successes(ppo_plain), 0);
  std::ifstream ppo_file(ppo / "config.json");
  const nlohmann::json ppo_config = nlohmann::json::parse(ppo_file)["ppo"];
  EXPECT_EQ(ppo_config["kl_stop"], "policy");
  std::ifstream ppo_losses(ppo / "losses.jsonl");
  std::string first_loss;
  ASSERT_TRUE(std::getline(ppo_losses, first_loss));
  EXPECT_TRUE(nlohmann::json::parse(first_loss).contains("value_minibatches")) << first_loss;
  const nlohmann::json ppo_network = ppo_config["network"];
  EXPECT_EQ(ppo_network["scalar_inputs"], 19);
  EXPECT_EQ(ppo_network["guide_view"], "seen");
  EXPECT_EQ(ppo_network["guide_correction"], 0.1);
  const auto ppo_contract = ppo / "guided.ts";
  ASSERT_EQ(RunCarrot("export " + (ppo / "policy.pt").string() + " --out " + ppo_contract.string() + " --quiet", true)
                .exit_code,
            0);
  std::ifstream ppo_contract_file(ppo / "policy_contract.json");
  const nlohmann::json ppo_exported = nlohmann::json::parse(ppo_contract_file);
  EXPECT_EQ(ppo_exported["observation_version"], 4);
  EXPECT_EQ(ppo_exported["network"]["guide_view"], "seen");
  EXPECT_EQ(ppo_exported["network"]["guide_correction"], 0.1);
  const CommandResult ppo_walked = RunCarrot("run --planner policy --policy " + (ppo / "policy.pt").string() +
                                                 " --scenario " + scenario.string() + " --max-steps 3 --json",
                                             false);
  ASSERT_EQ(ppo_walked.exit_code, 0) << ppo_walked.output;
  const auto other = std::filesystem::path(testing::TempDir()) / "train-guided-refused";
  std::filesystem::remove_all(other);
  EXPECT_NE(RunCarrot(ppo_run + other.string() + " --kl-stop value", true).exit_code, 0);
  EXPECT_NE(RunCarrot("train --algo sac --observation-version 5 --episodes 1 --quiet --out " + other.string(), true)
                .exit_code,
            0);
  const CommandResult unguided =
      RunCarrot("train --algo sac --guide-correction 0.5 --episodes 1 --quiet --out " + other.string(), true);
  EXPECT_NE(unguided.exit_code, 0);
  EXPECT_NE(unguided.output.find("--observation-version 4"), std::string::npos) << unguided.output;
  const CommandResult remembering =
      RunCarrot("train --algo sac --guide-view memory --episodes 1 --quiet --out " + other.string(), true);
  EXPECT_NE(remembering.exit_code, 0);
  EXPECT_NE(remembering.output.find("--guide-view needs --observation-version 4"), std::string::npos)
      << remembering.output;
  // A guide never plans on the whole map.
  EXPECT_NE(RunCarrot("train --algo sac --observation-version 4 --guide-view global --episodes 1 --quiet --out " +
                          other.string(),
                      true)
                .exit_code,
            0);
  EXPECT_FALSE(std::filesystem::exists(other));
}

// Guided demonstrations: carrot collect --guide-view records corrections of a guide, a guided
// SAC+demo and a guided CQL train on them, and a run whose guide differs from the file's (or has none) is refused
// with the option that fixes it, before it makes a run folder.
TEST(Cli, AGuidedSacDemoAndCqlTrainOnDemonstrationsCollectedWithTheirGuide) {
  const auto dir = std::filesystem::path(testing::TempDir());
  const auto scenario = TempFile("guided-demos.yaml", "name: gd\nstart: {x: 0, y: 0}\ngoal: {x: 4, y: 0}\n"
                                                       "obstacles:\n  - {type: circle, center: [2, 0.2], radius: 0.5}\n");
  const auto guided = dir / "guided-demos.h5", plain = dir / "plain-demos.h5";
  const std::string collect = "collect --suite " + scenario.string() + " --transitions 30 --quiet --json --out ";
  const CommandResult collected = RunCarrot(collect + guided.string() + " --guide-view memory", false);
  ASSERT_EQ(collected.exit_code, 0) << collected.output;
  EXPECT_EQ(nlohmann::json::parse(collected.output)["transitions"], 30);
  EXPECT_TRUE(nlohmann::json::parse(collected.output).contains("clipped_corrections"));
  ASSERT_EQ(RunCarrot(collect + plain.string(), false).exit_code, 0);
  EXPECT_NE(RunCarrot(collect + plain.string() + " --guide-view global", true).exit_code, 0);
  EXPECT_NE(RunCarrot(collect + plain.string() + " --guide-correction 0.5", true).exit_code, 0);

  const auto out = dir / "train-guided-demo";
  std::filesystem::remove_all(out);
  const std::string train = "train --algo sac-demo --suite " + scenario.string() +
                            " --max-steps 3 --episodes 2 --quiet --observation-version 4 --out ";
  const CommandResult trained = RunCarrot(train + out.string() + " --guide-view memory --demos " + guided.string(), true);
  ASSERT_EQ(trained.exit_code, 0) << trained.output;
  EXPECT_TRUE(std::filesystem::exists(out / "policy.pt"));
  // Offline CQL trains on the same file, its evaluation episodes walking with the guide.
  const auto cql = dir / "train-guided-cql";
  std::filesystem::remove_all(cql);
  const CommandResult cql_trained =
      RunCarrot("train --algo cql --updates-per-episode 2 --suite " + scenario.string() +
                    " --max-steps 3 --episodes 2 --quiet --observation-version 4 --guide-view memory --demos " +
                    guided.string() + " --out " + cql.string(),
                true);
  ASSERT_EQ(cql_trained.exit_code, 0) << cql_trained.output;
  std::ifstream cql_file(cql / "config.json");
  EXPECT_EQ(nlohmann::json::parse(cql_file)["sac"]["network"]["guide_view"], "memory");
  EXPECT_TRUE(std::filesystem::exists(cql / "policy.pt"));

  const auto other = dir / "train-guided-demo-refused";
  std::filesystem::remove_all(other);
  const CommandResult without_guide = RunCarrot(train + other.string() + " --guide-view memory --demos " + plain.string(), true);
  EXPECT_NE(without_guide.exit_code, 0);
  EXPECT_NE(without_guide.output.find("carrot collect --guide-view memory"), std::string::npos) << without_guide.output;
  const CommandResult other_view = RunCarrot(train + other.string() + " --demos " + guided.string(), true);
  EXPECT_NE(other_view.exit_code, 0);
  EXPECT_NE(other_view.output.find("view memory and this run's guide has view local"), std::string::npos)
      << other_view.output;
  const CommandResult unguided = RunCarrot("train --algo sac-demo --suite " + scenario.string() +
                                               " --max-steps 3 --episodes 1 --quiet --out " + other.string() +
                                               " --demos " + guided.string(),
                                           true);
  EXPECT_NE(unguided.exit_code, 0);
  EXPECT_NE(unguided.output.find("they train a guided policy only"), std::string::npos) << unguided.output;
  const CommandResult cql_without_guide =
      RunCarrot("train --algo cql --suite " + scenario.string() + " --max-steps 3 --episodes 1 --quiet "
                "--observation-version 4 --guide-view memory --out " + other.string() + " --demos " + plain.string(),
                true);
  EXPECT_NE(cql_without_guide.exit_code, 0);
  EXPECT_NE(cql_without_guide.output.find("carrot collect --guide-view memory"), std::string::npos)
      << cql_without_guide.output;
  EXPECT_FALSE(std::filesystem::exists(other));
}

TEST(Cli, TrainTakesTheNetworkWidthsAndThePolicyKeepsThem) {
  const auto out = std::filesystem::path(testing::TempDir()) / "train-widths";
  std::filesystem::remove_all(out);
  const std::string run = "train --algo sac --max-steps 3 --random-steps 4 --quiet --out " + out.string();
  const std::string widths = " --channels 2,4,6 --features 16 --hidden 32,24,16";
  ASSERT_EQ(RunCarrot(run + " --episodes 2" + widths, true).exit_code, 0);
  std::ifstream file(out / "config.json");
  const nlohmann::json network = nlohmann::json::parse(file)["sac"]["network"];
  EXPECT_EQ(network["channels"], nlohmann::json({2, 4, 6}));
  EXPECT_EQ(network["features"], 16);
  EXPECT_EQ(network["hidden"], nlohmann::json({32, 24, 16}));
  EXPECT_EQ(network["encoder_hidden"], 64);  // not an option: the default stays
  // The policy file carries the widths: it walks without being told them.
  const auto scenario = TempFile("widths.yaml", "name: w\nstart: {x: 0, y: 0}\ngoal: {x: 2, y: 0}\n");
  const CommandResult walked = RunCarrot("run --planner policy --policy " + (out / "policy.pt").string() +
                                             " --scenario " + scenario.string() + " --max-steps 3 --json",
                                         false);
  ASSERT_EQ(walked.exit_code, 0) << walked.output;
  EXPECT_EQ(nlohmann::json::parse(walked.output)["episodes"].size(), 1u);
  // Resuming with other widths is refused, naming the setting; bad widths are refused up front.
  const CommandResult resumed = RunCarrot(run + " --episodes 2 --resume --channels 4,8,8 --features 16 --hidden 32,24,16", true);
  EXPECT_NE(resumed.exit_code, 0);
  EXPECT_NE(resumed.output.find("channels"), std::string::npos) << resumed.output;
  const auto other = (std::filesystem::path(testing::TempDir()) / "train-widths-bad").string();
  for (const char* bad : {" --channels 2,4", " --channels 0,4,4", " --features 0", " --hidden 32,32,32,32"}) {
    const CommandResult refused = RunCarrot("train --algo sac --episodes 1 --quiet --out " + other + bad, true);
    EXPECT_NE(refused.exit_code, 0) << bad;
    EXPECT_FALSE(std::filesystem::exists(other)) << bad;
  }
}

TEST(Cli, UnknownPlannerAndMissingSuiteFail) {
  EXPECT_NE(RunCarrot("run --planner teleport --suite train", true).exit_code, 0);
  EXPECT_NE(RunCarrot("run --planner lmpc --suite no/such/folder", true).exit_code, 0);
  EXPECT_NE(RunCarrot("run --planner lmpc", true).exit_code, 0);
}

TEST(Cli, RunJsonHasTheContractFields) {
  const auto path = TempFile("two.yaml",
                             "- {name: s0, start: {x: 0, y: 0}, goal: {x: 4, y: 0}}\n"
                             "- {name: s1, start: {x: 0, y: 0}, goal: {x: 0, y: 4}, obstacles: "
                             "[{type: circle, center: [0.2, 2.0], radius: 0.4}]}\n");
  const CommandResult result = RunCarrot("run --planner lmpc --scenario " + path.string() + " --trials 2 --json", false);
  ASSERT_EQ(result.exit_code, 0);
  const nlohmann::json json = nlohmann::json::parse(result.output);
  for (const char* key : {"planner", "suite", "trials", "success_rate", "success_rate_std", "accumulated_reward",
                          "accumulated_reward_std", "episodes"})
    EXPECT_TRUE(json.contains(key)) << key;
  EXPECT_EQ(json["trials"], 2);
  ASSERT_EQ(json["episodes"].size(), 4u);
  for (const auto& e : json["episodes"]) {
    for (const char* key : {"scenario", "trial", "outcome", "steps", "time_s", "reward"})
      EXPECT_TRUE(e.contains(key)) << key;
  }
  EXPECT_NEAR(json["success_rate"].get<double>(), 1.0, 1e-12);
  EXPECT_EQ(json["reward"], "normalised");

  // The same walk scored with the paper-literal reward: the outcomes and steps are the same, the
  // rewards differ.
  const CommandResult literal =
      RunCarrot("run --planner lmpc --scenario " + path.string() + " --trials 2 --json --reward paper-literal", false);
  ASSERT_EQ(literal.exit_code, 0);
  const nlohmann::json other = nlohmann::json::parse(literal.output);
  EXPECT_EQ(other["reward"], "paper-literal");
  ASSERT_EQ(other["episodes"].size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(other["episodes"][i]["steps"], json["episodes"][i]["steps"]);
    EXPECT_EQ(other["episodes"][i]["outcome"], json["episodes"][i]["outcome"]);
    EXPECT_NE(other["episodes"][i]["reward"], json["episodes"][i]["reward"]);
  }
  EXPECT_NE(RunCarrot("run --planner lmpc --scenario " + path.string() + " --reward literal", false).exit_code, 0);
}

TEST(Cli, MujocoWalkerRunsThePlannersAndWritesJointTrajectoriesAndFrames) {
  const auto path = TempFile("mujoco.yaml", "name: m0\nstart: {x: 0, y: 0}\ngoal: {x: 3, y: 0}\n");
  const auto out = std::filesystem::path(testing::TempDir()) / "mujoco-run";
  const auto frames = std::filesystem::path(testing::TempDir()) / "mujoco-frames";
  const CommandResult result =
      RunCarrot("run --walker mujoco --planner lmpc --scenario " + path.string() + " --out " + out.string() +
                    " --trace-dt 0.1 --frames " + frames.string() + " --frame-period 1 --quiet --json",
                false);
  ASSERT_EQ(result.exit_code, 0);
  const nlohmann::json json = nlohmann::json::parse(result.output);
  ASSERT_EQ(json["episodes"].size(), 1u);
  EXPECT_EQ(json["episodes"][0]["outcome"], "success");  // 3 m straight ahead
  std::ifstream trace(out / "m0-trial0.json");
  const nlohmann::json episode = nlohmann::json::parse(trace);
  ASSERT_TRUE(episode.contains("joints"));
  EXPECT_EQ(episode["joints"]["names"].size(), 12u);
  ASSERT_GT(episode["joints"]["t"].size(), 20u);  // one sample per 0.1 s
  EXPECT_EQ(episode["joints"]["position_rad"][0].size(), 12u);
  EXPECT_EQ(episode["joints"]["torque_nm"].size(), episode["joints"]["t"].size());
  EXPECT_TRUE(std::filesystem::exists(frames / "frame-00000.png"));
  EXPECT_TRUE(std::filesystem::exists(frames / "frame-00002.png"));  // t = 0, 1, 2 s at least
  std::ifstream manifest_file(frames / "frames.json");
  const nlohmann::json manifest = nlohmann::json::parse(manifest_file);
  EXPECT_EQ(manifest["scenario"], "m0");
  EXPECT_EQ(manifest["outcome"], "success");
  EXPECT_GE(manifest["frames"].get<int>(), 3);
  EXPECT_DOUBLE_EQ(manifest["frame_period_s"].get<double>(), 1.0);
  const auto sheet = std::filesystem::path(testing::TempDir()) / "mujoco-sheet.png";
  EXPECT_EQ(RunCarrot("plot frames " + frames.string() + " --out " + sheet.string() + " --count 3", true).exit_code, 0);
  EXPECT_TRUE(std::filesystem::exists(sheet));
  const auto animation = std::filesystem::path(testing::TempDir()) / "mujoco-run.gif";
  EXPECT_EQ(RunCarrot("plot frames " + frames.string() + " --out " + animation.string() + " --speed 4", true).exit_code, 0);
  std::ifstream gif(animation, std::ios::binary);
  char magic[4] = {};
  gif.read(magic, 4);
  EXPECT_EQ(std::string(magic, 4), "GIF8");
  EXPECT_NE(RunCarrot("plot frames " + out.string() + " --out " + sheet.string(), true).exit_code, 0);  // no frames.json
  // --frames is for the full-body walker only; a bad model file names itself.
  EXPECT_NE(RunCarrot("run --planner lmpc --scenario " + path.string() + " --frames " + frames.string(), true).exit_code, 0);
  const CommandResult bad_model =
      RunCarrot("run --walker mujoco --model no/such.xml --planner lmpc --scenario " + path.string(), true);
  EXPECT_NE(bad_model.exit_code, 0);
  EXPECT_NE(bad_model.output.find("no/such.xml"), std::string::npos) << bad_model.output;
}

TEST(Cli, GaitCheckReportsEveryRunAndFailsOnAFall) {
  const CommandResult result = RunCarrot("gait-check --seeds 1 --duration 4 --json", false);
  ASSERT_EQ(result.exit_code, 0);
  const nlohmann::json json = nlohmann::json::parse(result.output);
  ASSERT_EQ(json["runs"].size(), 2u);  // straight and turn
  EXPECT_EQ(json["falls"], 0);
  // Shoves far beyond what a footstep can catch make it fall and exit non-zero.
  EXPECT_NE(RunCarrot("gait-check --seeds 1 --duration 4 --modes straight --push-probability 1 --push-magnitude 3", true)
                .exit_code,
            0);
}

TEST(Cli, WalkerConfigFileSetsTheControllerAndBadOnesNameTheirField) {
  // The printed defaults read back unchanged; a torso fall height above standing height falls at once.
  const CommandResult defaults = RunCarrot("gait-check --print-walker-config", false);
  ASSERT_EQ(defaults.exit_code, 0);
  EXPECT_NE(defaults.output.find("swing_height: 0.08"), std::string::npos) << defaults.output;
  std::string text = defaults.output;
  const std::string standard = "fall_height: 0.6";
  ASSERT_NE(text.find(standard), std::string::npos) << text;
  text.replace(text.find(standard), standard.size(), "fall_height: 1.5");
  const auto config = TempFile("walker.yaml", text);
  EXPECT_NE(RunCarrot("gait-check --print-walker-config --walker-config " + config.string(), false)
                .output.find("fall_height: 1.5"),
            std::string::npos);
  const auto scenario = TempFile("walker-config-scenario.yaml", "name: w0\nstart: {x: 0, y: 0}\ngoal: {x: 3, y: 0}\n");
  const CommandResult fell = RunCarrot(
      "run --walker mujoco --planner lmpc --scenario " + scenario.string() + " --walker-config " + config.string() + " --json --quiet",
      false);
  ASSERT_EQ(fell.exit_code, 0);
  const nlohmann::json json = nlohmann::json::parse(fell.output);
  EXPECT_EQ(json["episodes"][0]["outcome"], "fall");
  EXPECT_EQ(json["episodes"][0]["steps"], 1);

  const CommandResult lip = RunCarrot("run --planner lmpc --scenario " + scenario.string() + " --walker-config " + config.string(), true);
  EXPECT_NE(lip.exit_code, 0);
  EXPECT_NE(lip.output.find("--walker-config needs --walker mujoco"), std::string::npos) << lip.output;
  // --recovery picks what the full body does without a feasible footstep; the LIP walker has no such choice.
  const CommandResult lip_recovery = RunCarrot("run --planner lmpc --scenario " + scenario.string() + " --recovery capture", true);
  EXPECT_NE(lip_recovery.exit_code, 0);
  EXPECT_NE(lip_recovery.output.find("--recovery needs --walker mujoco"), std::string::npos) << lip_recovery.output;
  const CommandResult bad_recovery =
      RunCarrot("run --walker mujoco --planner lmpc --scenario " + scenario.string() + " --recovery walk-on", true);
  EXPECT_NE(bad_recovery.exit_code, 0);
  EXPECT_NE(bad_recovery.output.find("--recovery"), std::string::npos) << bad_recovery.output;

  const auto typo = TempFile("walker-typo.yaml", "swing_hieght: 0.1\n");
  const CommandResult bad = RunCarrot("gait-check --walker-config " + typo.string(), true);
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("walker-typo.yaml: swing_hieght: unknown field"), std::string::npos) << bad.output;
  const auto range = TempFile("walker-range.yaml", "touchdown_phase: 1.5\n");
  const CommandResult out_of_range =
      RunCarrot("evaluate --walker mujoco --walker-config " + range.string() + " --methods lmpc --out " +
                    (std::filesystem::path(testing::TempDir()) / "never").string(),
                true);
  EXPECT_NE(out_of_range.exit_code, 0);
  EXPECT_NE(out_of_range.output.find("walker-range.yaml: touchdown_phase: must be in [0, 1]"), std::string::npos)
      << out_of_range.output;
}

TEST(Cli, ScenariosCommandIsDeterministic) {
  const auto a = std::filesystem::path(testing::TempDir()) / "suite_a";
  const auto b = std::filesystem::path(testing::TempDir()) / "suite_b";
  ASSERT_EQ(RunCarrot("scenarios --suite unseen --out " + a.string(), true).exit_code, 0);
  ASSERT_EQ(RunCarrot("scenarios --suite unseen --out " + b.string(), true).exit_code, 0);
  int files = 0;
  for (const auto& item : std::filesystem::directory_iterator(a)) {
    std::ifstream fa(item.path()), fb(b / item.path().filename());
    const std::string ta((std::istreambuf_iterator<char>(fa)), {}), tb((std::istreambuf_iterator<char>(fb)), {});
    EXPECT_EQ(ta, tb) << item.path().filename();
    ++files;
  }
  EXPECT_EQ(files, 25);
  // The written folder loads back as a suite.
  EXPECT_EQ(RunCarrot("run --planner lmpc --suite-dir " + a.string() + " --max-steps 2 --quiet", true).exit_code, 0);
}

TEST(Cli, WallsSuiteIsWrittenAndJoinsAnotherWithPlus) {
  const auto dir = std::filesystem::path(testing::TempDir()) / "suite_walls";
  std::filesystem::remove_all(dir);
  ASSERT_EQ(RunCarrot("scenarios --suite walls --out " + dir.string(), true).exit_code, 0);
  int files = 0;
  for (const auto& item : std::filesystem::directory_iterator(dir)) files += item.path().extension() == ".yaml";
  EXPECT_EQ(files, 60);
  EXPECT_TRUE(std::filesystem::exists(dir / "walls-elbow-3.yaml"));
  // Two suites joined by '+' run as one: 50 + 60 scenarios, one step each.
  const CommandResult joined = RunCarrot("run --planner lmpc --suite train+walls --max-steps 1 --json --quiet", false);
  ASSERT_EQ(joined.exit_code, 0) << joined.output;
  EXPECT_EQ(nlohmann::json::parse(joined.output)["episodes"].size(), 110u);
  const CommandResult bad = RunCarrot("run --planner lmpc --suite train+wals --max-steps 1 --quiet", true);
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("wals: no such suite"), std::string::npos) << bad.output;
}

TEST(Cli, CollectWritesTheDatasetAndReportsItsStatistics) {
  const auto out = std::filesystem::path(testing::TempDir()) / "cli-demos.h5";
  std::filesystem::remove(out);
  const CommandResult result = RunCarrot("collect --transitions 200 --quiet --json --out " + out.string(), false);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const auto json = nlohmann::json::parse(result.output);
  EXPECT_EQ(json["transitions"], 200);
  EXPECT_GT(json["episodes"].get<int>(), 0);
  EXPECT_GE(json["expert_success_rate"].get<double>(), 0.0);
  EXPECT_GT(json["bytes"].get<long>(), 0);
  EXPECT_TRUE(std::filesystem::exists(out));
  EXPECT_EQ(json["greedy_transitions"], 0);

  const CommandResult greedy =
      RunCarrot("collect --transitions 200 --greedy-chance 0.2 --quiet --json --out " + out.string(), false);
  ASSERT_EQ(greedy.exit_code, 0) << greedy.output;
  EXPECT_GT(nlohmann::json::parse(greedy.output)["greedy_transitions"].get<int>(), 0);
  const CommandResult bad = RunCarrot("collect --greedy-chance 1.5 --out " + out.string(), true);
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("--greedy-chance"), std::string::npos) << bad.output;

  const CommandResult help = RunCarrot("collect --help", false);
  EXPECT_NE(help.output.find("/next_observations/grid"), std::string::npos);
}

TEST(Cli, CollectRefusesABadSuiteAndWritesNothing) {
  const auto out = std::filesystem::path(testing::TempDir()) / "cli-demos-bad.h5";
  std::filesystem::remove(out);
  const CommandResult result = RunCarrot("collect --suite no-such-suite --out " + out.string(), true);
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.output.find("no-such-suite"), std::string::npos) << result.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Cli, RunRrtLmpcJson) {
  const CommandResult result = RunCarrot("run --planner rrt-lmpc --suite train --trials 1 --quiet --json", false);
  ASSERT_EQ(result.exit_code, 0);
  const auto json = nlohmann::json::parse(result.output);
  EXPECT_EQ(json["planner"], "rrt-lmpc");
  EXPECT_GE(json["success_rate"].get<double>(), 0.95);  // measured 1.00 on the train suite
  EXPECT_NE(RunCarrot("run --planner rrt-lmpc --rrt-algorithm prm --suite train", true).exit_code, 0);

  // The expert that plans only on what its local map shows walks other paths (measured: 100 %,
  // 36.5 mean steps over 4 trials against the global expert's 35.7).
  const CommandResult local = RunCarrot("run --planner rrt-lmpc --rrt-view local --suite train --trials 1 --quiet --json", false);
  ASSERT_EQ(local.exit_code, 0);
  const auto local_json = nlohmann::json::parse(local.output);
  EXPECT_GE(local_json["success_rate"].get<double>(), 0.95);
  EXPECT_NE(local_json["mean_steps"].get<double>(), json["mean_steps"].get<double>());
  const CommandResult oracle = RunCarrot("run --planner rrt-lmpc --rrt-view oracle --suite train", true);
  EXPECT_NE(oracle.exit_code, 0);
  EXPECT_NE(oracle.output.find("--rrt-view"), std::string::npos) << oracle.output;
}

std::string ReadText(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(file)), {});
}

bool IsPng(const std::filesystem::path& path) {
  const std::string text = ReadText(path);
  return text.size() > 5000 && text.compare(1, 3, "PNG") == 0;
}

TEST(Cli, EvaluateWritesEveryArtefactAndReportsAFailedMethod) {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(testing::TempDir()) / "cli-evaluate";
  fs::remove_all(root);
  fs::create_directories(root / "suite");
  std::ofstream(root / "suite" / "s0.yaml") << "{name: s0, start: {x: 0, y: 0}, goal: {x: 4, y: 0}, obstacles: "
                                               "[{type: circle, center: [2.0, 0.3], radius: 0.4}]}\n";
  std::ofstream(root / "suite" / "s1.yaml") << "{name: s1, start: {x: 0, y: 0}, goal: {x: 1, y: 4}}\n";
  std::ofstream(root / "broken.pt") << "not a policy";
  fs::create_directories(root / "run");
  std::ofstream(root / "run" / "episodes.jsonl")
      << R"({"episode": 1, "reward": -50, "outcome": "collision"})" "\n"
      << R"({"episode": 2, "reward": 120, "outcome": "success"})" "\n";
  const fs::path out = root / "out";
  const CommandResult result =
      RunCarrot("evaluate --suite " + (root / "suite").string() + " --methods lmpc,rrt-lmpc," + (root / "broken.pt").string() +
                    " --reference lmpc --trials 1 --runs " + (root / "run").string() + " --out " + out.string(),
                false);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("| rrt-lmpc | 100.0 +- 0.0 |"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("| broken | failed |"), std::string::npos) << result.output;

  const auto json = nlohmann::json::parse(ReadText(out / "results.json"));
  ASSERT_EQ(json["results"].size(), 3u);
  EXPECT_EQ(json["results"][0]["status"], "ok");
  EXPECT_EQ(json["results"][0]["episodes"].size(), 2u);
  EXPECT_EQ(json["results"][1]["time_ratio_pairs"], 2);
  EXPECT_EQ(json["results"][2]["status"], "failed");
  EXPECT_NE(json["results"][2]["error"].get<std::string>().find("broken.pt"), std::string::npos)
      << json["results"][2]["error"];
  EXPECT_FALSE(json["timing"].empty());

  EXPECT_NE(ReadText(out / "results.md").find("## Timing per call"), std::string::npos);
  EXPECT_TRUE(fs::is_regular_file(out / "runs" / "lmpc-suite.json"));
  EXPECT_TRUE(fs::is_regular_file(out / "traces" / "rrt-lmpc" / "suite" / "s1-trial0.json"));
  for (const char* figure : {"success", "suite-suite", "training"}) {
    EXPECT_TRUE(IsPng(out / "figures" / (std::string(figure) + ".png"))) << figure;
    EXPECT_GT(fs::file_size(out / "figures" / (std::string(figure) + ".svg")), 5000u) << figure;
  }
  int scenario_figures = 0;
  for (const auto& item : fs::directory_iterator(out / "figures"))
    if (item.path().filename().string().rfind("scenario-suite-", 0) == 0 && IsPng(item.path())) ++scenario_figures;
  EXPECT_EQ(scenario_figures, 1);
  const std::string report = ReadText(out / "report.html");
  size_t images = 0;
  for (size_t at = report.find("data:image/png;base64,"); at != std::string::npos; at = report.find("data:image/png;base64,", at + 1))
    ++images;
  EXPECT_EQ(images, 4u);
  EXPECT_NE(report.find("<table>"), std::string::npos);

  // --resume reuses the finished runs, and refuses settings that differ from theirs.
  const std::string again = "evaluate --suite " + (root / "suite").string() + " --methods lmpc --reference lmpc --no-figures --out " +
                            out.string() + " --resume";
  const CommandResult resumed = RunCarrot(again + " --trials 1", true);
  EXPECT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("reused"), std::string::npos) << resumed.output;
  const CommandResult changed = RunCarrot(again + " --trials 1 --seed 7", true);
  EXPECT_NE(changed.exit_code, 0);
  EXPECT_NE(changed.output.find("settings.json: seed was 1, now 7"), std::string::npos) << changed.output;
  const CommandResult walker = RunCarrot(again + " --trials 1 --walker mujoco", true);
  EXPECT_NE(walker.exit_code, 0);
  EXPECT_NE(walker.output.find("walker was \"lip\", now \"mujoco\""), std::string::npos) << walker.output;
  // A full-body evaluation recorded before --recovery existed walked the last plan on: resuming it
  // under the capture step would mix the two.
  const auto old_body = std::filesystem::path(testing::TempDir()) / "old-mujoco-evaluation";
  std::filesystem::create_directories(old_body);
  {
    std::ofstream settings(old_body / "settings.json");
    settings << R"({"format": "carrot-evaluation-settings", "walker": "mujoco", "model": "", "walker_config": "", "trials": 1, "seed": 1})";
  }
  const std::string old_resume = "evaluate --suite " + (root / "suite").string() +
                                 " --methods lmpc --reference lmpc --no-figures --walker mujoco --trials 1 --resume --out " +
                                 old_body.string();
  const CommandResult mixed = RunCarrot(old_resume, true);
  EXPECT_NE(mixed.exit_code, 0);
  EXPECT_NE(mixed.output.find("recovery was \"last-plan\", now \"capture\""), std::string::npos) << mixed.output;

  // Bad input: one line naming the problem, non-zero exit.
  const CommandResult bad = RunCarrot("evaluate --suite no/such --out " + out.string(), true);
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("no/such"), std::string::npos) << bad.output;
}

TEST(Cli, EvaluateDisturbancesWritesTheRobustnessTableAndFigures) {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(testing::TempDir()) / "cli-robustness";
  fs::remove_all(root);
  fs::create_directories(root / "tiny");
  std::ofstream(root / "tiny" / "s0.yaml") << "{name: s0, start: {x: 0, y: 0}, goal: {x: 3, y: 0}, obstacles: "
                                              "[{type: circle, center: [1.5, 0.6], radius: 0.3}]}\n";
  const fs::path out = root / "out";
  const std::string common = "evaluate --suite " + (root / "tiny").string() + " --methods lmpc --reference lmpc --trials 1 --out " +
                             out.string() + " --disturbances --disturbance-suite " + (root / "tiny").string();
  const CommandResult result = RunCarrot(common + " --disturbance-kinds push,latency", false);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("### push (m/s)"), std::string::npos) << result.output;

  const auto json = nlohmann::json::parse(ReadText(out / "robustness.json"));
  ASSERT_EQ(json["rows"].size(), 9u);  // push at 5 levels, latency at 4, level 0 the undisturbed run
  for (const auto& row : json["rows"]) {
    EXPECT_EQ(row["method"], "lmpc");
    EXPECT_EQ(row["status"], "ok") << row;
    EXPECT_EQ(row["episodes"], 1);
  }
  EXPECT_EQ(json["rows"][0]["level"], 0.0);
  EXPECT_EQ(json["rows"][0]["success_rate"], 1.0);  // undisturbed, the goal-direct LMPC walks past the disc
  EXPECT_EQ(json["rows"][4]["disturbance"], "push");
  EXPECT_EQ(json["rows"][4]["level"], 0.3);
  EXPECT_TRUE(fs::is_regular_file(out / "robustness" / "runs" / "lmpc-push-0.3.json"));
  EXPECT_FALSE(fs::exists(out / "robustness" / "runs" / "lmpc-none.json"));  // level 0 is the main table's run
  for (const char* figure : {"robustness-push", "robustness-latency"})
    EXPECT_TRUE(IsPng(out / "figures" / (std::string(figure) + ".png"))) << figure;
  EXPECT_NE(ReadText(out / "report.html").find("Robustness"), std::string::npos);
  EXPECT_EQ(json["uncertainty_clearance"], 2.0);  // the default
  // Runs made under another uncertainty clearance are not reused.
  const CommandResult other = RunCarrot(common + " --disturbance-kinds push,latency --resume --uncertainty-clearance 1", true);
  EXPECT_NE(other.exit_code, 0);
  EXPECT_NE(other.output.find("uncertainty_clearance was 2.0, now 1.0"), std::string::npos) << other.output;

  const CommandResult bad = RunCarrot(common + " --disturbance-kinds push,wind", true);
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("unknown disturbance 'wind'"), std::string::npos) << bad.output;
  const CommandResult lip_mass = RunCarrot(common + " --disturbance-kinds torso-mass", true);
  EXPECT_NE(lip_mass.exit_code, 0);
  EXPECT_NE(lip_mass.output.find("the lip walker has no torso-mass"), std::string::npos) << lip_mass.output;
  const CommandResult run_mass = RunCarrot("run --planner lmpc --suite " + (root / "tiny").string() + " --torso-mass-scale 1.2", true);
  EXPECT_NE(run_mass.exit_code, 0);
  EXPECT_NE(run_mass.output.find("need --walker mujoco"), std::string::npos) << run_mass.output;
}

TEST(Cli, ViewWritesOnePageAndNamesUnreadableTraces) {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(testing::TempDir()) / "cli-view";
  fs::remove_all(root);
  const auto suite = TempFile("view.yaml",
                              "- {name: v0, start: {x: 0, y: 0}, goal: {x: 3, y: 0}, obstacles: "
                              "[{type: circle, center: [1.5, 0.5], radius: 0.3}]}\n"
                              "- {name: v1, start: {x: 0, y: 0}, goal: {x: 0, y: 2}}\n");
  ASSERT_EQ(RunCarrot("run --planner lmpc --scenario " + suite.string() + " --out " + (root / "run").string(), true)
                .exit_code,
            0);
  const fs::path page = root / "page.html";
  CommandResult result = RunCarrot("view " + (root / "run").string() + " --out " + page.string(), true);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("2 episodes of 2 scenarios"), std::string::npos) << result.output;
  std::ifstream in(page);
  std::stringstream html;
  html << in.rdbuf();
  EXPECT_NE(html.str().find("id=\"carrot-index\""), std::string::npos);
  EXPECT_NE(html.str().find("\"name\":\"v1\""), std::string::npos);
  int script_ends = 0;  // nothing inside the data ends a <script> element early
  for (size_t at = html.str().find("</script"); at != std::string::npos; at = html.str().find("</script", at + 1))
    ++script_ends;
  EXPECT_EQ(script_ends, 4);  // the index, one per episode, the viewer's script

  // A trace cut short: named on stderr and in the page, exit code 1, the readable ones kept.
  std::ifstream whole(root / "run" / "v0-trial0.json");
  std::stringstream text;
  text << whole.rdbuf();
  std::ofstream(root / "run" / "v2-trial0.json") << text.str().substr(0, text.str().size() / 2);
  result = RunCarrot("view " + (root / "run").string() + " --out " + page.string(), true);
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.output.find("v2-trial0.json: not valid JSON (truncated?)"), std::string::npos) << result.output;
  std::ifstream again(page);
  std::stringstream html2;
  html2 << again.rdbuf();
  EXPECT_NE(html2.str().find("v2-trial0.json: not valid JSON"), std::string::npos);

  // Nothing readable: one line, exit 1, no page.
  fs::create_directories(root / "empty");
  std::ofstream(root / "empty" / "x-trial0.json") << "{\"format\": \"carrot-trajectory\", \"format_version\": 2}";
  result = RunCarrot("view " + (root / "empty").string(), true);
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.output.find("no readable trajectory files"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("x-trial0.json: missing or mistyped field"), std::string::npos) << result.output;
  EXPECT_FALSE(fs::exists(root / "empty" / "viewer.html"));
}

}  // namespace
