#pragma once
// Pieces every trainer shares: run-folder checks, resumable JSON-lines logs, and the moving
// window of episode outcomes. Internal to the train module.
#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "carrot/core/status.h"
#include "carrot/train/trainer.h"
#include "carrot/world/generator.h"
#include "carrot/world/scenario.h"

namespace torch::serialize {
class InputArchive;
class OutputArchive;
}  // namespace torch::serialize

namespace carrot::learn {
class ReplayBuffer;
}  // namespace carrot::learn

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

// What every trainer carries from one episode to the next (its state struct extends it).
struct RunCounters {
  int64_t episode = 0;  // episodes finished (= started, at a checkpoint)
  int64_t env_steps = 0;
  int64_t updates = 0;  // gradient steps (PPO: minibatch steps)
  OutcomeWindow window;
};

// A checkpoint's identity: its format tag and version, and how errors name it.
struct CheckpointKind {
  const char* format;  // "carrot-checkpoint"
  int64_t version;
  const char* description;  // "carrot checkpoint"
};

// The SAC trainers' checkpoint (trainer.cc).
inline constexpr CheckpointKind kCheckpoint{"carrot-checkpoint", 1, "carrot checkpoint"};

// Writes a checkpoint atomically (temp file + rename): the part every trainer shares (kind,
// config, counters, RNG state, outcome window) and what `write_rest` adds (learner, buffer).
Status SaveRunCheckpoint(const std::filesystem::path& path, const CheckpointKind& kind, const std::string& config,
                         const RunCounters& counters, const DeterministicRng& rng,
                         const std::function<void(torch::serialize::OutputArchive&)>& write_rest);
// Reads one back, refusing another kind or version and a checkpoint of different settings; then
// `read_rest` reads the trainer's own part. Any read failure becomes one error naming the file.
Status LoadRunCheckpoint(const std::filesystem::path& path, const CheckpointKind& kind, const std::string& config,
                         RunCounters* counters, DeterministicRng* rng,
                         const std::function<Status(torch::serialize::InputArchive&)>& read_rest);

// The replay buffer in a checkpoint (keys buffer_*), in insertion order.
void WriteReplayBuffer(torch::serialize::OutputArchive& archive, const learn::ReplayBuffer& buffer);
// Reads it back into `buffer`, refusing what no run saves (inconsistent lengths, a scenario index
// outside [0, scenarios), non-finite numbers, flags other than 0/1); `name` names the file.
Status ReadReplayBuffer(torch::serialize::InputArchive& archive, const std::string& name, int scenarios,
                        learn::ReplayBuffer* buffer);

}  // namespace carrot::train
