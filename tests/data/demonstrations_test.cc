#include "carrot/data/demonstrations.h"

#include <H5Cpp.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <type_traits>

#include "carrot/core/angles.h"
#include "carrot/core/data_path.h"
#include "carrot/data/collect.h"
#include "carrot/world/generator.h"

namespace carrot {
namespace {

namespace fs = std::filesystem;

fs::path TempPath(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("carrot-demos-test-" + std::to_string(::getpid()));
  fs::create_directories(folder);
  return folder / name;
}

std::string ReadBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void WriteBytes(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

// A small real collection: two scenarios of the train suite, 120 transitions.
const DemoDataset& SmallCollection() {
  static const DemoDataset dataset = [] {
    std::vector<Scenario> suite = EmbeddedSuite("train").value();
    suite = {suite[12], suite[45]};
    CollectOptions options;
    options.transitions = 120;
    options.seed = 3;
    CollectStats stats;
    return CollectDemonstrations(suite, options, &stats).value();
  }();
  return dataset;
}

// The version-3 memory columns of a collection are the env's: the steps walked, and a stall count
// and retreat that follow ProgressMemory over each episode's goal distances.
void ExpectProgressMemoryOfEachEpisode(const DemoDataset& d) {
  ProgressMemory memory;
  for (int i = 0; i < d.size(); ++i) {
    const float* s = d.scalars.data() + static_cast<std::size_t>(i) * kScalarCount;
    const float* next = d.next_scalars.data() + static_cast<std::size_t>(i) * kScalarCount;
    if (d.step[i] == 0) memory.Reset(s[kGoalDistance]);
    else memory.Update(s[kGoalDistance]);
    EXPECT_EQ(s[kElapsedSteps], static_cast<float>(d.step[i])) << i;
    EXPECT_EQ(next[kElapsedSteps], static_cast<float>(d.step[i] + 1)) << i;
    EXPECT_EQ(s[kStallSteps], static_cast<float>(memory.steps_since_progress)) << i;
    EXPECT_NEAR(s[kGoalRetreat], s[kGoalDistance] - memory.best_goal_distance, 1e-5) << i;
    EXPECT_GE(s[kGoalRetreat], -ProgressMemory::kProgressStep - 1e-5) << i;
    ProgressMemory after = memory;  // s' of the row: one more step start (the end of an episode too)
    after.Update(next[kGoalDistance]);
    EXPECT_EQ(next[kStallSteps], static_cast<float>(after.steps_since_progress)) << i;
    EXPECT_NEAR(next[kGoalRetreat], next[kGoalDistance] - after.best_goal_distance, 1e-5) << i;
  }
}

TEST(Demonstrations, CollectionHasConsistentTransitions) {
  const DemoDataset& d = SmallCollection();
  ASSERT_EQ(d.size(), 120);
  ASSERT_TRUE(d.Validate().ok());
  for (int i = 0; i + 1 < d.size(); ++i) {
    const bool ended = d.terminals[i] || d.timeouts[i];
    if (!ended) {
      // s' of one transition is s of the next within an episode.
      EXPECT_EQ(d.episode[i + 1], d.episode[i]);
      EXPECT_EQ(d.step[i + 1], d.step[i] + 1);
      for (int k = 0; k < kScalarCount; ++k) EXPECT_EQ(d.next_scalars[i * kScalarCount + k], d.scalars[(i + 1) * kScalarCount + k]);
    } else {
      EXPECT_EQ(d.episode[i + 1], d.episode[i] + 1);
      EXPECT_EQ(d.step[i + 1], 0);
    }
    EXPECT_GE(d.actions[2 * i], 0.0f);
    EXPECT_LE(d.actions[2 * i], 3.0f);
    EXPECT_LE(std::abs(d.actions[2 * i + 1]), 0.7853982f);
  }
  EXPECT_EQ(d.timeouts.back() + d.terminals.back(), 1);  // the cut (or a real end) closes the last one
  EXPECT_EQ(d.attributes.at("planner"), "rrt-lmpc");
  EXPECT_EQ(d.attributes.at("seed"), "3");
  ExpectProgressMemoryOfEachEpisode(d);
}

// A file of observation version 2 (14 scalars per row, the committed fuzz seed) still reads: its
// rows gain the version-3 columns, recomputed from each episode's goal distances.
TEST(Demonstrations, VersionTwoFilesGainTheProgressMemory) {
  // Written by `carrot collect --transitions 3` before observation version 3 (and in format 1).
  const fs::path file = FindDataPath("tests/data/format1-observation2-three-transitions.h5");
  auto read = ReadDemonstrations(file);
  ASSERT_TRUE(read.ok()) << read.status().message();
  const DemoDataset& d = read.value();
  ASSERT_EQ(d.size(), 3);
  ASSERT_EQ(d.scalars.size(), 3u * kScalarCount);
  ExpectProgressMemoryOfEachEpisode(d);
  // By hand from the file's goal distances at the step starts, 6.7685, 6.7685, 6.6266, 6.3428 m:
  // the first step stays in place (one stall step), then each step gains more than 5 cm.
  const float stall[] = {0, 1, 0, 0};
  for (int i = 0; i < 3; ++i) {
    const float* s = d.scalars.data() + static_cast<std::size_t>(i) * kScalarCount;
    const float* next = d.next_scalars.data() + static_cast<std::size_t>(i) * kScalarCount;
    EXPECT_EQ(s[kStallSteps], stall[i]) << i;
    EXPECT_EQ(next[kStallSteps], stall[i + 1]) << i;
    EXPECT_EQ(s[kGoalRetreat], 0.0f) << i;
    EXPECT_EQ(next[kGoalRetreat], 0.0f) << i;
    EXPECT_EQ(s[kElapsedSteps], static_cast<float>(i)) << i;
    EXPECT_EQ(next[kElapsedSteps], static_cast<float>(i + 1)) << i;
  }
}

// A file of observation version 3 (17 scalars per row) reads with the version-4 guide columns 0
// (no guide ran in its collection) and its own columns as stored.
TEST(Demonstrations, VersionThreeFilesReadWithoutAGuide) {
  // Written by `carrot collect --transitions 3 --seed 1` before observation version 4.
  const fs::path file = FindDataPath("tests/data/format2-observation3-three-transitions.h5");
  auto read = ReadDemonstrations(file);
  ASSERT_TRUE(read.ok()) << read.status().message();
  const DemoDataset& d = read.value();
  ASSERT_EQ(d.size(), 3);
  ASSERT_EQ(d.scalars.size(), 3u * kScalarCount);
  ASSERT_EQ(d.next_scalars.size(), 3u * kScalarCount);
  ExpectProgressMemoryOfEachEpisode(d);
  for (int i = 0; i < 3; ++i) {
    for (const auto* rows : {&d.scalars, &d.next_scalars}) {
      const float* s = rows->data() + static_cast<std::size_t>(i) * kScalarCount;
      EXPECT_EQ(s[kGuideDistance], 0.0f) << i;
      EXPECT_EQ(s[kGuideDirection], 0.0f) << i;
      EXPECT_GT(s[kGoalDistance], 6.0f) << i;  // the stored columns kept their place
    }
    EXPECT_EQ(d.scalars[static_cast<std::size_t>(i) * kScalarCount + kElapsedSteps], static_cast<float>(i));
  }
}

TEST(Demonstrations, WriteThenReadIsIdentical) {
  const DemoDataset& d = SmallCollection();
  const fs::path path = TempPath("round-trip.h5");
  ASSERT_TRUE(WriteDemonstrations(path, d).ok());
  for (const auto& entry : fs::directory_iterator(path.parent_path())) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << "temporary file left behind";
  }
  const auto read = ReadDemonstrations(path);
  ASSERT_TRUE(read.ok()) << read.status().message();
  EXPECT_EQ(read->grids, d.grids);
  EXPECT_EQ(read->next_grids, d.next_grids);
  EXPECT_EQ(read->scalars, d.scalars);
  EXPECT_EQ(read->next_scalars, d.next_scalars);
  EXPECT_EQ(read->actions, d.actions);
  EXPECT_EQ(read->rewards, d.rewards);
  EXPECT_EQ(read->terminals, d.terminals);
  EXPECT_EQ(read->timeouts, d.timeouts);
  EXPECT_EQ(read->episode, d.episode);
  EXPECT_EQ(read->step, d.step);
  EXPECT_EQ(read->scenario, d.scenario);
  EXPECT_EQ(read->scenario_names, d.scenario_names);
  EXPECT_EQ(read->attributes, d.attributes);
  // Grids compress well: far below the raw 2 x 120 x 4096 bytes.
  EXPECT_LT(fs::file_size(path), 2u * 120u * 4096u / 4u);
}

TEST(Demonstrations, StringAttributesAreFixedLengthAndAVariableLengthOneIsRefusedUnread) {
  const fs::path path = TempPath("fixed.h5");
  ASSERT_TRUE(WriteDemonstrations(path, SmallCollection()).ok());
  {
    H5::H5File file(path.string(), H5F_ACC_RDWR);
    H5::Group root = file.openGroup("/");
    int strings = 0;
    for (int i = 0; i < root.getNumAttrs(); ++i) {
      H5::Attribute attribute = root.openAttribute(static_cast<unsigned>(i));
      if (attribute.getTypeClass() != H5T_STRING) continue;
      ++strings;
      EXPECT_FALSE(attribute.getStrType().isVariableStr()) << attribute.getName();
    }
    EXPECT_GT(strings, 20);
    // What only a corrupt or foreign file holds: a variable-length string, in the global heap.
    const H5::StrType variable(H5::PredType::C_S1, H5T_VARIABLE);
    root.createAttribute("note", variable, H5::DataSpace(H5S_SCALAR)).write(variable, std::string("heap"));
  }
  const auto read = ReadDemonstrations(path);
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.status().message().find(path.string() + ": attribute 'note' is a variable-length string"),
            std::string::npos)
      << read.status().message();
}

// A value no collection writes, put into a valid file with HDF5 itself, is refused on reading
// with the file, dataset and row (found by the fuzzer: a NaN was read into training).
template <typename T>
void OverwriteValue(const fs::path& path, const std::string& dataset, hsize_t row, T value) {
  H5::H5File file(path.string(), H5F_ACC_RDWR);
  H5::DataSet data = file.openDataSet(dataset);
  H5::DataSpace space = data.getSpace();  // the row's first value
  const int rank = space.getSimpleExtentNdims();
  std::vector<hsize_t> start(static_cast<std::size_t>(rank), 0), count(static_cast<std::size_t>(rank), 1);
  start[0] = row;
  space.selectHyperslab(H5S_SELECT_SET, count.data(), start.data());
  const H5::DataSpace one(rank, count.data());
  data.write(&value, std::is_same_v<T, float> ? H5::PredType::NATIVE_FLOAT
                     : std::is_same_v<T, uint8_t> ? H5::PredType::NATIVE_UINT8
                                                   : H5::PredType::NATIVE_INT32,
             one, space);
}

TEST(Demonstrations, ValuesNoCollectionWritesAreRefusedWithTheirDatasetAndRow) {
  const auto refused = [](const std::string& name, auto change, const std::string& message) {
    const fs::path path = TempPath(name);
    ASSERT_TRUE(WriteDemonstrations(path, SmallCollection()).ok());
    change(path);
    const auto read = ReadDemonstrations(path);
    ASSERT_FALSE(read.ok()) << name;
    EXPECT_NE(read.status().message().find(path.string() + ": " + message), std::string::npos)
        << read.status().message();
  };
  refused("nan-reward.h5", [](const fs::path& p) { OverwriteValue(p, "/rewards", 7, std::nanf("")); },
          "dataset '/rewards', row 7: a value is not finite");
  refused("inf-action.h5",
          [](const fs::path& p) { OverwriteValue(p, "/actions", 0, std::numeric_limits<float>::infinity()); },
          "dataset '/actions', row 0: a value is not finite");
  refused("flag-two.h5", [](const fs::path& p) { OverwriteValue<uint8_t>(p, "/terminals", 3, 2); },
          "dataset '/terminals', row 3: a value is neither 0 nor 1");
  refused("negative-step.h5", [](const fs::path& p) { OverwriteValue<int32_t>(p, "/infos/step", 5, -1); },
          "dataset '/infos/step', row 5: a negative index");
}

TEST(Demonstrations, FormatOneFilesWithVariableLengthStringsAreStillRead) {
  const fs::path file = FindDataPath("tests/data/format1-three-transitions.h5");
  {
    H5::H5File h5(file.string(), H5F_ACC_RDONLY);
    EXPECT_TRUE(h5.openGroup("/").openAttribute("scalar_names").getStrType().isVariableStr());
  }
  const auto read = ReadDemonstrations(file);
  ASSERT_TRUE(read.ok()) << read.status().message();
  EXPECT_EQ(read->size(), 3);
  EXPECT_FALSE(read->scenario_names.empty());
  EXPECT_EQ(read->attributes.at("planner"), "rrt-lmpc");
}

TEST(Demonstrations, AnAttributeTooLongForHdf5IsRefusedBeforeWriting) {
  DemoDataset d = SmallCollection();
  const std::size_t names = kMaxDemoAttributeBytes / 10 + 1;  // "scenario-N," is over 10 bytes each
  for (std::size_t i = d.scenario_names.size(); i < names; ++i) d.scenario_names.push_back("scenario-" + std::to_string(i));
  const fs::path path = TempPath("many-names.h5");
  const Status written = WriteDemonstrations(path, d);
  ASSERT_FALSE(written.ok());
  EXPECT_NE(written.message().find("attribute 'scenario_names' would hold"), std::string::npos) << written.message();
  EXPECT_FALSE(fs::exists(path));
}

TEST(Demonstrations, TruncatedFileIsRefused) {
  const fs::path path = TempPath("whole.h5"), cut = TempPath("truncated.h5");
  ASSERT_TRUE(WriteDemonstrations(path, SmallCollection()).ok());
  const std::string bytes = ReadBytes(path);
  WriteBytes(cut, bytes.substr(0, bytes.size() / 2));
  const auto read = ReadDemonstrations(cut);
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.status().message().find(cut.string()), std::string::npos);
}

TEST(Demonstrations, ForeignFilesAreRefusedWithTheReason) {
  const fs::path text = TempPath("notes.h5");
  WriteBytes(text, "just some text, not HDF5\n");
  auto read = ReadDemonstrations(text);
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.status().message().find("not an HDF5 file"), std::string::npos);

  // A valid HDF5 file whose format attribute names something else.
  const fs::path path = TempPath("good.h5"), foreign = TempPath("foreign.h5");
  ASSERT_TRUE(WriteDemonstrations(path, SmallCollection()).ok());
  std::string bytes = ReadBytes(path);
  const std::string format = kDemoFormat;
  const auto at = bytes.find(format);
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at, format.size(), std::string(format.size(), 'x'));
  WriteBytes(foreign, bytes);
  read = ReadDemonstrations(foreign);
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.status().message().find("not a carrot demonstration file"), std::string::npos);

  read = ReadDemonstrations(TempPath("missing.h5"));
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.status().message().find("no such file"), std::string::npos);
}

TEST(Demonstrations, InconsistentDatasetIsNotWritten) {
  DemoDataset d = SmallCollection();
  d.rewards.pop_back();
  const fs::path path = TempPath("bad.h5");
  EXPECT_FALSE(WriteDemonstrations(path, d).ok());
  EXPECT_FALSE(fs::exists(path));
}

TEST(Demonstrations, CollectionIsReproducible) {
  const std::vector<Scenario> suite = {EmbeddedSuite("train").value()[40]};
  CollectOptions options;
  options.transitions = 60;
  CollectStats a_stats, b_stats;
  const DemoDataset a = CollectDemonstrations(suite, options, &a_stats).value();
  const DemoDataset b = CollectDemonstrations(suite, options, &b_stats).value();
  EXPECT_EQ(a.actions, b.actions);
  EXPECT_EQ(a.rewards, b.rewards);
  EXPECT_EQ(a.grids, b.grids);
}

// Perturbed demonstrations: every recorded action is the expert's own plus noise (so they differ
// from a clean collection's first action on), within the bounds, reproducible, and each row is a
// real transition: the next row starts where this one ended.
TEST(Demonstrations, ActionNoisePerturbsTheWalkedAndRecordedActions) {
  const std::vector<Scenario> suite = {EmbeddedSuite("train").value()[40]};
  CollectOptions options;
  options.transitions = 60;
  CollectStats stats;
  const DemoDataset clean = CollectDemonstrations(suite, options, &stats).value();
  EXPECT_EQ(clean.attributes.at("action_noise"), "0");
  options.action_noise = 0.3;
  const DemoDataset noisy = CollectDemonstrations(suite, options, &stats).value();
  const DemoDataset again = CollectDemonstrations(suite, options, &stats).value();
  EXPECT_EQ(noisy.actions, again.actions);
  EXPECT_EQ(noisy.scalars, again.scalars);
  EXPECT_EQ(noisy.attributes.at("action_noise"), "0.3");
  ASSERT_EQ(noisy.size(), 60);
  EXPECT_NE(noisy.actions[0], clean.actions[0]);  // the first state is the same, its action is not
  EXPECT_EQ(noisy.scalars[kPositionX], clean.scalars[kPositionX]);
  int clipped = 0;
  for (int i = 0; i < noisy.size(); ++i) {
    const float d = noisy.actions[2 * i], phi = noisy.actions[2 * i + 1];
    EXPECT_GE(d, 0.0f);
    EXPECT_LE(d, 3.0f);
    EXPECT_LE(std::abs(phi), static_cast<float>(kPi / 4) + 1e-6f);
    clipped += d == 3.0f;
    if (i + 1 < noisy.size() && noisy.episode[i + 1] == noisy.episode[i]) {
      for (int k = 0; k < kScalarCount; ++k)
        EXPECT_EQ(noisy.next_scalars[i * kScalarCount + k], noisy.scalars[(i + 1) * kScalarCount + k]) << i;
    }
  }
  EXPECT_GT(clipped, 0);  // the expert commands the 3 m bound in the open, so noise above it clips
  options.action_noise = -0.1;
  EXPECT_FALSE(CollectDemonstrations(suite, options, &stats).ok());
}

// A goal-direct segment walks and records the action that points straight at the goal: with
// chance 1 every step is in one, so every row's action is ActionTowards(goal) from its state.
TEST(Demonstrations, GreedySegmentsRecordTheGoalDirectAction) {
  const std::vector<Scenario> suite = {EmbeddedSuite("train").value()[40]};
  CollectOptions options;
  options.transitions = 40;
  options.greedy_chance = 1.0;
  options.greedy_steps = 7;
  CollectStats stats;
  const DemoDataset d = CollectDemonstrations(suite, options, &stats).value();
  EXPECT_EQ(stats.greedy_transitions, 40);
  EXPECT_EQ(d.attributes.at("greedy_chance"), "1");
  EXPECT_EQ(d.attributes.at("greedy_steps"), "7");
  for (int i = 0; i < d.size(); ++i) {
    const float* s = d.scalars.data() + static_cast<std::size_t>(i) * kScalarCount;
    WalkerState walker;
    walker.com.position = Eigen::Vector2d(s[kPositionX], s[kPositionY]);
    walker.heading = s[kHeading];
    const SubgoalAction towards = ActionTowards(Eigen::Vector2d(s[kGoalX], s[kGoalY]), walker, SubgoalParams{});
    EXPECT_NEAR(d.actions[2 * i], towards.distance, 1e-4) << i;
    EXPECT_NEAR(d.actions[2 * i + 1], towards.direction, 1e-4) << i;
  }
  options.greedy_steps = 0;
  EXPECT_FALSE(CollectDemonstrations(suite, options, &stats).ok());
}

// The reward variant changes the rewards only, and the file says which one it holds.
TEST(Demonstrations, TheRewardVariantIsRecorded) {
  const std::vector<Scenario> suite = {EmbeddedSuite("train").value()[40]};
  CollectOptions options;
  options.transitions = 60;
  CollectStats stats;
  const DemoDataset normalised = CollectDemonstrations(suite, options, &stats).value();
  options.reward.variant = RewardVariant::kPaperLiteral;
  const DemoDataset literal = CollectDemonstrations(suite, options, &stats).value();
  EXPECT_EQ(normalised.actions, literal.actions);
  EXPECT_EQ(normalised.scalars, literal.scalars);
  EXPECT_NE(normalised.rewards, literal.rewards);
  EXPECT_EQ(normalised.attributes.at("reward"), "normalised");
  const fs::path file = TempPath("paper-literal.h5");
  ASSERT_TRUE(WriteDemonstrations(file, literal).ok());
  const DemoDataset read = ReadDemonstrations(file).value();
  EXPECT_EQ(DemoRewardVariant(read, file).value(), RewardVariant::kPaperLiteral);

  DemoDataset older = literal;  // a file from before the variants
  older.attributes.erase("reward");
  EXPECT_EQ(DemoRewardVariant(older, file).value(), RewardVariant::kNormalised);
  older.attributes["reward"] = "literal";
  const auto unknown = DemoRewardVariant(older, file);
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.status().message().find("attribute 'reward'"), std::string::npos);
}

// Guided demonstrations (CollectOptions::guide_view): the guide runs as in a guided training and
// fills the guide scalars; each recorded action is the correction that walks the expert's action,
// so the walk is the unguided collection's and the expert's action comes back through GuidedAction.
TEST(Demonstrations, AGuidedCollectionRecordsCorrectionsThatWalkTheExpertsActions) {
  const std::vector<Scenario> suite = {EmbeddedSuite("train").value()[14]};
  CollectOptions options;
  options.transitions = 60;
  CollectStats stats;
  const DemoDataset plain = CollectDemonstrations(suite, options, &stats).value();
  options.guide_view = "memory";
  const DemoDataset guided = CollectDemonstrations(suite, options, &stats).value();
  ASSERT_EQ(stats.clipped_corrections, 0);
  ASSERT_EQ(guided.size(), plain.size());
  EXPECT_EQ(guided.attributes.at("guide_view"), "memory");
  EXPECT_EQ(guided.attributes.at("guide_correction"), "1");
  EXPECT_EQ(guided.attributes.at("clipped_corrections"), "0");
  EXPECT_EQ(plain.attributes.count("guide_view"), 0u);
  const SubgoalParams subgoal;
  int corrected = 0;
  for (int i = 0; i < guided.size(); ++i) {
    const float* g = guided.scalars.data() + static_cast<std::size_t>(i) * kScalarCount;
    const float* p = plain.scalars.data() + static_cast<std::size_t>(i) * kScalarCount;
    for (int k = 0; k < kGuideDistance; ++k) EXPECT_NEAR(g[k], p[k], 1e-4) << i << " " << k;
    EXPECT_EQ(p[kGuideDistance], 0.0f);
    EXPECT_GT(g[kGuideDistance], 0.0f) << i;
    const SubgoalAction guide{g[kGuideDistance], g[kGuideDirection]};
    const SubgoalAction walked =
        GuidedAction(guide, {guided.actions[2 * i], guided.actions[2 * i + 1]}, subgoal);
    EXPECT_NEAR(walked.distance, plain.actions[2 * i], 1e-4) << i;
    EXPECT_NEAR(walked.direction, plain.actions[2 * i + 1], 1e-4) << i;
    corrected += std::abs(guided.actions[2 * i] - 1.5f) > 0.05f || std::abs(guided.actions[2 * i + 1]) > 0.05f;
  }
  EXPECT_GT(corrected, 0);  // the whole-map expert and the remembering guide disagree somewhere
  EXPECT_EQ(guided.rewards, plain.rewards);

  // Which runs may train on which file.
  const fs::path file = TempPath("guided.h5");
  EXPECT_TRUE(CheckDemoGuide(guided, file, "memory", 1.0).ok());
  EXPECT_TRUE(CheckDemoGuide(plain, file, "", 1.0).ok());
  const Status other_view = CheckDemoGuide(guided, file, "local", 1.0);
  ASSERT_FALSE(other_view.ok());
  EXPECT_NE(other_view.message().find("carrot collect --guide-view local"), std::string::npos) << other_view.message();
  EXPECT_NE(other_view.message().find(file.string()), std::string::npos);
  EXPECT_FALSE(CheckDemoGuide(guided, file, "memory", 0.5).ok());
  EXPECT_FALSE(CheckDemoGuide(guided, file, "", 1.0).ok());
  EXPECT_FALSE(CheckDemoGuide(plain, file, "memory", 1.0).ok());
  // The attributes survive the file.
  ASSERT_TRUE(WriteDemonstrations(file, guided).ok());
  EXPECT_TRUE(CheckDemoGuide(ReadDemonstrations(file).value(), file, "memory", 1.0).ok());

  // A share other than 1 is kept exactly, and a run with another share is told the whole command.
  options.transitions = 5;
  options.guide_correction = 0.1000004;
  const DemoDataset narrow = CollectDemonstrations(suite, options, &stats).value();
  EXPECT_TRUE(CheckDemoGuide(narrow, file, "memory", 0.1000004).ok());
  const Status other_share = CheckDemoGuide(narrow, file, "memory", 0.5);
  ASSERT_FALSE(other_share.ok());
  EXPECT_NE(other_share.message().find("carrot collect --guide-view memory --guide-correction 0.5"), std::string::npos)
      << other_share.message();
  options.guide_correction = 1.0;

  options.guide_view = "global";  // a guide never plans on the whole map
  EXPECT_FALSE(CollectDemonstrations(suite, options, &stats).ok());
  options.guide_view.clear();
  options.guide_correction = 0.5;  // a share without a guide
  EXPECT_FALSE(CollectDemonstrations(suite, options, &stats).ok());
}

}  // namespace
}  // namespace carrot
