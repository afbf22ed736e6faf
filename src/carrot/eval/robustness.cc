#include "carrot/eval/robustness.h"

#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "carrot/core/version.h"

namespace carrot {
namespace {

std::string Percent(double rate) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f", 100.0 * rate);
  return text;
}

}  // namespace

std::string LevelText(double level) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", level);
  return text;
}

const std::vector<DisturbanceSweep>& DisturbanceSweeps() {
  static const std::vector<DisturbanceSweep> sweeps = {
      {"push", "m/s",
       "velocity impulse in a random direction at a random time, on a quarter of the steps",
       {0.0, 0.05, 0.1, 0.2, 0.3}},
      {"velocity-noise", "m/s", "std of Gaussian noise added to the CoM velocity at each touchdown",
       {0.0, 0.02, 0.05, 0.1}, 0.0, WalkerKinds::kLipOnly},
      {"grid-dropout", "share", "each occupied grid cell reads free with this chance", {0.0, 0.1, 0.2, 0.4}},
      {"grid-spurious", "share", "each free grid cell reads occupied with this chance", {0.0, 0.005, 0.01, 0.02}},
      {"localisation", "m",
       "std of the pose estimate's position error per axis (heading error std 0.698 rad per m: 5 cm with 2 deg), "
       "redrawn each step",
       {0.0, 0.02, 0.05, 0.1, 0.2}},
      {"latency", "steps", "walking steps between a command and the step that walks it", {0.0, 1.0, 2.0, 4.0}},
      {"torso-mass", "x model",
       "simulated torso mass and inertia over the model's; the controller keeps the model's",
       {0.8, 0.9, 1.0, 1.1, 1.2}, 1.0, WalkerKinds::kMujocoOnly},
      {"friction", "coefficient", "sliding friction of the floor and soles (the model's: 1)",
       {0.5, 0.75, 1.0, 1.25, 1.5}, 1.0, WalkerKinds::kMujocoOnly},
  };
  return sweeps;
}

const DisturbanceSweep* FindDisturbance(const std::string& name) {
  for (const auto& sweep : DisturbanceSweeps())
    if (sweep.name == name) return &sweep;
  return nullptr;
}

std::vector<std::string> DisturbanceRunArguments(const std::string& disturbance, double level) {
  const DisturbanceSweep* sweep = FindDisturbance(disturbance);
  if (sweep == nullptr || level == sweep->nominal) return {};
  if (disturbance == "push")
    return {"--push-probability", LevelText(kPushProbability), "--push-magnitude", LevelText(level)};
  if (disturbance == "velocity-noise") return {"--velocity-noise", LevelText(level)};
  if (disturbance == "grid-dropout") return {"--grid-dropout", LevelText(level)};
  if (disturbance == "grid-spurious") return {"--grid-spurious", LevelText(level)};
  if (disturbance == "localisation")
    return {"--position-noise", LevelText(level), "--heading-noise", LevelText(kHeadingErrorPerMetre * level)};
  if (disturbance == "latency") return {"--action-latency", LevelText(level)};
  if (disturbance == "torso-mass") return {"--torso-mass-scale", LevelText(level)};
  if (disturbance == "friction") return {"--floor-friction", LevelText(level)};
  return {};
}

const char* CollisionCauseName(CollisionCause cause) {
  switch (cause) {
    case CollisionCause::kVerified: return "every solve verified";
    case CollisionCause::kSlack: return "obstacle slack";
    case CollisionCause::kNoVerifiedPlan: return "no verified plan";
  }
  return "?";
}

CollisionCause CauseOfCollision(const EpisodeResult& e) {
  if (e.solves_relaxed > 0) return CollisionCause::kSlack;
  if (e.solves_infeasible > 0 || e.solves_failed > 0 || e.solves_not_converged > 0 || e.fallback_steps > 0)
    return CollisionCause::kNoVerifiedPlan;
  return CollisionCause::kVerified;
}

RobustnessRow SummariseRobustness(const std::string& method, const std::string& disturbance, double level,
                                  const std::vector<EpisodeResult>& episodes) {
  RobustnessRow row;
  row.method = method;
  row.disturbance = disturbance;
  row.level = level;
  row.episodes = static_cast<int>(episodes.size());
  int successes = 0;
  double steps = 0.0;
  for (const auto& e : episodes) {
    steps += e.steps;
    switch (e.outcome) {
      case Outcome::kSuccess: ++successes; break;
      case Outcome::kFall: ++row.falls; break;
      case Outcome::kTimeout: ++row.timeouts; break;
      case Outcome::kCollision:
        ++row.collisions;
        switch (CauseOfCollision(e)) {
          case CollisionCause::kVerified: ++row.collisions_verified; break;
          case CollisionCause::kSlack: ++row.collisions_slack; break;
          case CollisionCause::kNoVerifiedPlan: ++row.collisions_no_plan; break;
        }
        break;
      case Outcome::kRunning: break;
    }
  }
  if (row.episodes > 0) {
    row.success_rate = static_cast<double>(successes) / row.episodes;
    row.mean_steps = steps / row.episodes;
  }
  return row;
}

LevelRange LevelsAtOrAbove(const Robustness& robustness, const std::string& method, const std::string& disturbance,
                           double rate) {
  const DisturbanceSweep* sweep = FindDisturbance(disturbance);
  const double nominal = sweep ? sweep->nominal : 0.0;
  std::map<double, double> by_level;
  for (const auto& row : robustness.rows)
    if (row.method == method && row.disturbance == disturbance)
      by_level[row.level] = row.error.empty() ? row.success_rate : -1.0;  // a failed run ends the range
  LevelRange range;
  const auto at = by_level.find(nominal);
  if (at == by_level.end() || at->second < rate) return range;
  range.held = true;
  range.low = range.high = nominal;
  for (auto up = std::next(at); up != by_level.end() && up->second >= rate; ++up) range.high = up->first;
  for (auto down = at; down != by_level.begin();) {
    --down;
    if (down->second < rate) break;
    range.low = down->first;
  }
  return range;
}

std::string RobustnessJson(const Robustness& r) {
  nlohmann::json json = {{"format", "carrot-robustness"},
                         {"version", kRobustnessFormatVersion},
                         {"carrot_version", kVersion},
                         {"date", r.date},
                         {"machine", r.machine},
                         {"suite", r.suite},
                         {"walker", r.walker},
                         {"trials", r.trials},
                         {"seed", r.seed},
                         {"methods", r.methods},
                         {"push_probability", kPushProbability},
                         {"heading_error_per_metre", kHeadingErrorPerMetre},
                         {"uncertainty_clearance", r.uncertainty_clearance}};
  if (r.walker != "lip") json["recovery"] = RecoveryName(r.recovery);
  json["disturbances"] = nlohmann::json::array();
  for (const auto& name : r.disturbances) {
    const DisturbanceSweep* sweep = FindDisturbance(name);
    json["disturbances"].push_back({{"name", name},
                                    {"unit", sweep ? sweep->unit : ""},
                                    {"description", sweep ? sweep->description : ""},
                                    {"levels", sweep ? sweep->levels : std::vector<double>{}}});
  }
  json["rows"] = nlohmann::json::array();
  for (const auto& row : r.rows) {
    nlohmann::json item = {{"method", row.method}, {"disturbance", row.disturbance}, {"level", row.level}};
    if (!row.error.empty()) {
      item["status"] = "failed";
      item["error"] = row.error;
    } else {
      item["status"] = "ok";
      item["episodes"] = row.episodes;
      item["success_rate"] = row.success_rate;
      item["collisions"] = row.collisions;
      item["falls"] = row.falls;
      item["timeouts"] = row.timeouts;
      item["collision_causes"] = {{"every_solve_verified", row.collisions_verified},
                                  {"obstacle_slack", row.collisions_slack},
                                  {"no_verified_plan", row.collisions_no_plan}};
      item["mean_steps"] = row.mean_steps;
    }
    json["rows"].push_back(item);
  }
  return json.dump(1);
}

std::string RobustnessMarkdown(const Robustness& r) {
  std::ostringstream md;
  md << "## Robustness (suite " << r.suite << ", " << r.walker << " walker, " << r.trials << " trials)\n\n"
     << "Success % / collisions / falls per level, and the levels from the undisturbed one outward at which the "
        "method keeps at least 80 %. Collisions are split by their cause in the LMPC's statuses: "
        "(v) every solve of the episode verified optimal without slack, (s) an obstacle constraint used its "
        "slack, (n) a solve without a verified plan.\n\n";
  for (const auto& name : r.disturbances) {
    const DisturbanceSweep* sweep = FindDisturbance(name);
    if (sweep == nullptr) continue;
    md << "### " << name << " (" << sweep->unit << "): " << sweep->description << "\n\n";
    if (name == "localisation")
      md << "The footstep controller, and the expert's path planner, keep " << LevelText(r.uncertainty_clearance)
         << " x the position std as extra clearance from every obstacle (`--uncertainty-clearance`).\n\n";
    md << "| method |";
    for (double level : sweep->levels) md << ' ' << LevelText(level) << " |";
    md << " levels >= 80 % |\n|---|";
    for (size_t i = 0; i <= sweep->levels.size(); ++i) md << "---|";
    md << '\n';
    for (const auto& method : r.methods) {
      md << "| " << method << " |";
      for (double level : sweep->levels) {
        const RobustnessRow* found = nullptr;
        for (const auto& row : r.rows)
          if (row.method == method && row.disturbance == name && row.level == level) found = &row;
        if (found == nullptr) {
          md << " - |";
        } else if (!found->error.empty()) {
          md << " failed |";
        } else {
          md << ' ' << Percent(found->success_rate) << " / " << found->collisions;
          if (found->collisions > 0)
            md << " (" << found->collisions_verified << "v " << found->collisions_slack << "s "
               << found->collisions_no_plan << "n)";
          md << " / " << found->falls << " |";
        }
      }
      const LevelRange range = LevelsAtOrAbove(r, method, name, 0.8);
      const bool two_sided = sweep->levels.front() < sweep->nominal;
      md << ' '
         << (!range.held  ? "below undisturbed"
             : two_sided ? LevelText(range.low) + " to " + LevelText(range.high)
                         : "up to " + LevelText(range.high))
         << " |\n";
    }
    md << '\n';
  }
  return md.str();
}

}  // namespace carrot
