#pragma once
// `carrot bench`: timing of the LMPC solve (and the same QPs in IPOPT), perception and whole
// walking steps, on inputs recorded from real LMPC episodes over the unseen suite.
#include <string>
#include <vector>

#include "carrot/mpc/footstep_controller.h"
#include "carrot/world/scenario.h"

namespace carrot {

struct TimingStats {
  int samples = 0;
  double mean = 0.0, std = 0.0, median = 0.0, p99 = 0.0, min = 0.0, max = 0.0;  // in the unit of the field name
};
TimingStats ComputeTimingStats(std::vector<double> values);

struct BenchOptions {
  int scenarios = 25;               // unseen scenarios to record from
  int ipopt_samples = 1500;         // QPs re-solved by IPOPT (it is slow), spread over the run
  int repeats = 3;                  // replays of the recorded LMPC sequence
  int required_obstacles = 8;       // the headline figure uses solves with this many obstacles in range
  int env_steps = 6000;             // random-action env steps timed (single env and batch)
  int batch_size = 8;               // envs in the batch benchmark
  int rrt_seeds = 8;                // RRT plans per scenario
  std::string policy_path;          // time this policy's inference (empty or missing: skipped)
  int policy_samples = 2000;
};

struct BenchReport {
  TimingStats lmpc_ms;              // solves with `required_obstacles` in range
  TimingStats lmpc_all_ms;          // every recorded solve
  TimingStats ipopt_ms;             // the same QPs in IPOPT
  TimingStats ipopt_lmpc_ms;        // ALGLIB on exactly the IPOPT subset
  double ipopt_ratio_median = 0.0;  // IPOPT median / ALGLIB median on the same QPs
  double ipopt_ratio_mean = 0.0;
  double max_objective_gap = 0.0;   // relative objective difference ALGLIB vs IPOPT
  TimingStats perception_us;        // occupancy grid + d_o, step starts with 8 obstacles in the scene
  double steps_per_second = 0.0;    // whole walking steps, one thread
  int throughput_steps = 0;
  double env_steps_per_second = 0.0;    // NavigationEnv::Step with random actions, one thread
  double batch_steps_per_second = 0.0;  // EnvBatch of batch_size envs on all cores
  int batch_size = 0;
  int batch_threads = 0;
  TimingStats rrt_plan_ms;          // one OMPL RRT plan + shortcut from the start, unseen suite
  TimingStats expert_replan_ms;     // one expert (re)plan: best of `candidates` RRT plans
  TimingStats nmpc_ms;              // every NMPC solve of closed-loop goal-direct NMPC episodes
  int nmpc_episodes = 0;
  TimingStats policy_ms;            // policy inference, batch 1, one thread (samples = 0: no policy)
  std::string policy_path;
  std::string machine;
};

// Records LMPC inputs from goal-direct episodes (one per scenario); their obstacle pointers
// point into `scenarios`, which must outlive them.
std::vector<FootstepInput> RecordLmpcInputs(const std::vector<Scenario>& scenarios);

BenchReport RunBenchmarks(const BenchOptions& options);
std::string BenchReportJson(const BenchReport& report);
std::string BenchReportText(const BenchReport& report);

}  // namespace carrot
