#pragma once
// `carrot view` (docs/viewer.md): one self-contained HTML page of the episodes in an evaluation
// or `run --out` folder, built from their trajectory files (docs/trajectory-format.md) and the
// viewer's JavaScript bundles (viewer/, built with npm).
#include <filesystem>
#include <string>
#include <vector>

#include "carrot/core/status.h"

namespace carrot {

struct ViewerPageOptions {
  std::string title;                   // empty: the folder's name
  std::string suite;                   // only this suite (empty: all)
  std::vector<std::string> scenarios;  // only these scenarios (empty: all)
};

// The viewer's scripts: every page has `main`; pages with MuJoCo episodes also `body_3d` (three.js).
struct ViewerBundle {
  std::string main;
  std::string body_3d;
};

struct ViewerPage {
  std::string html;
  int episodes = 0;
  int scenarios = 0;
  std::vector<std::string> broken;  // "FILE: why" for each trajectory file that could not be read
};

// The trajectory files under `folder` (an evaluation folder's traces/<method>/<suite>/, or the
// files of `run --out`). Fails when none can be read; files that cannot be read are listed in
// `broken` and in the page.
StatusOr<ViewerPage> BuildViewerPage(const std::filesystem::path& folder, const ViewerBundle& bundle,
                                     const ViewerPageOptions& options = {});

// viewer/dist/viewer.js and viewer-3d.js as found from any working directory.
StatusOr<ViewerBundle> LoadViewerBundle();

}  // namespace carrot
