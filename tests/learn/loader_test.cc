// Policy files and training checkpoints that no training writes: each is refused with one line
// naming the file and the field. These came out of writing the fuzz harnesses
// (fuzz/fuzz_policy.cc, fuzz/fuzz_checkpoint.cc, docs/fuzzing.md).
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <filesystem>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "carrot/learn/networks.h"
#include "carrot/learn/policy.h"
#include "carrot/learn/replay.h"
#include "carrot/learn/sac.h"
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
