#pragma once
// A navigation scenario (SPEC 2): start, goal and obstacles in the world frame.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "carrot/world/geometry.h"

namespace carrot {

struct Scenario {
  std::string name;
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  std::optional<double> start_heading;  // rad; default: facing the goal
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  std::vector<Obstacle> obstacles;

  double InitialHeading() const;
  // Smallest signed distance from `point` to any obstacle (+inf without obstacles).
  double Clearance(const Eigen::Vector2d& point) const;
  // The same distance where it is below `exact_below`; otherwise some value >= exact_below
  // (obstacles whose bounding circle is farther are not measured exactly). Cheap enough for
  // every collision sample and every RRT validity check.
  double BoundedClearance(const Eigen::Vector2d& point, double exact_below) const;
};

// Every coordinate of a scenario (start, goal, each obstacle's bounding box) lies within this
// distance of the origin in x and in y: a humanoid walks tens of metres in an episode, and the
// expert's RRT samples the whole box around start, goal and obstacles.
inline constexpr double kWorldHalfExtent = 500.0;  // m

// Checks the cross-field rules (start and goal outside every obstacle, finite values inside
// the world's extent).
Status ValidateScenario(const Scenario& scenario);

}  // namespace carrot
