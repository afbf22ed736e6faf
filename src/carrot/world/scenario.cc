#include "carrot/world/scenario.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace carrot {

double Scenario::InitialHeading() const {
  if (start_heading) return *start_heading;
  const Eigen::Vector2d to_goal = goal - start;
  return to_goal.norm() > 1e-9 ? std::atan2(to_goal.y(), to_goal.x()) : 0.0;
}

double Scenario::Clearance(const Eigen::Vector2d& point) const {
  double clearance = std::numeric_limits<double>::infinity();
  for (const auto& obstacle : obstacles) clearance = std::min(clearance, obstacle.SignedDistance(point));
  return clearance;
}

double Scenario::BoundedClearance(const Eigen::Vector2d& point, double exact_below) const {
  double clearance = std::numeric_limits<double>::infinity();
  for (const auto& obstacle : obstacles) {
    const double bound = (obstacle.bounding_center() - point).norm() - obstacle.bounding_radius();
    if (bound > exact_below || bound > clearance) {
      clearance = std::min(clearance, std::max(bound, exact_below));
      continue;
    }
    clearance = std::min(clearance, obstacle.SignedDistance(point));
  }
  return clearance;
}

Status ValidateScenario(const Scenario& scenario) {
  if (!std::isfinite(scenario.start.x()) || !std::isfinite(scenario.start.y()))
    return Status::Error("start: non-finite number");
  if (!std::isfinite(scenario.goal.x()) || !std::isfinite(scenario.goal.y()))
    return Status::Error("goal: non-finite number");
  if (scenario.start_heading && !std::isfinite(*scenario.start_heading))
    return Status::Error("start.heading: non-finite number");
  auto outside = [](const Eigen::Vector2d& p) {
    return !(std::abs(p.x()) <= kWorldHalfExtent && std::abs(p.y()) <= kWorldHalfExtent);
  };
  const std::string limit = "outside the world (|x|, |y| <= " + std::to_string(static_cast<int>(kWorldHalfExtent)) + " m)";
  if (outside(scenario.start)) return Status::Error("start: " + limit);
  if (outside(scenario.goal)) return Status::Error("goal: " + limit);
  for (size_t i = 0; i < scenario.obstacles.size(); ++i) {
    const std::string entry = "obstacles[" + std::to_string(i) + "]";
    const Box2& box = scenario.obstacles[i].bounds();
    if (outside(box.min) || outside(box.max)) return Status::Error(entry + ": reaches " + limit);
    if (scenario.obstacles[i].SignedDistance(scenario.start) <= 0.0)
      return Status::Error(entry + ": start lies inside this obstacle");
    if (scenario.obstacles[i].SignedDistance(scenario.goal) <= 0.0)
      return Status::Error(entry + ": goal lies inside this obstacle");
  }
  return Status::Ok();
}

}  // namespace carrot
