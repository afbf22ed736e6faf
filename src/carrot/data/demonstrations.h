#pragma once
// Demonstration datasets (SPEC 9): transitions (s, a, r, s', terminal, timeout) in HDF5 with
// D4RL-style names. Layout (docs/dataset.md), N transitions:
//   /observations/grid         uint8   [N, 64, 64]  occupancy grid (perception/occupancy_grid.h)
//   /observations/scalars      float32 [N, 19]      raw SI scalars, order of sim/navigation_env.h (version 4;
//                                                   files of version 3, with 17, read with the guide 0;
//                                                   files of version 2, with 14, gain the memory on reading)
//   /next_observations/grid    uint8   [N, 64, 64]
//   /next_observations/scalars float32 [N, 19]
//   /actions                   float32 [N, 2]       (d_c m, phi_c rad)
//   /rewards                   float32 [N]
//   /terminals                 uint8   [N]          1: success, collision or fall (no bootstrap)
//   /timeouts                  uint8   [N]          1: time-out at T_max or the collection's cut
//   /infos/episode             int32   [N]          episode index within the collection
//   /infos/step                int32   [N]          step index within the episode
//   /infos/scenario            int32   [N]          index into the attribute `scenario_names`
// Grids are stored in gzip-compressed, shuffled chunks. Root attributes carry the provenance
// (carrot version, suite, seed, planner settings, statistics) and `complete` = 1, written last.
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "carrot/core/status.h"
#include "carrot/sim/navigation_env.h"

namespace carrot {

inline constexpr const char* kDemoFormat = "carrot-demonstrations";
// Format 2 (since 2026-12-17) stores every string attribute as a fixed-length string; format 1
// stored them as variable-length strings, whose bytes lie in HDF5's global heap. libhdf5 crashes
// or hangs on a corrupt global heap (docs/fuzzing.md), so a format-2 file with a variable-length
// string attribute is refused before it is read. Format-1 files are still read.
inline constexpr int kDemoFormatVersion = 2;
inline constexpr int kDemoFormatVariableStrings = 1;
// An HDF5 attribute kept in the object header holds at most 64 KiB.
inline constexpr std::size_t kMaxDemoAttributeBytes = 60000;
inline constexpr int kGridCells = OccupancyGrid::kSize;

struct DemoDataset {
  std::vector<uint8_t> grids;         // N * 4096
  std::vector<float> scalars;         // N * kScalarCount
  std::vector<uint8_t> next_grids;    // N * 4096
  std::vector<float> next_scalars;    // N * kScalarCount
  std::vector<float> actions;         // N * 2
  std::vector<float> rewards;         // N
  std::vector<uint8_t> terminals;     // N
  std::vector<uint8_t> timeouts;      // N
  std::vector<int32_t> episode;       // N
  std::vector<int32_t> step;          // N
  std::vector<int32_t> scenario;      // N
  std::vector<std::string> scenario_names;
  std::map<std::string, std::string> attributes;  // provenance, written as string attributes

  int size() const { return static_cast<int>(rewards.size()); }
  // Appends one transition.
  void Add(const Observation& observation, const SubgoalAction& action, double reward, const Observation& next,
           bool terminal, bool timeout, int episode_index, int step_index, int scenario_index);
  // Checks that every array has the length N implies.
  Status Validate() const;
};

// Writes atomically (temporary sibling + rename); parent folders are created.
Status WriteDemonstrations(const std::filesystem::path& path, const DemoDataset& dataset);

// Reads a file written by WriteDemonstrations; refuses foreign, truncated or incomplete files
// with a one-line message naming the file and the problem.
StatusOr<DemoDataset> ReadDemonstrations(const std::filesystem::path& path);

// The reward variant the dataset's /rewards were computed with: its attribute 'reward', or
// normalised for files written before the variants existed. An unknown name is an error naming `path`.
StatusOr<RewardVariant> DemoRewardVariant(const DemoDataset& dataset, const std::filesystem::path& path);

// Whether the dataset's actions are what a run with guide view `view` (empty: no guide) and
// correction share `share` walks: a guided collection (attributes 'guide_view' and
// 'guide_correction', CollectOptions) records corrections of its guide, an unguided one plain
// actions. A mismatch is an error naming `path` and the carrot collect option that fixes it.
Status CheckDemoGuide(const DemoDataset& dataset, const std::filesystem::path& path, const std::string& view,
                      double share);
// A guide correction share as the attribute 'guide_correction' holds it: 17 significant digits,
// so that it reads back exactly.
std::string GuideCorrectionText(double share);

}  // namespace carrot
