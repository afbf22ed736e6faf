#include "carrot/perception/occupancy_grid.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>

#include "carrot/core/angles.h"

namespace carrot {
namespace {

constexpr int N = OccupancyGrid::kCells;

struct GridFrame {
  double cell_x;  // forward extent of one cell, m
  double cell_y;  // lateral extent of one cell, m
  double ahead;
  double side;
};

// Index ranges of the cells whose squares intersect robot-frame box [lo, hi]; false if none.
bool CellRange(const GridFrame& frame, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, int* row0, int* row1,
               int* col0, int* col1) {
  *row0 = std::max(0, static_cast<int>(std::floor((frame.ahead - hi.x()) / frame.cell_x)));
  *row1 = std::min(N - 1, static_cast<int>(std::floor((frame.ahead - lo.x()) / frame.cell_x)));
  *col0 = std::max(0, static_cast<int>(std::floor((frame.side - hi.y()) / frame.cell_y)));
  *col1 = std::min(N - 1, static_cast<int>(std::floor((frame.side - lo.y()) / frame.cell_y)));
  return *row0 <= *row1 && *col0 <= *col1;
}

Eigen::Vector2d Center(const GridFrame& frame, int row, int col) {
  return {frame.ahead - (row + 0.5) * frame.cell_x, frame.side - (col + 0.5) * frame.cell_y};
}

// Does segment a-b meet the axis-aligned box centred at c with half sizes h? (Liang-Barsky clip)
bool SegmentHitsBox(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                    const Eigen::Vector2d& h) {
  double t0 = 0.0, t1 = 1.0;
  const Eigen::Vector2d d = b - a;
  for (int axis = 0; axis < 2; ++axis) {
    const double lo = c[axis] - h[axis] - a[axis];
    const double hi = c[axis] + h[axis] - a[axis];
    if (std::abs(d[axis]) < 1e-15) {
      if (lo > 0.0 || hi < 0.0) return false;
      continue;
    }
    double ta = lo / d[axis], tb = hi / d[axis];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

// Squared distance from the origin to segment p-q.
double OriginSegmentDistance2(const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
  const Eigen::Vector2d d = q - p;
  const double t = std::clamp(-p.dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (p + t * d).squaredNorm();
}

// Does the disc of `radius` about `center` meet the box centred at q with half sizes h?
bool CircleHitsBox(const Eigen::Vector2d& center, double radius, const Eigen::Vector2d& q, const Eigen::Vector2d& h) {
  const Eigen::Vector2d nearest = center.cwiseMax(q - h).cwiseMin(q + h);
  return (nearest - center).squaredNorm() <= radius * radius;
}

void RasteriseCircle(const Circle& circle, const Eigen::Vector2d& position, double heading, const GridFrame& frame,
                     OccupancyGrid* grid, bool* touched) {
  const Eigen::Vector2d center = ToLocal(circle.center - position, heading);
  const Eigen::Vector2d r(circle.radius, circle.radius);
  int row0, row1, col0, col1;
  if (!CellRange(frame, center - r, center + r, &row0, &row1, &col0, &col1)) return;
  const Eigen::Vector2d half(0.5 * frame.cell_x, 0.5 * frame.cell_y);
  for (int row = row0; row <= row1; ++row) {
    for (int col = col0; col <= col1; ++col) {
      if (CircleHitsBox(center, circle.radius, Center(frame, row, col), half)) {
        grid->at(row, col) = 1;
        *touched = true;
      }
    }
  }
}

// An ellipse in the robot frame, ready to be tested against boxes of half sizes `half`: in the
// ellipse's own frame scaled to the unit circle each box becomes a parallelogram, and the box
// overlaps iff that parallelogram reaches within distance 1 of the origin.
struct EllipseBoxTest {
  EllipseBoxTest(const Ellipse& ellipse, const Eigen::Vector2d& position, double heading, const Eigen::Vector2d& half) {
    center = ToLocal(ellipse.center - position, heading);
    const double angle = ellipse.angle - heading;
    const double c = std::cos(angle), s = std::sin(angle);
    to_unit << c / ellipse.radii.x(), s / ellipse.radii.x(), -s / ellipse.radii.y(), c / ellipse.radii.y();
    e1 = to_unit * Eigen::Vector2d(half.x(), 0.0);
    e2 = to_unit * Eigen::Vector2d(0.0, half.y());
    Eigen::Matrix2d edges;
    edges << e1, e2;
    edges_inverse = edges.inverse();
    half_extent = {std::hypot(ellipse.radii.x() * c, ellipse.radii.y() * s),
                   std::hypot(ellipse.radii.x() * s, ellipse.radii.y() * c)};
  }
  // Does the ellipse meet the box centred at robot-frame q?
  bool Hits(const Eigen::Vector2d& q) const {
    const Eigen::Vector2d m = to_unit * (q - center);
    const Eigen::Vector2d st = edges_inverse * (-m);
    if (std::abs(st.x()) <= 1.0 && std::abs(st.y()) <= 1.0) return true;
    const Eigen::Vector2d corners[4] = {m - e1 - e2, m + e1 - e2, m + e1 + e2, m - e1 + e2};
    for (int k = 0; k < 4; ++k) {
      if (OriginSegmentDistance2(corners[k], corners[(k + 1) % 4]) <= 1.0) return true;
    }
    return false;
  }

  Eigen::Vector2d center;       // robot frame
  Eigen::Vector2d half_extent;  // of the ellipse's axis-aligned bounding box
  Eigen::Matrix2d to_unit, edges_inverse;
  Eigen::Vector2d e1, e2;
};

void RasteriseEllipse(const Ellipse& ellipse, const Eigen::Vector2d& position, double heading,
                      const GridFrame& frame, OccupancyGrid* grid, bool* touched) {
  const EllipseBoxTest test(ellipse, position, heading, {0.5 * frame.cell_x, 0.5 * frame.cell_y});
  int row0, row1, col0, col1;
  if (!CellRange(frame, test.center - test.half_extent, test.center + test.half_extent, &row0, &row1, &col0, &col1)) return;
  for (int row = row0; row <= row1; ++row) {
    for (int col = col0; col <= col1; ++col) {
      if (test.Hits(Center(frame, row, col))) {
        grid->at(row, col) = 1;
        *touched = true;
      }
    }
  }
}

// Does the polygon with robot-frame vertices v[0..count) meet the box centred at q with half
// sizes h? (q inside the polygon, or an edge through the box.)
bool PolygonHitsBox(const Eigen::Vector2d* v, int count, const Eigen::Vector2d& q, const Eigen::Vector2d& h) {
  bool inside = false;
  for (int i = 0, j = count - 1; i < count; j = i++) {
    const Eigen::Vector2d& a = v[i];
    const Eigen::Vector2d& b = v[j];
    if (SegmentHitsBox(a, b, q, h)) return true;
    if ((a.y() > q.y()) != (b.y() > q.y()) && q.x() < a.x() + (q.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
      inside = !inside;
  }
  return inside;
}

constexpr int kMaxVertices = 64;

// The polygon's vertices in the robot frame (at most kMaxVertices) and their bounding box.
int ToLocalVertices(const Polygon& polygon, const Eigen::Vector2d& position, double heading,
                    std::array<Eigen::Vector2d, kMaxVertices>* local, Eigen::Vector2d* lo, Eigen::Vector2d* hi) {
  const int count = std::min<int>(kMaxVertices, static_cast<int>(polygon.vertices.size()));
  *lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  *hi = -*lo;
  for (int i = 0; i < count; ++i) {
    (*local)[i] = ToLocal(polygon.vertices[i] - position, heading);
    *lo = lo->cwiseMin((*local)[i]);
    *hi = hi->cwiseMax((*local)[i]);
  }
  return count;
}

void RasterisePolygon(const Polygon& polygon, const Eigen::Vector2d& position, double heading,
                      const GridFrame& frame, OccupancyGrid* grid, bool* touched) {
  std::array<Eigen::Vector2d, kMaxVertices> local;
  Eigen::Vector2d lo, hi;
  const int count = ToLocalVertices(polygon, position, heading, &local, &lo, &hi);
  int row0, row1, col0, col1;
  if (!CellRange(frame, lo, hi, &row0, &row1, &col0, &col1)) return;
  const Eigen::Vector2d half(0.5 * frame.cell_x, 0.5 * frame.cell_y);
  for (int row = row0; row <= row1; ++row) {
    for (int col = col0; col <= col1; ++col) {
      if (PolygonHitsBox(local.data(), count, Center(frame, row, col), half)) {
        grid->at(row, col) = 1;
        *touched = true;
      }
    }
  }
}

// The map's reach from the CoM: its farthest corner bounds what can touch it.
double MapReach(const OccupancyGridParams& params) {
  return std::hypot(std::max(params.ahead, params.behind), params.side);
}

}  // namespace

int OccupancyGrid::CountOccupied() const {
  int count = 0;
  for (uint8_t c : cells_) count += c;
  return count;
}

double GridCellSize(const OccupancyGridParams& params) { return (params.ahead + params.behind) / N; }

Eigen::Vector2d CellCenter(int row, int col, const OccupancyGridParams& params) {
  const GridFrame frame{(params.ahead + params.behind) / N, 2.0 * params.side / N, params.ahead, params.side};
  return Center(frame, row, col);
}

void ComputeLocalMap(const std::vector<Obstacle>& obstacles, const Eigen::Vector2d& position, double heading,
                     const OccupancyGridParams& params, LocalMap* map) {
  const GridFrame frame{(params.ahead + params.behind) / N, 2.0 * params.side / N, params.ahead, params.side};
  map->grid.Clear();
  map->visible_obstacles = 0;
  map->nearest_obstacle_distance = params.obstacle_distance_cap;
  const double reach = MapReach(params);
  for (const auto& obstacle : obstacles) {
    if ((obstacle.bounding_center() - position).norm() > reach + obstacle.bounding_radius()) continue;
    bool touched = false;
    switch (obstacle.type()) {
      case ShapeType::kCircle: RasteriseCircle(obstacle.circle(), position, heading, frame, &map->grid, &touched); break;
      case ShapeType::kEllipse: RasteriseEllipse(obstacle.ellipse(), position, heading, frame, &map->grid, &touched); break;
      case ShapeType::kPolygon: RasterisePolygon(obstacle.polygon(), position, heading, frame, &map->grid, &touched); break;
    }
    if (touched) {
      ++map->visible_obstacles;
      const double distance = std::max(0.0, obstacle.SignedDistance(position));
      map->nearest_obstacle_distance = std::min(map->nearest_obstacle_distance, distance);
    }
  }
}

bool ObstacleInMap(const Obstacle& obstacle, const Eigen::Vector2d& position, double heading,
                   const OccupancyGridParams& params) {
  if ((obstacle.bounding_center() - position).norm() > MapReach(params) + obstacle.bounding_radius()) return false;
  // The cells tile the map's rectangle, so an obstacle overlaps a cell iff it overlaps the rectangle.
  const Eigen::Vector2d q(0.5 * (params.ahead - params.behind), 0.0);
  const Eigen::Vector2d half(0.5 * (params.ahead + params.behind), params.side);
  switch (obstacle.type()) {
    case ShapeType::kCircle:
      return CircleHitsBox(ToLocal(obstacle.circle().center - position, heading), obstacle.circle().radius, q, half);
    case ShapeType::kEllipse: return EllipseBoxTest(obstacle.ellipse(), position, heading, half).Hits(q);
    case ShapeType::kPolygon: {
      std::array<Eigen::Vector2d, kMaxVertices> local;
      Eigen::Vector2d lo, hi;
      const int count = ToLocalVertices(obstacle.polygon(), position, heading, &local, &lo, &hi);
      return PolygonHitsBox(local.data(), count, q, half);
    }
  }
  return false;
}

}  // namespace carrot
