#include "carrot/cli/commands.h"

#include "carrot/cli/common.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "carrot/body/mujoco_walker.h"
#include "carrot/core/atomic_file.h"
#include "carrot/core/data_path.h"
#include "carrot/eval/benchmarks.h"
#include "carrot/train/train_bench.h"
#include "carrot/eval/metrics.h"
#include "carrot/eval/run_json.h"
#include "carrot/eval/runner.h"
#include "carrot/learn/policy.h"
#include "carrot/stack/registry.h"
#include "carrot/sim/episode.h"
#include "carrot/sim/trajectory_io.h"
#include "carrot/world/generator.h"
#include "carrot/world/scenario_io.h"

namespace carrot::cli {
namespace {

std::string Percent(const MeanStd& rate) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.1f +- %.1f", 100.0 * rate.mean, 100.0 * rate.std);
  return text;
}

// `full_body`: also the success under the LIP walker's fall rule and the recovered touchdowns.
std::string SummaryTable(const Summary& s, bool full_body) {
  char text[1024];
  std::snprintf(text, sizeof(text),
                "| planner | suite | trials | success %% | reward | collisions | falls | time-outs | mean steps | "
                "mean time to goal s | MPC solve us |%s\n"
                "|---|---|---|---|---|---|---|---|---|---|---|%s\n"
                "| %s | %s | %d | %s | %.2f +- %.2f | %d | %d | %d | %.1f | %.1f | %.1f |",
                full_body ? " success % (LIP rule) | recovered touchdowns / episode |" : "", full_body ? "---|---|" : "",
                s.planner.c_str(), s.suite.c_str(), s.trials, Percent(s.success_rate).c_str(),
                s.accumulated_reward.mean, s.accumulated_reward.std, s.collisions, s.falls, s.timeouts, s.mean_steps,
                s.mean_success_time_s, s.solve_us.mean);
  std::string table = text;
  if (full_body) {
    std::snprintf(text, sizeof(text), " %s | %.2f |", Percent(s.success_rate_lip_rule).c_str(),
                  s.recovered_touchdowns_per_episode);
    table += text;
  }
  return table + "\n";
}

// Replays trial 0 of `scenario` on one MuJoCo walker that renders as it goes.
void RenderFirstEpisode(const Scenario& scenario, const RunRequest& request, const StackOptions& options,
                        const std::string& folder, double period, bool progress) {
  auto made = MakeStack(request.planner, "mujoco", options);
  if (!made.ok()) Fail(made.status().message());
  WalkingStack& stack = made.value();
  auto& walker = static_cast<MujocoWalker&>(*stack.walker);  // MakeWalker("mujoco") builds a MujocoWalker
  if (Status recording = walker.RecordFrames(folder, period); !recording.ok()) Fail(recording.message());
  walker.ShowInFrames(scenario.obstacles, scenario.goal, request.episode.goal_tolerance);
  const EpisodeRunner runner(request.episode, request.reward);
  const EpisodeResult result =
      runner.Run(scenario, *stack.planner, *stack.controller, walker, MixSeed(request.seed, 0), 0);
  const nlohmann::json manifest = {{"format", "carrot-frames"},       {"scenario", scenario.name},
                                   {"planner", request.planner},       {"outcome", OutcomeName(result.outcome)},
                                   {"time_s", result.time_s},          {"frame_period_s", period},
                                   {"frames", walker.frames_written()}};
  const Status written = WriteFileAtomically(std::filesystem::path(folder) / "frames.json", manifest.dump(1));
  if (!written.ok()) Fail(written.message());
  if (progress) {
    std::fprintf(stderr, "carrot: rendered %s (%s, %.1f s) as %d frames in %s\n", scenario.name.c_str(),
                 OutcomeName(result.outcome), result.time_s, walker.frames_written(), folder.c_str());
  }
}

}  // namespace

void AddScenariosCommand(CLI::App& app) {
  auto* command = app.add_subcommand("scenarios", "Write an embedded suite as YAML files (identical on every machine)");
  auto suite = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto seed = std::make_shared<uint64_t>(0);
  command->add_option("--suite", *suite, "train (50 scenarios), unseen (25), stress (30) or walls (60, a training set)")
      ->required()
      ->check(CLI::IsMember([] {
        std::vector<std::string> names;
        for (const NamedSuite& named : NamedSuites()) names.push_back(named.name);
        return names;
      }()));
  command->add_option("--seed", *seed, "generator seed (default: the suite's fixed seed)");
  command->add_option("--out", *out, "output folder")->required();
  command->callback([=]() {
    const NamedSuite named = FindNamedSuite(*suite).value();
    const uint64_t used_seed = *seed ? *seed : named.default_seed;
    const auto scenarios = GenerateSuite(named.kind, used_seed);
    const Status written = WriteSuite(scenarios, *out);
    if (!written.ok()) Fail(written.message());
    std::fprintf(stderr, "carrot: wrote %zu scenarios of suite '%s' (seed %llu) to %s\n", scenarios.size(),
                 suite->c_str(), static_cast<unsigned long long>(used_seed), out->c_str());
  });
}

void AddRunCommand(CLI::App& app) {
  auto* command = app.add_subcommand("run", "Walk a planner over a suite and report outcomes, steps, time and reward");
  struct Options {
    std::string planner = "lmpc";
    std::string policy;
    bool stochastic = false;
    std::string suite;
    std::string scenario;
    std::string suite_dir;
    std::string walker = "lip";
    std::string out;
    int trials = 1;
    uint64_t seed = 1;
    int threads = 0;
    int max_steps = 150;
    double mpc_rate = 20.0;
    double velocity_noise = 0.0;
    double push_probability = 0.0;
    double push_magnitude = 0.0;
    PerceptionNoise perception;
    int action_latency = 0;
    double uncertainty_clearance = EpisodeParams().uncertainty_clearance;
    RewardVariant reward = RewardVariant::kNormalised;
    double velocity_margin = 0.0;
    double torso_mass_scale = 1.0;
    double floor_friction = 0.0;
    bool json = false;
    bool quiet = false;
    int trace_trials = 1000;
    double trace_dt = 0.0;
    std::string frames;
    double frame_period = 0.1;
    WalkerOptions walker_options;
    RrtParams rrt;
  };
  auto o = std::make_shared<Options>();
  command->add_option("--planner", o->planner,
                      "high-level planner: lmpc (goal-direct LMPC baseline), rrt-lmpc (RRT expert + LMPC), nmpc (nonlinear MPC toward the goal, IPOPT), policy (a trained policy, --policy FILE)");
  command->add_option("--policy", o->policy, "policy file for --planner policy (default: the committed policies/sac-demo/policy.pt)");
  command->add_flag("--stochastic", o->stochastic, "policy: sample actions instead of the deterministic mean");
  auto* suite = command->add_option("--suite", o->suite, "train, unseen, stress, walls, a scenario file / folder, or several joined by +");
  auto* scenario = command->add_option("--scenario", o->scenario, "one scenario file");
  auto* suite_dir = command->add_option("--suite-dir", o->suite_dir, "folder of scenario files");
  suite->excludes(scenario)->excludes(suite_dir);
  scenario->excludes(suite_dir);
  command->add_option("--walker", o->walker,
                      "walker: lip (embedded LIP simulator) or mujoco (full-body biped in MuJoCo, docs/mujoco.md)");
  AddWalkerOptions(*command, &o->walker_options);
  AddRecoveryOption(*command, &o->walker_options);
  command->add_option("--frames", o->frames,
                      "--walker mujoco: also render the first scenario's trial-0 episode offscreen, PNG frames into this folder");
  command->add_option("--frame-period", o->frame_period, "with --frames: simulated seconds between frames (default 0.1)")
      ->check(CLI::PositiveNumber);
  command->add_option("--trials", o->trials, "full passes over the suite, each with its own seed")->check(CLI::Range(1, 1000));
  command->add_option("--seed", o->seed, "base seed");
  command->add_option("--threads", o->threads, "worker threads (default: all cores)");
  command->add_option("--max-steps", o->max_steps, "time-out in walking steps (default 150 = 60 s)")->check(CLI::Range(1, 100000));
  command->add_option("--mpc-rate", o->mpc_rate, "MPC re-solve rate within a step, Hz")->check(CLI::Range(2.5, 1000.0));
  command->add_option("--velocity-noise", o->velocity_noise, "std of velocity noise at touchdown, m/s (default 0)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--push-probability", o->push_probability, "chance of a push per step (default 0)")
      ->check(CLI::Range(0.0, 1.0));
  command->add_option("--push-magnitude", o->push_magnitude, "velocity impulse of a push, m/s")->check(CLI::NonNegativeNumber);
  command->add_option("--grid-dropout", o->perception.grid_dropout, "chance that an occupied grid cell reads free (default 0)")
      ->check(CLI::Range(0.0, 1.0));
  command->add_option("--grid-spurious", o->perception.grid_spurious, "chance that a free grid cell reads occupied (default 0)")
      ->check(CLI::Range(0.0, 1.0));
  command->add_option("--position-noise", o->perception.position_std,
                      "std of the localisation error per axis, m, drawn each step (default 0)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--heading-noise", o->perception.heading_std,
                      "std of the heading estimate's error, rad, drawn each step (default 0)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--uncertainty-clearance", o->uncertainty_clearance,
                      "with --position-noise: the controller keeps this many of its std as extra clearance from every "
                      "obstacle (default 2; 0 trusts the pose estimate)")
      ->check(CLI::Range(0.0, 10.0));
  command->add_option("--action-latency", o->action_latency, "walking steps between a command and the step that walks it (default 0)")
      ->check(CLI::Range(0, 10));
  command->add_option("--lmpc-velocity-margin", o->velocity_margin,
                      "tighten the LMPC's walking-velocity bounds by this much first, m/s, falling back to SPEC 5's (default 0)")
      ->check(CLI::Range(0.0, 0.15));
  command->add_option("--torso-mass-scale", o->torso_mass_scale,
                      "--walker mujoco: simulated torso mass over the model's, which the controller keeps (default 1)")
      ->check(CLI::Range(0.1, 10.0));
  command->add_option("--floor-friction", o->floor_friction,
                      "--walker mujoco: sliding friction of floor and soles (default: the model's, 1)")
      ->check(CLI::Range(0.01, 10.0));
  command->add_option("--out", o->out, "folder for per-episode trajectories and summary.json");
  command->add_option("--trace-trials", o->trace_trials, "with --out: write trajectories of the first N trials only (default: all)")
      ->check(CLI::Range(0, 1000));
  command->add_option("--trace-dt", o->trace_dt, "with --out: spacing of the written CoM path samples, s (default: every 0.01 s sample)")
      ->check(CLI::NonNegativeNumber);
  command->add_flag("--json", o->json, "print one JSON object on stdout");
  command->add_flag("--quiet", o->quiet, "no progress lines on stderr");
  AddRrtOptions(*command, &o->rrt);
  AddRewardOption(*command, &o->reward, "reward the episodes are scored with");
  command->callback([o]() {
    std::string source = !o->suite.empty() ? o->suite : !o->scenario.empty() ? o->scenario : o->suite_dir;
    if (source.empty()) Fail("run: give --suite, --scenario or --suite-dir");
    auto scenarios = LoadSuite(source);
    if (!scenarios.ok()) Fail(scenarios.status().message());

    RunRequest request;
    request.planner = o->planner;
    request.walker = o->walker;
    request.trials = o->trials;
    request.seed = o->seed;
    request.threads = o->threads;
    StackOptions stack;
    stack.policy_path =
        o->policy.empty() && o->planner == "policy" ? FindDataPath(learn::kDefaultPolicyPath).string() : o->policy;
    stack.stochastic = o->stochastic;
    learn::SetTorchThreads(1);  // one inference thread per episode worker
    stack.rrt = o->rrt;
    stack.disturbances = {o->velocity_noise, o->push_probability, o->push_magnitude};
    RequireMujocoForWalkerOptions("run", o->walker, o->walker_options);
    stack.mujoco = ResolveWalkerParams(o->walker_options);
    if ((o->torso_mass_scale != 1.0 || o->floor_friction > 0.0) && o->walker != "mujoco")
      Fail("run: --torso-mass-scale and --floor-friction need --walker mujoco");
    stack.lmpc.velocity_margin = o->velocity_margin;
    stack.mujoco.torso_mass_scale = o->torso_mass_scale;
    stack.mujoco.floor_friction = o->floor_friction;
    request.make_stack = MakeStackFactory(stack);
    request.episode.max_steps = o->max_steps;
    request.episode.mpc_rate_hz = o->mpc_rate;
    request.episode.perception = o->perception;
    request.episode.action_latency = o->action_latency;
    request.episode.uncertainty_clearance = o->uncertainty_clearance;
    request.episode.recovery = ResolveRecovery(o->walker_options);
    request.reward.variant = o->reward;
    request.trace_trials = o->out.empty() ? 0 : o->trace_trials;
    if (!o->frames.empty() && o->walker != "mujoco") Fail("run: --frames needs --walker mujoco");

    const bool progress = !o->quiet;
    auto results = RunSuite(scenarios.value(), request, [&](const EpisodeResult& e, int done, int total) {
      if (!progress) return;
      std::fprintf(stderr, "[%3d/%3d] %-12s trial %d: %-9s steps %3d  time %5.1f s  reward %7.2f\n", done, total,
                   e.scenario.c_str(), e.trial, OutcomeName(e.outcome), e.steps, e.time_s, e.reward);
    });
    if (!results.ok()) Fail(results.status().message());

    Summary summary = Summarise(results.value(), o->planner, source);
    summary.reward = o->reward;
    const std::string json = RunJson(summary, results.value());
    if (!o->out.empty()) {
      std::map<std::string, const Scenario*> by_name;
      for (const auto& s : scenarios.value()) by_name[s.name] = &s;
      for (const auto& e : results.value()) {
        if (e.trial >= o->trace_trials) continue;
        const Status written = WriteEpisodeTrace(e, *by_name[e.scenario], o->out, o->trace_dt);
        if (!written.ok()) Fail(written.message());
      }
      const Status written = WriteFileAtomically(std::filesystem::path(o->out) / "summary.json", json);
      if (!written.ok()) Fail(written.message());
      if (progress) std::fprintf(stderr, "carrot: wrote the trajectories and summary.json to %s\n", o->out.c_str());
    }
    if (!o->frames.empty()) RenderFirstEpisode(scenarios.value().front(), request, stack, o->frames, o->frame_period, progress);
    if (o->json) {
      std::cout << json << std::endl;
    } else {
      std::cout << SummaryTable(summary, o->walker != "lip");
    }
  });
}

void AddBenchCommand(CLI::App& app) {
  auto* command = app.add_subcommand("bench", "Time the LMPC (and IPOPT on the same QPs), perception and walking steps");
  auto json = std::make_shared<bool>(false);
  auto quick = std::make_shared<bool>(false);
  command->add_flag("--json", *json, "print one JSON object on stdout");
  command->add_flag("--quick", *quick, "fewer scenarios and samples (for smoke tests)");
  auto policy = std::make_shared<std::string>(learn::kDefaultPolicyPath);
  command->add_option("--policy", *policy, "policy file whose inference is timed (default: the committed SAC+demo policy)");
  auto train_only = std::make_shared<bool>(false);
  command->add_flag("--train", *train_only,
                    "time SAC training instead: the reference and fast update paths side by side (updates/s, and "
                    "env steps/s of the training loop)");
  command->callback([=]() {
    if (*train_only) {
      train::TrainBenchOptions options;
      if (*quick) {
        options.updates = 20;
        options.batches = 4;
        options.episodes = 1;
        options.max_steps = 120;
      }
      const train::TrainBenchReport report = train::RunTrainBenchmark(options);
      std::cout << (*json ? train::TrainBenchJson(report) + "\n" : train::TrainBenchText(report));
      return;
    }
    BenchOptions options;
    options.policy_path = *policy == learn::kDefaultPolicyPath ? FindDataPath(*policy).string() : *policy;
    if (*quick) {
      options.scenarios = 3;
      options.ipopt_samples = 100;
      options.repeats = 1;
      options.policy_samples = 300;
    }
    const BenchReport report = RunBenchmarks(options);
    if (*json) {
      std::cout << BenchReportJson(report) << std::endl;
    } else {
      std::cout << BenchReportText(report);
    }
  });
}

}  // namespace carrot::cli
