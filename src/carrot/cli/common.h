#pragma once
// Helpers shared by the subcommands.
#include <CLI/CLI.hpp>
#include <string>

#include "carrot/body/mujoco_walker.h"
#include "carrot/planners/rrt_expert.h"
#include "carrot/rl/reward.h"
#include "carrot/sim/navigation_env.h"

namespace carrot::cli {

// Subcommands end by throwing this so main's CLI11 handler sets the exit code.
[[noreturn]] void Exit(int code);
// One line on stderr ("carrot: error: ..."), exit code 1.
[[noreturn]] void Fail(const std::string& message);

// Options of the RRT-LMPC expert, shared by `run` and `collect`.
void AddRrtOptions(CLI::App& command, RrtParams* rrt);

// --reward VARIANT (rl/reward.h), shared by `run`, `collect`, `train` and `evaluate`.
void AddRewardOption(CLI::App& command, RewardVariant* variant, const std::string& what);

// --model and --walker-config of the MuJoCo walker, shared by `run`, `evaluate` and `gait-check`.
struct WalkerOptions {
  std::string model;     // MJCF file
  std::string config;    // YAML settings (body/walker_config.h)
  std::string recovery;  // "capture" or "last-plan" (sim/navigation_env.h's Recovery); empty: the default
};
void AddWalkerOptions(CLI::App& command, WalkerOptions* walker);
// --recovery, for the commands that walk episodes (run, evaluate).
void AddRecoveryOption(CLI::App& command, WalkerOptions* walker);
// The recovery `walker` names, else EpisodeParams' default.
Recovery ResolveRecovery(const WalkerOptions& walker);
// Fails when --model or --walker-config is given for another walker than mujoco.
void RequireMujocoForWalkerOptions(const std::string& command, const std::string& walker, const WalkerOptions& options);
// The defaults, then the settings file, then --model; a bad file fails with its own error.
MujocoWalkerParams ResolveWalkerParams(const WalkerOptions& walker);
// The same options again, for a `carrot run` started by another command.
void AppendWalkerArguments(const WalkerOptions& walker, std::vector<std::string>* argv);

// The Python for plots and ONNX export: $CARROT_PYTHON, else Debian's /usr/bin/python3, else python3.
std::string PythonInterpreter();

}  // namespace carrot::cli
