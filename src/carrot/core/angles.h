#pragma once
#include <Eigen/Core>

namespace carrot {

inline constexpr double kPi = 3.14159265358979323846;

// Wraps an angle to (-pi, pi] (SPEC 1).
double WrapAngle(double angle);

// Rotation of a 2-D vector by `angle`.
Eigen::Vector2d Rotate(const Eigen::Vector2d& v, double angle);

// World vector expressed in a frame rotated by `heading` (R(heading)^T v).
Eigen::Vector2d ToLocal(const Eigen::Vector2d& v, double heading);

}  // namespace carrot
