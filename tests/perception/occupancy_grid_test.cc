// Occupancy grid and nearest-obstacle distance (SPEC 3) against the documented layout and a
// brute-force reference rasteriser written here.
#include "carrot/perception/occupancy_grid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "carrot/core/angles.h"
#include "carrot/world/generator.h"

namespace carrot {
namespace {

constexpr int N = OccupancyGrid::kCells;
constexpr double kCell = 0.09375;  // 6 m / 64 (SPEC 3)

// Robot-frame box of cell (row, col), from the layout documented in occupancy_grid.h.
struct CellBox {
  double x_min, x_max, y_min, y_max;
};
CellBox BoxOf(int row, int col) {
  return {4.5 - (row + 1) * kCell, 4.5 - row * kCell, 3.0 - (col + 1) * kCell, 3.0 - col * kCell};
}

// Exact gap between a robot-frame circle and cell (row, col): < 0 when they overlap.
double CircleCellGap(const Eigen::Vector2d& center, double radius, int row, int col) {
  const CellBox box = BoxOf(row, col);
  const Eigen::Vector2d nearest(std::clamp(center.x(), box.x_min, box.x_max), std::clamp(center.y(), box.y_min, box.y_max));
  return (nearest - center).norm() - radius;
}

Eigen::Vector2d ToWorld(const Eigen::Vector2d& robot_point, const Eigen::Vector2d& position, double heading) {
  return position + Rotate(robot_point, heading);
}

Obstacle CircleAt(const Eigen::Vector2d& center, double radius) {
  return Obstacle::MakeCircle({center, radius}).value();
}

LocalMap Compute(const std::vector<Obstacle>& obstacles, const Eigen::Vector2d& position, double heading) {
  LocalMap map;
  ComputeLocalMap(obstacles, position, heading, OccupancyGridParams{}, &map);
  return map;
}

std::string Occupied(const OccupancyGrid& grid) {
  std::ostringstream text;
  for (int row = 0; row < N; ++row)
    for (int col = 0; col < N; ++col)
      if (grid.at(row, col)) text << "(" << row << "," << col << ") ";
  return text.str();
}

// Independent point-in-shape tests for the brute-force reference (world frame).
bool InsideShape(const Obstacle& o, const Eigen::Vector2d& p) {
  switch (o.type()) {
    case ShapeType::kCircle: return (p - o.circle().center).norm() <= o.circle().radius;
    case ShapeType::kEllipse: {
      const Ellipse& e = o.ellipse();
      const Eigen::Vector2d d = p - e.center;
      const double c = std::cos(e.angle), s = std::sin(e.angle);
      const double u = (c * d.x() + s * d.y()) / e.radii.x();
      const double v = (-s * d.x() + c * d.y()) / e.radii.y();
      return u * u + v * v <= 1.0;
    }
    case ShapeType::kPolygon: {
      // Winding number.
      const auto& vs = o.polygon().vertices;
      int winding = 0;
      for (size_t i = 0; i < vs.size(); ++i) {
        const Eigen::Vector2d& a = vs[i];
        const Eigen::Vector2d& b = vs[(i + 1) % vs.size()];
        const double cross = (b.x() - a.x()) * (p.y() - a.y()) - (p.x() - a.x()) * (b.y() - a.y());
        if (a.y() <= p.y()) {
          if (b.y() > p.y() && cross > 0) ++winding;
        } else if (b.y() <= p.y() && cross < 0) {
          --winding;
        }
      }
      return winding != 0;
    }
  }
  return false;
}

// Checks `map` against the brute force: (1) every cell in which one of 16 x 16 sample points lies
// inside some obstacle is marked; (2) every marked cell is within half a cell diagonal of an
// obstacle (its centre's signed distance), so no cell is marked far from every shape.
void ExpectMatchesBruteForce(const std::vector<Obstacle>& obstacles, const Eigen::Vector2d& position, double heading,
                             const LocalMap& map, const std::string& label) {
  constexpr int kSamples = 16;
  const double half_diagonal = 0.5 * std::sqrt(2.0) * kCell;
  int must_mark = 0, missed = 0, spurious = 0;
  for (int row = 0; row < N; ++row) {
    for (int col = 0; col < N; ++col) {
      const CellBox box = BoxOf(row, col);
      const Eigen::Vector2d centre_world =
          ToWorld({0.5 * (box.x_min + box.x_max), 0.5 * (box.y_min + box.y_max)}, position, heading);
      double nearest = std::numeric_limits<double>::infinity();
      for (const auto& o : obstacles) nearest = std::min(nearest, o.SignedDistance(centre_world));
      if (map.grid.at(row, col) && nearest > half_diagonal + 1e-9) {
        ++spurious;
        ADD_FAILURE() << label << ": cell (" << row << "," << col << ") marked but " << nearest << " m from every obstacle";
      }
      if (nearest > half_diagonal) continue;  // no sample of this cell can be inside
      bool hit = false;
      for (int i = 0; i < kSamples && !hit; ++i) {
        for (int j = 0; j < kSamples && !hit; ++j) {
          const Eigen::Vector2d sample(box.x_min + (i + 0.5) / kSamples * kCell, box.y_min + (j + 0.5) / kSamples * kCell);
          const Eigen::Vector2d world = ToWorld(sample, position, heading);
          for (const auto& o : obstacles) hit = hit || InsideShape(o, world);
        }
      }
      if (hit) {
        ++must_mark;
        if (!map.grid.at(row, col)) {
          ++missed;
          ADD_FAILURE() << label << ": cell (" << row << "," << col << ") overlaps an obstacle but is free";
        }
      }
    }
  }
  EXPECT_EQ(missed, 0) << label;
  EXPECT_EQ(spurious, 0) << label;
}

TEST(OccupancyGridTest, LayoutConstants) {
  const OccupancyGridParams params;
  EXPECT_DOUBLE_EQ(GridCellSize(params), kCell);
  EXPECT_EQ(OccupancyGrid::kSize, 64 * 64);
  // Row 0 is farthest ahead, col 0 leftmost (+y).
  const Eigen::Vector2d top_left = CellCenter(0, 0, params);
  EXPECT_DOUBLE_EQ(top_left.x(), 4.5 - 0.5 * kCell);
  EXPECT_DOUBLE_EQ(top_left.y(), 3.0 - 0.5 * kCell);
  const Eigen::Vector2d bottom_right = CellCenter(63, 63, params);
  EXPECT_DOUBLE_EQ(bottom_right.x(), -1.5 + 0.5 * kCell);
  EXPECT_DOUBLE_EQ(bottom_right.y(), -3.0 + 0.5 * kCell);
  // The CoM sits between rows 47 and 48 and between cols 31 and 32.
  EXPECT_DOUBLE_EQ(CellCenter(47, 31, params).x(), 0.5 * kCell);
  EXPECT_DOUBLE_EQ(CellCenter(48, 32, params).y(), -0.5 * kCell);
}

TEST(OccupancyGridTest, SmallCircleAheadLeftForSeveralHeadings) {
  const Eigen::Vector2d position(3.0, -2.0);
  const Eigen::Vector2d robot_centre(2.0, 1.0);  // 2 m ahead, 1 m to the left
  constexpr double kRadius = 0.2;
  for (const double heading : {0.0, kPi / 2, -3.0 * kPi / 4, 2.5}) {
    SCOPED_TRACE("heading " + std::to_string(heading));
    const std::vector<Obstacle> obstacles = {CircleAt(ToWorld(robot_centre, position, heading), kRadius)};
    const LocalMap map = Compute(obstacles, position, heading);
    EXPECT_EQ(map.visible_obstacles, 1);
    // Exact circle-square overlap, from the documented layout.
    int expected = 0;
    for (int row = 0; row < N; ++row) {
      for (int col = 0; col < N; ++col) {
        const double gap = CircleCellGap(robot_centre, kRadius, row, col);
        if (std::abs(gap) < 1e-9) continue;  // tangent within rounding: either answer is right
        const bool overlaps = gap < 0.0;
        expected += overlaps;
        EXPECT_EQ(map.grid.at(row, col), overlaps ? 1 : 0) << "cell (" << row << "," << col << ")";
      }
    }
    EXPECT_GT(expected, 10);  // the circle spans about 4 x 4 cells
    EXPECT_EQ(map.grid.CountOccupied(), expected) << Occupied(map.grid);
    // The cell containing robot-frame (2, 1): row floor(2.5 / c) = 26, col floor(2 / c) = 21.
    EXPECT_EQ(map.grid.at(26, 21), 1);
    // Nothing on the right half, nothing behind the CoM.
    for (int row = 0; row < N; ++row)
      for (int col = 32; col < N; ++col) EXPECT_EQ(map.grid.at(row, col), 0) << "cell (" << row << "," << col << ")";
    for (int row = 48; row < N; ++row)
      for (int col = 0; col < N; ++col) EXPECT_EQ(map.grid.at(row, col), 0) << "cell (" << row << "," << col << ")";
    // x in [1.8, 2.2] spans rows 24..28, y in [0.8, 1.2] cols 19..23.
    for (int row = 0; row < N; ++row)
      for (int col = 0; col < N; ++col)
        if (map.grid.at(row, col)) {
          EXPECT_GE(row, 24);
          EXPECT_LE(row, 28);
          EXPECT_GE(col, 19);
          EXPECT_LE(col, 23);
        }
    // d_o is the distance from the CoM to the circle's boundary.
    EXPECT_NEAR(map.nearest_obstacle_distance, std::sqrt(5.0) - kRadius, 1e-9);
  }
}

TEST(OccupancyGridTest, ObstaclesBeyondTheMapAreNotInTheGrid) {
  const Eigen::Vector2d position(1.0, 2.0);
  const double heading = 0.7;
  const OccupancyGridParams params;
  constexpr double kRadius = 0.2;
  // Robot-frame centres just beyond each side of the 6 x 6 m map.
  const std::vector<Eigen::Vector2d> outside = {
      {-1.5 - kRadius - 0.01, 0.0},  // behind beyond 1.5 m
      {1.0, 3.0 + kRadius + 0.01},   // 3+ m to the left
      {1.0, -3.0 - kRadius - 0.01},  // 3+ m to the right
      {4.5 + kRadius + 0.01, 0.5},   // beyond 4.5 m ahead
      {-3.0, 0.0},                   // well behind
  };
  for (const auto& c : outside) {
    const LocalMap map = Compute({CircleAt(ToWorld(c, position, heading), kRadius)}, position, heading);
    EXPECT_EQ(map.grid.CountOccupied(), 0) << "robot-frame centre " << c.transpose() << ": " << Occupied(map.grid);
    EXPECT_EQ(map.visible_obstacles, 0);
    EXPECT_DOUBLE_EQ(map.nearest_obstacle_distance, params.obstacle_distance_cap);
  }
  // All of them together: still an empty grid and the cap.
  std::vector<Obstacle> all;
  for (const auto& c : outside) all.push_back(CircleAt(ToWorld(c, position, heading), kRadius));
  const LocalMap map = Compute(all, position, heading);
  EXPECT_EQ(map.grid.CountOccupied(), 0);
  EXPECT_DOUBLE_EQ(map.nearest_obstacle_distance, 4.5);

  // Just inside the rear edge: only the last row is touched.
  const LocalMap rear = Compute({CircleAt(ToWorld({-1.65, 0.0}, position, heading), kRadius)}, position, heading);
  EXPECT_GT(rear.grid.CountOccupied(), 0);
  EXPECT_EQ(rear.visible_obstacles, 1);
  for (int row = 0; row < 63; ++row)
    for (int col = 0; col < N; ++col) EXPECT_EQ(rear.grid.at(row, col), 0) << "cell (" << row << "," << col << ")";
  EXPECT_EQ(rear.grid.at(63, 31), 1);
  EXPECT_EQ(rear.grid.at(63, 32), 1);
  EXPECT_NEAR(rear.nearest_obstacle_distance, 1.65 - kRadius, 1e-9);
}

TEST(OccupancyGridTest, NoObstacleGivesAnEmptyGridAndTheCap) {
  LocalMap map;
  map.grid.at(5, 5) = 1;  // stale content must be cleared
  map.nearest_obstacle_distance = 0.1;
  map.visible_obstacles = 3;
  ComputeLocalMap({}, {0.0, 0.0}, 0.0, OccupancyGridParams{}, &map);
  EXPECT_EQ(map.grid.CountOccupied(), 0);
  EXPECT_EQ(map.visible_obstacles, 0);
  EXPECT_DOUBLE_EQ(map.nearest_obstacle_distance, 4.5);
}

TEST(OccupancyGridTest, NearestObstacleDistanceIsTheNearestVisibleOne) {
  const Eigen::Vector2d position(5.0, 5.0);
  const double heading = -1.2;
  const Obstacle near_circle = CircleAt(ToWorld({2.0, 1.0}, position, heading), 0.2);   // sqrt(5) - 0.2
  const Obstacle far_circle = CircleAt(ToWorld({3.0, -2.0}, position, heading), 0.5);   // sqrt(13) - 0.5
  const Obstacle hidden = CircleAt(ToWorld({-1.75, 0.0}, position, heading), 0.2);      // 1.55 m, off the map
  Ellipse ellipse;
  ellipse.center = ToWorld({0.0, 2.5}, position, heading);
  ellipse.radii = {0.6, 0.3};
  ellipse.angle = heading;  // major axis along the robot's x
  const Obstacle side_ellipse = Obstacle::MakeEllipse(ellipse).value();  // 2.5 - 0.3 = 2.2 m to the left

  EXPECT_NEAR(Compute({far_circle}, position, heading).nearest_obstacle_distance, std::sqrt(13.0) - 0.5, 1e-9);
  const LocalMap both = Compute({far_circle, hidden, near_circle}, position, heading);
  EXPECT_EQ(both.visible_obstacles, 2);
  EXPECT_NEAR(both.nearest_obstacle_distance, std::sqrt(5.0) - 0.2, 1e-9);
  // Only the hidden one: the cap, although it is 1.55 m away.
  EXPECT_DOUBLE_EQ(Compute({hidden}, position, heading).nearest_obstacle_distance, 4.5);
  const LocalMap with_ellipse = Compute({far_circle, side_ellipse}, position, heading);
  EXPECT_EQ(with_ellipse.visible_obstacles, 2);
  EXPECT_NEAR(with_ellipse.nearest_obstacle_distance, 2.2, 1e-9);
  // The ellipse occupies cells on the left only, around robot-frame y = 2.5 (col 5).
  const LocalMap ellipse_only = Compute({side_ellipse}, position, heading);
  EXPECT_EQ(ellipse_only.grid.at(48, 5), 1);
  EXPECT_EQ(ellipse_only.grid.at(47, 5), 1);
  for (int row = 0; row < N; ++row)
    for (int col = 12; col < N; ++col) EXPECT_EQ(ellipse_only.grid.at(row, col), 0);
}

TEST(OccupancyGridTest, CircleExactOverlapForRandomPoses) {
  DeterministicRng rng(2024);
  for (int trial = 0; trial < 100; ++trial) {
    // Braced lists evaluate left to right (arguments of a call would not, on every compiler).
    const Eigen::Vector2d position{rng.Uniform(0.0, 10.0), rng.Uniform(0.0, 10.0)};
    const double heading = rng.Uniform(-kPi, kPi);
    const Eigen::Vector2d robot_centre{rng.Uniform(-2.5, 5.5), rng.Uniform(-4.0, 4.0)};
    const double radius = rng.Uniform(0.05, 1.2);
    const LocalMap map = Compute({CircleAt(ToWorld(robot_centre, position, heading), radius)}, position, heading);
    int expected = 0;
    for (int row = 0; row < N; ++row) {
      for (int col = 0; col < N; ++col) {
        const double gap = CircleCellGap(robot_centre, radius, row, col);
        if (std::abs(gap) < 1e-9) continue;
        expected += gap < 0.0;
        if (map.grid.at(row, col) != (gap < 0.0 ? 1 : 0)) {
          ADD_FAILURE() << "trial " << trial << " cell (" << row << "," << col << ") gap " << gap;
        }
      }
    }
    EXPECT_EQ(map.visible_obstacles, expected > 0 ? 1 : 0) << "trial " << trial;
  }
}

TEST(OccupancyGridTest, RandomShapesMatchTheBruteForceReference) {
  // Random circles, ellipses and (possibly non-convex) polygons from the generator, centred around
  // the robot so that some cross the map's edges.
  GeneratorParams params;
  params.center_min = 2.0;
  params.center_max = 8.0;
  DeterministicRng rng(99);
  const Eigen::Vector2d position(5.0, 5.0);
  int shapes[3] = {0, 0, 0};
  for (int trial = 0; trial < 90; ++trial) {
    const double heading = rng.Uniform(-kPi, kPi);
    std::vector<Obstacle> obstacles;
    const int count = 1 + trial % 3;
    for (int k = 0; k < count; ++k) {
      obstacles.push_back(RandomObstacle(rng, params));
      ++shapes[static_cast<int>(obstacles.back().type())];
    }
    const LocalMap map = Compute(obstacles, position, heading);
    ExpectMatchesBruteForce(obstacles, position, heading, map, "trial " + std::to_string(trial));
    if (HasFailure()) return;  // one failing trial is enough to read
  }
  for (int s : shapes) EXPECT_GT(s, 20);
}

TEST(OccupancyGridTest, ObstacleInMapAgreesWithTheRasterisedCount) {
  // ObstacleInMap tests the map's rectangle directly; ComputeLocalMap counts an obstacle when it
  // occupies a cell. Random shapes around the robot, so that many cross the map's edges, with the
  // default extents and with other ones.
  GeneratorParams params;
  params.center_min = 0.0;
  params.center_max = 10.0;
  DeterministicRng rng(7);
  const Eigen::Vector2d position(5.0, 5.0);
  OccupancyGridParams other;
  other.ahead = 2.0;
  other.behind = 1.0;
  other.side = 1.5;
  int in_map = 0, out_of_map = 0;
  for (const OccupancyGridParams& grid : {OccupancyGridParams{}, other}) {
    for (int trial = 0; trial < 300; ++trial) {
      const double heading = rng.Uniform(-kPi, kPi);
      const Obstacle obstacle = RandomObstacle(rng, params);
      LocalMap map;
      ComputeLocalMap({obstacle}, position, heading, grid, &map);
      const bool inside = ObstacleInMap(obstacle, position, heading, grid);
      EXPECT_EQ(inside, map.visible_obstacles == 1) << "trial " << trial << " ahead " << grid.ahead;
      (inside ? in_map : out_of_map) += 1;
    }
  }
  // Both answers occur often enough for the agreement to mean something.
  EXPECT_GT(in_map, 100);
  EXPECT_GT(out_of_map, 100);
  // A disc just beyond the map's front edge (4.5 m ahead) is out, one touching it is in.
  EXPECT_FALSE(ObstacleInMap(CircleAt({4.81, 0.0}, 0.3), {0.0, 0.0}, 0.0, OccupancyGridParams{}));
  EXPECT_TRUE(ObstacleInMap(CircleAt({4.79, 0.0}, 0.3), {0.0, 0.0}, 0.0, OccupancyGridParams{}));
}

TEST(OccupancyGridTest, NonConvexPolygonNotchStaysFree) {
  // A U shape 2 m ahead: the notch (0.6 m wide, several cells) must stay free, the arms occupied.
  const Eigen::Vector2d position(2.0, 3.0);
  const double heading = 0.4;
  std::vector<Eigen::Vector2d> robot_vertices = {{1.5, -1.0}, {3.0, -1.0}, {3.0, 1.0}, {1.5, 1.0},
                                                 {1.5, 0.3},  {2.7, 0.3},  {2.7, -0.3}, {1.5, -0.3}};
  Polygon polygon;
  for (const auto& v : robot_vertices) polygon.vertices.push_back(ToWorld(v, position, heading));
  const Obstacle u_shape = Obstacle::MakePolygon(polygon).value();
  ASSERT_FALSE(u_shape.is_convex());
  const LocalMap map = Compute({u_shape}, position, heading);
  // Robot-frame (2.0, 0.0) is in the notch: row floor(2.5 / c) = 26; cols 31 (y in [0, 0.094]) and
  // 32 (y in [-0.094, 0]).
  EXPECT_EQ(map.grid.at(26, 31), 0);
  EXPECT_EQ(map.grid.at(26, 32), 0);
  // Robot-frame (2.0, 0.6) lies in the left arm: col floor(2.4 / c) = 25; (2.0, -0.6): col 38.
  EXPECT_EQ(map.grid.at(26, 25), 1);
  EXPECT_EQ(map.grid.at(26, 38), 1);
  // (2.85, 0.0) is in the base of the U: row floor(1.65 / c) = 17.
  EXPECT_EQ(map.grid.at(17, 31), 1);
  ExpectMatchesBruteForce({u_shape}, position, heading, map, "U shape");
  EXPECT_NEAR(map.nearest_obstacle_distance, u_shape.SignedDistance(position), 1e-12);
}

TEST(OccupancyGridTest, LargeObstacleCoveringTheWholeMap) {
  // A circle of radius 20 m around the robot's map: every cell is occupied; d_o clamps at 0 inside.
  const Eigen::Vector2d position(5.0, 5.0);
  const LocalMap map = Compute({CircleAt({5.0, 5.0}, 20.0)}, position, 0.3);
  EXPECT_EQ(map.grid.CountOccupied(), OccupancyGrid::kSize);
  EXPECT_EQ(map.visible_obstacles, 1);
  EXPECT_GE(map.nearest_obstacle_distance, 0.0);
  EXPECT_LE(map.nearest_obstacle_distance, 1e-12);
}

}  // namespace
}  // namespace carrot
