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

void RasteriseCircle(const Circle& circle, const Eigen::Vector2d& position, double heading, const GridFrame& frame,
                     OccupancyGrid* grid, bool* touched) {
  const Eigen::Vector2d center = ToLocal(circle.center - position, heading);
  const Eigen::Vector2d r(circle.radius, circle.radius);
  int row0, row1, col0, col1;
  if (!CellRange(frame, center - r, center + r, &row0, &row1, &col0, &col1)) return;
  const Eigen::Vector2d half(0.5 * frame.cell_x, 0.5 * frame.cell_y);
  const double r2 = circle.radius * circle.radius;
  for (int row = row0; row <= row1; ++row) {
    for (int col = col0; col <= col1; ++col) {
      const Eigen::Vector2d q = Center(frame, row, col);
      const Eigen::Vector2d nearest = center.cwiseMax(q - half).cwiseMin(q + half);
      if ((nearest - center).squaredNorm() <= r2) {
        grid->at(row, col) = 1;
        *touched = true;
      }
    }
  }
}

void RasteriseEllipse(const Ellipse& ellipse, const Eigen::Vector2d& position, double heading,
                      const GridFrame& frame, OccupancyGrid* grid, bool* touched) {
  // In the ellipse's own frame scaled to the unit circle, each cell square becomes a
  // parallelogram; the cell overlaps iff that parallelogram reaches within distance 1 of the origin.
  const Eigen::Vector2d center = ToLocal(ellipse.center - position, heading);
  const double angle = ellipse.angle - heading;
  const double c = std::cos(angle), s = std::sin(angle);
  Eigen::Matrix2d to_unit;
  to_unit << c / ellipse.radii.x(), s / ellipse.radii.x(), -s / ellipse.radii.y(), c / ellipse.radii.y();
  const Eigen::Vector2d e1 = to_unit * Eigen::Vector2d(0.5 * frame.cell_x, 0.0);
  const Eigen::Vector2d e2 = to_unit * Eigen::Vector2d(0.0, 0.5 * frame.cell_y);
  Eigen::Matrix2d edges;
  edges << e1, e2;
  const Eigen::Matrix2d edges_inverse = edges.inverse();
  const Eigen::Vector2d half_extent(std::hypot(ellipse.radii.x() * c, ellipse.radii.y() * s),
                                    std::hypot(ellipse.radii.x() * s, ellipse.radii.y() * c));
  int row0, row1, col0, col1;
  if (!CellRange(frame, center - half_extent, center + half_extent, &row0, &row1, &col0, &col1)) return;
  for (int row = row0; row <= row1; ++row) {
    for (int col = col0; col <= col1; ++col) {
      const Eigen::Vector2d m = to_unit * (Center(frame, row, col) - center);
      const Eigen::Vector2d st = edges_inverse * (-m);
      bool overlap = std::abs(st.x()) <= 1.0 && std::abs(st.y()) <= 1.0;
      if (!overlap) {
        const Eigen::Vector2d corners[4] = {m - e1 - e2, m + e1 - e2, m + e1 + e2, m - e1 + e2};
        for (int k = 0; k < 4 && !overlap; ++k) overlap = OriginSegmentDistance2(corners[k], corners[(k + 1) % 4]) <= 1.0;
      }
      if (overlap) {
        grid->at(row, col) = 1;
        *touched = true;
      }
    }
  }
}

void RasterisePolygon(const Polygon& polygon, const Eigen::Vector2d& position, double heading,
                      const GridFrame& frame, OccupancyGrid* grid, bool* touched) {
  constexpr int kMaxVertices = 64;
  std::array<Eigen::Vector2d, kMaxVertices> local_storage;
  const int count = std::min<int>(kMaxVertices, static_cast<int>(polygon.vertices.size()));
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (int i = 0; i < count; ++i) {
    local_storage[i] = ToLocal(polygon.vertices[i] - position, heading);
    lo = lo.cwiseMin(local_storage[i]);
    hi = hi.cwiseMax(local_storage[i]);
  }
  int row0, row1, col0, col1;
  if (!CellRange(frame, lo, hi, &row0, &row1, &col0, &col1)) return;
  const Eigen::Vector2d half(0.5 * frame.cell_x, 0.5 * frame.cell_y);
  for (int row = row0; row <= row1; ++row) {
    for (int col = col0; col <= col1; ++col) {
      const Eigen::Vector2d q = Center(frame, row, col);
      bool inside = false;
      bool overlap = false;
      for (int i = 0, j = count - 1; i < count; j = i++) {
        const Eigen::Vector2d& a = local_storage[i];
        const Eigen::Vector2d& b = local_storage[j];
        if ((a.y() > q.y()) != (b.y() > q.y()) && q.x() < a.x() + (q.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
          inside = !inside;
        if (!overlap) overlap = SegmentHitsBox(a, b, q, half);
      }
      if (inside || overlap) {
        grid->at(row, col) = 1;
        *touched = true;
      }
    }
  }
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
  // The map is a rectangle around the CoM; its farthest corner bounds what can touch it.
  const double reach = std::hypot(std::max(params.ahead, params.behind), params.side);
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

}  // namespace carrot
