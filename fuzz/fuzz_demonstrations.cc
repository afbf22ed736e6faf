// Demonstration datasets (data/demonstrations.h): ReadDemonstrations on arbitrary bytes. What it
// accepts must pass DemoDataset::Validate and hold what a collection can write: finite numbers,
// grid cells and flags 0 or 1, episode and step indices >= 0.
#include <cmath>
#include <cstdint>
#include <string>

#include <hdf5.h>

#include "carrot/data/demonstrations.h"
#include "fuzz_input.h"

namespace {

template <typename T>
bool AllFinite(const std::vector<T>& values) {
  for (T v : values)
    if (!std::isfinite(v)) return false;
  return true;
}

template <typename T>
bool AllIn(const std::vector<T>& values, T low, T high) {
  for (T v : values)
    if (v < low || v > high) return false;
  return true;
}

}  // namespace

// HDF5 allocates its metadata cache (several hundred KB, zeroed) on every file open and, past
// its default free-list limits, hands it back to the allocator on close; under ASan each such
// block is a fresh mapping, and its page faults were most of a run's time. Keeping freed blocks
// on HDF5's free lists (no limit) reuses them: a speed change of the harness only.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  H5set_free_list_limits(-1, -1, -1, -1, -1, -1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using carrot::fuzz::Accepted;
  static carrot::fuzz::InputFile input("demos.h5");
  const auto read = carrot::ReadDemonstrations(input.Write(data, size));
  if (!read.ok()) {
    if (read.status().message().find(input.path()) == std::string::npos) Accepted("error without the file name");
    return 0;
  }
  const carrot::DemoDataset& d = read.value();
  if (!d.Validate().ok()) Accepted("dataset failing Validate");
  if (!AllFinite(d.scalars) || !AllFinite(d.next_scalars) || !AllFinite(d.actions) || !AllFinite(d.rewards))
    Accepted("dataset with a non-finite number");
  if (!AllIn<uint8_t>(d.grids, 0, 1) || !AllIn<uint8_t>(d.next_grids, 0, 1)) Accepted("grid cell other than 0 or 1");
  if (!AllIn<uint8_t>(d.terminals, 0, 1) || !AllIn<uint8_t>(d.timeouts, 0, 1)) Accepted("flag other than 0 or 1");
  if (!AllIn<int32_t>(d.episode, 0, INT32_MAX) || !AllIn<int32_t>(d.step, 0, INT32_MAX))
    Accepted("negative episode or step index");
  return 0;
}
