#include "carrot/data/collect.h"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <memory>

#include "carrot/core/version.h"
#include "carrot/sim/lip_walker.h"
#include "carrot/sim/navigation_env.h"
#include "carrot/world/generator.h"

namespace carrot {
namespace {

std::string Number(double value) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.6g", value);
  return text;
}

std::string UtcNow() {
  const std::time_t now = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return text;
}

// The stream of an episode's perturbations (EpisodePerturbation).
constexpr uint64_t kNoiseStream = 0x6e6f697365ULL;

// One episode's perturbation state (CollectOptions): its noise stream, apart from the expert's
// planner streams, and the steps left in the goal-direct segment in progress.
struct EpisodePerturbation {
  explicit EpisodePerturbation(uint64_t episode_seed) : rng(MixSeed(episode_seed, kNoiseStream)) {}
  DeterministicRng rng;
  int greedy_left = 0;
};

// The action walked and recorded instead of the expert's `command` (CollectOptions' perturbations);
// `command` itself when neither is on (no draw). Counts goal-direct steps in stats.
SubgoalCommand Perturbed(const SubgoalCommand& command, const PlannerObservation& observation,
                         const SubgoalParams& subgoal, const CollectOptions& options, EpisodePerturbation& state,
                         CollectStats* stats) {
  if (options.greedy_chance > 0.0 && state.greedy_left == 0 && state.rng.Uniform(0.0, 1.0) < options.greedy_chance)
    state.greedy_left = options.greedy_steps;
  if (state.greedy_left > 0) {
    --state.greedy_left;
    ++stats->greedy_transitions;
    const SubgoalAction towards = ActionTowards(observation.scenario->goal, observation.walker, subgoal);
    return CommandFromAction(towards, observation.walker, subgoal);
  }
  if (options.action_noise <= 0.0) return command;
  SubgoalAction action = command.action;
  action.distance += state.rng.Normal(0.0, options.action_noise * 0.5 * subgoal.max_distance);
  action.direction += state.rng.Normal(0.0, options.action_noise * subgoal.max_direction);
  return CommandFromAction(action, observation.walker, subgoal);  // clips to the bounds
}

}  // namespace

StatusOr<DemoDataset> CollectDemonstrations(const std::vector<Scenario>& suite, const CollectOptions& options,
                                            CollectStats* stats, const CollectProgress& progress) {
  if (suite.empty()) return Status::Error("collect: the suite has no scenarios");
  if (options.transitions < 1) return Status::Error("collect: --transitions must be at least 1");
  if (!(options.action_noise >= 0.0 && options.action_noise <= 10.0))
    return Status::Error("collect: --action-noise must be in [0, 10] (a share of each action's half range)");
  if (!(options.greedy_chance >= 0.0 && options.greedy_chance <= 1.0))
    return Status::Error("collect: --greedy-chance must be in [0, 1]");
  if (options.greedy_steps < 1) return Status::Error("collect: --greedy-steps must be at least 1");
  const bool guided = !options.guide_view.empty();
  if (guided && !IsGuideView(options.guide_view))
    return Status::Error("collect: --guide-view must be " + GuideViewList() + ", is '" + options.guide_view + "'");
  const double share = options.guide_correction;
  if (!(share > 0.0 && share <= 1.0)) return Status::Error("collect: --guide-correction must be in (0, 1]");
  if (!guided && share != 1.0) return Status::Error("collect: --guide-correction needs --guide-view");
  SubgoalParams subgoal;
  subgoal.horizon = options.lmpc.horizon;
  subgoal.step_duration = options.lip.step_duration;
  RrtParams rrt = options.rrt;
  rrt.subgoal = subgoal;
  if (Status valid = ValidateRrtParams(rrt); !valid.ok()) return valid;
  RrtExpertPlanner expert(rrt);
  Lmpc lmpc(options.lmpc, options.lip);
  LipWalker walker(options.lip, DisturbanceParams{});
  NavigationEnv env(lmpc, walker, options.episode, options.reward, OccupancyGridParams{}, subgoal);
  if (guided) env.SetGuide(std::make_unique<RrtExpertPlanner>(GuideRrtParams(subgoal, options.guide_view)), share);

  DemoDataset dataset;
  for (const auto& scenario : suite) dataset.scenario_names.push_back(scenario.name);
  const std::size_t n = static_cast<std::size_t>(options.transitions);
  dataset.grids.reserve(n * kGridCells);
  dataset.next_grids.reserve(n * kGridCells);
  *stats = CollectStats{};
  const auto start = std::chrono::steady_clock::now();

  Observation before;
  for (int episode = 0; dataset.size() < options.transitions; ++episode) {
    const int index = episode % static_cast<int>(suite.size());
    const uint64_t seed = MixSeed(options.seed, static_cast<uint64_t>(episode));
    before = env.Reset(suite[index], seed);
    expert.Reset(env.scenario(), seed);
    EpisodePerturbation perturbation(seed);
    ++stats->episodes;
    int step = 0;
    while (!env.done() && dataset.size() < options.transitions) {
      const PlannerObservation& observation = env.planner_observation();
      const SubgoalCommand command =
          Perturbed(expert.Plan(observation), observation, subgoal, options, perturbation, stats);
      SubgoalAction recorded = command.action;
      if (guided) {
        bool clipped = false;
        recorded = GuideCorrection(env.guide_action(), command.action, subgoal, share, &clipped);
        stats->clipped_corrections += clipped ? 1 : 0;
      }
      const StepResult& result = guided ? env.Step(recorded) : env.Step(command);
      const bool cut = !env.done() && dataset.size() + 1 == options.transitions;
      dataset.Add(before, recorded, result.reward.total, env.observation(), result.terminated,
                  result.truncated || cut, episode, step++, index);
      stats->terminal_transitions += result.terminated ? 1 : 0;
      stats->timeout_transitions += (result.truncated || cut) ? 1 : 0;
      before = env.observation();
    }
    if (env.done()) {
      ++stats->complete_episodes;
      const Outcome outcome = env.result().outcome;
      stats->successes += outcome == Outcome::kSuccess;
      stats->collisions += outcome == Outcome::kCollision;
      stats->falls += outcome == Outcome::kFall;
      stats->timeouts += outcome == Outcome::kTimeout;
    }
    if (progress) progress(*stats, dataset.size());
  }
  stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  auto& a = dataset.attributes;
  a["carrot_version"] = kVersion;
  a["created_utc"] = UtcNow();
  a["suite"] = options.suite_name;
  a["seed"] = std::to_string(options.seed);
  a["planner"] = "rrt-lmpc";
  a["reward"] = RewardVariantName(options.reward.variant);
  a["rrt_algorithm"] = rrt.algorithm;
  a["rrt_iterations"] = std::to_string(rrt.iterations);
  a["rrt_candidates"] = std::to_string(rrt.candidates);
  a["rrt_inflation_m"] = Number(rrt.robot_radius + rrt.inflation_margin);
  a["rrt_lookahead_m"] = Number(rrt.lookahead);
  a["rrt_view"] = rrt.view;
  a["action_noise"] = Number(options.action_noise);
  a["greedy_chance"] = Number(options.greedy_chance);
  a["greedy_steps"] = std::to_string(options.greedy_steps);
  if (guided) {
    a["guide_view"] = options.guide_view;
    a["guide_correction"] = GuideCorrectionText(share);  // read back and compared by CheckDemoGuide
    a["clipped_corrections"] = std::to_string(stats->clipped_corrections);
  }
  a["walker"] = "lip";
  a["mpc_rate_hz"] = Number(options.episode.mpc_rate_hz);
  a["max_steps"] = std::to_string(options.episode.max_steps);
  a["episodes"] = std::to_string(stats->episodes);
  a["complete_episodes"] = std::to_string(stats->complete_episodes);
  a["expert_success_rate"] = Number(stats->success_rate());
  a["terminal_share"] = Number(static_cast<double>(stats->terminal_transitions) / dataset.size());
  a["action_low"] = "0," + Number(-subgoal.max_direction);
  a["action_high"] = Number(subgoal.max_distance) + "," + Number(subgoal.max_direction);
  a["grid_layout"] = "64x64, row 0 = 4.5 m ahead, col 0 = 3 m left, cell 0.09375 m, 1 = occupied";
  return dataset;
}

}  // namespace carrot
