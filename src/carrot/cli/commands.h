#pragma once
// The CLI's subcommands (SPEC 12). Each returns the process exit code.
#include <CLI/CLI.hpp>

#include "carrot/eval/viewer_page.h"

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
void AddViewCommand(CLI::App& app);

// Writes the viewer page of `folder` to `out`; prints what went wrong and returns 1 on failure
// (also when some trajectory files were unreadable: the page is written and names them).
int WriteViewerPage(const std::string& folder, const std::string& out, const ViewerPageOptions& options,
                    bool quiet);

}  // namespace carrot::cli
