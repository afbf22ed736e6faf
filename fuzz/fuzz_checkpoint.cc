// Training checkpoints (train/run_common.h): LoadRunCheckpoint, with the SAC trainers' part
// (the replay buffer, ReadReplayBuffer, and a tiny SAC learner, SacLearner::Load) on arbitrary
// bytes with the zip CRCs made right. What it accepts must hold what a run can save: counters
// >= 0, at most kWindow outcomes, finite numbers, flags 0 or 1, scenario indices inside the
// list, and the networks' weights of the shapes the learner built and finite (each read through
// whole, so one reaching past its stored data is an out-of-bounds read).
//
// CARROT_FUZZ_WRITE_SEEDS=DIR writes a valid checkpoint (three transitions, a tiny learner after
// one update) to DIR/checkpoint.pt and exits.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include <c10/util/Logging.h>

#include "carrot/learn/replay.h"
#include "carrot/learn/sac.h"
#include "carrot/train/run_common.h"
#include "fuzz_input.h"
#include "zip_crc.h"

namespace {

// The run settings the seed was saved with (a checkpoint of other settings is refused early).
constexpr const char* kConfig = R"({"algo":"sac-demo","seed":1})";
constexpr int kCapacity = 100;
constexpr int kScenarios = 50;  // the train suite's

// The learner of the seed, as small as a network can be: its checkpoint is still 91 KB (the
// three-transition one without a learner: 11 KB), most of it the archive's records of five
// networks and three optimisers.
std::unique_ptr<carrot::learn::SacLearner> TinyLearner() {
  carrot::learn::SacConfig config;
  config.network.channels = {1, 1, 1};
  config.network.encoder_hidden = 2;
  config.network.features = 2;
  config.network.hidden = {2, 2, 2};
  return std::move(carrot::learn::MakeSacLearner(config, 1).value());
}

carrot::Status WriteSeeds(const std::string& folder) {
  carrot::train::RunCounters counters;
  counters.episode = 3;
  counters.env_steps = 42;
  counters.updates = 10;
  counters.window.Add(true, 12.5);
  counters.window.Add(false, -3.0);
  carrot::learn::ReplayBuffer buffer(kCapacity);
  for (int i = 0; i < 3; ++i) {
    carrot::learn::OnlineTransition t;
    t.scenario = i;
    t.scalars.fill(0.1 * i);
    t.next_scalars.fill(0.2 * i);
    t.action = {0.5f, -0.25f};
    t.reward = 1.0f + i;
    t.terminal = i == 2;
    buffer.Add(t);
  }
  const auto learner = TinyLearner();
  carrot::learn::Batch batch;
  batch.grid = torch::zeros({2, 1, carrot::learn::kGridSide, carrot::learn::kGridSide});
  batch.next_grid = batch.grid.clone();
  batch.scalars = torch::full({2, carrot::kScalarCount}, 0.5f);
  batch.next_scalars = batch.scalars.clone();
  batch.action = torch::full({2, 2}, 0.25f);
  batch.reward = torch::ones({2, 1});
  batch.not_done = torch::ones({2, 1});
  learner->Update(batch);  // so that the optimisers hold moments
  const carrot::DeterministicRng rng(7);
  return carrot::train::SaveRunCheckpoint(folder + "/checkpoint.pt", carrot::train::kCheckpoint, kConfig, counters,
                                          rng, [&](torch::serialize::OutputArchive& archive) {
                                            carrot::train::WriteReplayBuffer(archive, buffer);
                                            torch::serialize::OutputArchive sac;
                                            learner->Save(sac);
                                            archive.write("sac", sac);
                                          });
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  torch::set_num_threads(1);
  // Every c10::Error captures and symbolises a C++ backtrace (dladdr per frame), and LibTorch
  // throws one for nearly every corrupt archive: that was two thirds of a run. The harness keeps
  // the messages and drops the backtraces, which carrot's loaders cut off (they keep the first line).
  c10::SetStackTraceFetcher([] { return std::string(); });
  carrot::fuzz::WriteSeedsIfAsked(WriteSeeds);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using carrot::fuzz::Accepted;
  static carrot::fuzz::InputFile input("checkpoint.pt");
  std::string bytes(reinterpret_cast<const char*>(data), size);
  carrot::fuzz::FixZipCrcs(&bytes);
  const std::string& path = input.Write(bytes);
  carrot::train::RunCounters counters;
  carrot::DeterministicRng rng(1);
  carrot::learn::ReplayBuffer buffer(kCapacity);
  std::unique_ptr<carrot::learn::SacLearner> learner;  // built only for an input with one
  const carrot::Status loaded = carrot::train::LoadRunCheckpoint(
      path, carrot::train::kCheckpoint, kConfig, &counters, &rng, [&](torch::serialize::InputArchive& archive) {
        if (carrot::Status replay = carrot::train::ReadReplayBuffer(archive, path, kScenarios, &buffer); !replay.ok())
          return replay;
        // The older seed has no learner: its mutants reach the rest faster.
        torch::serialize::InputArchive sac;
        if (archive.try_read("sac", sac)) {
          learner = TinyLearner();
          learner->Load(sac);
        }
        return carrot::Status::Ok();
      });
  if (!loaded.ok()) {
    if (loaded.message().find(path) == std::string::npos) Accepted("error without the file name");
    return 0;
  }
  if (counters.episode < 0 || counters.env_steps < 0 || counters.updates < 0) Accepted("negative counter");
  if (counters.window.success.size() > carrot::train::kWindow) Accepted("outcome window longer than kWindow");
  for (double reward : counters.window.reward)
    if (!std::isfinite(reward)) Accepted("non-finite episode reward in the window");
  if (buffer.added() < buffer.size()) Accepted("replay buffer that added fewer than it holds");
  for (int i = 0; i < buffer.size(); ++i) {
    const carrot::learn::OnlineTransition& t = buffer.at(i);
    if (t.scenario < 0 || t.scenario >= kScenarios) Accepted("scenario index outside the scenarios");
    if (t.terminal > 1) Accepted("terminal flag other than 0 or 1");
    if (!std::isfinite(t.reward) || !std::isfinite(t.action[0]) || !std::isfinite(t.action[1]))
      Accepted("non-finite reward or action");
    for (size_t k = 0; k < t.scalars.size(); ++k)
      if (!std::isfinite(t.scalars[k]) || !std::isfinite(t.next_scalars[k])) Accepted("non-finite scalar");
  }
  // The weights of the actor and the first critic, read through whole (isfinite touches every
  // element); the other networks and the optimisers' moments load through the same code.
  if (!learner) return 0;
  static const auto fresh = TinyLearner();  // the shapes as built, the same for every input
  const auto check = [](const torch::nn::Module& loaded_module, const torch::nn::Module& built) {
    const auto built_parameters = built.named_parameters();
    for (const auto& parameter : loaded_module.named_parameters()) {
      const torch::Tensor& value = parameter.value();
      if (value.sizes() != built_parameters[parameter.key()].sizes()) Accepted("weight of another shape");
      if (!torch::isfinite(value).all().item<bool>()) Accepted("non-finite weight");
    }
  };
  check(*learner->actor(), *fresh->actor());
  check(*learner->q1(), *fresh->q1());
  return 0;
}
