#include "carrot/sim/episode.h"

#include <chrono>

namespace carrot {

EpisodeRunner::EpisodeRunner(const EpisodeParams& episode, const RewardParams& reward, const OccupancyGridParams& grid,
                             const SubgoalParams& subgoal)
    : episode_(episode), reward_(reward), grid_(grid), subgoal_(subgoal) {}

EpisodeResult EpisodeRunner::Run(const Scenario& scenario, SubgoalPlanner& planner, FootstepController& controller,
                                 Walker& walker, uint64_t seed, int trial) const {
  NavigationEnv env(controller, walker, episode_, reward_, grid_, subgoal_);
  return RunEpisode(env, planner, scenario, seed, trial);
}

EpisodeResult RunEpisode(NavigationEnv& env, SubgoalPlanner& planner, const Scenario& scenario, uint64_t seed,
                         int trial) {
  env.Reset(scenario, seed);
  planner.Reset(env.scenario(), seed);
  int calls = 0;
  double sum_us = 0.0, squares_us = 0.0;
  while (!env.done()) {
    const auto begin = std::chrono::steady_clock::now();
    const SubgoalCommand command = planner.Plan(env.planner_observation());
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - begin).count();
    ++calls;
    sum_us += us;
    squares_us += us * us;
    env.Step(command);
  }
  EpisodeResult result = env.result();
  result.plan_calls = calls;
  result.plan_us_sum = sum_us;
  result.plan_us_squares = squares_us;
  result.planner = planner.name();
  result.trial = trial;
  return result;
}

}  // namespace carrot
