#include "carrot/eval/run_json.h"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

namespace carrot {
namespace {

// A field of an episode with the wrong type or a value no run writes.
struct BadField {
  std::string field;
  std::string problem;
};

// An integer in [0, 2^31) (counts, the trial, steps); absent: 0.
int Count(const nlohmann::json& item, const char* key) {
  if (!item.contains(key)) return 0;
  const nlohmann::json& value = item[key];
  if (!value.is_number_integer() || value.get<int64_t>() < 0 || value.get<int64_t>() > std::numeric_limits<int>::max())
    throw BadField{key, "must be an integer >= 0"};
  return static_cast<int>(value.get<int64_t>());
}

// A finite number (>= 0 when `non_negative`); absent: 0.
double Real(const nlohmann::json& item, const char* key, bool non_negative) {
  if (!item.contains(key)) return 0.0;
  const nlohmann::json& value = item[key];
  if (!value.is_number() || !std::isfinite(value.get<double>()) || (non_negative && value.get<double>() < 0.0))
    throw BadField{key, non_negative ? "must be a finite number >= 0" : "must be a finite number"};
  return value.get<double>();
}

std::string Text(const nlohmann::json& item, const char* key) {
  if (!item.contains(key)) return "";
  if (!item[key].is_string()) throw BadField{key, "must be a text"};
  return item[key].get<std::string>();
}

// The five shaping terms, and R_F when `with_terminal`.
nlohmann::json TermsJson(const RewardTerms& t, bool with_terminal) {
  nlohmann::json json = nlohmann::json::object();
  for (int i = 0; i < kShapingTerms + (with_terminal ? 1 : 0); ++i)
    json[kRewardTermFields[i].name] = t.*kRewardTermFields[i].value;
  return json;
}

// The inverse of TermsJson; absent fields read as 0.
RewardTerms TermsFromJson(const nlohmann::json& json) {
  if (!json.is_object()) throw BadField{"reward_terms", "must be an object"};
  RewardTerms t;
  for (int i = 0; i <= kShapingTerms; ++i) t.*kRewardTermFields[i].value = Real(json, kRewardTermFields[i].name, false);
  return t;
}

}  // namespace

std::string RunJson(const Summary& s, const std::vector<EpisodeResult>& episodes, bool pretty) {
  nlohmann::json json;
  json["planner"] = s.planner;
  json["suite"] = s.suite;
  json["reward"] = RewardVariantName(s.reward);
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
  if (json.contains("planner") && !json["planner"].is_string())
    return Status::Error(source + ": field 'planner' is not a text");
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
      e.scenario = Text(item, "scenario");
      e.planner = planner;
      e.trial = Count(item, "trial");
      if (item.contains("seed")) {
        if (!item["seed"].is_number_unsigned()) throw BadField{"seed", "must be an integer >= 0"};
        e.seed = item["seed"].get<uint64_t>();
      }
      const auto outcome = OutcomeFromName(Text(item, "outcome"));
      if (!outcome) return Status::Error(where + ": field 'outcome' is not success|collision|fall|timeout");
      e.outcome = *outcome;
      e.steps = Count(item, "steps");
      e.time_s = Real(item, "time_s", true);
      e.reward = Real(item, "reward", false);
      // Infinite clearances (an obstacle-free episode) are written as null.
      const bool infinite = item.contains("min_clearance_m") && item["min_clearance_m"].is_null();
      e.min_clearance = infinite ? std::numeric_limits<double>::infinity() : Real(item, "min_clearance_m", false);
      e.solves = Count(item, "mpc_solves");
      e.solves_relaxed = Count(item, "mpc_relaxed");
      e.solves_infeasible = Count(item, "mpc_infeasible");
      e.solves_failed = Count(item, "mpc_failed");
      e.solves_not_converged = Count(item, "mpc_not_converged");
      e.fallback_steps = Count(item, "fallback_steps");
      e.fallback_touchdowns = Count(item, "fallback_touchdowns");
      e.solve_us_mean = Real(item, "mpc_solve_us_mean", true);
      e.solve_us_max = Real(item, "mpc_solve_us_max", true);
      e.solve_us_squares = Real(item, "mpc_solve_us_squares", true);
      e.plan_calls = Count(item, "planner_calls");
      e.plan_us_sum = Real(item, "planner_call_us_sum", true);
      e.plan_us_squares = Real(item, "planner_call_us_squares", true);
      // Diagnostics: absent from runs written before they existed (then zero).
      EpisodeDiagnostics& d = e.diagnostics;
      if (item.contains("reward_terms")) {
        d.term_sums = TermsFromJson(item["reward_terms"]);
        d.term_sums.total = e.reward;
      }
      d.discounted_return = Real(item, "discounted_return", false);
      d.path_length = Real(item, "path_length_m", true);
      d.straight_line = Real(item, "straight_line_m", true);
      d.turn_rate_change_sum = Real(item, "turn_rate_change_sum", true);
      d.direction_change_sum = Real(item, "direction_change_sum", true);
      d.steering_changes = Count(item, "steering_changes");
    } catch (const BadField& bad) {
      return Status::Error(where + ": field '" + bad.field + "' " + bad.problem);
    }
    episodes.push_back(std::move(e));
  }
  return episodes;
}

}  // namespace carrot
