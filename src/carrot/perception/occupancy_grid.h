#pragma once
// Robot-centric, heading-aligned occupancy grid and nearest-obstacle distance (SPEC 3).
//
// Layout (documented contract, read by the policy and the plots): 64 x 64 cells of 0.09375 m,
// row-major, cell(row, col).
//   row 0 is the farthest ahead (4.5 m in front of the CoM), row 63 the farthest behind (1.5 m);
//   col 0 is the leftmost (3 m to the robot's left), col 63 the rightmost (3 m to its right).
// So printed as an image with row 0 on top, the robot looks "up" and its left is on the left.
// Cell (row, col) covers robot-frame x in [4.5 - (row+1) c, 4.5 - row c], y in [3 - (col+1) c, 3 - col c].
// A cell is occupied (1) when it overlaps an obstacle (exact square-vs-shape test), else 0.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "carrot/world/scenario.h"

namespace carrot {

struct OccupancyGridParams {
  double ahead = 4.5;                  // m in front of the CoM (SPEC 3)
  double behind = 1.5;                 // m behind the CoM
  double side = 3.0;                   // m to each side
  double obstacle_distance_cap = 4.5;  // d_o when no obstacle touches the map, m (ours)
};

class OccupancyGrid {
 public:
  static constexpr int kCells = 64;
  static constexpr int kSize = kCells * kCells;

  uint8_t at(int row, int col) const { return cells_[row * kCells + col]; }
  uint8_t& at(int row, int col) { return cells_[row * kCells + col]; }
  const std::array<uint8_t, kSize>& cells() const { return cells_; }
  int CountOccupied() const;
  void Clear() { cells_.fill(0); }

 private:
  std::array<uint8_t, kSize> cells_{};
};

struct LocalMap {
  OccupancyGrid grid;
  double nearest_obstacle_distance = 0.0;  // d_o, m
  int visible_obstacles = 0;
};

// Cell size for the given extents (0.09375 m by default).
double GridCellSize(const OccupancyGridParams& params);

// Robot-frame centre of cell (row, col).
Eigen::Vector2d CellCenter(int row, int col, const OccupancyGridParams& params);

// Rasterises `obstacles` around the CoM `position` with heading `heading`. Allocation-free.
void ComputeLocalMap(const std::vector<Obstacle>& obstacles, const Eigen::Vector2d& position, double heading,
                     const OccupancyGridParams& params, LocalMap* map);

// True when `obstacle` overlaps the map around `position` and `heading`, i.e. when
// ComputeLocalMap would count it in visible_obstacles; tests the map's rectangle directly.
bool ObstacleInMap(const Obstacle& obstacle, const Eigen::Vector2d& position, double heading,
                   const OccupancyGridParams& params);

}  // namespace carrot
