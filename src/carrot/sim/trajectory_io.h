#pragma once
// Episode trajectories on disk (docs/trajectory-format.md): one JSON file per episode, read by
// the plotting and viewing tools.
#include <filesystem>
#include <string>

#include "carrot/sim/episode.h"
#include "carrot/world/scenario.h"

namespace carrot {

// 2 added each step's occupancy grid, each solve's planned footsteps and CBF half-planes, and
// the full-body walker's body poses.
inline constexpr int kTrajectoryFormatVersion = 2;

// `path_dt` > 0 keeps one CoM path sample per that many seconds (and the last one); 0 keeps all.
std::string EpisodeTraceJson(const EpisodeResult& result, const Scenario& scenario, double path_dt = 0.0);
// Writes `<folder>/<scenario>-trial<k>.json` atomically.
Status WriteEpisodeTrace(const EpisodeResult& result, const Scenario& scenario, const std::filesystem::path& folder,
                         double path_dt = 0.0);

}  // namespace carrot
