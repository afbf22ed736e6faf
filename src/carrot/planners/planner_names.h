#pragma once
// The planner names the CLI takes (`--planner`), for the modules that list or classify methods
// without building them. stack/registry.cc builds each of them (tested).
#include <string>
#include <vector>

namespace carrot {

inline std::vector<std::string> PlannerNames() { return {"lmpc", "rrt-lmpc", "nmpc", "policy"}; }

}  // namespace carrot
