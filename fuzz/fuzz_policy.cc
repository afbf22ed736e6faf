// Policy files (learn/policy.h): Policy::Load on arbitrary bytes, with the zip CRCs made right
// so that mutations reach the pickled records. A policy it accepts must act: a finite action
// for an empty observation, deterministic and sampled.
//
// CARROT_FUZZ_WRITE_SEEDS=DIR writes a valid policy with a tiny network to DIR/tiny.pt (a seed
// small enough for the mutations to matter) and exits.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include <c10/util/Logging.h>

#include "carrot/learn/networks.h"
#include "carrot/learn/policy.h"
#include "carrot/learn/sac.h"
#include "fuzz_input.h"
#include "zip_crc.h"

namespace {

carrot::Status WriteSeeds(const std::string& folder) {
  carrot::learn::NetworkConfig tiny;
  tiny.channels = {1, 1, 1};
  tiny.encoder_hidden = 2;
  tiny.features = 2;
  tiny.hidden = {2, 2, 2};
  carrot::learn::Actor actor(tiny);
  return carrot::learn::WritePolicyFile(folder + "/tiny.pt", actor, tiny, R"({"algorithm":"fuzz-seed"})");
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  carrot::learn::SetTorchThreads(1);
  // Every c10::Error captures and symbolises a C++ backtrace (dladdr per frame), and LibTorch
  // throws one for nearly every corrupt archive: that was two thirds of a run. The harness keeps
  // the messages and drops the backtraces, which carrot's loaders cut off (they keep the first line).
  c10::SetStackTraceFetcher([] { return std::string(); });
  carrot::fuzz::WriteSeedsIfAsked(WriteSeeds);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using carrot::fuzz::Accepted;
  static carrot::fuzz::InputFile input("policy.pt");
  std::string bytes(reinterpret_cast<const char*>(data), size);
  carrot::fuzz::FixZipCrcs(&bytes);
  const auto policy = carrot::learn::Policy::Load(input.Write(bytes));
  if (!policy.ok()) {
    if (policy.status().message().find(input.path()) == std::string::npos) Accepted("error without the file name");
    return 0;
  }
  carrot::learn::Policy& loaded = *policy.value();
  const carrot::Observation empty;
  loaded.Seed(1);
  for (bool stochastic : {false, true}) {
    const carrot::SubgoalAction action = loaded.Act(empty, stochastic);
    if (!std::isfinite(action.distance) || !std::isfinite(action.direction)) Accepted("policy with a non-finite action");
  }
  return 0;
}
