#pragma once
// Hand-made episodes for the metric and report tests.
#include <string>

#include "carrot/sim/navigation_env.h"

namespace carrot::testing_episodes {

inline EpisodeResult Episode(const std::string& scenario, int trial, Outcome outcome, double time, double reward) {
  EpisodeResult e;
  e.scenario = scenario;
  e.trial = trial;
  e.outcome = outcome;
  e.time_s = time;
  e.reward = reward;
  e.steps = static_cast<int>(time / 0.4);  // one walking step is 0.4 s
  return e;
}

}  // namespace carrot::testing_episodes
