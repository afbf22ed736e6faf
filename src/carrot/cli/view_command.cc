// carrot view: one self-contained HTML page to watch the episodes of an evaluation or
// `run --out` folder (docs/viewer.md).
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "carrot/cli/commands.h"
#include "carrot/cli/common.h"
#include "carrot/core/atomic_file.h"
#include "carrot/eval/viewer_page.h"

namespace carrot::cli {

int WriteViewerPage(const std::string& folder, const std::string& out, const ViewerPageOptions& options, bool quiet) {
  auto bundle = LoadViewerBundle();
  if (!bundle.ok()) {
    std::fprintf(stderr, "carrot: error: %s\n", bundle.status().message().c_str());
    return 1;
  }
  auto page = BuildViewerPage(folder, bundle.value(), options);
  if (!page.ok()) {
    std::fprintf(stderr, "carrot: error: view: %s\n", page.status().message().c_str());
    return 1;
  }
  for (const auto& broken : page->broken) std::fprintf(stderr, "carrot: error: view: %s\n", broken.c_str());
  const Status written = WriteFileAtomically(out, page->html);
  if (!written.ok()) {
    std::fprintf(stderr, "carrot: error: %s\n", written.message().c_str());
    return 1;
  }
  if (!quiet)
    std::fprintf(stderr, "carrot: wrote %s: %d episodes of %d scenarios, %.2f MB%s\n", out.c_str(), page->episodes,
                 page->scenarios, page->html.size() / 1e6,
                 page->broken.empty() ? "" : " (the unreadable files above are listed in the page)");
  return page->broken.empty() ? 0 : 1;
}

void AddViewCommand(CLI::App& app) {
  auto* command =
      app.add_subcommand("view", "Write one HTML page to watch the episodes of an evaluation or run --out folder");
  struct Options {
    std::string folder;
    std::string out;
    std::string suite;
    std::vector<std::string> scenarios;
    bool quiet = false;
  };
  auto o = std::make_shared<Options>();
  command->add_option("folder", o->folder, "a `carrot evaluate --out` or `carrot run --out` folder")->required();
  command->add_option("--out", o->out, "HTML file to write (default: FOLDER/viewer.html)");
  command->add_option("--suite", o->suite, "only this suite's episodes");
  command->add_option("--scenario", o->scenarios, "only these scenarios (repeat the option)");
  command->add_flag("--quiet", o->quiet, "no summary line on stderr");
  command->footer(
      "The page works offline with no server: a map with every method's path, footsteps, subgoal, the LMPC's\n"
      "planned footsteps and CBF half-planes; a timeline with play, pause and speed; plots linked to it; the\n"
      "occupancy grid the policy saw; and, for MuJoCo episodes, the biped in 3-D. Unreadable trajectory files\n"
      "are named on stderr and in the page, and the exit code is 1.");
  command->callback([o]() {
    const std::string out = o->out.empty() ? (std::filesystem::path(o->folder) / "viewer.html").string() : o->out;
    ViewerPageOptions options;
    options.suite = o->suite;
    options.scenarios = o->scenarios;
    if (const int code = WriteViewerPage(o->folder, out, options, o->quiet); code != 0) Exit(code);
  });
}

}  // namespace carrot::cli
