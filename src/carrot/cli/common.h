#pragma once
// Helpers shared by the subcommands.
#include <CLI/CLI.hpp>
#include <string>

#include "carrot/planners/rrt_expert.h"

namespace carrot::cli {

// Subcommands end by throwing this so main's CLI11 handler sets the exit code.
[[noreturn]] void Exit(int code);
// One line on stderr ("carrot: error: ..."), exit code 1.
[[noreturn]] void Fail(const std::string& message);

// Options of the RRT-LMPC expert, shared by `run` and `collect`.
void AddRrtOptions(CLI::App& command, RrtParams* rrt);

}  // namespace carrot::cli
