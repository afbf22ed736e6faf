#include "carrot/sim/episode.h"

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
  while (!env.done()) env.Step(planner.Plan(env.planner_observation()));
  EpisodeResult result = env.result();
  result.planner = planner.name();
  result.trial = trial;
  return result;
}

}  // namespace carrot
