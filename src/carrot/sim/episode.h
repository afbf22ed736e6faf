#pragma once
// One navigation episode with a SubgoalPlanner driving the NavigationEnv (SPEC 1, 7, 8).
#include "carrot/sim/navigation_env.h"

namespace carrot {

class EpisodeRunner {
 public:
  EpisodeRunner(const EpisodeParams& episode = {}, const RewardParams& reward = {},
                const OccupancyGridParams& grid = {}, const SubgoalParams& subgoal = {});

  EpisodeResult Run(const Scenario& scenario, SubgoalPlanner& planner, FootstepController& controller,
                    Walker& walker, uint64_t seed, int trial = 0) const;

  const EpisodeParams& params() const { return episode_; }

 private:
  EpisodeParams episode_;
  RewardParams reward_;
  OccupancyGridParams grid_;
  SubgoalParams subgoal_;
};

// Runs `planner` on an already constructed env until the episode ends.
EpisodeResult RunEpisode(NavigationEnv& env, SubgoalPlanner& planner, const Scenario& scenario, uint64_t seed,
                         int trial = 0);

}  // namespace carrot
