#include "carrot/body/walker_config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace carrot {
namespace {

std::string Write(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::path(testing::TempDir()) / name;
  std::ofstream(path) << text;
  return path.string();
}

TEST(WalkerConfig, PrintedSettingsReadBackAndMissingKeysKeepTheBase) {
  MujocoWalkerParams changed;
  changed.swing_height = 0.1;
  changed.yaw_moment_weight = 2.5e-4;
  changed.model_path = "models/other.xml";
  const auto loaded = LoadMujocoWalkerConfig(Write("all.yaml", MujocoWalkerConfigYaml(changed)), MujocoWalkerParams{});
  ASSERT_TRUE(loaded.ok()) << loaded.status().message();
  EXPECT_DOUBLE_EQ(loaded->swing_height, 0.1);
  EXPECT_DOUBLE_EQ(loaded->yaw_moment_weight, 2.5e-4);
  EXPECT_EQ(loaded->model_path, "models/other.xml");

  const auto partial = LoadMujocoWalkerConfig(Write("partial.yaml", "torso_kp: 250\n"), changed);
  ASSERT_TRUE(partial.ok()) << partial.status().message();
  EXPECT_DOUBLE_EQ(partial->torso_kp, 250.0);
  EXPECT_DOUBLE_EQ(partial->swing_height, 0.1);  // from the base
  EXPECT_TRUE(LoadMujocoWalkerConfig(Write("empty.yaml", ""), changed).ok());
}

TEST(WalkerConfig, ErrorsNameTheFileAndTheField) {
  auto message = [](const std::string& name, const std::string& text) {
    const auto loaded = LoadMujocoWalkerConfig(Write(name, text), MujocoWalkerParams{});
    EXPECT_FALSE(loaded.ok()) << text;
    return loaded.ok() ? std::string() : loaded.status().message();
  };
  EXPECT_NE(message("typo.yaml", "swing_heigth: 0.1\n").find("typo.yaml: swing_heigth: unknown field"), std::string::npos);
  EXPECT_NE(message("word.yaml", "com_weight: heavy\n").find("word.yaml: com_weight: expected a number, got 'heavy'"),
            std::string::npos);
  EXPECT_NE(message("range.yaml", "late_touchdown_phase: 2\n").find("range.yaml: late_touchdown_phase: must be in [0, 1]"),
            std::string::npos);
  EXPECT_NE(message("negative.yaml", "swing_kp: -1\n").find("negative.yaml: swing_kp: must be >= 0"), std::string::npos);
  EXPECT_NE(message("twice.yaml", "torso_kp: 1\ntorso_kp: 2\n").find("twice.yaml: torso_kp: given twice"), std::string::npos);
  EXPECT_NE(message("list.yaml", "- 1\n- 2\n").find("list.yaml: expected a map"), std::string::npos);
  EXPECT_NE(message("broken.yaml", "a: [1, 2\n").find("broken.yaml: malformed YAML"), std::string::npos);
  const auto missing = LoadMujocoWalkerConfig("no/such/walker.yaml", MujocoWalkerParams{});
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("no/such/walker.yaml"), std::string::npos);
}

// Fuzz finding (fuzz/fuzz_walker_config.cc): a model path with a quote was written unescaped,
// so the printed settings read back as another path; a path with a line break was accepted.
TEST(WalkerConfig, ModelPathsReadBackAndControlCharactersAreRefused) {
  MujocoWalkerParams quoted;
  quoted.model_path = "models/\"odd\" \\ name.xml";
  const auto loaded = LoadMujocoWalkerConfig(Write("quoted.yaml", MujocoWalkerConfigYaml(quoted)), MujocoWalkerParams{});
  ASSERT_TRUE(loaded.ok()) << loaded.status().message();
  EXPECT_EQ(loaded->model_path, quoted.model_path);

  const auto broken = LoadMujocoWalkerConfig(Write("newline.yaml", "model: \"a\\nb.xml\"\n"), MujocoWalkerParams{});
  ASSERT_FALSE(broken.ok());
  EXPECT_NE(broken.status().message().find("newline.yaml: model: control character"), std::string::npos)
      << broken.status().message();
}

}  // namespace
}  // namespace carrot
