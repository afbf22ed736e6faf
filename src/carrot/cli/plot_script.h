#pragma once
// scripts/carrot_plot.py, embedded at build time so that the binary can draw figures anywhere.
#include <string>
#include <vector>

namespace carrot::cli {

extern const char kPlotScript[];

// Runs the embedded script with `arguments` under Debian's python3 (or $CARROT_PYTHON); returns 0
// on success, else prints one error line and returns 1.
int RunPlotScript(const std::vector<std::string>& arguments);

}  // namespace carrot::cli
