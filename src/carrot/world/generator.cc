#include "carrot/world/generator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <deque>
#include <optional>

#include "carrot/core/angles.h"

namespace carrot {

std::string DeterministicRng::SaveState() const {
  std::ostringstream out;
  out << engine_;
  return out.str();
}

bool DeterministicRng::LoadState(const std::string& state) {
  std::istringstream in(state);
  std::mt19937_64 engine;
  in >> engine;
  if (in.fail()) return false;
  engine_ = engine;
  return true;
}

namespace {

// Rounds to 1 mm / 1 mrad so files are short and read back exactly.
double Round3(double value) { return std::round(value * 1000.0) / 1000.0; }

}  // namespace

double DeterministicRng::Uniform(double low, double high) {
  const double unit = static_cast<double>(engine_() >> 11) * 0x1.0p-53;  // [0, 1)
  return low + (high - low) * unit;
}

int DeterministicRng::UniformInt(int low, int high) {
  const uint64_t span = static_cast<uint64_t>(high - low) + 1;
  return low + static_cast<int>(engine_() % span);
}

double DeterministicRng::Normal(double mean, double stddev) {
  // Box-Muller on our own uniforms (std::normal_distribution differs between libraries).
  const double u1 = 1.0 - Uniform(0.0, 1.0);
  const double u2 = Uniform(0.0, 1.0);
  return mean + stddev * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

uint64_t MixSeed(uint64_t seed, uint64_t index) {
  uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (index + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

Obstacle RandomObstacle(DeterministicRng& rng, const GeneratorParams& params) {
  // One statement per draw: the order of evaluation of function arguments is unspecified.
  const double center_x = Round3(rng.Uniform(params.center_min, params.center_max));
  const double center_y = Round3(rng.Uniform(params.center_min, params.center_max));
  const Eigen::Vector2d center(center_x, center_y);
  switch (rng.UniformInt(0, 2)) {
    case 0: {
      Circle circle{center, Round3(rng.Uniform(params.circle_radius_min, params.circle_radius_max))};
      return Obstacle::MakeCircle(circle).value();
    }
    case 1: {
      Ellipse ellipse;
      ellipse.center = center;
      const double major = Round3(rng.Uniform(params.ellipse_major_min, params.ellipse_major_max));
      const double minor = Round3(rng.Uniform(params.ellipse_minor_min, params.ellipse_minor_max));
      ellipse.radii = {major, minor};
      ellipse.angle = Round3(rng.Uniform(-kPi / 2, kPi / 2));
      return Obstacle::MakeEllipse(ellipse).value();
    }
    default: {
      // Random angles around the centre, sorted, give a simple (star-shaped) polygon.
      const int count = rng.UniformInt(params.polygon_vertices_min, params.polygon_vertices_max);
      const double radius = rng.Uniform(params.polygon_radius_min, params.polygon_radius_max);
      for (;;) {
        std::vector<double> angles(count);
        for (auto& a : angles) a = rng.Uniform(0.0, 2.0 * kPi);
        std::sort(angles.begin(), angles.end());
        Polygon polygon;
        for (double a : angles) {
          const double r = radius * rng.Uniform(0.6, 1.0);  // some non-convex polygons
          polygon.vertices.emplace_back(Round3(center.x() + r * std::cos(a)), Round3(center.y() + r * std::sin(a)));
        }
        auto obstacle = Obstacle::MakePolygon(polygon);
        // Refuse slivers: the polygon must cover at least 15 % of its circumscribed disc.
        if (obstacle.ok() && std::abs(SignedArea(obstacle->polygon().vertices)) > 0.15 * kPi * radius * radius)
          return obstacle.value();
      }
    }
  }
}

const std::vector<std::string>& StressFamilies() {
  static const std::vector<std::string> families = {"dense", "behind", "gap", "large", "trap", "corridor"};
  return families;
}

namespace {

// A rectangle of `length` x `width` centred at `center`, its length along `direction`.
Obstacle Wall(const Eigen::Vector2d& center, const Eigen::Vector2d& direction, double length, double width) {
  const Eigen::Vector2d along = direction.normalized() * (length / 2);
  const Eigen::Vector2d across = Eigen::Vector2d(-direction.y(), direction.x()).normalized() * (width / 2);
  const std::array<Eigen::Vector2d, 4> corners = {Eigen::Vector2d(center - along - across), Eigen::Vector2d(center + along - across),
                                                  Eigen::Vector2d(center + along + across), Eigen::Vector2d(center - along + across)};
  Polygon polygon;
  for (const Eigen::Vector2d& corner : corners) polygon.vertices.emplace_back(Round3(corner.x()), Round3(corner.y()));
  return Obstacle::MakePolygon(polygon).value();
}

bool EndpointsClear(const Obstacle& obstacle, const Scenario& scenario, const GeneratorParams& params) {
  return obstacle.SignedDistance(scenario.start) >= params.endpoint_clearance &&
         obstacle.SignedDistance(scenario.goal) >= params.endpoint_clearance;
}

// Draws (each draw may give up with nullopt) until a scenario has every obstacle clear of its
// start and goal and a collision-free path, at most params.max_attempts times from `seed`'s
// stream; then the empty scenario toward `fallback_goal` (never with the defaults: tested).
template <class Draw>
Scenario FirstValidDraw(const std::string& name, const Eigen::Vector2d& fallback_goal, uint64_t seed,
                        const GeneratorParams& params, Draw draw) {
  DeterministicRng rng(seed);
  for (int attempt = 0; attempt < params.max_attempts; ++attempt) {
    std::optional<Scenario> scenario = draw(rng);
    if (!scenario) continue;
    scenario->name = name;
    const bool clear = std::all_of(scenario->obstacles.begin(), scenario->obstacles.end(),
                                   [&](const Obstacle& o) { return EndpointsClear(o, *scenario, params); });
    if (clear && HasCollisionFreePath(*scenario, params)) return *std::move(scenario);
  }
  Scenario empty;
  empty.name = name;
  empty.goal = fallback_goal;
  return empty;
}

// The start of a stress or walls scenario: start at the origin, the goal 8-11 m away toward the
// obstacle area's quadrant (two draws: bearing, then distance), and the frame along the way.
struct FarGoal {
  Scenario scenario;
  double bearing = 0.0, distance = 0.0;
  Eigen::Vector2d way, side;  // unit vectors along the straight line and to its left
};

FarGoal DrawFarGoal(DeterministicRng& rng) {
  FarGoal far;
  far.scenario.start = Eigen::Vector2d::Zero();
  far.bearing = rng.Uniform(0.0, kPi / 2);
  far.distance = rng.Uniform(8.0, 11.0);
  far.scenario.goal = {Round3(far.distance * std::cos(far.bearing)), Round3(far.distance * std::sin(far.bearing))};
  far.way = far.scenario.goal.normalized();
  far.side = {-far.way.y(), far.way.x()};
  return far;
}

void AddRandomObstacles(Scenario& scenario, int count, DeterministicRng& rng, const GeneratorParams& params) {
  for (int i = 0; i < count; ++i) scenario.obstacles.push_back(RandomObstacle(rng, params));
}

// One draw of a stress family (SuiteKind::kStress); it may block the way (the caller checks).
Scenario DrawStressScenario(const std::string& family, DeterministicRng& rng, const GeneratorParams& params) {
  FarGoal far = DrawFarGoal(rng);
  Scenario& scenario = far.scenario;
  const double bearing = far.bearing, distance = far.distance;
  const Eigen::Vector2d way = far.way, side = far.side;
  auto random_obstacles = [&](int count) { AddRandomObstacles(scenario, count, rng, params); };
  if (family == "dense") {
    random_obstacles(rng.UniformInt(10, 14));
  } else if (family == "behind") {
    random_obstacles(6);
    const double turn = (rng.UniformInt(0, 1) ? 1.0 : -1.0) * rng.Uniform(kPi / 2, kPi);
    scenario.start_heading = Round3(WrapAngle(bearing + turn));
  } else if (family == "gap") {
    const double at = rng.Uniform(0.4, 0.6) * distance, gap = rng.Uniform(1.2, 1.6), offset = rng.Uniform(-2.0, 2.0);
    const Eigen::Vector2d middle = at * way + offset * side;
    const double half = 3.5;  // the wall spans 7 m, centred on the straight line
    const double left = half - offset - gap / 2, right = half + offset - gap / 2;
    if (left > 0.1) scenario.obstacles.push_back(Wall(middle + (gap / 2 + left / 2) * side, side, left, 0.3));
    if (right > 0.1) scenario.obstacles.push_back(Wall(middle - (gap / 2 + right / 2) * side, side, right, 0.3));
    random_obstacles(rng.UniformInt(0, 2));
  } else if (family == "large") {
    const int count = rng.UniformInt(2, 3);
    for (int i = 0; i < count; ++i) {
      const Eigen::Vector2d center = rng.Uniform(0.3, 0.7) * distance * way + rng.Uniform(-1.5, 1.5) * side;
      scenario.obstacles.push_back(
          Obstacle::MakeCircle({{Round3(center.x()), Round3(center.y())}, Round3(rng.Uniform(1.4, 2.2))}).value());
    }
  } else if (family == "trap") {
    const double width = rng.Uniform(2.6, 3.4), depth = rng.Uniform(1.8, 2.6);
    const Eigen::Vector2d back = rng.Uniform(0.5, 0.65) * distance * way + rng.Uniform(-0.5, 0.5) * side;
    scenario.obstacles.push_back(Wall(back, side, width + 0.3, 0.3));  // the U's bottom, across the way
    for (double s : {-1.0, 1.0})  // its arms, reaching back toward the start
      scenario.obstacles.push_back(Wall(back + s * (width / 2) * side - (depth / 2) * way, way, depth, 0.3));
    random_obstacles(rng.UniformInt(0, 2));
  } else {  // corridor
    const double width = rng.Uniform(1.3, 1.8), length = 5.0;
    const Eigen::Vector2d middle = rng.Uniform(0.4, 0.55) * distance * way + rng.Uniform(-0.6, 0.6) * side;
    for (double s : {-1.0, 1.0}) scenario.obstacles.push_back(Wall(middle + s * (width / 2 + 0.15) * side, way, length, 0.3));
    // Blocks beside the corridor's mouths, so that walking round it is the longer way.
    for (double s : {-1.0, 1.0})
      scenario.obstacles.push_back(Wall(middle + s * (width / 2 + 0.3 + 1.5) * side, side, 3.0, 0.3));
  }
  return std::move(far.scenario);
}

// One draw of a walls family (SuiteKind::kWalls): walls in shapes none of the evaluated suites
// has, the goal drawn as the stress suite's.
Scenario DrawWallsScenario(const std::string& family, DeterministicRng& rng, const GeneratorParams& params) {
  FarGoal far = DrawFarGoal(rng);
  Scenario& scenario = far.scenario;
  const double distance = far.distance;
  const Eigen::Vector2d way = far.way, side = far.side;
  auto random_obstacles = [&](int count) { AddRandomObstacles(scenario, count, rng, params); };
  auto direction = [](double angle) { return Eigen::Vector2d(std::cos(angle), std::sin(angle)); };
  if (family == "scattered") {
    const int count = rng.UniformInt(2, 4);
    for (int i = 0; i < count; ++i) {
      const double x = rng.Uniform(params.center_min, params.center_max);
      const double y = rng.Uniform(params.center_min, params.center_max);
      const double angle = rng.Uniform(0.0, kPi);
      scenario.obstacles.push_back(Wall({x, y}, direction(angle), rng.Uniform(1.5, 4.0), 0.3));
    }
    random_obstacles(rng.UniformInt(0, 2));
  } else if (family == "block") {
    const double at = rng.Uniform(0.35, 0.65) * distance, offset = rng.Uniform(-1.5, 1.5);
    scenario.obstacles.push_back(Wall(at * way + offset * side, side, rng.Uniform(3.0, 6.0), 0.3));
    random_obstacles(rng.UniformInt(1, 3));
  } else if (family == "elbow") {
    // Half a U: one wall across the way and one arm from its end back toward the start.
    const double across = rng.Uniform(2.0, 3.5), arm = rng.Uniform(1.5, 3.0), s = rng.UniformInt(0, 1) ? 1.0 : -1.0;
    const Eigen::Vector2d corner = rng.Uniform(0.45, 0.65) * distance * way + s * rng.Uniform(0.5, 1.5) * side;
    scenario.obstacles.push_back(Wall(corner - s * (across / 2) * side, side, across + 0.3, 0.3));
    scenario.obstacles.push_back(Wall(corner - (arm / 2) * way, way, arm, 0.3));
    random_obstacles(rng.UniformInt(0, 2));
  } else {  // stagger: walls from alternating sides across the way, so the path weaves
    const int count = rng.UniformInt(2, 3);
    const double first = rng.Uniform(0.25, 0.35) * distance, spacing = rng.Uniform(2.0, 3.0);
    double s = rng.UniformInt(0, 1) ? 1.0 : -1.0;
    for (int i = 0; i < count; ++i, s = -s) {
      const double length = rng.Uniform(2.0, 3.5);
      const Eigen::Vector2d middle = (first + i * spacing) * way + s * (length / 2 - rng.Uniform(0.3, 0.8)) * side;
      scenario.obstacles.push_back(Wall(middle, side, length, 0.3));
    }
  }
  return std::move(far.scenario);
}

}  // namespace

const std::vector<std::string>& WallsFamilies() {
  static const std::vector<std::string> families = {"scattered", "block", "elbow", "stagger"};
  return families;
}

namespace {

// The first valid draw of `draw_family(family, rng, params)` from `seed` (FirstValidDraw).
template <class DrawFamily>
Scenario GenerateFamilyScenario(const std::string& name, const std::string& family, uint64_t seed,
                                const GeneratorParams& params, DrawFamily draw_family) {
  return FirstValidDraw(name, {params.area_max, params.area_max}, seed, params,
                        [&](DeterministicRng& rng) -> std::optional<Scenario> { return draw_family(family, rng, params); });
}

}  // namespace

Scenario GenerateWallsScenario(const std::string& name, const std::string& family, uint64_t seed,
                               const GeneratorParams& params) {
  return GenerateFamilyScenario(name, family, seed, params, DrawWallsScenario);
}

Scenario GenerateStressScenario(const std::string& name, const std::string& family, uint64_t seed,
                                const GeneratorParams& params) {
  return GenerateFamilyScenario(name, family, seed, params, DrawStressScenario);
}

Scenario GenerateScenario(const std::string& name, int obstacle_count, const std::optional<Eigen::Vector2d>& goal,
                          uint64_t seed, const GeneratorParams& params) {
  const Eigen::Vector2d fallback_goal = goal.value_or(Eigen::Vector2d(params.area_max, params.area_max));
  return FirstValidDraw(name, fallback_goal, seed, params, [&](DeterministicRng& rng) -> std::optional<Scenario> {
    Scenario scenario;
    scenario.start = Eigen::Vector2d::Zero();
    if (goal) {
      scenario.goal = *goal;
    } else {
      do {
        const double goal_x = Round3(rng.Uniform(params.area_min, params.area_max));
        const double goal_y = Round3(rng.Uniform(params.area_min, params.area_max));
        scenario.goal = {goal_x, goal_y};
      } while ((scenario.goal - scenario.start).norm() < params.goal_min_distance);
    }
    for (int i = 0; i < obstacle_count; ++i) {
      bool placed = false;
      for (int tries = 0; tries < 200 && !placed; ++tries) {
        Obstacle obstacle = RandomObstacle(rng, params);
        if (EndpointsClear(obstacle, scenario, params)) {
          scenario.obstacles.push_back(std::move(obstacle));
          placed = true;
        }
      }
      if (!placed) return std::nullopt;
    }
    return scenario;
  });
}

std::vector<Scenario> GenerateSuite(SuiteKind kind, uint64_t seed, const GeneratorParams& params) {
  std::vector<Scenario> suite;
  char name[32];
  if (kind == SuiteKind::kTrain) {
    constexpr std::array<int, 5> kObstacleCounts = {0, 1, 2, 6, 8};
    int index = 0;
    for (int count : kObstacleCounts) {
      for (int i = 0; i < 10; ++i, ++index) {
        std::snprintf(name, sizeof(name), "train-%02d", index);
        suite.push_back(GenerateScenario(name, count, std::nullopt, MixSeed(seed, index), params));
      }
    }
  } else if (kind == SuiteKind::kUnseen) {
    for (int index = 0; index < 25; ++index) {
      std::snprintf(name, sizeof(name), "unseen-%02d", index);
      suite.push_back(GenerateScenario(name, 8, Eigen::Vector2d(10.0, 10.0), MixSeed(seed, index), params));
    }
  } else {
    // Families of `per_family` scenarios each, named <prefix>-<family>-<i>, scenario index as the seed's.
    const bool walls = kind == SuiteKind::kWalls;
    const char* prefix = walls ? "walls" : "stress";
    const int per_family = walls ? kWallsPerFamily : 5;
    int index = 0;
    for (const auto& family : walls ? WallsFamilies() : StressFamilies()) {
      for (int i = 0; i < per_family; ++i, ++index) {
        std::snprintf(name, sizeof(name), "%s-%s-%d", prefix, family.c_str(), i);
        const uint64_t scenario_seed = MixSeed(seed, index);
        suite.push_back(walls ? GenerateWallsScenario(name, family, scenario_seed, params)
                              : GenerateStressScenario(name, family, scenario_seed, params));
      }
    }
  }
  return suite;
}

const std::vector<NamedSuite>& NamedSuites() {
  static const std::vector<NamedSuite> suites = {{"train", SuiteKind::kTrain, kTrainSeed},
                                                 {"unseen", SuiteKind::kUnseen, kUnseenSeed},
                                                 {"stress", SuiteKind::kStress, kStressSeed},
                                                 {"walls", SuiteKind::kWalls, kWallsSeed}};
  return suites;
}

std::optional<NamedSuite> FindNamedSuite(const std::string& name) {
  for (const NamedSuite& suite : NamedSuites())
    if (name == suite.name) return suite;
  return std::nullopt;
}

std::string NamedSuiteList() {
  std::string list;
  const auto& suites = NamedSuites();
  for (size_t i = 0; i < suites.size(); ++i) {
    if (i > 0) list += i + 1 == suites.size() ? " or " : ", ";
    list += suites[i].name;
  }
  return list;
}

std::optional<std::vector<Scenario>> EmbeddedSuite(const std::string& name) {
  const auto suite = FindNamedSuite(name);
  if (!suite) return std::nullopt;
  return GenerateSuite(suite->kind, suite->default_seed);
}

bool HasCollisionFreePath(const Scenario& scenario, const GeneratorParams& params) {
  const double low = params.area_min - params.path_margin_outside;
  const double high = params.area_max + params.path_margin_outside;
  const double cell = params.path_resolution;
  const int size = static_cast<int>(std::ceil((high - low) / cell));
  auto index_of = [&](const Eigen::Vector2d& p) {
    const int ix = std::clamp(static_cast<int>((p.x() - low) / cell), 0, size - 1);
    const int iy = std::clamp(static_cast<int>((p.y() - low) / cell), 0, size - 1);
    return std::array<int, 2>{ix, iy};
  };
  auto free = [&](int ix, int iy) {
    const Eigen::Vector2d p(low + (ix + 0.5) * cell, low + (iy + 0.5) * cell);
    for (const auto& obstacle : scenario.obstacles) {
      if ((p - obstacle.bounding_center()).norm() > obstacle.bounding_radius() + params.path_inflation) continue;
      if (obstacle.SignedDistance(p) < params.path_inflation) return false;
    }
    return true;
  };
  const auto start = index_of(scenario.start);
  const auto goal = index_of(scenario.goal);
  std::vector<uint8_t> visited(static_cast<size_t>(size) * size, 0);
  std::deque<std::array<int, 2>> frontier;
  if (!free(start[0], start[1]) || !free(goal[0], goal[1])) return false;
  frontier.push_back(start);
  visited[start[1] * size + start[0]] = 1;
  constexpr int kSteps[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  while (!frontier.empty()) {
    const auto current = frontier.front();
    frontier.pop_front();
    if (current == goal) return true;
    for (const auto& step : kSteps) {
      const int nx = current[0] + step[0], ny = current[1] + step[1];
      if (nx < 0 || ny < 0 || nx >= size || ny >= size) continue;
      uint8_t& seen = visited[ny * size + nx];
      if (seen) continue;
      seen = 1;
      if (free(nx, ny)) frontier.push_back({nx, ny});
    }
  }
  return false;
}

}  // namespace carrot
