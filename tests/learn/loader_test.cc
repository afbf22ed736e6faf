// Policy files and training checkpoints that no training writes: each is refused with one line
// naming the file and the field. These came out of writing the fuzz harnesses
// (fuzz/fuzz_policy.cc, fuzz/fuzz_checkpoint.cc, docs/fuzzing.md).
#include <gtest/gtest.h>
#include <torch/script.h>
#include <torch/torch.h>

#include <filesystem>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "carrot/learn/networks.h"
#include "carrot/learn/policy.h"
#include "carrot/learn/ppo.h"
#include "carrot/learn/replay.h"
#include "carrot/learn/sac.h"
#include "carrot/learn/stored_tensors.h"
#include "carrot/train/run_common.h"

namespace carrot {
namespace {

namespace fs = std::filesystem;

#define EXPECT_CONTAINS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << "\"" << (part) << "\" not in: " << (text)

fs::path TempFile(const std::string& name) {
  const fs::path folder = fs::path(testing::TempDir()) / "loader_test";
  fs::create_directories(folder);
  return folder / name;
}

learn::NetworkConfig Tiny() {
  learn::NetworkConfig tiny;
  tiny.channels = {1, 1, 1};
  tiny.encoder_hidden = 2;
  tiny.features = 2;
  tiny.hidden = {2, 2, 2};
  return tiny;
}

// A policy file as WritePolicyFile writes it, but with `network` as its network description.
fs::path PolicyWithNetwork(const std::string& name, const std::string& network) {
  learn::Actor actor(Tiny());
  torch::serialize::OutputArchive archive, weights;
  archive.write("format", c10::IValue(std::string(learn::kPolicyFormat)));
  archive.write("format_version", c10::IValue(static_cast<int64_t>(learn::kPolicyFormatVersion)));
  archive.write("network", c10::IValue(network));
  actor->save(weights);
  archive.write("actor", weights);
  const fs::path path = TempFile(name);
  archive.save_to(path.string());
  return path;
}

std::string LoadError(const fs::path& path) {
  const auto policy = learn::Policy::Load(path);
  EXPECT_FALSE(policy.ok()) << path;
  return policy.ok() ? std::string() : policy.status().message();
}

TEST(PolicyFile, AbsurdNetworkSizesAreRefusedBeforeTheActorIsBuilt) {
  nlohmann::json network = nlohmann::json::parse(Tiny().ToJson());
  EXPECT_TRUE(learn::Policy::Load(PolicyWithNetwork("tiny.pt", network.dump())).ok());

  // 100000 channels would build a first layer of 100000 * 64 weights per channel of the next.
  nlohmann::json wide = network;
  wide["channels"] = {1, 1, 100000};
  const fs::path wide_file = PolicyWithNetwork("wide.pt", wide.dump());
  const std::string wide_error = LoadError(wide_file);
  EXPECT_CONTAINS(wide_error, wide_file.string());
  EXPECT_CONTAINS(wide_error, "network 'channels' must be an integer in [1, 64]");

  // A float where an int belongs was converted with undefined behaviour.
  nlohmann::json stride = network;
  stride["first_stride"] = 1e30;
  EXPECT_CONTAINS(LoadError(PolicyWithNetwork("stride.pt", stride.dump())),
                  "network 'first_stride' must be an integer in [1, 8]");

  nlohmann::json spread = network;
  spread["log_std_min"] = 3.0;
  spread["log_std_max"] = -3.0;
  EXPECT_CONTAINS(LoadError(PolicyWithNetwork("spread.pt", spread.dump())), "'log_std_min' must be below 'log_std_max'");
  EXPECT_CONTAINS(LoadError(PolicyWithNetwork("array.pt", "[1, 2]")), "network description is not a JSON object");
}

TEST(PolicyFile, NonFiniteWeightsAreRefused) {
  learn::Actor actor(Tiny());
  {
    torch::NoGradGuard no_grad;
    actor->parameters().front().fill_(std::numeric_limits<float>::quiet_NaN());
  }
  const fs::path path = TempFile("nan.pt");
  ASSERT_TRUE(learn::WritePolicyFile(path, actor, Tiny(), "{}").ok());
  const std::string error = LoadError(path);
  EXPECT_CONTAINS(error, path.string());
  EXPECT_CONTAINS(error, "holds a non-finite number or one beyond 1e4");
}

// Fuzz findings (fuzz/fuzz_policy.cc): weights of 1e30 loaded and the policy acted +-inf; a
// stored weight of another shape than the description's loaded, and the first Act threw
// c10::Error out of the planner.
TEST(PolicyFile, WeightsOfAnotherShapeOrAbsurdSizeAreRefused) {
  auto written = [](const std::string& name, const std::function<void(learn::Actor&)>& edit) {
    learn::Actor actor(Tiny());
    {
      torch::NoGradGuard no_grad;
      edit(actor);
    }
    const fs::path path = TempFile(name);
    EXPECT_TRUE(learn::WritePolicyFile(path, actor, Tiny(), "{}").ok());
    return path;
  };
  EXPECT_CONTAINS(LoadError(written("huge.pt", [](learn::Actor& a) { a->parameters().back().fill_(1e30f); })),
                  "holds a non-finite number or one beyond 1e4");
  const fs::path reshaped = written("shape.pt", [](learn::Actor& a) {
    a->named_parameters()["head.fc1.weight"].set_(torch::zeros({2, 130}));
  });
  EXPECT_CONTAINS(LoadError(reshaped), "policy parameter 'head.fc1.weight' does not have the type and shape");
}

// Fuzz finding (2026-12-24): a policy file whose encoder.fc2.bias has the right shape but a stored
// offset past the end of its data loaded, and the first Act threw c10::Error from the Linear layer
// (LibTorch checks the storage's bounds only when it re-strides the bias) and ended the process.
TEST(PolicyFile, AWeightThatReachesPastItsStoredDataIsRefused) {
  const fs::path path = fs::path(CARROT_LEARN_TEST_DATA) / "policy-bias-past-its-storage.pt";
  const std::string error = LoadError(path);
  EXPECT_CONTAINS(error, path.string());
  EXPECT_CONTAINS(error, "policy parameter 'encoder.fc2.bias' does not fit in its stored data");
}

// Learner checkpoints (SacLearner::Load, PpoAgent::Load; stored_tensors.h): loading takes each
// network, optimiser moment and generator state as stored, so a corrupt one is refused by name
// before the flat buffers are built over it or an update runs on it.
std::unique_ptr<learn::SacLearner> TinyLearner(const std::string& update, uint64_t seed) {
  learn::SacConfig config;
  config.network = Tiny();
  config.update = update;
  auto made = learn::MakeSacLearner(config, seed);
  EXPECT_TRUE(made.ok()) << made.status().message();
  return std::move(made.value());
}

// n transitions of random scalars on an empty grid: enough for one update of every network.
learn::Batch RandomBatch(int64_t n) {
  torch::manual_seed(5);
  learn::Batch batch;
  batch.grid = torch::zeros({n, 1, learn::kGridSide, learn::kGridSide});
  batch.next_grid = batch.grid.clone();
  batch.scalars = torch::rand({n, kScalarCount});
  batch.next_scalars = torch::rand({n, kScalarCount});
  batch.action = torch::rand({n, 2}) * 2 - 1;
  batch.reward = torch::ones({n, 1});
  batch.not_done = torch::ones({n, 1});
  return batch;
}

// Saves `saved` (then applies `edit` to the archive, which may overwrite any key), loads the file
// into a fresh learner of the same update, and returns what Load threw ("" when it loaded).
std::string LearnerLoadError(const std::string& name, learn::SacLearner& saved, const std::string& update,
                             const std::function<void(torch::serialize::OutputArchive&)>& edit = {}) {
  torch::serialize::OutputArchive archive;
  saved.Save(archive);
  if (edit) edit(archive);
  const fs::path path = TempFile(name);
  archive.save_to(path.string());
  torch::serialize::InputArchive in;
  in.load_from(path.string());
  try {
    TinyLearner(update, 2)->Load(in);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(Checkpoint, LearnersOfEitherUpdateReloadAfterUpdates) {
  for (const std::string update : {"reference", "fast"}) {
    auto learner = TinyLearner(update, 1);
    learner->Update(RandomBatch(8));
    learner->Update(RandomBatch(8));
    EXPECT_EQ(LearnerLoadError("good-" + update + ".pt", *learner, update), "") << update;
  }
}

TEST(Checkpoint, CorruptLearnerNetworksAreRefusedByName) {
  for (const std::string update : {"reference", "fast"}) {
    auto nan = TinyLearner(update, 1);
    {
      torch::NoGradGuard no_grad;
      nan->q1()->named_parameters()["head.fc1.weight"].fill_(std::numeric_limits<float>::quiet_NaN());
    }
    EXPECT_CONTAINS(LearnerLoadError("nan.pt", *nan, update), "network 'q1' parameter 'head.fc1.weight' holds a non-finite number");

    auto reshaped = TinyLearner(update, 1);
    {
      torch::NoGradGuard no_grad;
      reshaped->actor()->named_parameters()["encoder.fc2.bias"].set_(torch::zeros({3}));
    }
    EXPECT_CONTAINS(LearnerLoadError("reshaped.pt", *reshaped, update),
                    "network 'actor' parameter 'encoder.fc2.bias' does not have the type and shape its network needs "
                    "(float32 [2])");

    // The fuzz finding of the policy loader (2026-12-24), made by hand: an offset past the data.
    auto outside = TinyLearner(update, 1);
    {
      torch::NoGradGuard no_grad;
      torch::Tensor bias = outside->actor()->named_parameters()["encoder.fc2.bias"];
      bias.set_(torch::zeros({2}));
      bias.unsafeGetTensorImpl()->set_storage_offset(1000);
    }
    EXPECT_CONTAINS(LearnerLoadError("outside.pt", *outside, update),
                    "network 'actor' parameter 'encoder.fc2.bias' does not fit in its stored data");
  }
}

// Applies `edit` to every parameter state that the saved optimiser `optimizer` holds in the
// learner file `path` (each state is a submodule of the archive, keyed by a tensor's address).
void EditAdamStates(const fs::path& path, const std::string& optimizer,
                    const std::function<void(torch::jit::Module&)>& edit) {
  torch::jit::Module file = torch::jit::load(path.string());
  for (torch::jit::Module state : file.attr(optimizer).toModule().attr("state").toModule().children()) edit(state);
  file.save(path.string());
}

// A learner file with `edit` applied to its actor optimiser's states, loaded into a fresh one.
std::string AdamLoadError(const std::string& name, learn::SacLearner& saved,
                          const std::function<void(torch::jit::Module&)>& edit) {
  torch::serialize::OutputArchive archive;
  saved.Save(archive);
  const fs::path path = TempFile(name);
  archive.save_to(path.string());
  EditAdamStates(path, "actor_optimizer", edit);
  torch::serialize::InputArchive in;
  in.load_from(path.string());
  try {
    TinyLearner("reference", 2)->Load(in);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(Checkpoint, CorruptOptimiserMomentsAlphaAndGeneratorStateAreRefused) {
  auto learner = TinyLearner("reference", 1);
  learner->Update(RandomBatch(8));
  const auto moment = [](const char* key, const std::function<torch::Tensor(const torch::Tensor&)>& make) {
    return [=](torch::jit::Module& state) { state.setattr(key, make(state.attr(key).toTensor())); };
  };
  EXPECT_EQ(AdamLoadError("adam-same.pt", *learner, moment("exp_avg", [](const torch::Tensor& t) { return t; })), "");
  EXPECT_CONTAINS(AdamLoadError("adam-inf.pt", *learner, moment("exp_avg", [](const torch::Tensor& t) {
                                  return torch::full_like(t, std::numeric_limits<float>::infinity());
                                })),
                  "'actor_optimizer' state of parameter 0 (first moment) holds a non-finite number");
  EXPECT_CONTAINS(AdamLoadError("adam-negative.pt", *learner,
                                moment("exp_avg_sq", [](const torch::Tensor& t) { return torch::full_like(t, -1.0f); })),
                  "'actor_optimizer' state of parameter 0 (second moment) holds a negative number");
  EXPECT_CONTAINS(AdamLoadError("adam-shape.pt", *learner, moment("exp_avg", [](const torch::Tensor&) {
                                  return torch::zeros({7});
                                })),
                  "'actor_optimizer' state of parameter 0 (first moment) does not have the type and shape");
  EXPECT_CONTAINS(AdamLoadError("adam-step.pt", *learner,
                                [](torch::jit::Module& state) { state.setattr("step", c10::IValue(int64_t{-3})); }),
                  "'actor_optimizer' state of parameter 0 has a negative step count");

  EXPECT_CONTAINS(LearnerLoadError("alpha.pt", *learner, "reference", [](torch::serialize::OutputArchive& a) {
                    a.write("log_alpha", torch::full({1}, std::numeric_limits<float>::quiet_NaN()));
                  }),
                  "'log_alpha' holds a non-finite number");
  EXPECT_CONTAINS(LearnerLoadError("generator.pt", *learner, "reference", [](torch::serialize::OutputArchive& a) {
                    a.write("generator_state", torch::zeros({4, 4}));
                  }),
                  "'generator_state' is not a generator state");
}

TEST(Checkpoint, CorruptPpoNetworksAndGeneratorStatesAreRefusedByName) {
  learn::PpoConfig config;
  config.network = Tiny();
  const auto error = [&](const std::string& name, const std::function<void(learn::PpoAgent&)>& edit_agent,
                         const std::function<void(torch::serialize::OutputArchive&)>& edit_archive) -> std::string {
    learn::PpoAgent saved(config, 1);
    {
      torch::NoGradGuard no_grad;
      edit_agent(saved);
    }
    torch::serialize::OutputArchive archive;
    saved.Save(archive);
    edit_archive(archive);
    const fs::path path = TempFile(name);
    archive.save_to(path.string());
    torch::serialize::InputArchive in;
    in.load_from(path.string());
    learn::PpoAgent agent(config, 2);
    try {
      agent.Load(in);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  };
  const auto unchanged_agent = [](learn::PpoAgent&) {};
  const auto unchanged_archive = [](torch::serialize::OutputArchive&) {};
  EXPECT_EQ(error("ppo-good.pt", unchanged_agent, unchanged_archive), "");
  EXPECT_CONTAINS(error("ppo-nan.pt",
                        [](learn::PpoAgent& a) {
                          a.actor()->named_parameters()["head.fc1.weight"].fill_(std::numeric_limits<float>::quiet_NaN());
                        },
                        unchanged_archive),
                  "network 'actor' parameter 'head.fc1.weight' holds a non-finite number");
  EXPECT_CONTAINS(error("ppo-generator.pt", unchanged_agent,
                        [](torch::serialize::OutputArchive& a) { a.write("generator_state", torch::zeros({3})); }),
                  "'generator_state' is not a generator state");
}

constexpr const char* kConfig = R"({"algo":"sac-demo","seed":1})";
constexpr int kScenarios = 5;

learn::OnlineTransition Transition(int scenario) {
  learn::OnlineTransition t;
  t.scenario = scenario;
  t.scalars.fill(0.5);
  t.next_scalars.fill(0.25);
  t.action = {0.1f, -0.2f};
  t.reward = 2.0f;
  return t;
}

// Saves a checkpoint of `counters` and a buffer holding `transitions`, with `edit` applied to
// the archive last (it may overwrite any key), and loads it back (into `out` when given).
Status SaveAndLoad(const std::string& name, train::RunCounters counters,
                   const std::vector<learn::OnlineTransition>& transitions,
                   const std::function<void(torch::serialize::OutputArchive&)>& edit = {},
                   std::vector<learn::OnlineTransition>* out = nullptr) {
  learn::ReplayBuffer saved(100);
  for (const auto& t : transitions) saved.Add(t);
  const fs::path path = TempFile(name);
  const Status written = train::SaveRunCheckpoint(path, train::kCheckpoint, kConfig, counters, DeterministicRng(3),
                                                  [&](torch::serialize::OutputArchive& archive) {
                                                    train::WriteReplayBuffer(archive, saved);
                                                    if (edit) edit(archive);
                                                  });
  EXPECT_TRUE(written.ok()) << written.message();
  train::RunCounters loaded_counters;
  DeterministicRng rng(1);
  learn::ReplayBuffer loaded(100);
  const Status status = train::LoadRunCheckpoint(path, train::kCheckpoint, kConfig, &loaded_counters, &rng,
                                                 [&](torch::serialize::InputArchive& archive) {
                                                   return train::ReadReplayBuffer(archive, path.string(), kScenarios, &loaded);
                                                 });
  if (out) *out = loaded.Entries();
  return status;
}

TEST(Checkpoint, CountersWindowsAndBuffersNoRunSavesAreRefused) {
  train::RunCounters counters;
  counters.episode = 4;
  counters.window.Add(true, 10.0);
  EXPECT_TRUE(SaveAndLoad("good.pt", counters, {Transition(0), Transition(4)}).ok());

  train::RunCounters negative = counters;
  negative.updates = -1;
  EXPECT_CONTAINS(SaveAndLoad("negative.pt", negative, {}).message(), "checkpoint counter 'updates' is negative");

  train::RunCounters nan_reward = counters;
  nan_reward.window.Add(false, std::numeric_limits<double>::quiet_NaN());
  EXPECT_CONTAINS(SaveAndLoad("window.pt", nan_reward, {}).message(), "'recent_reward' holds a non-finite number");

  // A scenario index past the trainer's list was used to index it.
  const std::string outside = SaveAndLoad("scenario.pt", counters, {Transition(kScenarios)}).message();
  EXPECT_CONTAINS(outside, "scenario.pt: replay buffer scenario index outside the 5 scenarios");

  learn::OnlineTransition infinite = Transition(1);
  infinite.scalars[3] = std::numeric_limits<double>::infinity();
  EXPECT_CONTAINS(SaveAndLoad("scalar.pt", counters, {infinite}).message(), "replay buffer holds a non-finite number");

  learn::OnlineTransition flag = Transition(1);
  flag.terminal = 7;
  EXPECT_CONTAINS(SaveAndLoad("flag.pt", counters, {flag}).message(), "terminal flag is not 0 or 1");

  // A column of another type was read through a pointer of the expected one.
  const std::string typed = SaveAndLoad("typed.pt", counters, {Transition(1)}, [](torch::serialize::OutputArchive& a) {
                              a.write("buffer_reward", torch::ones({1}, torch::kFloat64));
                            }).message();
  EXPECT_CONTAINS(typed, "'buffer_reward' has the wrong type or length");
}

// Fuzz finding (2026-12-25): LibTorch's unpickler takes a storage's length from the pickle and its
// bytes from the record the pickle names. The fuzzer's checkpoint gives 'buffer_next_scalars' a
// storage of 336 bytes (3 x 14 doubles) over a record of 12, and reading the rows overflowed the
// heap (AddressSanitizer).
TEST(Checkpoint, AStorageLongerThanItsRecordIsRefused) {
  const fs::path path = fs::path(CARROT_LEARN_TEST_DATA) / "checkpoint-storage-longer-than-its-record.pt";
  train::RunCounters counters;
  DeterministicRng rng(1);
  learn::ReplayBuffer buffer(100);
  const Status status = train::LoadRunCheckpoint(path, train::kCheckpoint, kConfig, &counters, &rng,
                                                 [&](torch::serialize::InputArchive& archive) {
                                                   return train::ReadReplayBuffer(archive, path.string(), 50, &buffer);
                                                 });
  ASSERT_FALSE(status.ok());
  EXPECT_CONTAINS(status.message(), path.string());
  EXPECT_CONTAINS(status.message(), "'buffer_next_scalars' does not fit in its stored data");
  // A storage of the allocator's own, as long as it says, is backed.
  EXPECT_TRUE(learn::StorageIsBacked(torch::zeros({3, 14}, torch::kFloat64).storage()));
}

TEST(Checkpoint, StridedColumnsAreReadAsTheirValues) {
  // A saved view with stride 0 has one stored element for all its rows: reading it through
  // data_ptr() row by row read past that element.
  train::RunCounters counters;
  const Status loaded = SaveAndLoad("strided.pt", counters, {Transition(2), Transition(2), Transition(2)},
                                    [](torch::serialize::OutputArchive& a) {
                                      a.write("buffer_scenario", torch::full({1}, 2, torch::kInt32).expand({3}));
                                      a.write("buffer_reward", torch::full({1}, 2.0f).expand({3}));
                                    });
  EXPECT_TRUE(loaded.ok()) << loaded.message();
}

// Checkpoints written before observation version 4 hold 17 scalars per replay row, those before
// version 3 hold 14: they resume with every stored column in place and the newer ones zero.
TEST(Checkpoint, ReplayRowsOfOlderObservationVersionsResumeWithTheNewColumnsZero) {
  std::vector<learn::OnlineTransition> rows = {Transition(1), Transition(3)};
  for (int k = 0; k < kScalarCount; ++k) {
    rows[0].scalars[k] = k + 1;
    rows[1].next_scalars[k] = -(k + 1);
  }
  for (const int64_t width : {int64_t{kScalarCountV3}, int64_t{kScalarCountV2}}) {
    std::vector<learn::OnlineTransition> loaded;
    const auto narrow = [&](torch::serialize::OutputArchive& a) {
      for (const char* key : {"buffer_scalars", "buffer_next_scalars"}) {
        torch::Tensor wide = torch::empty({2, kScalarCount}, torch::kFloat64);
        for (int i = 0; i < 2; ++i) {
          const auto& values = std::string(key) == "buffer_scalars" ? rows[i].scalars : rows[i].next_scalars;
          for (int k = 0; k < kScalarCount; ++k) wide[i][k] = values[k];
        }
        a.write(key, wide.narrow(1, 0, width).contiguous());
      }
    };
    const Status status = SaveAndLoad("narrow-" + std::to_string(width) + ".pt", train::RunCounters{}, rows, narrow, &loaded);
    ASSERT_TRUE(status.ok()) << status.message();
    ASSERT_EQ(loaded.size(), 2u);
    for (int i = 0; i < 2; ++i) {
      EXPECT_EQ(loaded[i].scenario, rows[i].scenario);
      for (int k = 0; k < kScalarCount; ++k) {
        EXPECT_EQ(loaded[i].scalars[k], k < width ? rows[i].scalars[k] : 0.0) << width << " " << i << " " << k;
        EXPECT_EQ(loaded[i].next_scalars[k], k < width ? rows[i].next_scalars[k] : 0.0) << width << " " << i << " " << k;
      }
    }
  }
  // A width of no version is refused.
  const std::string odd = SaveAndLoad("narrow-odd.pt", train::RunCounters{}, rows, [](torch::serialize::OutputArchive& a) {
                            a.write("buffer_scalars", torch::zeros({2, 15}, torch::kFloat64));
                            a.write("buffer_next_scalars", torch::zeros({2, 15}, torch::kFloat64));
                          }).message();
  EXPECT_CONTAINS(odd, "corrupt replay buffer (inconsistent lengths)");
}

}  // namespace
}  // namespace carrot
