// `carrot evaluate` (SPEC 11, 12): every method on every suite, each (method, suite) run as a
// `carrot run` child process, then results.json, results.md, figures and report.html.
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "carrot/cli/commands.h"
#include "carrot/cli/common.h"
#include "carrot/cli/plot_script.h"
#include "carrot/cli/subprocess.h"
#include "carrot/core/atomic_file.h"
#include "carrot/core/machine.h"
#include "carrot/eval/evaluation.h"
#include "carrot/eval/robustness.h"
#include "carrot/eval/run_json.h"
#include "carrot/world/generator.h"
#include "carrot/world/scenario_io.h"

namespace carrot::cli {
namespace {

namespace fs = std::filesystem;

struct EvaluateOptions {
  std::string suites = "train,unseen,stress";
  std::string methods;  // empty: DefaultMethods()
  std::string runs;     // extra training-run folders for the curves
  std::string out;
  std::string reference = "sac-demo";
  std::string figure_scenario;
  std::string walker = "lip";
  WalkerOptions walker_options;
  int trials = 4;
  uint64_t seed = 1;
  int threads = 0;
  int max_steps = 150;
  RewardVariant reward = RewardVariant::kNormalised;
  double trace_dt = 0.05;
  bool no_figures = false;
  bool quiet = false;
  bool resume = false;  // reuse finished runs/<method>-<suite>.json of an interrupted evaluation
  bool disturbances = false;              // also run the robustness sweep
  std::string disturbance_suite = "unseen";
  std::string disturbance_kinds;          // empty: every kind the walker has
  double uncertainty_clearance = EpisodeParams().uncertainty_clearance;  // `carrot run --uncertainty-clearance`
};

// Where one `carrot run` of an evaluation writes, and what it adds to the method's own options.
struct RunJob {
  std::string label;                // in progress lines: "<method> on <suite>[, <disturbance> <level>]"
  fs::path run_file;
  fs::path traces;                  // empty: no trajectory files
  std::vector<std::string> extra;   // more `carrot run` options (a disturbance)
};

std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream stream(text);
  for (std::string item; std::getline(stream, item, ',');) {
    const auto begin = item.find_first_not_of(' ');
    const auto end = item.find_last_not_of(' ');
    if (begin != std::string::npos) items.push_back(item.substr(begin, end - begin + 1));
  }
  return items;
}

std::string SuiteName(const std::string& source) {
  if (FindNamedSuite(source)) return source;
  const fs::path path = fs::path(source).lexically_normal();
  std::string name = path.filename().string();
  if (name.empty()) name = path.parent_path().filename().string();
  return fs::path(name).stem().string();
}

// A folder or file name that keeps method names like "my run" or "a/b" usable on disk.
std::string SafeName(const std::string& name) {
  std::string safe;
  for (char c : name) safe += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' ? c : '_';
  return safe;
}

// Parses "[ 12/200] scenario trial 0: success ..." progress lines of `carrot run`.
bool ParseProgress(const std::string& line, int* done, bool* success) {
  int total = 0;
  if (std::sscanf(line.c_str(), "[%d/%d]", done, &total) != 2) return false;
  *success = line.find(": success") != std::string::npos;
  return true;
}

// Reads a finished run's JSON into `result` (episodes and summary); refuses a file that does not
// hold exactly `total` episodes.
Status LoadRunFile(const fs::path& run_file, int total, MethodResult* result) {
  std::ifstream file(run_file);
  std::stringstream text;
  text << file.rdbuf();
  auto episodes = ParseRunJson(text.str(), run_file.string());
  if (!episodes.ok()) return episodes.status();
  if (static_cast<int>(episodes->size()) != total)
    return Status::Error(run_file.string() + ": " + std::to_string(episodes->size()) + " episodes, expected " +
                         std::to_string(total));
  result->episodes = std::move(episodes.value());
  result->summary = Summarise(result->episodes, result->method, result->suite);
  return Status::Ok();
}

// What the (method, suite) runs in --out depend on, kept in OUT/settings.json so that --resume
// never mixes runs made under other settings (methods and suites may be added on a resume).
nlohmann::json RunSettings(const EvaluateOptions& o, const Evaluation& e) {
  nlohmann::json settings = {{"format", "carrot-evaluation-settings"},
                             {"walker", o.walker},
                             {"model", o.walker_options.model},  // empty unless --walker mujoco
                             {"walker_config", o.walker_options.config},
                             {"recovery", o.walker == "mujoco" ? RecoveryName(ResolveRecovery(o.walker_options)) : ""},
                             {"trials", o.trials},
                             {"seed", o.seed},
                             {"max_steps", o.max_steps},
                             {"reward", RewardVariantName(o.reward)},
                             {"uncertainty_clearance", o.uncertainty_clearance},
                             {"methods", nlohmann::json::object()},
                             {"suites", nlohmann::json::object()}};
  for (const auto& m : e.methods) settings["methods"][m.name] = {{"planner", m.planner}, {"policy", m.policy_path}};
  for (const auto& s : e.suites) settings["suites"][s.name] = s.source;
  return settings;
}

void RecordRunSettings(const EvaluateOptions& o, const Evaluation& e) {
  const fs::path path = fs::path(o.out) / "settings.json";
  nlohmann::json settings = RunSettings(o, e);
  if (o.resume && fs::is_regular_file(path)) {
    std::ifstream file(path);
    nlohmann::json before = nlohmann::json::parse(file, nullptr, /*allow_exceptions=*/false);
    if (before.is_discarded() || !before.is_object()) Fail(path.string() + ": not a JSON object");
    // Full-body runs recorded before --recovery existed walked the last plan on.
    if (!before.contains("recovery") && before.value("walker", "") == "mujoco")
      before["recovery"] = RecoveryName(Recovery::kLastPlan);
    // Sweeps recorded before --uncertainty-clearance existed ran with none; the undisturbed runs
    // do not depend on it.
    if (!before.contains("uncertainty_clearance"))
      before["uncertainty_clearance"] = fs::is_directory(fs::path(o.out) / "robustness") ? 0.0 : o.uncertainty_clearance;
    const std::string advice = "; rerun without --resume or use another --out";
    for (const char* key : {"walker", "model", "walker_config", "recovery", "trials", "seed", "max_steps", "reward",
                            "uncertainty_clearance"}) {
      if (before.contains(key) && before[key] != settings[key])
        Fail("evaluate --resume: " + path.string() + ": " + key + " was " + before[key].dump() + ", now " +
             settings[key].dump() + advice);
    }
    for (const char* group : {"methods", "suites"}) {
      if (!before.contains(group) || !before[group].is_object()) continue;
      for (const auto& [name, value] : before[group].items()) {
        if (settings[group].contains(name) && settings[group][name] != value)
          Fail("evaluate --resume: " + path.string() + ": " + group + "." + name + " was " + value.dump() + ", now " +
               settings[group][name].dump() + advice);
        settings[group][name] = settings[group].value(name, value);  // keep the earlier ones' record
      }
    }
  }
  const Status written = WriteFileAtomically(path, settings.dump(1));
  if (!written.ok()) Fail(written.message());
}

MethodResult RunOne(const EvaluateOptions& o, const MethodSpec& method, const EvaluatedSuite& suite, const RunJob& job,
                    int index, int count) {
  MethodResult result;
  result.method = method.name;
  result.suite = suite.name;
  const int total = static_cast<int>(suite.scenarios.size()) * o.trials;
  const char* label = job.label.c_str();
  if (!o.quiet)
    std::fprintf(stderr, "carrot evaluate: [%d/%d] %s (%zu scenarios x %d trials)\n", index, count, label,
                 suite.scenarios.size(), o.trials);
  if (!method.error.empty()) {
    result.error = method.error;
    if (!o.quiet) std::fprintf(stderr, "carrot evaluate:   %s failed: %s\n", method.name.c_str(), result.error.c_str());
    return result;
  }
  std::error_code ignored;
  fs::create_directories(job.run_file.parent_path(), ignored);
  if (!job.traces.empty()) fs::create_directories(job.traces, ignored);

  if (o.resume && fs::is_regular_file(job.run_file) && LoadRunFile(job.run_file, total, &result).ok()) {
    if (!o.quiet)
      std::fprintf(stderr, "carrot evaluate:   %s: reused %s (--resume)\n", label, job.run_file.string().c_str());
    return result;
  }
  std::vector<std::string> argv = {SelfExecutable(), "run", "--planner", method.planner, "--suite", suite.source,
                                   "--trials", std::to_string(o.trials), "--seed", std::to_string(o.seed),
                                   "--walker", o.walker, "--max-steps", std::to_string(o.max_steps),
                                   "--reward", RewardVariantName(o.reward),
                                   "--uncertainty-clearance", LevelText(o.uncertainty_clearance), "--json"};
  if (!job.traces.empty())
    argv.insert(argv.end(), {"--out", job.traces.string(), "--trace-trials", "1", "--trace-dt", std::to_string(o.trace_dt)});
  if (!method.policy_path.empty()) argv.insert(argv.end(), {"--policy", method.policy_path});
  if (o.threads > 0) argv.insert(argv.end(), {"--threads", std::to_string(o.threads)});
  AppendWalkerArguments(o.walker_options, &argv);  // none unless --walker mujoco
  argv.insert(argv.end(), job.extra.begin(), job.extra.end());

  const fs::path partial = job.run_file.string() + ".tmp";
  int successes = 0, next_report = 1;
  std::string last_error;
  const auto begin = std::chrono::steady_clock::now();
  ProcessIo io;
  io.stdout_path = partial.string();
  io.stderr_line = [&](const std::string& line) {
    int done = 0;
    bool success = false;
    if (ParseProgress(line, &done, &success)) {
      successes += success;
      if (!o.quiet && (done * 4 >= next_report * total || done == total)) {
        std::fprintf(stderr, "carrot evaluate:   %s: %d/%d episodes, %d successes\n", label, done, total, successes);
        while (next_report * total <= done * 4) ++next_report;
      }
      return;
    }
    if (line.rfind("carrot: wrote", 0) == 0) return;
    if (line.rfind("carrot: error: ", 0) == 0) last_error = line.substr(15);
    if (!o.quiet) std::fprintf(stderr, "carrot evaluate:   %s: %s\n", method.name.c_str(), line.c_str());
  };
  const ProcessResult process = RunProcess(argv, io);
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  if (!process.ok()) {
    result.error = process.signal || last_error.empty() ? "carrot run " + process.Describe() : last_error;
    fs::remove(partial, ignored);
  } else {
    fs::rename(partial, job.run_file, ignored);
    if (const Status loaded = LoadRunFile(job.run_file, total, &result); !loaded.ok()) result.error = loaded.message();
  }
  if (!o.quiet) {
    if (result.ok()) {
      std::fprintf(stderr, "carrot evaluate:   %s: success %.1f %%, reward %.2f, %.1f s\n", label,
                   100.0 * result.summary.success_rate.mean, result.summary.accumulated_reward.mean, result.wall_s);
    } else {
      std::fprintf(stderr, "carrot evaluate:   %s failed: %s\n", label, result.error.c_str());
    }
  }
  return result;
}

MethodResult RunMethod(const EvaluateOptions& o, const MethodSpec& method, const EvaluatedSuite& suite, int index,
                       int count) {
  const fs::path out(o.out);
  RunJob job;
  job.label = method.name + " on " + suite.name;
  job.run_file = out / "runs" / (SafeName(method.name) + "-" + SafeName(suite.name) + ".json");
  job.traces = out / "traces" / SafeName(method.name) / SafeName(suite.name);
  return RunOne(o, method, suite, job, index, count);
}

// The disturbance kinds the sweep runs: --disturbance-kinds, else every kind the walker has (the
// MuJoCo walker has no velocity noise at touchdown, the LIP walker no body to mismatch).
std::vector<std::string> DisturbanceKinds(const EvaluateOptions& o) {
  std::vector<std::string> kinds;
  if (o.disturbance_kinds.empty()) {
    for (const auto& sweep : DisturbanceSweeps())
      if (sweep.Has(o.walker)) kinds.push_back(sweep.name);
    return kinds;
  }
  for (const auto& kind : SplitList(o.disturbance_kinds)) {
    if (FindDisturbance(kind) == nullptr) {
      std::string known;
      for (const auto& sweep : DisturbanceSweeps()) known += (known.empty() ? "" : ", ") + sweep.name;
      Fail("evaluate: --disturbance-kinds: unknown disturbance '" + kind + "' (known: " + known + ")");
    }
    if (!FindDisturbance(kind)->Has(o.walker))
      Fail("evaluate: --disturbance-kinds: the " + o.walker + " walker has no " + kind);
    kinds.push_back(kind);
  }
  if (kinds.empty()) Fail("evaluate: --disturbance-kinds is empty");
  return kinds;
}

// `--disturbances`: every method on one suite under each disturbance and level; writes
// robustness.json and robustness.md to --out (and prints the table).
void RunRobustness(const EvaluateOptions& o, const Evaluation& evaluation) {
  const std::vector<std::string> kinds = DisturbanceKinds(o);
  EvaluatedSuite suite;
  bool evaluated = false;
  for (const auto& s : evaluation.suites) {
    if (s.name == SuiteName(o.disturbance_suite) && s.source == o.disturbance_suite) {
      suite = s;
      evaluated = true;
    }
  }
  if (!evaluated) {
    auto scenarios = LoadSuite(o.disturbance_suite);
    if (!scenarios.ok()) Fail("evaluate: --disturbance-suite: " + scenarios.status().message());
    suite = {SuiteName(o.disturbance_suite), o.disturbance_suite, std::move(scenarios.value())};
  }
  Robustness robustness;
  robustness.date = evaluation.date;
  robustness.machine = evaluation.machine;
  robustness.suite = suite.name;
  robustness.walker = o.walker;
  robustness.recovery = ResolveRecovery(o.walker_options);
  robustness.uncertainty_clearance = o.uncertainty_clearance;
  robustness.trials = o.trials;
  robustness.seed = o.seed;
  robustness.disturbances = kinds;
  int count = 0;
  for (const auto& kind : kinds) count += static_cast<int>(FindDisturbance(kind)->levels.size()) - 1;
  count = (count + 1) * static_cast<int>(evaluation.methods.size());
  int index = 0;
  const fs::path runs = fs::path(o.out) / "robustness" / "runs";
  for (const auto& method : evaluation.methods) {
    robustness.methods.push_back(method.name);
    // The nominal level of every kind is the undisturbed run: the main table's when it ran this suite.
    const MethodResult* main = evaluated ? evaluation.Find(method.name, suite.name) : nullptr;
    MethodResult baseline;
    if (main != nullptr) {
      baseline = *main;
      ++index;
    } else {
      RunJob job{method.name + " on " + suite.name + ", undisturbed", runs / (SafeName(method.name) + "-none.json"), {}, {}};
      baseline = RunOne(o, method, suite, job, ++index, count);
    }
    for (const auto& kind : kinds) {
      const DisturbanceSweep& sweep = *FindDisturbance(kind);
      for (double level : sweep.levels) {
        MethodResult disturbed;
        const MethodResult* result = &baseline;
        if (level != sweep.nominal) {
          RunJob job{method.name + " on " + suite.name + ", " + kind + " " + LevelText(level),
                     runs / (SafeName(method.name) + "-" + kind + "-" + LevelText(level) + ".json"), {},
                     DisturbanceRunArguments(kind, level)};
          disturbed = RunOne(o, method, suite, job, ++index, count);
          result = &disturbed;
        }
        RobustnessRow row = SummariseRobustness(method.name, kind, level, result->episodes);
        row.error = result->error;
        robustness.rows.push_back(row);
      }
    }
  }
  const fs::path out(o.out);
  const std::string markdown = RobustnessMarkdown(robustness);
  for (const auto& [file, text] : {std::pair<const char*, std::string>{"robustness.json", RobustnessJson(robustness)},
                                   {"robustness.md", markdown}}) {
    const Status written = WriteFileAtomically(out / file, text);
    if (!written.ok()) Fail(written.message());
  }
  std::cout << markdown << std::flush;
  if (!o.quiet)
    std::fprintf(stderr, "carrot evaluate: wrote robustness.json and robustness.md to %s\n", o.out.c_str());
}

std::string CommandLine(int argc, char** argv) {
  std::string line = "carrot";
  for (int i = 1; i < argc; ++i) line += std::string(" ") + argv[i];
  return line;
}

}  // namespace

int RunPlotScript(const std::vector<std::string>& arguments) {
  std::vector<std::string> argv = {PythonInterpreter(), "-"};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  ProcessIo io;
  io.stdin_text = kPlotScript;
  const ProcessResult process = RunProcess(argv, io);
  if (process.ok()) return 0;
  std::fprintf(stderr, "carrot: error: the plotting script (%s) failed: %s%s\n", argv[0].c_str(),
               process.Describe().c_str(),
               process.started ? "" : " (install python3-matplotlib, or set CARROT_PYTHON to a Python with matplotlib)");
  return 1;
}

void AddEvaluateCommand(CLI::App& app, int argc, char** argv) {
  auto* command = app.add_subcommand("evaluate", "Run every method on every suite and write tables, figures and report.html");
  command->footer(R"(
Methods: lmpc, rrt-lmpc, nmpc (model-based), sac-demo, sac, ppo, cql (the committed policies under
policies/), any run folder or policy file, or NAME=PATH. Each (method, suite) runs as its own
`carrot run` process: one that fails is reported as failed and the others go on.
Writes to --out: results.json, results.md (also printed), runs/*.json, traces/ (trial 0),
figures/*.png and *.svg, report.html. --disturbances adds robustness.json, robustness.md,
robustness/runs/*.json and figures/robustness-*.png: every method on --disturbance-suite under
pushes, velocity noise, grid dropout and spurious cells, localisation error and action latency,
each at several levels (docs/evaluation.md, "Robustness").)");
  auto o = std::make_shared<EvaluateOptions>();
  command->add_option("--suite", o->suites, "comma-separated suites: train, unseen, stress, or files / folders (default train,unseen,stress)");
  command->add_option("--methods", o->methods, "comma-separated methods (default: lmpc, rrt-lmpc, nmpc and every committed policy)");
  command->add_option("--trials", o->trials, "full passes over each suite (default 4)")->check(CLI::Range(1, 1000));
  command->add_option("--out", o->out, "output folder")->required();
  command->add_option("--seed", o->seed, "base seed (the same for every method, so trials match)");
  command->add_option("--threads", o->threads, "worker threads per run (default: all cores)");
  command->add_option("--walker", o->walker, "walker: lip (embedded LIP simulator) or mujoco (full-body biped, docs/mujoco.md)");
  AddWalkerOptions(*command, &o->walker_options);
  AddRecoveryOption(*command, &o->walker_options);
  command->add_option("--max-steps", o->max_steps, "time-out in walking steps (default 150 = 60 s)")->check(CLI::Range(1, 100000));
  AddRewardOption(*command, &o->reward, "reward every method is scored with");
  command->add_option("--reference", o->reference, "method the time ratios divide by (default sac-demo)");
  command->add_option("--figure-scenario", o->figure_scenario, "scenario of the path / velocity / turn-rate figure (default: picked)");
  command->add_option("--runs", o->runs, "comma-separated extra training-run folders for the training curves");
  command->add_option("--trace-dt", o->trace_dt, "spacing of the stored CoM path samples, s (default 0.05)")->check(CLI::PositiveNumber);
  command->add_flag("--no-figures", o->no_figures, "tables only (no Python)");
  command->add_flag("--resume", o->resume, "reuse the (method, suite) runs an interrupted evaluation in --out finished");
  command->add_flag("--quiet", o->quiet, "no progress lines on stderr");
  command->add_flag("--disturbances", o->disturbances, "also run the robustness sweep (robustness.json, robustness.md)");
  command->add_option("--disturbance-suite", o->disturbance_suite, "suite of the robustness sweep (default unseen)");
  command->add_option("--uncertainty-clearance", o->uncertainty_clearance,
                      "under localisation error, the std multiples of extra obstacle clearance the controller and the "
                      "expert keep (default 2; carrot run --uncertainty-clearance)")
      ->check(CLI::Range(0.0, 10.0));
  command->add_option("--disturbance-kinds", o->disturbance_kinds,
                      "comma-separated disturbances of the sweep: push, velocity-noise, grid-dropout, grid-spurious, "
                      "localisation, latency (default: all the walker has)");
  const std::string command_line = CommandLine(argc, argv);
  command->callback([o, command_line]() {
    const auto begin = std::chrono::steady_clock::now();
    Evaluation evaluation;
    evaluation.date = UtcTimestamp();
    evaluation.machine = MachineDescription();
    evaluation.command = command_line;
    evaluation.walker = o->walker;
    evaluation.recovery = ResolveRecovery(o->walker_options);
    evaluation.reward = o->reward;
    RequireMujocoForWalkerOptions("evaluate", o->walker, o->walker_options);
    ResolveWalkerParams(o->walker_options);  // a bad settings file fails here, once
    evaluation.trials = o->trials;
    evaluation.seed = o->seed;
    evaluation.reference = o->reference;
    evaluation.figure_scenario = o->figure_scenario;

    for (const auto& source : SplitList(o->suites)) {
      auto scenarios = LoadSuite(source);
      if (!scenarios.ok()) Fail(scenarios.status().message());
      EvaluatedSuite suite{SuiteName(source), source, std::move(scenarios.value())};
      for (const auto& other : evaluation.suites)
        if (other.name == suite.name) Fail("evaluate: --suite names '" + suite.name + "' twice");
      evaluation.suites.push_back(std::move(suite));
    }
    if (evaluation.suites.empty()) Fail("evaluate: --suite is empty");
    if (!o->figure_scenario.empty()) {
      bool found = false;
      for (const auto& suite : evaluation.suites)
        for (const auto& s : suite.scenarios) found |= s.name == o->figure_scenario;
      if (!found) Fail("evaluate: --figure-scenario '" + o->figure_scenario + "' is in none of the suites");
    }
    const auto tokens = o->methods.empty() ? DefaultMethods() : SplitList(o->methods);
    if (tokens.empty()) Fail("evaluate: --methods is empty");
    for (const auto& token : tokens) {
      MethodSpec method = ResolveMethod(token);
      for (const auto& other : evaluation.methods)
        if (other.name == method.name) Fail("evaluate: two methods are named '" + method.name + "' (use NAME=PATH)");
      evaluation.methods.push_back(std::move(method));
    }
    if (o->disturbances) DisturbanceKinds(*o);  // a bad kind fails before anything runs
    std::error_code error;
    fs::create_directories(o->out, error);
    if (error) Fail("evaluate: cannot create " + o->out + ": " + error.message());
    RecordRunSettings(*o, evaluation);

    const int count = static_cast<int>(evaluation.methods.size() * evaluation.suites.size());
    int index = 0;
    for (const auto& method : evaluation.methods)
      for (const auto& suite : evaluation.suites) evaluation.results.push_back(RunMethod(*o, method, suite, ++index, count));
    ComputeTimeRatios(evaluation);

    for (const auto& method : evaluation.methods)
      if (!method.run_folder.empty() && fs::is_regular_file(fs::path(method.run_folder) / "episodes.jsonl"))
        evaluation.training_runs.push_back({method.name, method.run_folder});
    for (const auto& folder : SplitList(o->runs)) {
      if (!fs::is_regular_file(fs::path(folder) / "episodes.jsonl"))
        Fail("evaluate: --runs " + folder + ": no episodes.jsonl in that folder");
      evaluation.training_runs.push_back({SuiteName(folder), folder});
    }
    evaluation.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();

    const fs::path out(o->out);
    for (const auto& [file, text] : {std::pair<const char*, std::string>{"results.json", EvaluationJson(evaluation)},
                                     {"results.md", EvaluationMarkdown(evaluation)}}) {
      const Status written = WriteFileAtomically(out / file, text);
      if (!written.ok()) Fail(written.message());
    }
    std::cout << EvaluationMarkdown(evaluation) << std::flush;
    int failed = 0;
    for (const auto& r : evaluation.results) failed += !r.ok();
    if (!o->quiet)
      std::fprintf(stderr, "carrot evaluate: wrote results.json and results.md to %s (%d of %d runs failed), %.0f s\n",
                   o->out.c_str(), failed, count, evaluation.wall_s);
    if (o->disturbances) RunRobustness(*o, evaluation);
    // One viewer page per suite (linked from report.html): a suite's traces are read lazily, so
    // the page opens as fast as its first scenario.
    for (const auto& suite : evaluation.suites) {
      ViewerPageOptions view;
      view.suite = SafeName(suite.name);
      view.title = fs::path(o->out).filename().string() + ", suite " + suite.name;
      const std::string page = (out / ("viewer-" + SafeName(suite.name) + ".html")).string();
      if (WriteViewerPage(o->out, page, view, o->quiet) != 0 && !o->quiet)
        std::fprintf(stderr, "carrot evaluate: no viewer page for suite %s (see above)\n", suite.name.c_str());
    }
    if (o->no_figures) return;
    if (RunPlotScript({"evaluation", o->out}) != 0) Exit(1);
  });
}

void AddPlotCommand(CLI::App& app) {
  auto* command = app.add_subcommand("plot", "Draw figures: `plot evaluation DIR`, `plot training RUN... --out FILE.png` or `plot frames DIR --out FILE.png`");
  command->allow_extras();
  command->prefix_command();
  command->callback([command]() {
    const auto arguments = command->remaining();
    if (arguments.empty()) Fail("plot: give `evaluation DIR`, `training RUN... --out FILE.png` or `frames DIR --out FILE.png`");
    if (const int code = RunPlotScript(arguments); code != 0) Exit(code);
  });
}

}  // namespace carrot::cli
