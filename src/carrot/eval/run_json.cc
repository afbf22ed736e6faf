#include "carrot/eval/run_json.h"

#include <limits>
#include <nlohmann/json.hpp>

namespace carrot {
namespace {

// Infinite values (e.g. the clearance of an obstacle-free episode) are written as null.
double NumberOr(const nlohmann::json& item, const char* key, double fallback) {
  if (!item.contains(key)) return fallback;
  if (item[key].is_null()) return std::numeric_limits<double>::infinity();
  return item[key].get<double>();
}

// The five shaping terms, and R_F when `with_terminal`.
nlohmann::json TermsJson(const RewardTerms& t, bool with_terminal) {
  nlohmann::json json{{"goal", t.goal}, {"heading", t.heading}, {"action", t.action}, {"velocity", t.velocity},
                      {"obstacle", t.obstacle}};
  if (with_terminal) json["terminal"] = t.terminal;
  return json;
}

// The inverse of TermsJson; absent fields read as 0.
RewardTerms TermsFromJson(const nlohmann::json& json) {
  RewardTerms t;
  t.goal = json.value("goal", 0.0);
  t.heading = json.value("heading", 0.0);
  t.action = json.value("action", 0.0);
  t.velocity = json.value("velocity", 0.0);
  t.obstacle = json.value("obstacle", 0.0);
  t.terminal = json.value("terminal", 0.0);
  return t;
}

}  // namespace

std::string RunJson(const Summary& s, const std::vector<EpisodeResult>& episodes, bool pretty) {
  nlohmann::json json;
  json["planner"] = s.planner;
  json["suite"] = s.suite;
  json["trials"] = s.trials;
  json["success_rate"] = s.success_rate.mean;
  json["success_rate_std"] = s.success_rate.std;
  json["accumulated_reward"] = s.accumulated_reward.mean;
  json["accumulated_reward_std"] = s.accumulated_reward.std;
  json["accumulated_reward_episode_std"] = s.reward_episode_std;
  json["successes"] = s.successes;
  json["collisions"] = s.collisions;
  json["falls"] = s.falls;
  json["timeouts"] = s.timeouts;
  json["mean_steps"] = s.mean_steps;
  json["mean_time_s"] = s.mean_time_s;
  json["mean_success_time_s"] = s.mean_success_time_s;
  json["mpc_solve_us_mean"] = s.solve_us.mean;
  json["mpc_solve_us_std"] = s.solve_us.std;
  json["mpc_solves"] = s.solves;
  json["mpc_solves_relaxed"] = s.solves_relaxed;
  json["mpc_solves_infeasible"] = s.solves_infeasible;
  json["fallback_steps"] = s.fallback_steps;
  json["fallback_touchdowns"] = s.fallback_touchdowns;
  json["recovered_touchdowns_per_episode"] = s.recovered_touchdowns_per_episode;
  json["success_rate_lip_rule"] = s.success_rate_lip_rule.mean;
  json["success_rate_lip_rule_std"] = s.success_rate_lip_rule.std;
  json["planner_call_us_mean"] = s.plan_us.mean;
  json["planner_call_us_std"] = s.plan_us.std;
  json["planner_calls"] = s.plan_calls;
  json["diagnostics"] = {{"reward_terms_per_step", TermsJson(s.step_terms, false)},
                         {"step_reward_mean", s.step_terms.total},
                         {"terminal_reward_mean", s.step_terms.terminal},
                         {"discounted_return", s.discounted_return.mean},
                         {"discounted_return_std", s.discounted_return.std},
                         {"path_ratio", s.path_ratio},
                         {"turn_rate_change_mean", s.mean_turn_rate_change},
                         {"direction_change_mean", s.mean_direction_change}};
  json["episodes"] = nlohmann::json::array();
  for (const auto& e : episodes) {
    json["episodes"].push_back({{"scenario", e.scenario},
                                {"trial", e.trial},
                                {"seed", e.seed},
                                {"outcome", OutcomeName(e.outcome)},
                                {"steps", e.steps},
                                {"time_s", e.time_s},
                                {"reward", e.reward},
                                {"min_clearance_m", e.min_clearance},
                                {"mpc_solves", e.solves},
                                {"mpc_relaxed", e.solves_relaxed},
                                {"mpc_infeasible", e.solves_infeasible},
                                {"mpc_failed", e.solves_failed},
                                {"mpc_not_converged", e.solves_not_converged},
                                {"fallback_steps", e.fallback_steps},
                                {"fallback_touchdowns", e.fallback_touchdowns},
                                {"mpc_solve_us_mean", e.solve_us_mean},
                                {"mpc_solve_us_max", e.solve_us_max},
                                {"mpc_solve_us_squares", e.solve_us_squares},
                                {"planner_calls", e.plan_calls},
                                {"planner_call_us_sum", e.plan_us_sum},
                                {"planner_call_us_squares", e.plan_us_squares},
                                {"reward_terms", TermsJson(e.diagnostics.term_sums, true)},
                                {"discounted_return", e.diagnostics.discounted_return},
                                {"path_length_m", e.diagnostics.path_length},
                                {"straight_line_m", e.diagnostics.straight_line},
                                {"turn_rate_change_sum", e.diagnostics.turn_rate_change_sum},
                                {"direction_change_sum", e.diagnostics.direction_change_sum},
                                {"steering_changes", e.diagnostics.steering_changes}});
  }
  return pretty ? json.dump(2) : json.dump();
}

StatusOr<std::vector<EpisodeResult>> ParseRunJson(const std::string& text, const std::string& source) {
  const nlohmann::json json = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (json.is_discarded() || !json.is_object()) return Status::Error(source + ": not a JSON object");
  if (!json.contains("episodes") || !json["episodes"].is_array())
    return Status::Error(source + ": field 'episodes' is missing or not a list");
  std::vector<EpisodeResult> episodes;
  const std::string planner = json.value("planner", "");
  int index = 0;
  for (const auto& item : json["episodes"]) {
    const std::string where = source + ": episodes[" + std::to_string(index++) + "]";
    if (!item.is_object()) return Status::Error(where + ": not an object");
    for (const char* field : {"scenario", "trial", "outcome", "steps", "time_s", "reward"})
      if (!item.contains(field)) return Status::Error(where + ": field '" + field + "' is missing");
    EpisodeResult e;
    try {
      e.scenario = item["scenario"].get<std::string>();
      e.planner = planner;
      e.trial = item["trial"].get<int>();
      e.seed = item.value("seed", uint64_t{0});
      const auto outcome = OutcomeFromName(item["outcome"].get<std::string>());
      if (!outcome) return Status::Error(where + ": field 'outcome' is not success|collision|fall|timeout");
      e.outcome = *outcome;
      e.steps = item["steps"].get<int>();
      e.time_s = item["time_s"].get<double>();
      e.reward = item["reward"].get<double>();
      e.min_clearance = NumberOr(item, "min_clearance_m", 0.0);
      e.solves = item.value("mpc_solves", 0);
      e.solves_relaxed = item.value("mpc_relaxed", 0);
      e.solves_infeasible = item.value("mpc_infeasible", 0);
      e.solves_failed = item.value("mpc_failed", 0);
      e.solves_not_converged = item.value("mpc_not_converged", 0);
      e.fallback_steps = item.value("fallback_steps", 0);
      e.fallback_touchdowns = item.value("fallback_touchdowns", 0);
      e.solve_us_mean = item.value("mpc_solve_us_mean", 0.0);
      e.solve_us_max = item.value("mpc_solve_us_max", 0.0);
      e.solve_us_squares = item.value("mpc_solve_us_squares", 0.0);
      e.plan_calls = item.value("planner_calls", 0);
      e.plan_us_sum = item.value("planner_call_us_sum", 0.0);
      e.plan_us_squares = item.value("planner_call_us_squares", 0.0);
      // Diagnostics: absent from runs written before they existed (then zero).
      EpisodeDiagnostics& d = e.diagnostics;
      if (item.contains("reward_terms")) {
        d.term_sums = TermsFromJson(item["reward_terms"]);
        d.term_sums.total = e.reward;
      }
      d.discounted_return = item.value("discounted_return", 0.0);
      d.path_length = item.value("path_length_m", 0.0);
      d.straight_line = item.value("straight_line_m", 0.0);
      d.turn_rate_change_sum = item.value("turn_rate_change_sum", 0.0);
      d.direction_change_sum = item.value("direction_change_sum", 0.0);
      d.steering_changes = item.value("steering_changes", 0);
    } catch (const nlohmann::json::exception&) {
      return Status::Error(where + ": a field has the wrong type");
    }
    episodes.push_back(std::move(e));
  }
  return episodes;
}

}  // namespace carrot
