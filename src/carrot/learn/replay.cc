#include "carrot/learn/replay.h"

#include <algorithm>
#include <cmath>

#include "carrot/core/base64.h"
#include "carrot/perception/occupancy_grid.h"

namespace carrot::learn {

void ReplayBuffer::Add(const OnlineTransition& t) {
  if (static_cast<int>(data_.size()) < capacity_) {
    data_.push_back(t);
    grids_.emplace_back();
    next_grids_.emplace_back();
    rendered_.push_back(0);
  } else {
    data_[next_] = t;
    rendered_[next_] = 0;
  }
  next_ = (next_ + 1) % capacity_;
  ++added_;
}

std::vector<OnlineTransition> ReplayBuffer::Entries() const {
  if (static_cast<int>(data_.size()) < capacity_) return data_;
  std::vector<OnlineTransition> ordered(data_.begin() + next_, data_.end());
  ordered.insert(ordered.end(), data_.begin(), data_.begin() + next_);
  return ordered;
}

void ReplayBuffer::Restore(const std::vector<OnlineTransition>& entries, int64_t added) {
  data_.clear();
  grids_.clear();
  next_grids_.clear();
  rendered_.clear();
  next_ = 0;
  for (const auto& e : entries) Add(e);
  added_ = added;
}

int DemonstrationRows(double rho, int batch, int online_size, int demo_size) {
  if (demo_size <= 0) return 0;
  const int wanted = static_cast<int>(std::lround(std::clamp(rho, 0.0, 1.0) * batch));
  if (online_size < batch - wanted) return batch;  // not enough online data yet
  return wanted;
}

namespace {

// One network-input row: 0/1 cells as floats, scalars normalised (sim/navigation_env.h).
void WriteCells(const uint8_t* cells, float* out) { std::copy(cells, cells + OccupancyGrid::kSize, out); }

void WriteScalars(const std::array<double, kScalarCount>& scalars, float* out) {
  const auto n = NormalisedScalars(scalars);
  std::copy(n.begin(), n.end(), out);
}

}  // namespace

void ReplayBuffer::WriteGrids(int i, const std::vector<Scenario>& scenarios, float* grid, float* next_grid) const {
  if (!rendered_[i]) {
    const OnlineTransition& t = data_[i];
    const Scenario& scenario = scenarios[t.scenario];
    const OccupancyGridParams params;
    LocalMap map;
    auto pack = [&](const std::array<double, kScalarCount>& s, PackedGrid* out) {
      ComputeLocalMap(scenario.obstacles, {s[kPositionX], s[kPositionY]}, s[kHeading], params, &map);
      const std::vector<uint8_t> bytes = PackBits(map.grid.cells().data(), OccupancyGrid::kSize);
      std::copy(bytes.begin(), bytes.end(), out->begin());
    };
    pack(t.scalars, &grids_[i]);
    pack(t.next_scalars, &next_grids_[i]);
    rendered_[i] = 1;
  }
  auto unpack = [](const PackedGrid& bytes, float* out) {
    for (int c = 0; c < OccupancyGrid::kSize; ++c) out[c] = static_cast<float>((bytes[c / 8] >> (c % 8)) & 1u);
  };
  unpack(grids_[i], grid);
  unpack(next_grids_[i], next_grid);
}

torch::Tensor GridTensor(const OccupancyGrid& grid) {
  torch::Tensor t = torch::empty({1, 1, kGridSide, kGridSide});
  WriteCells(grid.cells().data(), t.data_ptr<float>());
  return t;
}

torch::Tensor ScalarTensor(const std::array<double, kScalarCount>& scalars) {
  torch::Tensor t = torch::empty({1, static_cast<int64_t>(kScalarCount)});
  WriteScalars(scalars, t.data_ptr<float>());
  return t;
}

Batch SampleBatch(const ReplayBuffer& online, const DemoDataset* demos, double rho, int batch,
                  const std::vector<Scenario>& scenarios, DeterministicRng& rng) {
  const int demo_size = demos ? demos->size() : 0;
  const int from_demos = DemonstrationRows(rho, batch, online.size(), demo_size);
  Batch b;
  b.demonstrations = from_demos;
  b.grid = torch::empty({batch, 1, kGridSide, kGridSide});
  b.next_grid = torch::empty({batch, 1, kGridSide, kGridSide});
  b.scalars = torch::empty({batch, static_cast<int64_t>(kScalarCount)});
  b.next_scalars = torch::empty({batch, static_cast<int64_t>(kScalarCount)});
  b.action = torch::empty({batch, 2});
  b.reward = torch::empty({batch, 1});
  b.not_done = torch::empty({batch, 1});
  float* grid = b.grid.data_ptr<float>();
  float* next_grid = b.next_grid.data_ptr<float>();
  float* scalars = b.scalars.data_ptr<float>();
  float* next_scalars = b.next_scalars.data_ptr<float>();
  float* action = b.action.data_ptr<float>();
  float* reward = b.reward.data_ptr<float>();
  float* not_done = b.not_done.data_ptr<float>();
  const RewardParams bounds;
  constexpr int kCells = OccupancyGrid::kSize;
  for (int row = 0; row < batch; ++row) {
    if (row < from_demos) {
      const int i = rng.UniformInt(0, demo_size - 1);
      WriteCells(demos->grids.data() + static_cast<std::size_t>(i) * kCells, grid + row * kCells);
      WriteCells(demos->next_grids.data() + static_cast<std::size_t>(i) * kCells, next_grid + row * kCells);
      std::array<double, kScalarCount> s{}, n{};
      for (int k = 0; k < kScalarCount; ++k) {
        s[k] = demos->scalars[i * kScalarCount + k];
        n[k] = demos->next_scalars[i * kScalarCount + k];
      }
      WriteScalars(s, scalars + row * kScalarCount);
      WriteScalars(n, next_scalars + row * kScalarCount);
      SubgoalAction a{demos->actions[2 * i], demos->actions[2 * i + 1]};
      const Eigen::Vector2d normalised = NormaliseAction(a, bounds);
      action[2 * row] = static_cast<float>(std::clamp(normalised.x(), -1.0, 1.0));
      action[2 * row + 1] = static_cast<float>(std::clamp(normalised.y(), -1.0, 1.0));
      reward[row] = demos->rewards[i];
      not_done[row] = demos->terminals[i] ? 0.0f : 1.0f;
    } else {
      const int i = rng.UniformInt(0, online.size() - 1);
      const OnlineTransition& t = online.at(i);
      online.WriteGrids(i, scenarios, grid + row * kCells, next_grid + row * kCells);
      WriteScalars(t.scalars, scalars + row * kScalarCount);
      WriteScalars(t.next_scalars, next_scalars + row * kScalarCount);
      action[2 * row] = t.action[0];
      action[2 * row + 1] = t.action[1];
      reward[row] = t.reward;
      not_done[row] = t.terminal ? 0.0f : 1.0f;
    }
  }
  return b;
}

}  // namespace carrot::learn
