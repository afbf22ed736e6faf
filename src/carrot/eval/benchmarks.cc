#include "carrot/eval/benchmarks.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "carrot/core/machine.h"
#include "carrot/eval/metrics.h"
#include "carrot/learn/policy.h"
#include "carrot/mpc/lmpc.h"
#include "carrot/mpc/nmpc.h"
#include "carrot/core/angles.h"
#include "carrot/planners/goal_direct.h"
#include "carrot/planners/rrt_expert.h"
#include "carrot/sim/env_batch.h"
#include "carrot/sim/episode.h"
#include "carrot/sim/lip_walker.h"
#include "carrot/world/generator.h"

namespace carrot {
namespace {

using Clock = std::chrono::steady_clock;

// Wraps the LMPC and keeps a copy of every input it is asked to solve.
class RecordingController final : public FootstepController {
 public:
  explicit RecordingController(std::vector<FootstepInput>* inputs) : inputs_(inputs) {}
  std::string name() const override { return "lmpc"; }
  void Reset() override { lmpc_.Reset(); }
  int horizon() const override { return lmpc_.horizon(); }
  const FootstepPlan& Solve(const FootstepInput& input) override {
    inputs_->push_back(input);
    return lmpc_.Solve(input);
  }

 private:
  Lmpc lmpc_;
  std::vector<FootstepInput>* inputs_;
};

nlohmann::json StatsJson(const TimingStats& s) {
  return {{"samples", s.samples}, {"mean", s.mean}, {"std", s.std}, {"median", s.median},
          {"p99", s.p99},         {"min", s.min},   {"max", s.max}};
}

}  // namespace

TimingStats ComputeTimingStats(std::vector<double> values) {
  TimingStats stats;
  stats.samples = static_cast<int>(values.size());
  if (values.empty()) return stats;
  const MeanStd ms = ComputeMeanStd(values);
  stats.mean = ms.mean;
  stats.std = ms.std;
  std::sort(values.begin(), values.end());
  auto quantile = [&](double q) {
    const double position = q * (values.size() - 1);
    const size_t low = static_cast<size_t>(std::floor(position));
    const size_t high = std::min(values.size() - 1, low + 1);
    return values[low] + (position - low) * (values[high] - values[low]);
  };
  stats.median = quantile(0.5);
  stats.p99 = quantile(0.99);
  stats.min = values.front();
  stats.max = values.back();
  return stats;
}

std::vector<FootstepInput> RecordLmpcInputs(const std::vector<Scenario>& scenarios) {
  std::vector<FootstepInput> inputs;
  RecordingController controller(&inputs);
  GoalDirectPlanner planner;
  LipWalker walker;
  EpisodeRunner runner;
  for (size_t i = 0; i < scenarios.size(); ++i) {
    const size_t first = inputs.size();
    runner.Run(scenarios[i], planner, controller, walker, MixSeed(7, i));
    // The env solved against its own copy of the scenario: point the inputs at the caller's.
    for (size_t j = first; j < inputs.size(); ++j) inputs[j].obstacles = &scenarios[i].obstacles;
  }
  return inputs;
}

BenchReport RunBenchmarks(const BenchOptions& options) {
  BenchReport report;
  report.machine = MachineDescription();
  std::vector<Scenario> scenarios = *EmbeddedSuite("unseen");
  if (options.scenarios < static_cast<int>(scenarios.size())) scenarios.resize(options.scenarios);
  const std::vector<FootstepInput> inputs = RecordLmpcInputs(scenarios);
  const LmpcParams params;

  // LMPC: replay the recorded sequence (warm starts as in the loop), time every solve.
  std::vector<double> all_ms, full_ms;
  std::vector<int> in_range(inputs.size());  // obstacles the LMPC put a CBF on, per input
  for (int repeat = 0; repeat < options.repeats; ++repeat) {
    Lmpc lmpc(params);
    for (size_t i = 0; i < inputs.size(); ++i) {
      const FootstepPlan& plan = lmpc.Solve(inputs[i]);
      in_range[i] = plan.obstacle_constraints;
      all_ms.push_back(plan.solve_time_us / 1000.0);
      if (in_range[i] >= options.required_obstacles) full_ms.push_back(plan.solve_time_us / 1000.0);
    }
  }
  report.lmpc_ms = ComputeTimingStats(full_ms);
  report.lmpc_all_ms = ComputeTimingStats(all_ms);

  // IPOPT on the same QPs: the LMPC as it runs in the loop (build + warm-started ALGLIB solve)
  // against building the identical QP and solving it with IPOPT from IPOPT's previous answer.
  {
    Lmpc lmpc(params);
    Lmpc builder(params);
    auto ipopt = MakeIpoptQpSolver();
    QpProblem problem;
    FootstepPlan plan;
    Eigen::VectorXd ipopt_z, lmpc_z;
    std::vector<double> ipopt_ms, alglib_ms;
    bool have_ipopt = false;
    // Spread the IPOPT subset evenly over the recorded sequence (every stride-th qualifying solve).
    const int qualifying = static_cast<int>(std::count_if(in_range.begin(), in_range.end(),
                                                          [&](int n) { return n >= options.required_obstacles; }));
    const int stride = std::max(1, qualifying / std::max(1, options.ipopt_samples));
    int seen = 0;
    for (size_t i = 0; i < inputs.size(); ++i) {
      const FootstepPlan& solved = lmpc.Solve(inputs[i]);  // keeps the LMPC's warm start realistic
      if (in_range[i] < options.required_obstacles || (seen++ % stride) != 0) continue;
      alglib_ms.push_back(solved.solve_time_us / 1000.0);
      const auto t0 = Clock::now();
      // The QP the LMPC answered (one slack per obstacle when its plan needed slack).
      builder.BuildProblem(inputs[i], &problem, &plan, 0.0, lmpc.last_slack_layout());
      const QpResult b = ipopt->Solve(problem, have_ipopt && ipopt_z.size() == problem.variables(), &ipopt_z);
      ipopt_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
      have_ipopt = b.status == QpStatus::kSolved;
      if (have_ipopt && IsUsable(solved.status)) {
        lmpc_z = lmpc.last_solution();
        const double fa = problem.Objective(lmpc_z), fb = problem.Objective(ipopt_z);
        report.max_objective_gap = std::max(report.max_objective_gap, std::abs(fa - fb) / std::max(1.0, std::abs(fb)));
      }
    }
    report.ipopt_ms = ComputeTimingStats(ipopt_ms);
    report.ipopt_lmpc_ms = ComputeTimingStats(alglib_ms);
    if (report.ipopt_lmpc_ms.median > 0) report.ipopt_ratio_median = report.ipopt_ms.median / report.ipopt_lmpc_ms.median;
    if (report.ipopt_lmpc_ms.mean > 0) report.ipopt_ratio_mean = report.ipopt_ms.mean / report.ipopt_lmpc_ms.mean;
  }

  // NMPC in the loop: goal-direct episodes driven by the NMPC, every solve timed (warm starts as
  // they happen in an episode; the NMPC's inputs depend on its own earlier answers).
  {
    GoalDirectParams goal;
    goal.name = "nmpc";
    GoalDirectPlanner planner(goal);
    Nmpc nmpc;
    LipWalker walker;
    EpisodeParams traced;
    traced.record_trace = true;
    const EpisodeRunner runner(traced);
    std::vector<double> ms;
    for (size_t i = 0; i < scenarios.size(); ++i) {
      const EpisodeResult r = runner.Run(scenarios[i], planner, nmpc, walker, MixSeed(7, i));
      for (const auto& solve : r.trace.solves) ms.push_back(solve.solve_us / 1000.0);
      ++report.nmpc_episodes;
    }
    report.nmpc_ms = ComputeTimingStats(ms);
  }

  // Perception at every recorded solve state with 8 obstacles in the scene.
  {
    std::vector<double> us;
    LocalMap map;
    const OccupancyGridParams grid;
    for (int repeat = 0; repeat < options.repeats; ++repeat) {
      for (const auto& input : inputs) {
        const auto t0 = Clock::now();
        ComputeLocalMap(*input.obstacles, input.com.position, input.heading, grid, &map);
        us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
      }
    }
    report.perception_us = ComputeTimingStats(us);
  }

  // Whole walking steps on one thread: perception + 8 solves + reward + simulation.
  {
    GoalDirectPlanner planner;
    Lmpc lmpc(params);
    LipWalker walker;
    EpisodeRunner runner;
    int steps = 0;
    const auto t0 = Clock::now();
    for (size_t i = 0; i < scenarios.size(); ++i) steps += runner.Run(scenarios[i], planner, lmpc, walker, MixSeed(7, i)).steps;
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    report.throughput_steps = steps;
    report.steps_per_second = seconds > 0 ? steps / seconds : 0.0;
  }

  // The MDP as a learner drives it: random actions, resets when an episode ends.
  {
    Lmpc lmpc(params);
    LipWalker walker;
    NavigationEnv env(lmpc, walker);
    DeterministicRng rng(11);
    int episode = 0;
    env.Reset(scenarios[0], 1);
    const auto t0 = Clock::now();
    for (int i = 0; i < options.env_steps; ++i) {
      if (env.done()) {
        ++episode;
        env.Reset(scenarios[episode % scenarios.size()], static_cast<uint64_t>(episode));
      }
      env.Step(SubgoalAction{rng.Uniform(0.0, 3.0), rng.Uniform(-kPi / 4, kPi / 4)});
    }
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    report.env_steps_per_second = seconds > 0 ? options.env_steps / seconds : 0.0;
  }
  {
    const int size = options.batch_size;
    EnvBatch batch(size, [&] { return EnvParts{std::make_unique<Lmpc>(params), std::make_unique<LipWalker>()}; }, 0);
    DeterministicRng rng(12);
    int episode = 0;
    for (int i = 0; i < size; ++i) batch.Reset(i, scenarios[(episode++) % scenarios.size()], static_cast<uint64_t>(i));
    std::vector<SubgoalAction> actions(size);
    const int rounds = std::max(1, options.env_steps / size);
    const auto t0 = Clock::now();
    for (int r = 0; r < rounds; ++r) {
      for (int i = 0; i < size; ++i) {
        if (batch.env(i).done()) {
          batch.Reset(i, scenarios[episode % scenarios.size()], static_cast<uint64_t>(episode));
          ++episode;
        }
        actions[i] = {rng.Uniform(0.0, 3.0), rng.Uniform(-kPi / 4, kPi / 4)};
      }
      batch.Step(actions);
    }
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    report.batch_steps_per_second = seconds > 0 ? rounds * size / seconds : 0.0;
    report.batch_size = size;
    report.batch_threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  }

  // The expert's path planning.
  {
    RrtParams rrt;
    PathPlanner planner(rrt);
    std::vector<double> plan_ms, replan_ms;
    for (std::size_t i = 0; i < scenarios.size(); ++i) {
      for (int seed = 0; seed < options.rrt_seeds; ++seed) {
        const auto t0 = Clock::now();
        (void)planner.Plan(scenarios[i], scenarios[i].start, static_cast<uint32_t>(seed + 1));
        plan_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
      }
      RrtExpertPlanner expert(rrt);
      expert.Reset(scenarios[i], 1);
      const LocalMap map;
      const auto t0 = Clock::now();
      PlannerObservation observation;
      observation.scenario = &scenarios[i];
      observation.walker = RestingState(scenarios[i].start, scenarios[i].InitialHeading());
      observation.local_map = &map;
      expert.Plan(observation);
      replan_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
    report.rrt_plan_ms = ComputeTimingStats(plan_ms);
    report.expert_replan_ms = ComputeTimingStats(replan_ms);
  }

  // Policy inference on observations from real env steps (deterministic mean action).
  if (!options.policy_path.empty() && std::filesystem::exists(options.policy_path)) {
    auto policy = learn::Policy::Load(options.policy_path);
    if (policy.ok()) {
      learn::SetTorchThreads(1);
      Lmpc lmpc(params);
      LipWalker walker;
      NavigationEnv env(lmpc, walker);
      std::vector<double> ms;
      int episode = 0;
      env.Reset(scenarios[0], 1);
      for (int i = 0; i < options.policy_samples; ++i) {
        if (env.done()) {
          ++episode;
          env.Reset(scenarios[episode % scenarios.size()], static_cast<uint64_t>(episode));
        }
        const auto t0 = Clock::now();
        const SubgoalAction action = policy.value()->Act(env.observation(), false);
        ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        env.Step(action);
      }
      ms.erase(ms.begin(), ms.begin() + std::min<std::size_t>(ms.size(), 20));  // warm-up calls
      report.policy_ms = ComputeTimingStats(ms);
      report.policy_path = options.policy_path;
    }
  }
  return report;
}

std::string BenchReportJson(const BenchReport& report) {
  nlohmann::json json;
  json["machine"] = report.machine;
  json["lmpc_ms"] = StatsJson(report.lmpc_ms);
  json["lmpc_ms"]["obstacles_in_range"] = 8;
  json["lmpc_all_ms"] = StatsJson(report.lmpc_all_ms);
  json["ipopt_qp_ms"] = StatsJson(report.ipopt_ms);
  json["lmpc_on_ipopt_subset_ms"] = StatsJson(report.ipopt_lmpc_ms);
  json["ipopt_over_lmpc_median"] = report.ipopt_ratio_median;
  json["ipopt_over_lmpc_mean"] = report.ipopt_ratio_mean;
  json["max_relative_objective_gap"] = report.max_objective_gap;
  json["perception_us"] = StatsJson(report.perception_us);
  json["walking_steps_per_second"] = report.steps_per_second;
  json["walking_steps_timed"] = report.throughput_steps;
  json["env_steps_per_second"] = report.env_steps_per_second;
  json["batch_steps_per_second"] = report.batch_steps_per_second;
  json["batch_size"] = report.batch_size;
  json["batch_threads"] = report.batch_threads;
  json["rrt_plan_ms"] = StatsJson(report.rrt_plan_ms);
  json["expert_replan_ms"] = StatsJson(report.expert_replan_ms);
  json["nmpc_ms"] = StatsJson(report.nmpc_ms);
  json["nmpc_ms"]["episodes"] = report.nmpc_episodes;
  if (report.policy_ms.samples > 0) {
    json["policy_ms"] = StatsJson(report.policy_ms);
    json["policy_ms"]["policy"] = report.policy_path;
  } else {
    json["policy_ms"] = nullptr;  // no policy file found
  }
  return json.dump(2);
}

std::string BenchReportText(const BenchReport& report) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(4);
  auto row = [&](const std::string& name, const TimingStats& s, const std::string& unit) {
    out << "  " << name << " [" << unit << "]: mean " << s.mean << "  std " << s.std << "  median " << s.median
        << "  p99 " << s.p99 << "  (n=" << s.samples << ")\n";
  };
  out << "carrot bench on " << report.machine << "\n";
  row("LMPC solve, 8 obstacles in range", report.lmpc_ms, "ms");
  row("LMPC solve, all recorded", report.lmpc_all_ms, "ms");
  row("IPOPT, same QPs", report.ipopt_ms, "ms");
  row("LMPC (ALGLIB), same QPs", report.ipopt_lmpc_ms, "ms");
  out.precision(1);
  out << "  IPOPT / ALGLIB: median " << report.ipopt_ratio_median << "x, mean " << report.ipopt_ratio_mean << "x\n";
  out.precision(4);
  out << "  max relative objective gap ALGLIB vs IPOPT: " << report.max_objective_gap << "\n";
  row("occupancy grid + d_o", report.perception_us, "us");
  out.precision(0);
  out << "  whole walking steps: " << report.steps_per_second << " steps/s on one thread (" << report.throughput_steps
      << " steps)\n";
  out << "  env steps (random actions): " << report.env_steps_per_second << " steps/s on one thread; batch of "
      << report.batch_size << " on " << report.batch_threads << " threads: " << report.batch_steps_per_second
      << " steps/s\n";
  out.precision(3);
  row("RRT plan + shortcut", report.rrt_plan_ms, "ms");
  row("expert (re)plan, best of 8", report.expert_replan_ms, "ms");
  row("NMPC solve (IPOPT, in the loop, " + std::to_string(report.nmpc_episodes) + " episodes)", report.nmpc_ms, "ms");
  if (report.policy_ms.samples > 0) row("policy inference (" + report.policy_path + ")", report.policy_ms, "ms");
  return out.str();
}

}  // namespace carrot
