#include "carrot/cli/common.h"

#include <cstdio>

namespace carrot::cli {

void Exit(int code) { throw CLI::RuntimeError(code); }

void Fail(const std::string& message) {
  std::fprintf(stderr, "carrot: error: %s\n", message.c_str());
  Exit(1);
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
}

}  // namespace carrot::cli
