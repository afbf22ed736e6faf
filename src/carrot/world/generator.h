#pragma once
// Random scenario generator and the two embedded suites (SPEC 2). Every draw goes through
// DeterministicRng, whose output is fixed by the C++ standard's mt19937_64 and our own
// integer-to-real conversion, so the suites are identical on every machine.
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "carrot/world/scenario.h"

namespace carrot {

class DeterministicRng {
 public:
  explicit DeterministicRng(uint64_t seed) : engine_(seed) {}
  double Uniform(double low, double high);  // [low, high)
  int UniformInt(int low, int high);        // [low, high]
  double Normal(double mean, double stddev);
  uint64_t NextU64() { return engine_(); }
  // The engine state as text (for checkpoints) and back.
  std::string SaveState() const;
  bool LoadState(const std::string& state);

 private:
  std::mt19937_64 engine_;
};

// Mixes a base seed with an index (splitmix64), so scenario i of a suite has its own stream.
uint64_t MixSeed(uint64_t seed, uint64_t index);

struct GeneratorParams {
  double area_min = 0.0;                 // obstacle area [0, 10]^2, m (SPEC 2)
  double area_max = 10.0;
  double center_min = 1.0;               // obstacle centres uniform in [1, 9]^2, m
  double center_max = 9.0;
  double circle_radius_min = 0.3;        // m
  double circle_radius_max = 1.0;
  double ellipse_major_min = 0.3;        // first semi-axis U[0.3, 1.2] m
  double ellipse_major_max = 1.2;
  double ellipse_minor_min = 0.2;        // second semi-axis U[0.2, 0.8] m
  double ellipse_minor_max = 0.8;
  int polygon_vertices_min = 3;
  int polygon_vertices_max = 7;
  double polygon_radius_min = 0.4;       // circumradius, m
  double polygon_radius_max = 1.2;
  double endpoint_clearance = 0.8;       // no obstacle within 0.8 m of start or goal, m
  double goal_min_distance = 6.0;        // random goals at least 6 m from the start, m
  double path_inflation = 0.30;          // r_robot 0.25 m + 0.05 m margin for the path check, m
  double path_resolution = 0.05;         // grid cell of the path check, m
  double path_margin_outside = 2.0;      // the robot may walk this far outside the area, m
  int max_attempts = 1000;               // redraws per scenario before giving up
};

enum class SuiteKind { kTrain, kUnseen, kStress, kWalls };

inline constexpr uint64_t kTrainSeed = 20250101;   // default seed of the embedded train suite
inline constexpr uint64_t kUnseenSeed = 20250202;  // default seed of the embedded unseen suite
inline constexpr uint64_t kStressSeed = 20261216;  // default seed of the embedded stress suite
inline constexpr uint64_t kWallsSeed = 20261218;   // default seed of the embedded walls suite
inline constexpr int kWallsPerFamily = 15;

// The families of the stress suite, 5 scenarios each, in this order (names stress-<family>-<i>).
const std::vector<std::string>& StressFamilies();

// The families of the walls suite, kWallsPerFamily scenarios each (names walls-<family>-<i>): a
// training set of wall shapes that no evaluated suite has, for testing generalisation to the
// stress families (docs/training.md, "Training on wall families").
const std::vector<std::string>& WallsFamilies();

// One random obstacle of a random type (circle, ellipse, polygon), centred in the area.
Obstacle RandomObstacle(DeterministicRng& rng, const GeneratorParams& params);

// Scenario with `obstacle_count` obstacles; `goal` fixed, or random when empty.
Scenario GenerateScenario(const std::string& name, int obstacle_count, const std::optional<Eigen::Vector2d>& goal,
                          uint64_t seed, const GeneratorParams& params = {});

// One scenario of a stress family (StressFamilies), path-checked like GenerateScenario.
Scenario GenerateStressScenario(const std::string& name, const std::string& family, uint64_t seed,
                                const GeneratorParams& params = {});

// One scenario of a walls family (WallsFamilies), path-checked like GenerateScenario.
Scenario GenerateWallsScenario(const std::string& name, const std::string& family, uint64_t seed,
                               const GeneratorParams& params = {});

// train: 50 scenarios (10 each with 0, 1, 2, 6, 8 obstacles, random goals);
// unseen: 25 scenarios with 8 obstacles and goal (10, 10);
// stress: 30 scenarios of families in neither (StressFamilies): dense (10-14 random obstacles),
// behind (the goal behind or beside the start heading, 6 obstacles), gap (a 7 m wall across the
// way with one 1.2-1.6 m gap), large (2-3 discs of radius 1.4-2.2 m near the straight line), trap
// (a U open toward the start, the goal behind it) and corridor (two 5 m walls 1.3-1.8 m apart on
// the way, the goal beyond). walls (not evaluated by default; a training set): 60 scenarios of
// four wall families, 15 each: scattered (2-4 walls of 1.5-4 m at random places and angles, 0-2
// random obstacles), block (one 3-6 m wall across the way, 1-3 random obstacles), elbow (a 2-3.5 m
// wall across the way and a 1.5-3 m arm from its end back toward the start, 0-2 random
// obstacles) and stagger (2-3 walls of 2-3.5 m from alternating sides across the way). Every
// scenario passes the path check.
std::vector<Scenario> GenerateSuite(SuiteKind kind, uint64_t seed, const GeneratorParams& params = {});

// The embedded suites by name ("train", "unseen", "stress", "walls") with their default seeds.
struct NamedSuite {
  const char* name;
  SuiteKind kind;
  uint64_t default_seed;
};
const std::vector<NamedSuite>& NamedSuites();
std::optional<NamedSuite> FindNamedSuite(const std::string& name);
std::string NamedSuiteList();  // "train, unseen, stress or walls", for error messages

// "train" / "unseen" / "stress" / "walls" with their default seeds; nullopt for any other name.
std::optional<std::vector<Scenario>> EmbeddedSuite(const std::string& name);

// True when a grid search finds a path from start to goal whose cells all keep `inflation`
// clearance from every obstacle (4-connected grid of `resolution`).
bool HasCollisionFreePath(const Scenario& scenario, const GeneratorParams& params);

}  // namespace carrot
