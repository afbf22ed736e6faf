#include "carrot/train/run_common.h"

#include <torch/torch.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "carrot/core/atomic_file.h"
#include "carrot/core/version.h"
#include "carrot/learn/replay.h"
#include "carrot/learn/stored_tensors.h"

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
  full["reward"] = RewardVariantName(options.reward.variant);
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

// A saved tensor as `dtype`, contiguous (a stored view may have any strides), `numel` long.
torch::Tensor Column(const torch::Tensor& tensor, torch::ScalarType dtype, int64_t numel, const std::string& key) {
  if (tensor.scalar_type() != dtype || tensor.numel() != numel)
    throw std::runtime_error("'" + key + "' has the wrong type or length");
  if (!learn::FitsItsStorage(tensor)) throw std::runtime_error("'" + key + "' does not fit in its stored data");
  return tensor.contiguous();
}

bool AllFinite(const torch::Tensor& tensor) { return torch::isfinite(tensor).all().item<bool>(); }

Status ReadWindow(torch::serialize::InputArchive& archive, const std::string& name, OutcomeWindow* window) {
  torch::Tensor success, reward;
  archive.read("recent_success", success);
  archive.read("recent_reward", reward);
  const int64_t n = success.numel();
  if (n > kWindow) return Status::Error(name + ": 'recent_success' holds more than " + std::to_string(kWindow) + " episodes");
  success = Column(success, torch::kInt64, n, "recent_success");
  reward = Column(reward, torch::kFloat64, n, "recent_reward");
  if (!AllFinite(reward)) return Status::Error(name + ": 'recent_reward' holds a non-finite number");
  *window = OutcomeWindow{};
  for (int64_t i = 0; i < n; ++i) window->Add(success.data_ptr<int64_t>()[i] != 0, reward.data_ptr<double>()[i]);
  return Status::Ok();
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
    const std::pair<const char*, int64_t*> fields[] = {
        {"episode", &counters->episode}, {"env_steps", &counters->env_steps}, {"updates", &counters->updates}};
    for (const auto& [key, counter] : fields) {
      archive.read(key, value);
      *counter = value.toInt();
      if (*counter < 0) return Status::Error(name + ": checkpoint counter '" + key + "' is negative");
    }
    archive.read("rng", value);
    if (!rng->LoadState(value.toStringRef())) return Status::Error(name + ": corrupt RNG state");
    if (Status window = ReadWindow(archive, name, &counters->window); !window.ok()) return window;
    return read_rest(archive);
  } catch (const std::exception& e) {
    const std::string what = e.what();
    return Status::Error(name + ": corrupt or unreadable checkpoint (" + what.substr(0, what.find('\n')) + ")");
  }
}

void WriteReplayBuffer(torch::serialize::OutputArchive& archive, const learn::ReplayBuffer& buffer) {
  const auto entries = buffer.Entries();
  const int64_t n = static_cast<int64_t>(entries.size());
  torch::Tensor scenario = torch::empty({n}, torch::kInt32), terminal = torch::empty({n}, torch::kUInt8);
  torch::Tensor scalars = torch::empty({n, kScalarCount}, torch::kFloat64);
  torch::Tensor next = torch::empty({n, kScalarCount}, torch::kFloat64);
  torch::Tensor action = torch::empty({n, 2}, torch::kFloat32), reward_t = torch::empty({n}, torch::kFloat32);
  for (int64_t i = 0; i < n; ++i) {
    const auto& e = entries[i];
    scenario[i] = e.scenario;
    terminal[i] = e.terminal;
    std::copy(e.scalars.begin(), e.scalars.end(), scalars.data_ptr<double>() + i * kScalarCount);
    std::copy(e.next_scalars.begin(), e.next_scalars.end(), next.data_ptr<double>() + i * kScalarCount);
    action.data_ptr<float>()[2 * i] = e.action[0];
    action.data_ptr<float>()[2 * i + 1] = e.action[1];
    reward_t.data_ptr<float>()[i] = e.reward;
  }
  archive.write("buffer_added", c10::IValue(buffer.added()));
  archive.write("buffer_scenario", scenario);
  archive.write("buffer_terminal", terminal);
  archive.write("buffer_scalars", scalars);
  archive.write("buffer_next_scalars", next);
  archive.write("buffer_action", action);
  archive.write("buffer_reward", reward_t);
}

Status ReadReplayBuffer(torch::serialize::InputArchive& archive, const std::string& name, int scenarios,
                        learn::ReplayBuffer* buffer) {
  c10::IValue value;
  torch::Tensor scenario, terminal, scalars, next, action, reward_t;
  archive.read("buffer_added", value);
  const int64_t added = value.toInt();
  archive.read("buffer_scenario", scenario);
  archive.read("buffer_terminal", terminal);
  archive.read("buffer_scalars", scalars);
  archive.read("buffer_next_scalars", next);
  archive.read("buffer_action", action);
  archive.read("buffer_reward", reward_t);
  const int64_t n = scenario.numel();
  // Checkpoints written before observation version 3 hold 14 scalars per row, those before
  // version 4 hold 17; they resume with the newer columns zero, which the networks of those runs
  // never read.
  int64_t width = kScalarCount;
  for (int64_t older : {kScalarCountV2, kScalarCountV3})
    if (n > 0 && scalars.numel() == n * older) width = older;
  if (terminal.numel() != n || scalars.numel() != n * width || next.numel() != n * width ||
      action.numel() != 2 * n || reward_t.numel() != n || added < n) {
    return Status::Error(name + ": corrupt replay buffer (inconsistent lengths)");
  }
  scenario = Column(scenario, torch::kInt32, n, "buffer_scenario");
  terminal = Column(terminal, torch::kUInt8, n, "buffer_terminal");
  scalars = Column(scalars, torch::kFloat64, n * width, "buffer_scalars");
  next = Column(next, torch::kFloat64, n * width, "buffer_next_scalars");
  action = Column(action, torch::kFloat32, 2 * n, "buffer_action");
  reward_t = Column(reward_t, torch::kFloat32, n, "buffer_reward");
  if (n > 0 && (scenario.min().item<int32_t>() < 0 || scenario.max().item<int32_t>() >= scenarios))
    return Status::Error(name + ": replay buffer scenario index outside the " + std::to_string(scenarios) + " scenarios");
  if (n > 0 && terminal.max().item<uint8_t>() > 1) return Status::Error(name + ": replay buffer terminal flag is not 0 or 1");
  if (!AllFinite(scalars) || !AllFinite(next) || !AllFinite(action) || !AllFinite(reward_t))
    return Status::Error(name + ": replay buffer holds a non-finite number");
  std::vector<learn::OnlineTransition> entries(static_cast<std::size_t>(n));
  for (int64_t i = 0; i < n; ++i) {
    auto& e = entries[i];
    e.scenario = scenario.data_ptr<int32_t>()[i];
    e.terminal = terminal.data_ptr<uint8_t>()[i];
    std::copy_n(scalars.data_ptr<double>() + i * width, width, e.scalars.begin());
    std::copy_n(next.data_ptr<double>() + i * width, width, e.next_scalars.begin());
    e.action = {action.data_ptr<float>()[2 * i], action.data_ptr<float>()[2 * i + 1]};
    e.reward = reward_t.data_ptr<float>()[i];
  }
  buffer->Restore(entries, added);
  return Status::Ok();
}

}  // namespace carrot::train
