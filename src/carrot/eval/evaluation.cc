#include "carrot/eval/evaluation.h"

#include "carrot/core/data_path.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "carrot/core/version.h"
#include "carrot/eval/run_json.h"
#include "carrot/planners/planner_names.h"
#include "carrot/rl/reward.h"

namespace carrot {
namespace {

namespace fs = std::filesystem;

// SPEC 11: the paper's results on the Digit humanoid in MuJoCo (success %, reward), for orientation.
struct PaperRow {
  const char* seen_success;
  const char* seen_reward;
  const char* unseen_success;
  const char* unseen_reward;
};
const std::map<std::string, PaperRow>& PaperResults() {
  static const std::map<std::string, PaperRow> rows = {
      {"lmpc", {"84 +- 0.0", "91.06", "-", "-"}},         {"rrt-lmpc", {"90 +- 1.4", "96.11", "-", "-"}},
      {"cql", {"44.3 +- 4.2", "14.32", "14 +- 8.2", "-48"}}, {"ppo", {"0", "-73.43", "0", "-75.43"}},
      {"sac", {"9 +- 2.6", "-32.72", "5 +- 2", "-49.21"}},   {"sac-demo", {"93.3 +- 2.1", "101.07", "89.3 +- 2.2", "101.47"}},
  };
  return rows;
}

std::string Format(const char* format, double a, double b = 0.0) {
  char text[96];
  std::snprintf(text, sizeof(text), format, a, b);
  return text;
}

bool IsModelBased(const std::string& name) {
  for (const auto& planner : PlannerNames())
    if (planner == name && planner != "policy") return true;
  return false;
}

nlohmann::json Xy(const Eigen::Vector2d& v) { return nlohmann::json::array({v.x(), v.y()}); }

nlohmann::json ScenarioGeometry(const Scenario& scenario) {
  nlohmann::json json;
  json["name"] = scenario.name;
  json["start"] = Xy(scenario.start);
  json["goal"] = Xy(scenario.goal);
  json["start_heading"] = scenario.InitialHeading();
  json["obstacles"] = nlohmann::json::array();
  for (const auto& obstacle : scenario.obstacles) {
    nlohmann::json o;
    o["type"] = ShapeTypeName(obstacle.type());
    switch (obstacle.type()) {
      case ShapeType::kCircle:
        o["center"] = Xy(obstacle.circle().center);
        o["radius"] = obstacle.circle().radius;
        break;
      case ShapeType::kEllipse:
        o["center"] = Xy(obstacle.ellipse().center);
        o["radii"] = Xy(obstacle.ellipse().radii);
        o["angle"] = obstacle.ellipse().angle;
        break;
      case ShapeType::kPolygon:
        o["vertices"] = nlohmann::json::array();
        for (const auto& v : obstacle.polygon().vertices) o["vertices"].push_back(Xy(v));
        break;
    }
    json["obstacles"].push_back(o);
  }
  return json;
}

nlohmann::json MeanStdMs(const MeanStd& us, int calls) {
  return {{"mean", us.mean / 1000.0}, {"std", us.std / 1000.0}, {"calls", calls}};
}

std::string SuiteTitle(const EvaluatedSuite& suite, int trials) {
  std::string kind = suite.name == "train" ? "Testing-seen: " : suite.name == "unseen" ? "Testing-unseen: " : "";
  return kind + "suite `" + suite.name + "` (" + std::to_string(suite.scenarios.size()) + " scenarios, " +
         std::to_string(trials) + (trials == 1 ? " trial)" : " trials)");
}

// Every episode of a method over all suites, for the timing table.
Summary MethodTotals(const Evaluation& evaluation, const std::string& method) {
  std::vector<EpisodeResult> all;
  for (const auto& r : evaluation.results)
    if (r.method == method && r.ok()) all.insert(all.end(), r.episodes.begin(), r.episodes.end());
  return Summarise(all, method, "all");
}

std::string Ms(const MeanStd& us, int calls) {
  if (calls == 0) return "-";
  return Format("%.3f +- %.3f", us.mean / 1000.0, us.std / 1000.0);
}

// Why one method scores more than another on a suite (EpisodeDiagnostics, metrics.h).
std::string DiagnosticsTable(const Evaluation& e, const std::string& suite) {
  std::ostringstream out;
  const bool unit = e.reward != RewardVariant::kPaperLiteral;
  out << "Per step: the mean of each reward term ("
      << (unit ? std::string("each in [0, 1]") : "the `" + std::string(RewardVariantName(e.reward)) + "` variant")
      << ") and of w . terms; per episode: R_F and the discounted return at gamma "
      << Format("%.2f", EpisodeParams{}.discount)
      << "; path / straight line over successful episodes; steering as the mean change between consecutive steps.\n\n";
  out << "| method | r_g | r_theta | r_a | r_v | r_o | step reward | R_F | discounted return | path / straight line | "
         "mean abs d omega (rad/s) | mean abs d phi_c (rad) |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& method : e.methods) {
    const MethodResult* r = e.Find(method.name, suite);
    if (r == nullptr || !r->ok()) continue;
    const Summary& s = r->summary;
    const RewardTerms& t = s.step_terms;
    out << "| " << method.name << " | " << Format("%.3f", t.goal) << " | " << Format("%.3f", t.heading) << " | "
        << Format("%.3f", t.action) << " | " << Format("%.3f", t.velocity) << " | " << Format("%.3f", t.obstacle)
        << " | " << Format("%.3f", t.total) << " | " << Format("%.2f", t.terminal) << " | "
        << Format("%.2f +- %.2f", s.discounted_return.mean, s.discounted_return.std) << " | "
        << (s.successes ? Format("%.3f", s.path_ratio) : std::string("-")) << " | "
        << Format("%.3f", s.mean_turn_rate_change) << " | " << Format("%.3f", s.mean_direction_change) << " |\n";
  }
  return out.str();
}

}  // namespace

std::vector<std::string> LearningAlgorithms() { return {"sac-demo", "sac", "ppo", "cql"}; }

MethodSpec ResolveMethod(const std::string& token, const std::string& policies_folder_given) {
  const std::string policies_folder =
      policies_folder_given.empty() ? FindDataPath(kPoliciesFolder).string() : policies_folder_given;
  MethodSpec spec;
  std::string target = token;
  if (const auto equals = token.find('='); equals != std::string::npos) {
    spec.name = token.substr(0, equals);
    target = token.substr(equals + 1);
  }
  if (IsModelBased(target)) {
    if (spec.name.empty()) spec.name = target;
    spec.planner = target;
    return spec;
  }
  spec.planner = "policy";
  for (const auto& algo : LearningAlgorithms()) {
    if (target != algo) continue;
    if (spec.name.empty()) spec.name = algo;
    spec.run_folder = (fs::path(policies_folder) / algo).string();
    spec.policy_path = (fs::path(spec.run_folder) / "policy.pt").string();
    if (!fs::is_regular_file(spec.policy_path))
      spec.error = "no committed policy " + spec.policy_path + " (train one with `carrot train --algo " + algo + "`)";
    return spec;
  }
  const fs::path path(target);
  if (fs::is_directory(path)) {
    spec.run_folder = path.string();
    spec.policy_path = (path / "policy.pt").string();
    if (spec.name.empty()) spec.name = path.lexically_normal().filename().string();
    if (spec.name.empty()) spec.name = path.lexically_normal().parent_path().filename().string();
    if (!fs::is_regular_file(spec.policy_path)) spec.error = "run folder " + path.string() + " has no policy.pt";
    return spec;
  }
  if (fs::is_regular_file(path)) {
    spec.policy_path = path.string();
    const fs::path parent = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    if (fs::is_regular_file(parent / "episodes.jsonl")) spec.run_folder = parent.string();
    if (spec.name.empty())
      spec.name = path.stem() == "policy" && !path.parent_path().empty() ? path.parent_path().filename().string()
                                                                         : path.stem().string();
    return spec;
  }
  if (spec.name.empty()) spec.name = target;
  spec.planner.clear();
  std::string known;
  for (const auto& planner : PlannerNames())
    if (planner != "policy") known += planner + ", ";
  for (const auto& algo : LearningAlgorithms()) known += algo + ", ";
  spec.error = "unknown method '" + target + "': not a planner, an algorithm (" + known +
               "or NAME=PATH) or an existing run folder / policy file";
  return spec;
}

std::vector<std::string> DefaultMethods(const std::string& policies_folder_given) {
  const std::string policies_folder =
      policies_folder_given.empty() ? FindDataPath(kPoliciesFolder).string() : policies_folder_given;
  std::vector<std::string> methods;
  for (const auto& planner : PlannerNames())
    if (planner != "policy") methods.push_back(planner);
  for (const auto& algo : LearningAlgorithms())
    if (fs::is_regular_file(fs::path(policies_folder) / algo / "policy.pt")) methods.push_back(algo);
  return methods;
}

const MethodResult* Evaluation::Find(const std::string& method, const std::string& suite) const {
  for (const auto& r : results)
    if (r.method == method && r.suite == suite) return &r;
  return nullptr;
}

void ComputeTimeRatios(Evaluation& evaluation) {
  for (auto& r : evaluation.results) {
    r.time_ratio = TimeRatioResult{};
    const MethodResult* reference = evaluation.Find(evaluation.reference, r.suite);
    if (!r.ok() || reference == nullptr || !reference->ok()) continue;
    r.time_ratio = TimeRatioOver(r.episodes, reference->episodes);
  }
}

std::string EvaluationJson(const Evaluation& e) {
  nlohmann::json json;
  json["format"] = "carrot-evaluation";
  json["format_version"] = kEvaluationFormatVersion;
  json["carrot_version"] = kVersion;
  json["date"] = e.date;
  json["machine"] = e.machine;
  json["command"] = e.command;
  json["walker"] = e.walker;
  if (e.walker != "lip") json["recovery"] = RecoveryName(e.recovery);
  json["reward"] = RewardVariantName(e.reward);
  json["trials"] = e.trials;
  json["seed"] = e.seed;
  json["reference"] = e.reference;
  json["wall_s"] = e.wall_s;
  json["figure_scenario"] = e.figure_scenario;
  json["traces"] = "traces";  // <traces>/<method>/<suite>/<scenario>-trial0.json
  json["methods"] = nlohmann::json::array();
  for (const auto& m : e.methods)
    json["methods"].push_back({{"name", m.name},
                               {"planner", m.planner},
                               {"policy", m.policy_path},
                               {"run_folder", m.run_folder},
                               {"error", m.error}});
  json["suites"] = nlohmann::json::array();
  for (const auto& s : e.suites) {
    nlohmann::json suite{{"name", s.name}, {"source", s.source}, {"scenarios", nlohmann::json::array()}};
    for (const auto& scenario : s.scenarios) suite["scenarios"].push_back(ScenarioGeometry(scenario));
    json["suites"].push_back(suite);
  }
  json["results"] = nlohmann::json::array();
  for (const auto& r : e.results) {
    nlohmann::json result{{"method", r.method}, {"suite", r.suite}, {"status", r.ok() ? "ok" : "failed"},
                          {"error", r.error},   {"wall_s", r.wall_s}};
    if (r.ok()) {
      nlohmann::json run = nlohmann::json::parse(RunJson(r.summary, r.episodes, false));
      run["planner"] = r.method;
      run["suite"] = r.suite;
      result.update(run);
      result["time_ratio"] = r.time_ratio.pairs ? nlohmann::json(r.time_ratio.ratio) : nlohmann::json(nullptr);
      result["time_ratio_pairs"] = r.time_ratio.pairs;
    }
    json["results"].push_back(result);
  }
  json["timing"] = nlohmann::json::array();
  for (const auto& m : e.methods) {
    const Summary totals = MethodTotals(e, m.name);
    if (totals.episodes == 0) continue;
    json["timing"].push_back({{"method", m.name},
                              {"mpc_solve_ms", MeanStdMs(totals.solve_us, totals.solves)},
                              {"planner_call_ms", MeanStdMs(totals.plan_us, totals.plan_calls)}});
  }
  json["training_runs"] = nlohmann::json::array();
  for (const auto& t : e.training_runs) json["training_runs"].push_back({{"name", t.name}, {"folder", t.folder}});
  return json.dump(1);
}

std::string EvaluationMarkdown(const Evaluation& e) {
  std::ostringstream out;
  out << "# carrot evaluation\n\n";
  out << "Measured " << e.date << " on " << e.machine << "; walker `" << e.walker << "`, " << e.trials
      << (e.trials == 1 ? " trial" : " trials") << ", seed " << e.seed << ", wall time "
      << Format("%.0f s", e.wall_s) << ".\n";
  if (e.reward != RewardVariant::kNormalised)
    out << "Rewards are scored with the `" << RewardVariantName(e.reward) << "` variant (docs/reward.md).\n";
  out << "Time ratio: mean of T_method / T_" << e.reference
      << " over the (scenario, trial) pairs both solved (pairs in brackets). Success % is the mean +- std over "
         "trials; reward is the mean accumulated reward per episode +- the std of the trials' means.\n";
  const bool paper = std::any_of(e.suites.begin(), e.suites.end(),
                                 [](const EvaluatedSuite& s) { return s.name == "train" || s.name == "unseen"; });
  if (paper) out << "The paper's columns are its Digit results in MuJoCo (SPEC 11), for orientation only.\n";

  for (const auto& suite : e.suites) {
    const bool with_paper = suite.name == "train" || suite.name == "unseen";
    out << "\n## " << SuiteTitle(suite, e.trials) << "\n\n";
    // Full-body walkers: the episodes' success under the LIP walker's fall rule and the recovered
    // touchdowns that make the difference, so the two walkers compare like for like.
    const bool full_body = e.walker != "lip";
    out << "| method | success % | accumulated reward | time ratio | collisions | falls | time-outs | mean steps |";
    if (full_body) out << " success % (LIP rule) | recovered touchdowns / episode |";
    if (with_paper) out << " paper success % | paper reward |";
    out << "\n|---|---|---|---|---|---|---|---|" << (full_body ? "---|---|" : "") << (with_paper ? "---|---|" : "")
        << "\n";
    for (const auto& method : e.methods) {
      const MethodResult* r = e.Find(method.name, suite.name);
      if (r == nullptr) continue;
      out << "| " << method.name << " | ";
      if (!r->ok()) {
        out << "failed | - | - | - | - | - | - |" << (full_body ? " - | - |" : "");
      } else {
        const Summary& s = r->summary;
        std::string ratio = "-";
        if (method.name == e.reference) {
          ratio = "1 (reference)";
        } else if (r->time_ratio.pairs) {
          ratio = Format("%.3f", r->time_ratio.ratio) + " (" + std::to_string(r->time_ratio.pairs) + ")";
        }
        out << Format("%.1f +- %.1f", 100.0 * s.success_rate.mean, 100.0 * s.success_rate.std) << " | "
            << Format("%.2f +- %.2f", s.accumulated_reward.mean, s.accumulated_reward.std) << " | " << ratio << " | "
            << s.collisions << " | " << s.falls << " | " << s.timeouts << " | " << Format("%.1f", s.mean_steps) << " |";
        if (full_body)
          out << " " << Format("%.1f +- %.1f", 100.0 * s.success_rate_lip_rule.mean, 100.0 * s.success_rate_lip_rule.std)
              << " | " << Format("%.2f", s.recovered_touchdowns_per_episode) << " |";
      }
      if (with_paper) {
        const auto row = PaperResults().find(method.name);
        if (row == PaperResults().end()) {
          out << " - | - |";
        } else if (suite.name == "train") {
          out << " " << row->second.seen_success << " | " << row->second.seen_reward << " |";
        } else {
          out << " " << row->second.unseen_success << " | " << row->second.unseen_reward << " |";
        }
      }
      out << "\n";
    }
    out << "\n" << DiagnosticsTable(e, suite.name);
  }

  if (e.walker != "lip") {
    out << "\n## LMPC misses in the full-body walker\n\n";
    if (e.recovery == Recovery::kCapture) {
      out << "Its falls are physical (docs/mujoco.md, \"Recovery\"): at a re-solve that finds no footstep the "
             "walker takes the LMPC's capture step (every leg-reach and obstacle row kept, the walking-velocity "
             "rows violated by the least it can), re-solved at every period until a plan is feasible again; the "
             "episode falls only when the body falls.\n\n";
    } else {
      out << "Its falls are physical (docs/mujoco.md, \"Recovery\"): at a step whose first re-solve finds no "
             "footstep the swing heads for the last usable plan's next footstep, and a touchdown whose last "
             "re-solve finds none lands there; the episode falls only once that plan has no footstep left or the "
             "body falls (`--recovery last-plan`).\n\n";
    }
    out << "| method | suite | infeasible solves | steps that recovered | touchdowns without a feasible plan | falls |\n"
           "|---|---|---|---|---|---|\n";
    for (const auto& r : e.results) {
      if (!r.ok()) continue;
      const Summary& s = r.summary;
      out << "| " << r.method << " | " << r.suite << " | " << s.solves_infeasible << " | " << s.fallback_steps << " | "
          << s.fallback_touchdowns << " | " << s.falls << " |\n";
    }
  }

  out << "\n## Timing per call (ms, mean +- std over all episodes of both suites)\n\n";
  out << "Measured inside the evaluation while episodes ran on every core, so under load. Paper: NMPC 110 +- 57, "
         "LMPC 0.94 +- 0.07, RL subgoal 1.3 +- 0.5.\n\n";
  out << "| method | MPC solve ms | MPC solves | subgoal planner call ms | planner calls |\n|---|---|---|---|---|\n";
  for (const auto& method : e.methods) {
    const Summary totals = MethodTotals(e, method.name);
    if (totals.episodes == 0) continue;
    out << "| " << method.name << " | " << Ms(totals.solve_us, totals.solves) << " | " << totals.solves << " | "
        << Ms(totals.plan_us, totals.plan_calls) << " | " << totals.plan_calls << " |\n";
  }
  out << "\nThe MPC column is the footstep controller's solve (IPOPT for nmpc, the LMPC for every other method); "
         "the planner column is the subgoal choice once per step: policy inference with its observation for learned "
         "methods, the RRT expert's (re)plans and path following for rrt-lmpc, the goal itself for lmpc and nmpc. "
         "`carrot bench` times them on an otherwise idle core.\n";

  bool any_failed = false;
  for (const auto& r : e.results) any_failed |= !r.ok();
  if (any_failed) {
    out << "\n## Failed\n\n";
    for (const auto& r : e.results)
      if (!r.ok()) out << "- " << r.method << " on " << r.suite << ": " << r.error << "\n";
  }
  out << "\n## Methods\n\n| method | planner | policy |\n|---|---|---|\n";
  for (const auto& m : e.methods)
    out << "| " << m.name << " | " << (m.planner.empty() ? "-" : m.planner) << " | " << (m.policy_path.empty() ? "-" : "`" + m.policy_path + "`")
        << " |\n";
  return out.str();
}

}  // namespace carrot
