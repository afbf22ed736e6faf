// Scenario files (SPEC 2): parsing every field, lists, round trips, one test per kind of error
// (each message must name the file, the entry and the problem), suites on disk.
#include "carrot/world/scenario_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "carrot/world/generator.h"

namespace carrot {
namespace {

// Message check that prints the whole message on failure.
#define EXPECT_CONTAINS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << "\"" << (part) << "\" not in: " << (text)

constexpr char kSpecExample[] = R"(name: unseen-07
start: {x: 0.0, y: 0.0, heading: 0.785}   # heading optional
goal: {x: 10.0, y: 10.0}
obstacles:
  - {type: circle, center: [3.0, 4.0], radius: 0.6}
  - {type: ellipse, center: [6.0, 5.0], radii: [0.8, 0.4], angle: 0.3}
  - {type: polygon, vertices: [[1, 1], [2, 1], [1.5, 2]]}
)";

// Parses `text` expecting an error; returns its message.
std::string ErrorOf(const std::string& text, const std::string& source = "bad_scenario.yaml") {
  const auto parsed = ParseScenarios(text, source);
  EXPECT_FALSE(parsed.ok()) << "accepted:\n" << text;
  return parsed.ok() ? std::string() : parsed.status().message();
}

// A valid scenario whose obstacle list is `obstacles` (YAML flow entries, one per line).
std::string WithObstacles(const std::string& obstacles) {
  return "name: s\nstart: {x: 0.0, y: 0.0}\ngoal: {x: 10.0, y: 10.0}\nobstacles:\n" + obstacles;
}

constexpr char kGoodCircle[] = "  - {type: circle, center: [3.0, 4.0], radius: 0.6}\n";

std::filesystem::path FreshTempDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / name;
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(ScenarioIoTest, ParsesTheSpecExampleFieldByField) {
  const auto parsed = ParseScenarios(kSpecExample, "unseen-07.yaml");
  ASSERT_TRUE(parsed.ok()) << parsed.status().message();
  ASSERT_EQ(parsed->size(), 1u);
  const Scenario& s = parsed->front();
  EXPECT_EQ(s.name, "unseen-07");
  EXPECT_DOUBLE_EQ(s.start.x(), 0.0);
  EXPECT_DOUBLE_EQ(s.start.y(), 0.0);
  ASSERT_TRUE(s.start_heading.has_value());
  EXPECT_DOUBLE_EQ(*s.start_heading, 0.785);
  EXPECT_DOUBLE_EQ(s.InitialHeading(), 0.785);
  EXPECT_DOUBLE_EQ(s.goal.x(), 10.0);
  EXPECT_DOUBLE_EQ(s.goal.y(), 10.0);
  ASSERT_EQ(s.obstacles.size(), 3u);

  ASSERT_EQ(s.obstacles[0].type(), ShapeType::kCircle);
  EXPECT_DOUBLE_EQ(s.obstacles[0].circle().center.x(), 3.0);
  EXPECT_DOUBLE_EQ(s.obstacles[0].circle().center.y(), 4.0);
  EXPECT_DOUBLE_EQ(s.obstacles[0].circle().radius, 0.6);

  ASSERT_EQ(s.obstacles[1].type(), ShapeType::kEllipse);
  EXPECT_DOUBLE_EQ(s.obstacles[1].ellipse().center.x(), 6.0);
  EXPECT_DOUBLE_EQ(s.obstacles[1].ellipse().center.y(), 5.0);
  EXPECT_DOUBLE_EQ(s.obstacles[1].ellipse().radii.x(), 0.8);
  EXPECT_DOUBLE_EQ(s.obstacles[1].ellipse().radii.y(), 0.4);
  EXPECT_DOUBLE_EQ(s.obstacles[1].ellipse().angle, 0.3);

  ASSERT_EQ(s.obstacles[2].type(), ShapeType::kPolygon);
  const auto& vertices = s.obstacles[2].polygon().vertices;
  ASSERT_EQ(vertices.size(), 3u);
  // Already counter-clockwise, so kept in file order.
  EXPECT_EQ(vertices[0], Eigen::Vector2d(1.0, 1.0));
  EXPECT_EQ(vertices[1], Eigen::Vector2d(2.0, 1.0));
  EXPECT_EQ(vertices[2], Eigen::Vector2d(1.5, 2.0));
}

TEST(ScenarioIoTest, HeadingIsOptionalAndDefaultsToFacingTheGoal) {
  const auto parsed = ParseScenarios("start: {x: 0.0, y: 0.0}\ngoal: {x: 0.0, y: 5.0}\n", "north.yaml");
  ASSERT_TRUE(parsed.ok()) << parsed.status().message();
  const Scenario& s = parsed->front();
  EXPECT_FALSE(s.start_heading.has_value());
  EXPECT_NEAR(s.InitialHeading(), M_PI / 2, 1e-12);
  EXPECT_TRUE(s.obstacles.empty());
  EXPECT_EQ(s.name, "north");  // without a name field the file stem names the scenario
}

TEST(ScenarioIoTest, ParsesAListOfTwoScenarios) {
  const std::string text = R"(- name: first
  start: {x: 0.0, y: 0.0}
  goal: {x: 7.0, y: 1.0}
  obstacles:
    - {type: circle, center: [3.0, 0.5], radius: 0.4}
- name: second
  start: {x: 1.0, y: 2.0, heading: -1.5}
  goal: {x: 9.0, y: 9.5}
  obstacles: []
)";
  const auto parsed = ParseScenarios(text, "pair.yaml");
  ASSERT_TRUE(parsed.ok()) << parsed.status().message();
  ASSERT_EQ(parsed->size(), 2u);
  EXPECT_EQ((*parsed)[0].name, "first");
  EXPECT_EQ((*parsed)[0].goal, Eigen::Vector2d(7.0, 1.0));
  ASSERT_EQ((*parsed)[0].obstacles.size(), 1u);
  EXPECT_DOUBLE_EQ((*parsed)[0].obstacles[0].circle().radius, 0.4);
  EXPECT_FALSE((*parsed)[0].start_heading.has_value());
  EXPECT_EQ((*parsed)[1].name, "second");
  EXPECT_EQ((*parsed)[1].start, Eigen::Vector2d(1.0, 2.0));
  EXPECT_DOUBLE_EQ((*parsed)[1].start_heading.value_or(0.0), -1.5);
  EXPECT_EQ((*parsed)[1].goal, Eigen::Vector2d(9.0, 9.5));
  EXPECT_TRUE((*parsed)[1].obstacles.empty());
}

TEST(ScenarioIoTest, ErrorInASecondListEntryNamesThatEntry) {
  const std::string text = R"(- name: first
  start: {x: 0.0, y: 0.0}
  goal: {x: 7.0, y: 1.0}
- name: second
  start: {x: 0.0, y: 0.0}
  goal: {x: 7.0, y: 1.0}
  obstacles:
    - {type: circle, center: [3.0, 0.5]}
)";
  const std::string message = ErrorOf(text, "pair.yaml");
  EXPECT_CONTAINS(message, "pair.yaml");
  EXPECT_CONTAINS(message, "[1].obstacles[0]");
  EXPECT_CONTAINS(message, "radius");
  EXPECT_CONTAINS(message, "missing field");
}

void ExpectSameScenario(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.start, b.start);
  EXPECT_EQ(a.start_heading, b.start_heading);
  EXPECT_EQ(a.goal, b.goal);
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (size_t i = 0; i < a.obstacles.size(); ++i) {
    const Obstacle& x = a.obstacles[i];
    const Obstacle& y = b.obstacles[i];
    ASSERT_EQ(x.type(), y.type()) << "obstacle " << i;
    switch (x.type()) {
      case ShapeType::kCircle:
        EXPECT_EQ(x.circle().center, y.circle().center);
        EXPECT_EQ(x.circle().radius, y.circle().radius);
        break;
      case ShapeType::kEllipse:
        EXPECT_EQ(x.ellipse().center, y.ellipse().center);
        EXPECT_EQ(x.ellipse().radii, y.ellipse().radii);
        EXPECT_EQ(x.ellipse().angle, y.ellipse().angle);
        break;
      case ShapeType::kPolygon:
        EXPECT_EQ(x.polygon().vertices, y.polygon().vertices);
        break;
    }
  }
}

TEST(ScenarioIoTest, RoundTripKeepsEveryNumberExactly) {
  // Numbers with no short decimal form must survive bit for bit.
  Scenario scenario;
  scenario.name = "round-trip";
  scenario.start = {0.1 + 0.2, -1.0 / 3.0};
  scenario.start_heading = 2.0 / 3.0 * M_PI;
  scenario.goal = {9.87654321987, 1e-7};
  scenario.obstacles.push_back(Obstacle::MakeCircle({{3.0, 4.0}, std::sqrt(0.5)}).value());
  Ellipse ellipse;
  ellipse.center = {6.000000000001, 5.0};
  ellipse.radii = {0.8, 1.0 / 7.0};
  ellipse.angle = -0.3;
  scenario.obstacles.push_back(Obstacle::MakeEllipse(ellipse).value());
  scenario.obstacles.push_back(
      Obstacle::MakePolygon(Polygon{{{1.0, 1.0}, {2.0 + 1e-9, 1.0}, {1.5, 2.0 / 3.0 + 1.0}, {1.2, 1.5}}}).value());
  const std::string yaml = ScenarioToYaml(scenario);
  const auto parsed = ParseScenarios(yaml, "round-trip.yaml");
  ASSERT_TRUE(parsed.ok()) << parsed.status().message() << "\n" << yaml;
  ASSERT_EQ(parsed->size(), 1u);
  ExpectSameScenario(parsed->front(), scenario);
  // Writing the parsed scenario again gives the same text.
  EXPECT_EQ(ScenarioToYaml(parsed->front()), yaml);
}

TEST(ScenarioIoTest, RoundTripOfTheSpecExampleAndAGeneratedSuite) {
  const auto parsed = ParseScenarios(kSpecExample, "unseen-07.yaml");
  ASSERT_TRUE(parsed.ok());
  const auto again = ParseScenarios(ScenarioToYaml(parsed->front()), "unseen-07.yaml");
  ASSERT_TRUE(again.ok()) << again.status().message();
  ExpectSameScenario(again->front(), parsed->front());

  for (const Scenario& scenario : GenerateSuite(SuiteKind::kUnseen, kUnseenSeed)) {
    const auto read = ParseScenarios(ScenarioToYaml(scenario), scenario.name + ".yaml");
    ASSERT_TRUE(read.ok()) << read.status().message();
    ExpectSameScenario(read->front(), scenario);
  }
}

TEST(ScenarioIoTest, RoundTripKeepsNamesThatNeedQuoting) {
  // A file called "corridor #2.yaml" names its scenario "corridor #2"; writing it back must not turn
  // the "#2" into a YAML comment, nor a ": " into a mapping.
  for (const std::string name : {"corridor #2", "a: b", "[x]"}) {
    Scenario scenario;
    scenario.name = name;
    scenario.goal = {5.0, 5.0};
    const auto parsed = ParseScenarios(ScenarioToYaml(scenario), "names.yaml");
    ASSERT_TRUE(parsed.ok()) << name << ": " << parsed.status().message() << "\n" << ScenarioToYaml(scenario);
    EXPECT_EQ(parsed->front().name, name) << ScenarioToYaml(scenario);
  }
}

// ---------------------------------------------------------------------------------------------
// One test per kind of error (SPEC 2): file, entry and problem in the message.

TEST(ScenarioIoErrorTest, UnknownObstacleType) {
  const std::string message = ErrorOf(WithObstacles(std::string(kGoodCircle) +
                                                    "  - {type: square, center: [5.0, 5.0], side: 1.0}\n"));
  EXPECT_CONTAINS(message, "bad_scenario.yaml");
  EXPECT_CONTAINS(message, "obstacles[1]");
  EXPECT_CONTAINS(message, "unknown type");
  EXPECT_CONTAINS(message, "square");
}

TEST(ScenarioIoErrorTest, MissingRadius) {
  const std::string message =
      ErrorOf(WithObstacles(std::string(kGoodCircle) + "  - {type: circle, center: [5.0, 5.0]}\n"));
  EXPECT_CONTAINS(message, "bad_scenario.yaml");
  EXPECT_CONTAINS(message, "obstacles[1]");
  EXPECT_CONTAINS(message, "radius");
  EXPECT_CONTAINS(message, "missing field");
}

TEST(ScenarioIoErrorTest, MissingObstacleType) {
  const std::string message = ErrorOf(WithObstacles("  - {center: [5.0, 5.0], radius: 0.5}\n"));
  EXPECT_CONTAINS(message, "bad_scenario.yaml");
  EXPECT_CONTAINS(message, "obstacles[0]");
  EXPECT_CONTAINS(message, "type");
  EXPECT_CONTAINS(message, "missing field");
}

TEST(ScenarioIoErrorTest, MissingGoal) {
  const std::string message = ErrorOf("name: s\nstart: {x: 0.0, y: 0.0}\nobstacles: []\n");
  EXPECT_CONTAINS(message, "bad_scenario.yaml");
  EXPECT_CONTAINS(message, "goal");
  EXPECT_CONTAINS(message, "missing field");
}

TEST(ScenarioIoErrorTest, MissingGoalCoordinate) {
  const std::string message = ErrorOf("start: {x: 0.0, y: 0.0}\ngoal: {x: 10.0}\n");
  EXPECT_CONTAINS(message, "bad_scenario.yaml");
  EXPECT_CONTAINS(message, "goal.y");
  EXPECT_CONTAINS(message, "missing field");
}

TEST(ScenarioIoErrorTest, WrongArityOfCenter) {
  const std::string message =
      ErrorOf(WithObstacles(std::string(kGoodCircle) + "  - {type: circle, center: [5.0, 5.0, 1.0], radius: 0.5}\n"));
  EXPECT_CONTAINS(message, "bad_scenario.yaml");
  EXPECT_CONTAINS(message, "obstacles[1].center");
  EXPECT_CONTAINS(message, "wrong arity");
  EXPECT_CONTAINS(message, "3");
}

TEST(ScenarioIoErrorTest, WrongArityOfPolygonVertex) {
  const std::string message =
      ErrorOf(WithObstacles("  - {type: polygon, vertices: [[1, 1], [2, 1], [1.5]]}\n"));
  EXPECT_CONTAINS(message, "bad_scenario.yaml");
  EXPECT_CONTAINS(message, "obstacles[0].vertices[2]");
  EXPECT_CONTAINS(message, "wrong arity");
}

TEST(ScenarioIoErrorTest, NotANumber) {
  const std::string message =
      ErrorOf(WithObstacles(std::string(kGoodCircle) + "  - {type: circle, center: [5.0, 5.0], radius: .nan}\n"));
  EXPECT_CONTAINS(message, "bad_scenario.yaml");
  EXPECT_CONTAINS(message, "obstacles[1].radius");
  EXPECT_CONTAINS(message, "non-finite");
}

TEST(ScenarioIoErrorTest, InfiniteNumber) {
  const std::string message =
      ErrorOf(WithObstacles("  - {type: ellipse, center: [5.0, -.inf], radii: [0.5, 0.3]}\n"));
  EXPECT_CONTAINS(message, "bad_scenario.yaml");
  EXPECT_CONTAINS(message, "obstacles[0].center");
  EXPECT_CONTAINS(message, "non-finite");

  const std::string goal_message = ErrorOf("start: {x: 0.0, y: 0.0}\ngoal: {x: .inf, y: 1.0}\n");
  EXPECT_CONTAINS(goal_message, "goal.x");
  EXPECT_CONTAINS(goal_message, "non-finite");

  const std::string heading_message = ErrorOf("start: {x: 0.0, y: 0.0, heading: .nan}\ngoal: {x: 5.0, y: 1.0}\n");
  EXPECT_CONTAINS(heading_message, "start.heading");
  EXPECT_CONTAINS(heading_message, "non-finite");
}

TEST(ScenarioIoErrorTest, CoordinatesOutsideTheWorldAreRefused) {
  // A goal at 1e308 m once reached ALGLIB as an overflow and aborted the run.
  const std::string huge = ErrorOf("start: {x: 0.0, y: 0.0}\ngoal: {x: 1e308, y: 10}\n");
  EXPECT_CONTAINS(huge, "bad_scenario.yaml");
  EXPECT_CONTAINS(huge, "goal");
  EXPECT_CONTAINS(huge, "outside the world");
  // 100 km away: once an RRT over a 100 km box for minutes, now refused at once.
  EXPECT_CONTAINS(ErrorOf("start: {x: 0.0, y: 0.0}\ngoal: {x: 100000, y: 0}\n"), "outside the world");
  EXPECT_CONTAINS(ErrorOf("start: {x: -501, y: 0.0}\ngoal: {x: 1, y: 0}\n"), "start: outside the world");
  const std::string obstacle = ErrorOf(WithObstacles("  - {type: circle, center: [499.5, 0], radius: 1}\n"));
  EXPECT_CONTAINS(obstacle, "obstacles[0]: reaches outside the world");
  // The edge itself is inside.
  EXPECT_TRUE(ParseScenarios("start: {x: -500, y: 500}\ngoal: {x: 500, y: -500}\n", "edge.yaml").ok());
}

TEST(ScenarioIoErrorTest, NumberThatIsText) {
  const std::string message =
      ErrorOf(WithObstacles("  - {type: circle, center: [5.0, 5.0], radius: big}\n"));
  EXPECT_CONTAINS(message, "bad_scenario.yaml");
  EXPECT_CONTAINS(message, "obstacles[0].radius");
  EXPECT_CONTAINS(message, "expected a number");
}

TEST(ScenarioIoErrorTest, DegenerateShapes) {
  const std::string zero_radius =
      ErrorOf(WithObstacles(std::string(kGoodCircle) + "  - {type: circle, center: [5.0, 5.0], radius: 0.0}\n"));
  EXPECT_CONTAINS(zero_radius, "bad_scenario.yaml");
  EXPECT_CONTAINS(zero_radius, "obstacles[1]");
  EXPECT_CONTAINS(zero_radius, "degenerate");

  const std::string negative_radii = ErrorOf(WithObstacles("  - {type: ellipse, center: [5.0, 5.0], radii: [0.5, -0.2]}\n"));
  EXPECT_CONTAINS(negative_radii, "obstacles[0]");
  EXPECT_CONTAINS(negative_radii, "degenerate");

  const std::string bow_tie =
      ErrorOf(WithObstacles("  - {type: polygon, vertices: [[4, 4], [6, 6], [6, 4], [4, 5]]}\n"));
  EXPECT_CONTAINS(bow_tie, "obstacles[0]");
  EXPECT_CONTAINS(bow_tie, "degenerate");

  const std::string two_vertices = ErrorOf(WithObstacles("  - {type: polygon, vertices: [[4, 4], [6, 6]]}\n"));
  EXPECT_CONTAINS(two_vertices, "obstacles[0]");
  EXPECT_CONTAINS(two_vertices, "degenerate");
}

TEST(ScenarioIoErrorTest, StartInsideAnObstacle) {
  const std::string message =
      ErrorOf(WithObstacles(std::string(kGoodCircle) + "  - {type: circle, center: [0.2, 0.1], radius: 0.5}\n"));
  EXPECT_CONTAINS(message, "bad_scenario.yaml");
  EXPECT_CONTAINS(message, "obstacles[1]");
  EXPECT_CONTAINS(message, "start lies inside");
}

TEST(ScenarioIoErrorTest, GoalInsideAnObstacle) {
  const std::string message = ErrorOf(WithObstacles(
      std::string(kGoodCircle) + "  - {type: polygon, vertices: [[9, 9], [11, 9], [11, 11], [9, 11]]}\n"));
  EXPECT_CONTAINS(message, "bad_scenario.yaml");
  EXPECT_CONTAINS(message, "obstacles[1]");
  EXPECT_CONTAINS(message, "goal lies inside");
}

// Fuzz finding (fuzz/fuzz_scenario.cc): a name with a NUL byte was accepted, and the name
// becomes file names (WriteSuite, a run's trajectories).
TEST(ScenarioIoErrorTest, NameUnusableAsAFileName) {
  constexpr char kNul[] = "name: \x9e\0rin-10\nstart: {x: 0.0, y: 0.0}\ngoal: {x: 7.3, y: 2.8}\n";
  const std::string nul = ErrorOf(std::string(kNul, sizeof(kNul) - 1));
  EXPECT_CONTAINS(nul, "bad_scenario.yaml: name: control character");
  for (const std::string name : {"a/b", "..", "''", "\"tab\\there\"", "[1, 2]"}) {
    const std::string message = ErrorOf("name: " + name + "\nstart: [0, 0]\ngoal: [5, 5]\n");
    EXPECT_CONTAINS(message, "bad_scenario.yaml: name: ");
  }
  EXPECT_CONTAINS(ErrorOf("- name: ok\n  start: [0, 0]\n  goal: [5, 5]\n- name: x/y\n  start: [0, 0]\n  goal: [5, 5]\n"),
                  "bad_scenario.yaml: [1].name: must be usable as a file name");
}

TEST(ScenarioIoErrorTest, FieldGivenTwice) {
  const std::string twice = ErrorOf("start: {x: 0.0, y: 0.0}\ngoal: {x: 5.0, y: 1.0}\ngoal: {x: 6.0, y: 1.0}\n");
  EXPECT_CONTAINS(twice, "bad_scenario.yaml");
  EXPECT_CONTAINS(twice, "goal: given twice");
}

TEST(ScenarioIoErrorTest, UnknownField) {
  const std::string top = ErrorOf("start: {x: 0.0, y: 0.0}\ngoal: {x: 5.0, y: 1.0}\ncolour: red\n");
  EXPECT_CONTAINS(top, "bad_scenario.yaml");
  EXPECT_CONTAINS(top, "colour");
  EXPECT_CONTAINS(top, "unknown field");

  const std::string in_obstacle = ErrorOf(WithObstacles(
      std::string(kGoodCircle) + "  - {type: circle, center: [5.0, 5.0], radius: 0.5, height: 2.0}\n"));
  EXPECT_CONTAINS(in_obstacle, "bad_scenario.yaml");
  EXPECT_CONTAINS(in_obstacle, "obstacles[1].height");
  EXPECT_CONTAINS(in_obstacle, "unknown field");

  // A field of another shape type is unknown too (radius on an ellipse).
  const std::string wrong_shape_field =
      ErrorOf(WithObstacles("  - {type: ellipse, center: [5.0, 5.0], radii: [0.5, 0.2], radius: 1.0}\n"));
  EXPECT_CONTAINS(wrong_shape_field, "obstacles[0].radius");
  EXPECT_CONTAINS(wrong_shape_field, "unknown field");

  const std::string in_goal = ErrorOf("start: {x: 0.0, y: 0.0}\ngoal: {x: 5.0, y: 1.0, heading: 0.2}\n");
  EXPECT_CONTAINS(in_goal, "goal.heading");
  EXPECT_CONTAINS(in_goal, "unknown field");
}

TEST(ScenarioIoErrorTest, InvalidYamlSyntax) {
  const std::string message = ErrorOf("name: s\nstart: {x: 0.0, y: 0.0\ngoal: [1, 2\n");
  EXPECT_CONTAINS(message, "bad_scenario.yaml");
  EXPECT_CONTAINS(message, "invalid YAML");
  EXPECT_CONTAINS(message, "line");
}

TEST(ScenarioIoErrorTest, WrongKindOfNode) {
  const std::string obstacles_map = ErrorOf(
      "start: {x: 0.0, y: 0.0}\ngoal: {x: 5.0, y: 1.0}\nobstacles: {type: circle, center: [3, 3], radius: 1}\n");
  EXPECT_CONTAINS(obstacles_map, "obstacles");
  EXPECT_CONTAINS(obstacles_map, "expected a list");

  const std::string scalar_document = ErrorOf("just some text\n");
  EXPECT_CONTAINS(scalar_document, "bad_scenario.yaml");
  EXPECT_CONTAINS(scalar_document, "expected a scenario map");

  const std::string empty = ErrorOf("");
  EXPECT_CONTAINS(empty, "bad_scenario.yaml");
}

// ---------------------------------------------------------------------------------------------
// Suites on disk

TEST(ScenarioSuiteTest, LoadSuiteReadsAFolderWrittenByWriteSuite) {
  const std::filesystem::path dir = FreshTempDir("carrot_scenario_io_suite");
  const std::vector<Scenario> suite = GenerateSuite(SuiteKind::kTrain, kTrainSeed);
  const std::vector<Scenario> first(suite.begin(), suite.begin() + 12);  // includes 0- and 1-obstacle cases
  ASSERT_TRUE(WriteSuite(first, dir).ok());
  for (const auto& s : first) EXPECT_TRUE(std::filesystem::is_regular_file(dir / (s.name + ".yaml"))) << s.name;
  // Other files in the folder are ignored.
  std::ofstream(dir / "README.txt") << "not a scenario\n";

  const auto loaded = LoadSuite(dir.string());
  ASSERT_TRUE(loaded.ok()) << loaded.status().message();
  ASSERT_EQ(loaded->size(), first.size());
  for (size_t i = 0; i < first.size(); ++i) ExpectSameScenario((*loaded)[i], first[i]);  // sorted by name
  std::filesystem::remove_all(dir);
}

TEST(ScenarioSuiteTest, LoadSuiteReadsAYamlListFile) {
  const std::filesystem::path dir = FreshTempDir("carrot_scenario_io_list");
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "two.yaml";
  std::ofstream(file) << "- {start: {x: 0, y: 0}, goal: {x: 6, y: 1}}\n- {start: {x: 0, y: 0}, goal: {x: 1, y: 6}}\n";
  const auto loaded = LoadSuite(file.string());
  ASSERT_TRUE(loaded.ok()) << loaded.status().message();
  ASSERT_EQ(loaded->size(), 2u);
  EXPECT_EQ((*loaded)[0].goal, Eigen::Vector2d(6.0, 1.0));
  EXPECT_EQ((*loaded)[1].goal, Eigen::Vector2d(1.0, 6.0));
  EXPECT_NE((*loaded)[0].name, (*loaded)[1].name);  // list entries get distinct default names
  std::filesystem::remove_all(dir);
}

TEST(ScenarioSuiteTest, SuitesJoinedByPlusAreConcatenatedInOrder) {
  const std::filesystem::path dir = FreshTempDir("carrot_scenario_io_join");
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "one.yaml";
  std::ofstream(file) << "name: extra\nstart: {x: 0, y: 0}\ngoal: {x: 6, y: 1}\n";
  const auto joined = LoadSuite("train+walls+" + file.string());
  ASSERT_TRUE(joined.ok()) << joined.status().message();
  ASSERT_EQ(joined->size(), 50u + 60u + 1u);
  EXPECT_EQ((*joined)[0].name, "train-00");
  EXPECT_EQ((*joined)[50].name, "walls-scattered-0");
  EXPECT_EQ((*joined)[110].name, "extra");
  ExpectSameScenario((*joined)[77], EmbeddedSuite("walls").value()[27]);

  const auto bad = LoadSuite("train+no_such_suite_here");
  ASSERT_FALSE(bad.ok());
  EXPECT_CONTAINS(bad.status().message(), "no_such_suite_here: no such suite");
  EXPECT_CONTAINS(bad.status().message(), "train, unseen, stress or walls");
  std::filesystem::remove_all(dir);
}

TEST(ScenarioSuiteTest, ABadFileInAFolderNamesThatFile) {
  const std::filesystem::path dir = FreshTempDir("carrot_scenario_io_bad");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "a_good.yaml") << "start: {x: 0, y: 0}\ngoal: {x: 6, y: 1}\n";
  std::ofstream(dir / "b_bad.yaml") << WithObstacles("  - {type: blob, center: [3, 3]}\n");
  const auto loaded = LoadSuite(dir.string());
  ASSERT_FALSE(loaded.ok());
  EXPECT_CONTAINS(loaded.status().message(), "b_bad.yaml");
  EXPECT_CONTAINS(loaded.status().message(), "obstacles[0]");
  EXPECT_CONTAINS(loaded.status().message(), "unknown type");
  std::filesystem::remove_all(dir);
}

TEST(ScenarioSuiteTest, MissingPathAndEmptyFolderAreErrors) {
  const std::filesystem::path missing = std::filesystem::path(testing::TempDir()) / "carrot_no_such_suite_dir";
  std::filesystem::remove_all(missing);
  const auto loaded = LoadSuite(missing.string());
  ASSERT_FALSE(loaded.ok());
  EXPECT_CONTAINS(loaded.status().message(), "carrot_no_such_suite_dir");

  const std::filesystem::path empty = FreshTempDir("carrot_scenario_io_empty");
  std::filesystem::create_directories(empty);
  const auto from_empty = LoadSuite(empty.string());
  ASSERT_FALSE(from_empty.ok());
  EXPECT_CONTAINS(from_empty.status().message(), "carrot_scenario_io_empty");
  std::filesystem::remove_all(empty);
}

TEST(ScenarioSuiteTest, EmbeddedSuiteNames) {
  const auto train = LoadSuite("train");
  ASSERT_TRUE(train.ok());
  EXPECT_EQ(train->size(), 50u);
  const auto unseen = LoadSuite("unseen");
  ASSERT_TRUE(unseen.ok());
  EXPECT_EQ(unseen->size(), 25u);
}

}  // namespace
}  // namespace carrot
