// Google Benchmark microbenchmarks of the hot paths; `carrot bench` prints the same figures as
// mean / std / median / p99 tables.
#include <benchmark/benchmark.h>

#include "carrot/eval/benchmarks.h"
#include "carrot/mpc/lmpc.h"
#include "carrot/perception/occupancy_grid.h"
#include "carrot/planners/goal_direct.h"
#include "carrot/sim/episode.h"
#include "carrot/sim/lip_walker.h"
#include "carrot/world/generator.h"

namespace {

const std::vector<carrot::Scenario>& Scenarios() {
  static const std::vector<carrot::Scenario> scenarios = [] {
    auto suite = *carrot::EmbeddedSuite("unseen");
    suite.resize(5);
    return suite;
  }();
  return scenarios;
}

const std::vector<carrot::FootstepInput>& Inputs() {
  static const std::vector<carrot::FootstepInput> inputs = carrot::RecordLmpcInputs(Scenarios());
  return inputs;
}

void BM_LmpcSolve(benchmark::State& state) {
  carrot::Lmpc lmpc;
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(lmpc.Solve(Inputs()[i]).footsteps[0]);
    i = (i + 1) % Inputs().size();
  }
}
BENCHMARK(BM_LmpcSolve);

void BM_IpoptSameQp(benchmark::State& state) {
  carrot::Lmpc builder;
  auto ipopt = carrot::MakeIpoptQpSolver();
  carrot::QpProblem problem;
  carrot::FootstepPlan plan;
  Eigen::VectorXd z;
  size_t i = 0;
  for (auto _ : state) {
    builder.BuildProblem(Inputs()[i], &problem, &plan);
    benchmark::DoNotOptimize(ipopt->Solve(problem, false, &z).status);
    i = (i + 1) % Inputs().size();
  }
}
BENCHMARK(BM_IpoptSameQp);

void BM_OccupancyGrid(benchmark::State& state) {
  carrot::LocalMap map;
  const carrot::OccupancyGridParams params;
  size_t i = 0;
  for (auto _ : state) {
    const auto& input = Inputs()[i];
    carrot::ComputeLocalMap(*input.obstacles, input.com.position, input.heading, params, &map);
    benchmark::DoNotOptimize(map.nearest_obstacle_distance);
    i = (i + 1) % Inputs().size();
  }
}
BENCHMARK(BM_OccupancyGrid);

void BM_WalkingEpisode(benchmark::State& state) {
  carrot::GoalDirectPlanner planner;
  carrot::Lmpc lmpc;
  carrot::LipWalker walker;
  carrot::EpisodeRunner runner;
  int64_t steps = 0;
  for (auto _ : state) steps += runner.Run(Scenarios()[0], planner, lmpc, walker, 1).steps;
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_WalkingEpisode)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
