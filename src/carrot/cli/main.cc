// carrot: humanoid navigation by dynamic subgoal pursuit.
#include <malloc.h>

#include <CLI/CLI.hpp>
#include <cstdio>

#include "carrot/cli/commands.h"
#include "carrot/core/version.h"

int main(int argc, char** argv) {
  // Keep freed memory in the process: big per-call buffers otherwise come from fresh mmap pages.
  mallopt(M_MMAP_THRESHOLD, 256 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);

  CLI::App app{"carrot: humanoid navigation by dynamic subgoal pursuit (RL subgoals + linear LIP-MPC)"};
  app.set_version_flag("--version", carrot::kVersion);
  app.require_subcommand(1);
  carrot::cli::AddScenariosCommand(app);
  carrot::cli::AddRunCommand(app);
  carrot::cli::AddCollectCommand(app);
  carrot::cli::AddTrainCommand(app);
  carrot::cli::AddEvaluateCommand(app, argc, argv);
  carrot::cli::AddPlotCommand(app);
  carrot::cli::AddBenchCommand(app);
  carrot::cli::AddGaitCheckCommand(app);
  carrot::cli::AddExportCommand(app);
  carrot::cli::AddViewCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error);
  }
  return 0;
}
