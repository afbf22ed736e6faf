#pragma once
// Pieces every trainer shares: run-folder checks, resumable JSON-lines logs, and the moving
// window of episode outcomes. Internal to the train module.
#include <cstdint>
#include <deque>
#include <filesystem>
#include <string>
#include <vector>

#include "carrot/core/status.h"
#include "carrot/train/trainer.h"
#include "carrot/world/scenario.h"

namespace torch::serialize {
class InputArchive;
class OutputArchive;
}  // namespace torch::serialize

namespace carrot::train {

inline constexpr int kWindow = 100;  // episodes in the moving success rate and mean reward

// Names the first setting that differs between two config JSON objects ("" when equal).
std::string FirstDifference(const std::string& saved, const std::string& current);

// Keeps the lines of a JSON-lines log whose `key` is below `limit` (a resumed run rewrites what
// the killed run logged after its last checkpoint); a line cut by a kill ends the kept part.
Status TruncateLog(const std::filesystem::path& path, const std::string& key, int64_t limit);

// Refuses to overwrite a run without --resume and to resume a run that is not there; creates
// the folder.
Status PrepareRunFolder(const TrainOptions& options);

// Writes config.json: the settings that must match on resume plus where and how the run ran.
Status WriteRunConfig(const TrainOptions& options, const std::string& config);

// `carrot train --algo ppo` (ppo_trainer.cc), called by Train once the options are checked.
Status TrainPpo(const TrainOptions& options, const std::vector<Scenario>& scenarios, const TrainCallback& progress);

struct OutcomeWindow {
  std::deque<int> success;  // 1/0 for the last kWindow episodes
  std::deque<double> reward;
  void Add(bool succeeded, double episode_reward);
  double SuccessRate() const;
  double MeanReward() const;
};

// The window in a checkpoint (keys recent_success, recent_reward), shared by every trainer.
void WriteWindow(torch::serialize::OutputArchive& archive, const OutcomeWindow& window);
void ReadWindow(torch::serialize::InputArchive& archive, OutcomeWindow* window);

}  // namespace carrot::train
