#pragma once
// The CLI's subcommands (SPEC 12). Each returns the process exit code.
#include <CLI/CLI.hpp>

namespace carrot::cli {

void AddScenariosCommand(CLI::App& app);
void AddRunCommand(CLI::App& app);
void AddBenchCommand(CLI::App& app);
void AddCollectCommand(CLI::App& app);
void AddTrainCommand(CLI::App& app);
// `argc`/`argv` are recorded in results.json.
void AddEvaluateCommand(CLI::App& app, int argc, char** argv);
void AddPlotCommand(CLI::App& app);
void AddGaitCheckCommand(CLI::App& app);
void AddExportCommand(CLI::App& app);

}  // namespace carrot::cli
