#include "carrot/cli/common.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>

#include "carrot/body/walker_config.h"

namespace carrot::cli {

void Exit(int code) { throw CLI::RuntimeError(code); }

void Fail(const std::string& message) {
  std::fprintf(stderr, "carrot: error: %s\n", message.c_str());
  Exit(1);
}

void AddRewardOption(CLI::App& command, RewardVariant* variant, const std::string& what) {
  command
      .add_option_function<std::string>(
          "--reward", [variant](const std::string& name) { *variant = ParseRewardVariant(name).value(); },
          what + ": normalised (default; every term in [0, 1]) or paper-literal (docs/reward.md)")
      ->check(CLI::IsMember(RewardVariantNames()));
}

void AddRrtOptions(CLI::App& command, RrtParams* rrt) {
  command.add_option("--rrt-algorithm", rrt->algorithm, "expert path planner: rrt, rrtstar or rrtconnect (OMPL)")
      ->check(CLI::IsMember(RrtAlgorithmNames()));
  command.add_option("--rrt-iterations", rrt->iterations, "planner iterations per plan (deterministic budget)")
      ->check(CLI::Range(1, 10000000));
  command.add_option("--rrt-candidates", rrt->candidates, "independent plans per (re)plan; the shortest is kept")
      ->check(CLI::Range(1, 1000));
  command.add_option("--rrt-time-limit", rrt->time_limit, "wall-time cap per plan, s")->check(CLI::PositiveNumber);
  command.add_option("--rrt-margin", rrt->inflation_margin, "extra obstacle inflation beyond r_robot for planning, m")
      ->check(CLI::NonNegativeNumber);
  command.add_option("--rrt-lookahead", rrt->lookahead, "subgoal distance along the path, m")->check(CLI::PositiveNumber);
  command
      .add_option("--rrt-view", rrt->view,
                  "what the expert plans on: global (the whole map, default), memory (every obstacle its local map has "
                  "shown so far, whole), local (what its local map shows now) or seen (what its local map has shown of each "
                  "obstacle so far); docs/mdp.md")
      ->check(CLI::IsMember(RrtViewNames()));
}

void AddWalkerOptions(CLI::App& command, WalkerOptions* walker) {
  command.add_option("--model", walker->model, "--walker mujoco: MJCF file (default: the embedded carrot biped)");
  command.add_option("--walker-config", walker->config,
                     "--walker mujoco: YAML file of controller settings (keys: docs/mujoco.md, or gait-check --print-walker-config)");
}

namespace {
constexpr Recovery kRecoveries[] = {Recovery::kCapture, Recovery::kLastPlan};
}  // namespace

void AddRecoveryOption(CLI::App& command, WalkerOptions* walker) {
  std::vector<std::string> names;
  for (const Recovery recovery : kRecoveries) names.push_back(RecoveryName(recovery));
  command
      .add_option("--recovery", walker->recovery,
                  std::string("--walker mujoco: where the LMPC has no feasible footstep, take a capture step (capture) or "
                              "walk the last feasible plan on (last-plan); default ") +
                      RecoveryName(EpisodeParams().recovery) + " (docs/mujoco.md)")
      ->check(CLI::IsMember(names));
}

Recovery ResolveRecovery(const WalkerOptions& walker) {
  for (const Recovery recovery : kRecoveries)
    if (walker.recovery == RecoveryName(recovery)) return recovery;
  return EpisodeParams().recovery;
}

void RequireMujocoForWalkerOptions(const std::string& command, const std::string& walker, const WalkerOptions& options) {
  if (walker == "mujoco") return;
  if (!options.model.empty()) Fail(command + ": --model needs --walker mujoco");
  if (!options.config.empty()) Fail(command + ": --walker-config needs --walker mujoco");
  if (!options.recovery.empty()) Fail(command + ": --recovery needs --walker mujoco (the LIP walker falls there, SPEC 7)");
}

MujocoWalkerParams ResolveWalkerParams(const WalkerOptions& walker) {
  MujocoWalkerParams params;
  if (!walker.config.empty()) {
    auto loaded = LoadMujocoWalkerConfig(walker.config, params);
    if (!loaded.ok()) Fail(loaded.status().message());
    params = loaded.value();
  }
  if (!walker.model.empty()) params.model_path = walker.model;
  return params;
}

void AppendWalkerArguments(const WalkerOptions& walker, std::vector<std::string>* argv) {
  if (!walker.model.empty()) argv->insert(argv->end(), {"--model", walker.model});
  if (!walker.config.empty()) argv->insert(argv->end(), {"--walker-config", walker.config});
  if (!walker.recovery.empty()) argv->insert(argv->end(), {"--recovery", walker.recovery});
}

std::string PythonInterpreter() {
  if (const char* chosen = std::getenv("CARROT_PYTHON"); chosen && *chosen) return chosen;
  // Debian's interpreter has python3-matplotlib and python3-torch; a python3 earlier on PATH may not.
  if (access("/usr/bin/python3", X_OK) == 0) return "/usr/bin/python3";
  return "python3";
}

}  // namespace carrot::cli
