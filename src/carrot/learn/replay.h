#pragma once
// Replay memory for SAC (SPEC 10): the online buffer (ring, capacity 100 000) and the
// demonstration set, and the batch that mixes a fraction rho of demonstrations.
//
// Online transitions do not store their occupancy grids: a grid is a pure function of the
// scenario and the CoM pose (both stored), so it is rendered (about 8 us) the first time the
// transition is drawn and then kept as 512 bytes of bits beside it. The checkpoint holds only
// the transitions (about 200 bytes each), and a resumed run renders the grids again on demand,
// bit for bit the same. Demonstrations keep the grids of their file.
#include <torch/torch.h>

#include <array>
#include <cstdint>
#include <vector>

#include "carrot/data/demonstrations.h"
#include "carrot/learn/networks.h"
#include "carrot/perception/occupancy_grid.h"
#include "carrot/world/generator.h"
#include "carrot/world/scenario.h"

namespace carrot::learn {

struct OnlineTransition {
  int32_t scenario = 0;                     // index into the trainer's scenario list
  std::array<double, kScalarCount> scalars{};
  std::array<double, kScalarCount> next_scalars{};
  std::array<float, 2> action{};            // normalised to [-1, 1]^2
  float reward = 0.0f;
  uint8_t terminal = 0;                     // success, collision or fall (time-outs bootstrap)
};

class ReplayBuffer {
 public:
  explicit ReplayBuffer(int capacity) : capacity_(capacity) { data_.reserve(capacity); }
  void Add(const OnlineTransition& t);
  int size() const { return static_cast<int>(data_.size()); }
  int capacity() const { return capacity_; }
  const OnlineTransition& at(int i) const { return data_[i]; }
  // Insertion order is kept for checkpoints: Restore(Entries()) rebuilds the same buffer.
  std::vector<OnlineTransition> Entries() const;
  void Restore(const std::vector<OnlineTransition>& entries, int64_t added);
  int64_t added() const { return added_; }
  // The network-input grids (0/1 floats, 64 x 64 each) of transition i, rendered from
  // `scenarios` the first time and from the kept bits after. Not thread-safe: callers that add
  // and draw from two threads already hold one lock around both.
  void WriteGrids(int i, const std::vector<Scenario>& scenarios, float* grid, float* next_grid) const;

 private:
  using PackedGrid = std::array<uint8_t, OccupancyGrid::kSize / 8>;  // core/base64.h's PackBits layout
  int capacity_;
  std::vector<OnlineTransition> data_;
  mutable std::vector<PackedGrid> grids_, next_grids_;  // parallel to data_, valid where rendered_
  mutable std::vector<uint8_t> rendered_;
  int next_ = 0;
  int64_t added_ = 0;
};

struct Batch {
  torch::Tensor grid, scalars, action, reward, next_grid, next_scalars, not_done;
  int demonstrations = 0;  // rows drawn from the demonstration set
};

// Rows drawn from the demonstrations: round(rho * batch), all of them while the online buffer
// holds fewer transitions than the rest of the batch needs.
int DemonstrationRows(double rho, int batch, int online_size, int demo_size);

// Draws a batch (indices from `rng`): demonstration rows first, then online rows.
Batch SampleBatch(const ReplayBuffer& online, const DemoDataset* demos, double rho, int batch,
                  const std::vector<Scenario>& scenarios, DeterministicRng& rng);

// Network inputs for one observation: grid [1, 1, 64, 64], normalised scalars [1, 11].
torch::Tensor GridTensor(const OccupancyGrid& grid);
torch::Tensor ScalarTensor(const std::array<double, kScalarCount>& scalars);

}  // namespace carrot::learn
