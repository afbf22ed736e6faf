#include "carrot/sim/env_batch.h"

namespace carrot {

EnvBatch::EnvBatch(int size, const EnvPartsFactory& factory, int threads, const EpisodeParams& episode,
                   const RewardParams& reward, const SubgoalParams& subgoal)
    : last_(static_cast<std::size_t>(size)), pool_(threads) {
  parts_.reserve(size);
  envs_.reserve(size);
  for (int i = 0; i < size; ++i) {
    parts_.push_back(factory());
    envs_.push_back(std::make_unique<NavigationEnv>(*parts_.back().controller, *parts_.back().walker, episode, reward,
                                                    OccupancyGridParams{}, subgoal));
  }
}

void EnvBatch::Step(const std::vector<SubgoalAction>& actions) {
  pool_.ParallelFor(size(), [&](int i) {
    if (!envs_[i]->done()) last_[i] = envs_[i]->Step(actions[i]);
  });
}

}  // namespace carrot
