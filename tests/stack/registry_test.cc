#include "carrot/stack/registry.h"

#include <gtest/gtest.h>

#include "carrot/core/data_path.h"
#include "carrot/learn/policy.h"

namespace carrot {
namespace {

TEST(Registry, BuildsTheRrtExpertAndRejectsAnUnknownAlgorithm) {
  StackOptions options;
  EXPECT_TRUE(MakePlanner("rrt-lmpc", options).ok());
  options.rrt.algorithm = "prm";
  const auto bad = MakePlanner("rrt-lmpc", options);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("prm"), std::string::npos);
}

// Every planner name the CLI lists is one the composition root builds, on every walker.
TEST(Registry, BuildsEveryListedPlannerOnEveryWalker) {
  StackOptions options;
  options.policy_path = FindDataPath(learn::kDefaultPolicyPath).string();
  for (const std::string& planner : PlannerNames()) {
    for (const std::string& walker : WalkerNames()) {
      auto stack = MakeStackFactory(options)(planner, walker);
      ASSERT_TRUE(stack.ok()) << planner << " on " << walker << ": " << stack.status().message();
      EXPECT_NE(stack.value().planner, nullptr);
      EXPECT_NE(stack.value().controller, nullptr);
      EXPECT_NE(stack.value().walker, nullptr);
    }
  }
  const auto unknown = MakeStack("teleport", "lip", options);
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.status().message().find("rrt-lmpc"), std::string::npos);  // the list of known names
}

}  // namespace
}  // namespace carrot
