#include "carrot/train/run_common.h"

#include <torch/torch.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "carrot/core/atomic_file.h"
#include "carrot/core/version.h"

namespace carrot::train {

namespace fs = std::filesystem;

// Names the first setting that differs between two config JSON objects.
std::string FirstDifference(const std::string& saved, const std::string& current) {
  const auto a = nlohmann::json::parse(saved), b = nlohmann::json::parse(current);
  for (auto it = b.begin(); it != b.end(); ++it) {
    if (!a.contains(it.key())) return it.key() + " (missing in the checkpoint)";
    if (a[it.key()] != it.value()) return it.key() + " (checkpoint " + a[it.key()].dump() + ", now " + it.value().dump() + ")";
  }
  for (auto it = a.begin(); it != a.end(); ++it) {
    if (!b.contains(it.key())) return it.key() + " (only in the checkpoint)";
  }
  return "";
}

// Keeps the lines of a JSON-lines log whose `key` is below `limit` (a resumed run rewrites
// what the killed run logged after its last checkpoint).
Status TruncateLog(const fs::path& path, const std::string& key, int64_t limit) {
  if (!fs::exists(path)) return Status::Ok();
  std::ifstream in(path);
  std::string kept, line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    try {
      if (nlohmann::json::parse(line).at(key).get<int64_t>() < limit) kept += line + "\n";
    } catch (const std::exception&) {
      break;  // a line cut by the kill: drop it and what follows
    }
  }
  return WriteFileAtomically(path, kept);
}


Status PrepareRunFolder(const TrainOptions& options) {
  const fs::path checkpoint = options.out / "checkpoint.pt";
  if (!options.resume && fs::exists(checkpoint)) {
    return Status::Error(checkpoint.string() + " exists: pass --resume to continue it, or choose another --out");
  }
  if (options.resume && !fs::exists(checkpoint)) return Status::Error(checkpoint.string() + ": nothing to resume");
  std::error_code error;
  fs::create_directories(options.out, error);
  if (error) return Status::Error(options.out.string() + ": cannot create (" + error.message() + ")");
  return Status::Ok();
}

Status WriteRunConfig(const TrainOptions& options, const std::string& config) {
  nlohmann::json full = nlohmann::json::parse(config);
  full["carrot_version"] = kVersion;
  full["demos_path"] = options.demos.string();
  full["checkpoint_every"] = options.checkpoint_every;
  full["threads"] = options.threads;
  if (options.algo != "ppo") {
    full["asynchronous"] = options.asynchronous;
    if (options.asynchronous) full["max_policy_lag"] = options.max_policy_lag;
  }
  return WriteFileAtomically(options.out / "config.json", full.dump(2));
}

void OutcomeWindow::Add(bool succeeded, double episode_reward) {
  success.push_back(succeeded ? 1 : 0);
  reward.push_back(episode_reward);
  if (static_cast<int>(success.size()) > kWindow) success.pop_front();
  if (static_cast<int>(reward.size()) > kWindow) reward.pop_front();
}

double OutcomeWindow::SuccessRate() const {
  double sum = 0.0;
  for (int s : success) sum += s;
  return success.empty() ? 0.0 : sum / success.size();
}

double OutcomeWindow::MeanReward() const {
  double sum = 0.0;
  for (double r : reward) sum += r;
  return reward.empty() ? 0.0 : sum / reward.size();
}

namespace {

// The outcome window in a checkpoint (keys recent_success, recent_reward).
void WriteWindow(torch::serialize::OutputArchive& archive, const OutcomeWindow& window) {
  const std::vector<int64_t> success(window.success.begin(), window.success.end());
  const std::vector<double> reward(window.reward.begin(), window.reward.end());
  archive.write("recent_success", torch::tensor(success, torch::kInt64));
  archive.write("recent_reward", torch::tensor(reward, torch::kFloat64));
}

void ReadWindow(torch::serialize::InputArchive& archive, OutcomeWindow* window) {
  torch::Tensor success, reward;
  archive.read("recent_success", success);
  archive.read("recent_reward", reward);
  *window = OutcomeWindow{};
  for (int64_t i = 0; i < success.numel(); ++i) window->Add(success[i].item<int64_t>() != 0, reward[i].item<double>());
}

}  // namespace

Status SaveRunCheckpoint(const std::filesystem::path& path, const CheckpointKind& kind, const std::string& config,
                         const RunCounters& counters, const DeterministicRng& rng,
                         const std::function<void(torch::serialize::OutputArchive&)>& write_rest) {
  const std::filesystem::path temporary = TemporarySibling(path);
  try {
    torch::serialize::OutputArchive archive;
    archive.write("format", c10::IValue(std::string(kind.format)));
    archive.write("format_version", c10::IValue(kind.version));
    archive.write("config", c10::IValue(config));
    archive.write("episode", c10::IValue(counters.episode));
    archive.write("env_steps", c10::IValue(counters.env_steps));
    archive.write("updates", c10::IValue(counters.updates));
    archive.write("rng", c10::IValue(rng.SaveState()));
    WriteWindow(archive, counters.window);
    write_rest(archive);
    archive.save_to(temporary.string());
  } catch (const std::exception& e) {
    std::error_code error;
    std::filesystem::remove(temporary, error);
    return Status::Error(path.string() + ": cannot write the checkpoint (" + std::string(e.what()).substr(0, 200) + ")");
  }
  return CommitTemporary(temporary, path);
}

Status LoadRunCheckpoint(const std::filesystem::path& path, const CheckpointKind& kind, const std::string& config,
                         RunCounters* counters, DeterministicRng* rng,
                         const std::function<Status(torch::serialize::InputArchive&)>& read_rest) {
  const std::string name = path.string();
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(name);
    c10::IValue format, version, saved_config, value;
    if (!archive.try_read("format", format) || !format.isString() || format.toStringRef() != kind.format) {
      return Status::Error(name + ": not a " + kind.description);
    }
    if (!archive.try_read("format_version", version) || version.toInt() != kind.version) {
      return Status::Error(name + ": unsupported checkpoint version");
    }
    archive.read("config", saved_config);
    const std::string difference = FirstDifference(saved_config.toStringRef(), config);
    if (!difference.empty()) {
      return Status::Error(name + ": checkpoint does not match this run's settings: " + difference);
    }
    archive.read("episode", value);
    counters->episode = value.toInt();
    archive.read("env_steps", value);
    counters->env_steps = value.toInt();
    archive.read("updates", value);
    counters->updates = value.toInt();
    archive.read("rng", value);
    if (!rng->LoadState(value.toStringRef())) return Status::Error(name + ": corrupt RNG state");
    ReadWindow(archive, &counters->window);
    return read_rest(archive);
  } catch (const std::exception& e) {
    const std::string what = e.what();
    return Status::Error(name + ": corrupt or unreadable checkpoint (" + what.substr(0, what.find('\n')) + ")");
  }
}

}  // namespace carrot::train
