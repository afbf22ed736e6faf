// Scenario generator and the embedded suites (SPEC 2): counts, ranges, clearances, solvability,
// determinism, and a golden check that catches any change of the generated suites.
#include "carrot/world/generator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "carrot/core/angles.h"
#include "carrot/world/scenario_io.h"

namespace carrot {
namespace {

const std::vector<Scenario>& TrainSuite() {
  static const std::vector<Scenario> suite = GenerateSuite(SuiteKind::kTrain, kTrainSeed);
  return suite;
}

const std::vector<Scenario>& UnseenSuite() {
  static const std::vector<Scenario> suite = GenerateSuite(SuiteKind::kUnseen, kUnseenSeed);
  return suite;
}

std::string SuiteText(const std::vector<Scenario>& suite) {
  std::string text;
  for (const auto& s : suite) text += ScenarioToYaml(s);
  return text;
}

// Checks every per-scenario rule of SPEC 2 that does not depend on the suite.
void ExpectValidGeneratedScenario(const Scenario& s, const GeneratorParams& params) {
  SCOPED_TRACE(s.name);
  EXPECT_EQ(s.start, Eigen::Vector2d(0.0, 0.0));
  EXPECT_FALSE(s.start_heading.has_value());  // default heading: facing the goal
  EXPECT_TRUE(ValidateScenario(s).ok()) << ValidateScenario(s).message();
  for (size_t i = 0; i < s.obstacles.size(); ++i) {
    SCOPED_TRACE("obstacle " + std::to_string(i));
    const Obstacle& o = s.obstacles[i];
    EXPECT_GE(o.SignedDistance(s.start), params.endpoint_clearance);
    EXPECT_GE(o.SignedDistance(s.goal), params.endpoint_clearance);
    switch (o.type()) {
      case ShapeType::kCircle:
        EXPECT_GE(o.circle().center.minCoeff(), 1.0);
        EXPECT_LE(o.circle().center.maxCoeff(), 9.0);
        EXPECT_GE(o.circle().radius, 0.3);
        EXPECT_LE(o.circle().radius, 1.0);
        break;
      case ShapeType::kEllipse:
        EXPECT_GE(o.ellipse().center.minCoeff(), 1.0);
        EXPECT_LE(o.ellipse().center.maxCoeff(), 9.0);
        EXPECT_GE(o.ellipse().radii.x(), 0.3);
        EXPECT_LE(o.ellipse().radii.x(), 1.2);
        EXPECT_GE(o.ellipse().radii.y(), 0.2);
        EXPECT_LE(o.ellipse().radii.y(), 0.8);
        EXPECT_LE(std::abs(o.ellipse().angle), kPi / 2 + 1e-3);
        break;
      case ShapeType::kPolygon: {
        const auto& vertices = o.polygon().vertices;
        EXPECT_GE(vertices.size(), 3u);
        EXPECT_LE(vertices.size(), 7u);
        Eigen::Vector2d mean = Eigen::Vector2d::Zero();
        for (const auto& v : vertices) mean += v;
        mean /= static_cast<double>(vertices.size());
        EXPECT_GE(mean.minCoeff(), 0.4);
        EXPECT_LE(mean.maxCoeff(), 9.6);
        // Vertices lie within the largest circumradius (+ 1 mm rounding) of a centre in [1, 9]^2, so
        // the vertex box is at most 2.4 m wide and within [-0.2, 10.2]^2.
        const Box2& box = o.bounds();
        EXPECT_LE((box.max - box.min).maxCoeff(), 2 * 1.2 + 2e-3);
        EXPECT_GE(box.min.minCoeff(), 1.0 - 1.2 - 1e-3);
        EXPECT_LE(box.max.maxCoeff(), 9.0 + 1.2 + 1e-3);
        break;
      }
    }
  }
  EXPECT_TRUE(HasCollisionFreePath(s, params));
}

TEST(GeneratorTest, TrainSuiteHasTheSpecCountsInOrder) {
  const auto& suite = TrainSuite();
  ASSERT_EQ(suite.size(), 50u);
  const int expected_counts[5] = {0, 1, 2, 6, 8};
  std::set<std::string> names;
  for (size_t i = 0; i < suite.size(); ++i) {
    EXPECT_EQ(static_cast<int>(suite[i].obstacles.size()), expected_counts[i / 10]) << suite[i].name;
    char name[32];
    std::snprintf(name, sizeof(name), "train-%02zu", i);
    EXPECT_EQ(suite[i].name, name);
    names.insert(suite[i].name);
  }
  EXPECT_EQ(names.size(), 50u);
}

TEST(GeneratorTest, TrainGoalsAreRandomFarAndInsideTheArea) {
  std::set<std::pair<double, double>> goals;
  for (const auto& s : TrainSuite()) {
    EXPECT_GE((s.goal - s.start).norm(), 6.0) << s.name;
    EXPECT_GE(s.goal.minCoeff(), 0.0) << s.name;
    EXPECT_LE(s.goal.maxCoeff(), 10.0) << s.name;
    goals.insert({s.goal.x(), s.goal.y()});
  }
  EXPECT_GT(goals.size(), 45u);  // random, not one fixed goal
}

TEST(GeneratorTest, UnseenSuiteHasEightObstaclesAndTheFixedGoal) {
  const auto& suite = UnseenSuite();
  ASSERT_EQ(suite.size(), 25u);
  std::set<int> types;
  for (size_t i = 0; i < suite.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "unseen-%02zu", i);
    EXPECT_EQ(suite[i].name, name);
    EXPECT_EQ(suite[i].obstacles.size(), 8u) << suite[i].name;
    EXPECT_EQ(suite[i].goal, Eigen::Vector2d(10.0, 10.0)) << suite[i].name;
    for (const auto& o : suite[i].obstacles) types.insert(static_cast<int>(o.type()));
  }
  EXPECT_EQ(types.size(), 3u);  // circles, ellipses and polygons all occur
}

TEST(GeneratorTest, EveryScenarioKeepsClearancesRangesAndAPath) {
  GeneratorParams params;
  for (const auto& s : TrainSuite()) ExpectValidGeneratedScenario(s, params);
  for (const auto& s : UnseenSuite()) ExpectValidGeneratedScenario(s, params);
}

TEST(GeneratorTest, SomeGeneratedPolygonsAreNonConvex) {
  int polygons = 0, non_convex = 0;
  for (const auto* suite : {&TrainSuite(), &UnseenSuite()}) {
    for (const auto& s : *suite) {
      for (const auto& o : s.obstacles) {
        if (o.type() != ShapeType::kPolygon) continue;
        ++polygons;
        non_convex += o.is_convex() ? 0 : 1;
      }
    }
  }
  EXPECT_GT(polygons, 10);
  EXPECT_GT(non_convex, 0);
}

TEST(GeneratorTest, GenerationIsDeterministic) {
  const std::string train_a = SuiteText(GenerateSuite(SuiteKind::kTrain, kTrainSeed));
  const std::string train_b = SuiteText(GenerateSuite(SuiteKind::kTrain, kTrainSeed));
  EXPECT_EQ(train_a, train_b);
  EXPECT_EQ(train_a, SuiteText(TrainSuite()));
  const std::string unseen_a = SuiteText(GenerateSuite(SuiteKind::kUnseen, kUnseenSeed));
  EXPECT_EQ(unseen_a, SuiteText(UnseenSuite()));
  // EmbeddedSuite uses the default seeds.
  EXPECT_EQ(SuiteText(EmbeddedSuite("train").value()), train_a);
  EXPECT_EQ(SuiteText(EmbeddedSuite("unseen").value()), unseen_a);
  EXPECT_FALSE(EmbeddedSuite("no-such-suite").has_value());
  // Another seed gives another suite.
  EXPECT_NE(SuiteText(GenerateSuite(SuiteKind::kUnseen, kUnseenSeed + 1)), unseen_a);
}

// True when a disc of radius 0.25 m walking the straight line from start to goal hits an obstacle.
bool StraightLineBlocked(const Scenario& s) {
  Scenario straight;
  straight.goal = s.goal;
  straight.obstacles = s.obstacles;
  bool blocked = false;
  for (double t = 0.0; t <= 1.0; t += 0.005) blocked |= straight.BoundedClearance(t * s.goal, 1.0) < 0.25;
  return blocked;
}

TEST(GeneratorTest, StressSuiteHasSixFamiliesOfFiveSolvableScenarios) {
  const std::vector<Scenario> stress = EmbeddedSuite("stress").value();
  ASSERT_EQ(stress.size(), 30u);
  EXPECT_EQ(SuiteText(stress), SuiteText(GenerateSuite(SuiteKind::kStress, kStressSeed)));  // deterministic
  EXPECT_NE(SuiteText(stress), SuiteText(GenerateSuite(SuiteKind::kStress, kStressSeed + 1)));
  const GeneratorParams params;
  std::set<std::string> names;
  for (size_t i = 0; i < stress.size(); ++i) {
    const Scenario& s = stress[i];
    SCOPED_TRACE(s.name);
    const std::string& family = StressFamilies()[i / 5];
    EXPECT_EQ(s.name, "stress-" + family + "-" + std::to_string(i % 5));
    names.insert(s.name);
    EXPECT_TRUE(ValidateScenario(s).ok()) << ValidateScenario(s).message();
    EXPECT_TRUE(HasCollisionFreePath(s, params));
    EXPECT_GE(s.goal.norm(), 8.0 - 1e-3);
    for (const auto& o : s.obstacles) {
      EXPECT_GE(o.SignedDistance(s.start), params.endpoint_clearance);
      EXPECT_GE(o.SignedDistance(s.goal), params.endpoint_clearance);
    }
    const int count = static_cast<int>(s.obstacles.size());
    if (family == "dense") {
      EXPECT_GE(count, 10);
      EXPECT_LE(count, 14);
    }
    if (family == "behind") {
      ASSERT_TRUE(s.start_heading.has_value());
      const double to_goal = std::atan2(s.goal.y(), s.goal.x());
      EXPECT_GE(std::abs(WrapAngle(*s.start_heading - to_goal)), kPi / 2 - 1e-3);  // the goal is beside or behind
    }
    if (family == "large") {
      int large = 0;
      for (const auto& o : s.obstacles) large += o.type() == ShapeType::kCircle && o.circle().radius >= 1.4;
      EXPECT_GE(large, 2);
    }
    if (family == "trap") EXPECT_GE(count, 3);      // the U's three walls
    if (family == "corridor") EXPECT_EQ(count, 4);  // two walls and two blocks
    // The U lies across the straight line: walking straight at the goal ends inside it.
    if (family == "trap") EXPECT_TRUE(StraightLineBlocked(s));
  }
  EXPECT_EQ(names.size(), 30u);
}

TEST(GeneratorTest, WallsSuiteHasFourFamiliesOfFifteenSolvableScenarios) {
  const std::vector<Scenario> walls = EmbeddedSuite("walls").value();
  ASSERT_EQ(walls.size(), 60u);
  EXPECT_EQ(SuiteText(walls), SuiteText(GenerateSuite(SuiteKind::kWalls, kWallsSeed)));  // deterministic
  EXPECT_NE(SuiteText(walls), SuiteText(GenerateSuite(SuiteKind::kWalls, kWallsSeed + 1)));
  EXPECT_EQ(WallsFamilies(), (std::vector<std::string>{"scattered", "block", "elbow", "stagger"}));
  const GeneratorParams params;
  std::set<std::string> names;
  int blocked_block = 0, blocked_elbow = 0, blocked_stagger = 0;
  for (size_t i = 0; i < walls.size(); ++i) {
    const Scenario& s = walls[i];
    SCOPED_TRACE(s.name);
    const std::string& family = WallsFamilies()[i / kWallsPerFamily];
    EXPECT_EQ(s.name, "walls-" + family + "-" + std::to_string(i % kWallsPerFamily));
    names.insert(s.name);
    EXPECT_TRUE(ValidateScenario(s).ok()) << ValidateScenario(s).message();
    EXPECT_TRUE(HasCollisionFreePath(s, params));
    EXPECT_FALSE(s.start_heading.has_value());
    EXPECT_GE(s.goal.norm(), 8.0 - 1e-3);
    EXPECT_LE(s.goal.norm(), 11.0 + 1e-3);
    EXPECT_GE(s.goal.minCoeff(), -1e-3);  // the goal lies in the obstacle quadrant
    for (const auto& o : s.obstacles) {
      EXPECT_GE(o.SignedDistance(s.start), params.endpoint_clearance);
      EXPECT_GE(o.SignedDistance(s.goal), params.endpoint_clearance);
    }
    // Walls are 0.3 m thick rectangles: count the obstacles that are long four-vertex polygons.
    int wall_count = 0;
    for (const auto& o : s.obstacles) {
      if (o.type() != ShapeType::kPolygon || o.polygon().vertices.size() != 4) continue;
      const auto& v = o.polygon().vertices;
      const double a = (v[1] - v[0]).norm(), b = (v[2] - v[1]).norm();
      wall_count += std::min(a, b) < 0.31 && std::max(a, b) >= 1.5 - 1e-3;
    }
    const int count = static_cast<int>(s.obstacles.size());
    if (family == "scattered") {
      EXPECT_GE(wall_count, 2);
      EXPECT_LE(count, 6);
    }
    if (family == "block") {
      EXPECT_GE(wall_count, 1);
      EXPECT_GE(count, 2);
      EXPECT_LE(count, 4);
      blocked_block += StraightLineBlocked(s);
    }
    if (family == "elbow") {
      EXPECT_GE(wall_count, 2);
      blocked_elbow += StraightLineBlocked(s);
    }
    if (family == "stagger") {
      EXPECT_GE(wall_count, 2);
      EXPECT_LE(count, 3);
      blocked_stagger += StraightLineBlocked(s);
    }
  }
  EXPECT_EQ(names.size(), 60u);
  // Block, elbow and stagger put their walls across the straight line (the random obstacles only add to it).
  EXPECT_EQ(blocked_elbow, kWallsPerFamily);
  EXPECT_EQ(blocked_stagger, kWallsPerFamily);
  EXPECT_GE(blocked_block, kWallsPerFamily - 3);  // a block offset by up to 1.5 m may leave the line free
  // No scenario of the walls suite has the name of one of the evaluated suites'.
  for (const char* other : {"train", "unseen", "stress"}) {
    const std::vector<Scenario> suite = EmbeddedSuite(other).value();  // the loop must not outlive it
    for (const auto& s : suite) EXPECT_EQ(names.count(s.name), 0u);
  }
}

TEST(GeneratorTest, NamedSuitesListEverySuiteWithItsSeed) {
  ASSERT_EQ(NamedSuites().size(), 4u);
  EXPECT_EQ(FindNamedSuite("walls")->kind, SuiteKind::kWalls);
  EXPECT_EQ(FindNamedSuite("walls")->default_seed, kWallsSeed);
  EXPECT_EQ(FindNamedSuite("stress")->default_seed, kStressSeed);
  EXPECT_FALSE(FindNamedSuite("Train").has_value());
  EXPECT_EQ(NamedSuiteList(), "train, unseen, stress or walls");
}

TEST(GeneratorTest, GoldenFirstObstaclesOfTheEmbeddedSuites) {
  // Golden values observed from the generator when this test was written: any change of the
  // generator, its parameters, seeds or RNG breaks the embedded suites and must fail here.
  const Scenario& unseen0 = UnseenSuite()[0];
  ASSERT_EQ(unseen0.obstacles.size(), 8u);
  const Obstacle& first = unseen0.obstacles[0];
  ASSERT_EQ(first.type(), ShapeType::kPolygon);
  const std::vector<Eigen::Vector2d> expected_vertices = {{2.347, 7.174}, {2.088, 7.377}, {1.474, 6.75},
                                                          {1.631, 6.276}, {1.797, 6.331}, {1.944, 6.16}};
  EXPECT_EQ(first.polygon().vertices, expected_vertices);
  ASSERT_EQ(unseen0.obstacles[1].type(), ShapeType::kCircle);
  EXPECT_EQ(unseen0.obstacles[1].circle().center, Eigen::Vector2d(1.938, 5.414));
  EXPECT_EQ(unseen0.obstacles[1].circle().radius, 0.54);
  ASSERT_EQ(unseen0.obstacles[7].type(), ShapeType::kEllipse);
  EXPECT_EQ(unseen0.obstacles[7].ellipse().center, Eigen::Vector2d(6.644, 8.693));
  EXPECT_EQ(unseen0.obstacles[7].ellipse().radii, Eigen::Vector2d(0.593, 0.337));
  EXPECT_EQ(unseen0.obstacles[7].ellipse().angle, -0.973);

  EXPECT_EQ(TrainSuite()[0].goal, Eigen::Vector2d(3.553, 5.761));
  EXPECT_TRUE(TrainSuite()[0].obstacles.empty());
  const Scenario& train10 = TrainSuite()[10];
  EXPECT_EQ(train10.goal, Eigen::Vector2d(8.317, 2.788));
  ASSERT_EQ(train10.obstacles.size(), 1u);
  ASSERT_EQ(train10.obstacles[0].type(), ShapeType::kEllipse);
  EXPECT_EQ(train10.obstacles[0].ellipse().center, Eigen::Vector2d(8.179, 4.761));
  EXPECT_EQ(train10.obstacles[0].ellipse().radii, Eigen::Vector2d(0.636, 0.488));
  EXPECT_EQ(train10.obstacles[0].ellipse().angle, 0.303);
}

// ---------------------------------------------------------------------------------------------
// Collision-free path check

// Goal (5, 5) inside a ring of 16 circles of radius 0.5 on a 2 m ring; neighbours are 0.78 m apart,
// so the circles overlap. `skip` leaves out that many adjacent circles to open a gap.
Scenario RingAroundGoal(int skip) {
  Scenario s;
  s.name = "ring";
  s.goal = {5.0, 5.0};
  for (int i = skip; i < 16; ++i) {
    const double a = 2.0 * kPi * i / 16;
    s.obstacles.push_back(Obstacle::MakeCircle({{5.0 + 2.0 * std::cos(a), 5.0 + 2.0 * std::sin(a)}, 0.5}).value());
  }
  return s;
}

TEST(CollisionFreePathTest, GoalEnclosedByARingIsUnreachable) {
  const Scenario closed = RingAroundGoal(0);
  ASSERT_TRUE(ValidateScenario(closed).ok());
  EXPECT_FALSE(HasCollisionFreePath(closed, GeneratorParams{}));
  // One missing circle leaves a 0.53 m gap between surfaces: narrower than 2 x 0.30 m inflation.
  EXPECT_FALSE(HasCollisionFreePath(RingAroundGoal(1), GeneratorParams{}));
  // Two missing circles leave 1.22 m: passable.
  EXPECT_TRUE(HasCollisionFreePath(RingAroundGoal(2), GeneratorParams{}));
  // With little inflation the 0.53 m gap is passable too.
  GeneratorParams thin;
  thin.path_inflation = 0.05;
  EXPECT_TRUE(HasCollisionFreePath(RingAroundGoal(1), thin));
}

TEST(CollisionFreePathTest, EndpointsTooCloseToAnObstacleFail) {
  Scenario s;
  s.goal = {6.0, 6.0};
  EXPECT_TRUE(HasCollisionFreePath(s, GeneratorParams{}));  // empty world
  // Goal 0.1 m from a circle: inside the 0.30 m inflation.
  s.obstacles.push_back(Obstacle::MakeCircle({{6.6, 6.0}, 0.5}).value());
  EXPECT_FALSE(HasCollisionFreePath(s, GeneratorParams{}));
  s.obstacles[0] = Obstacle::MakeCircle({{7.0, 6.0}, 0.5}).value();
  EXPECT_TRUE(HasCollisionFreePath(s, GeneratorParams{}));
}

TEST(CollisionFreePathTest, AWallAcrossTheAreaIsBypassedOutsideIt) {
  // A wall across the whole area, from x = -1 to 11: the robot may walk 2 m outside the area.
  Scenario s;
  s.goal = {5.0, 9.0};
  s.obstacles.push_back(Obstacle::MakePolygon(Polygon{{{-1.0, 4.8}, {11.0, 4.8}, {11.0, 5.2}, {-1.0, 5.2}}}).value());
  EXPECT_TRUE(HasCollisionFreePath(s, GeneratorParams{}));
  // A wall past the margin on both sides blocks.
  s.obstacles[0] = Obstacle::MakePolygon(Polygon{{{-3.0, 4.8}, {13.0, 4.8}, {13.0, 5.2}, {-3.0, 5.2}}}).value();
  EXPECT_FALSE(HasCollisionFreePath(s, GeneratorParams{}));
}

// ---------------------------------------------------------------------------------------------
// Random draws

// The first two draws of RandomObstacle, rounded to 1 mm, in draw order.
std::pair<double, double> PeekCentreDraws(const DeterministicRng& rng, const GeneratorParams& params) {
  DeterministicRng peek = rng;
  const double first = std::round(peek.Uniform(params.center_min, params.center_max) * 1000.0) / 1000.0;
  const double second = std::round(peek.Uniform(params.center_min, params.center_max) * 1000.0) / 1000.0;
  return {first, second};
}

Eigen::Vector2d CentreOf(const Obstacle& o) {
  return o.type() == ShapeType::kCircle ? o.circle().center : o.ellipse().center;
}

TEST(RandomObstacleTest, CentreIsTheFirstDrawForXAndTheSecondForY) {
  // The suites must be identical on every machine (generator.h). If the two centre draws are
  // arguments of one call, their order is unspecified in C++ and differs between compilers (GCC
  // evaluates right to left, Clang left to right), so x must be drawn first, by construction.
  GeneratorParams params;
  DeterministicRng rng(42);
  int checked = 0, wrong = 0;
  for (int i = 0; i < 50; ++i) {
    const auto [first, second] = PeekCentreDraws(rng, params);
    const Obstacle o = RandomObstacle(rng, params);
    if (o.type() == ShapeType::kPolygon) continue;
    ++checked;
    if (CentreOf(o) == Eigen::Vector2d(first, second)) continue;
    if (wrong++ == 0) {
      ADD_FAILURE() << "draw " << i << ": centre (" << CentreOf(o).transpose() << "), draws in order (" << first
                    << " " << second << ")";
    }
  }
  EXPECT_GT(checked, 20);
  EXPECT_EQ(wrong, 0) << "of " << checked << " circles and ellipses";
}

TEST(RandomObstacleTest, ShapesStayInTheirRangesAroundTheDrawnCentre) {
  GeneratorParams params;
  DeterministicRng rng(42);
  int counts[3] = {0, 0, 0};
  for (int i = 0; i < 300; ++i) {
    // Order-independent: the centre is made of the first two draws, in one order or the other.
    const auto [first, second] = PeekCentreDraws(rng, params);
    const Eigen::Vector2d in_order(first, second), swapped(second, first);
    const Obstacle o = RandomObstacle(rng, params);
    ++counts[static_cast<int>(o.type())];
    if (o.type() != ShapeType::kPolygon) {
      EXPECT_TRUE(CentreOf(o) == in_order || CentreOf(o) == swapped) << "draw " << i;
      continue;
    }
    // radius U[0.4, 1.2] scaled by U[0.6, 1.0], vertices rounded to 1 mm.
    auto within_ring = [&](const Eigen::Vector2d& centre) {
      for (const auto& v : o.polygon().vertices) {
        const double r = (v - centre).norm();
        if (r < 0.6 * params.polygon_radius_min - 1e-3 || r > params.polygon_radius_max + 1e-3) return false;
      }
      return true;
    };
    EXPECT_TRUE(within_ring(in_order) || within_ring(swapped)) << "draw " << i;
    EXPECT_GE(o.polygon().vertices.size(), 3u);
    EXPECT_LE(o.polygon().vertices.size(), 7u);
  }
  for (int c : counts) EXPECT_GT(c, 60);  // each type about a third of the draws
}

TEST(DeterministicRngTest, RangesAndReproducibility) {
  DeterministicRng a(7), b(7);
  for (int i = 0; i < 1000; ++i) {
    const double u = a.Uniform(-2.0, 3.0);
    EXPECT_EQ(u, b.Uniform(-2.0, 3.0));
    EXPECT_GE(u, -2.0);
    EXPECT_LT(u, 3.0);
  }
  std::set<int> seen;
  for (int i = 0; i < 1000; ++i) {
    const int k = a.UniformInt(3, 7);
    EXPECT_GE(k, 3);
    EXPECT_LE(k, 7);
    seen.insert(k);
  }
  EXPECT_EQ(seen.size(), 5u);
  double sum = 0.0, sum2 = 0.0;
  constexpr int kDraws = 20000;
  for (int i = 0; i < kDraws; ++i) {
    const double x = a.Normal(1.0, 2.0);
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / kDraws;
  EXPECT_NEAR(mean, 1.0, 0.1);
  EXPECT_NEAR(std::sqrt(sum2 / kDraws - mean * mean), 2.0, 0.1);
  // Seeds mixed with different indices give different streams.
  EXPECT_NE(MixSeed(1, 0), MixSeed(1, 1));
  EXPECT_NE(MixSeed(1, 0), MixSeed(2, 0));
  EXPECT_EQ(MixSeed(5, 3), MixSeed(5, 3));
}

}  // namespace
}  // namespace carrot
