#pragma once
// Obstacle shapes and the distance queries the MPC, perception and collision checks need.
// Shapes are immutable after construction; queries never allocate.
#include <Eigen/Core>
#include <variant>
#include <vector>

#include "carrot/core/status.h"

namespace carrot {

struct Circle {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0.0;  // m
};

struct Ellipse {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  Eigen::Vector2d radii = Eigen::Vector2d::Zero();  // semi-axes along the rotated x and y, m
  double angle = 0.0;                               // rotation of the first semi-axis, rad
};

// Polygon vertices beyond this are refused before any geometry is computed on them (scenarios
// refuse anything beyond kWorldHalfExtent = 500 m later, with their own message).
inline constexpr double kMaxPolygonCoordinate = 1e6;  // m

struct Polygon {
  std::vector<Eigen::Vector2d> vertices;  // simple polygon, counter-clockwise once normalised
};

enum class ShapeType { kCircle, kEllipse, kPolygon };
const char* ShapeTypeName(ShapeType type);

// Result of a boundary query from a point.
struct BoundaryPoint {
  double signed_distance = 0.0;              // > 0 outside, < 0 inside, m
  Eigen::Vector2d closest = Eigen::Vector2d::Zero();  // closest boundary point
  Eigen::Vector2d normal = Eigen::Vector2d::UnitX();  // outward unit normal at `closest`
};

// Axis-aligned bounding box in the world frame.
struct Box2 {
  Eigen::Vector2d min = Eigen::Vector2d::Zero();
  Eigen::Vector2d max = Eigen::Vector2d::Zero();
};

class Obstacle {
 public:
  // Validating constructors: degenerate shapes are refused with a message.
  static StatusOr<Obstacle> MakeCircle(const Circle& circle);
  static StatusOr<Obstacle> MakeEllipse(const Ellipse& ellipse);
  static StatusOr<Obstacle> MakePolygon(const Polygon& polygon);

  ShapeType type() const;
  const Circle& circle() const { return std::get<Circle>(shape_); }
  const Ellipse& ellipse() const { return std::get<Ellipse>(shape_); }
  const Polygon& polygon() const { return std::get<Polygon>(shape_); }

  // Exact signed distance to the shape's boundary.
  double SignedDistance(const Eigen::Vector2d& point) const;
  // Closest boundary point and outward normal of the shape itself.
  BoundaryPoint Query(const Eigen::Vector2d& point) const;
  // Same on the convex hull (exact for circles and ellipses): used by the linear CBF.
  BoundaryPoint HullQuery(const Eigen::Vector2d& point) const;

  bool is_convex() const { return hull_is_shape_; }
  const Polygon& hull() const { return hull_; }  // polygons only
  const Box2& bounds() const { return bounds_; }
  // Bounding circle used to cull far obstacles cheaply.
  const Eigen::Vector2d& bounding_center() const { return bounding_center_; }
  double bounding_radius() const { return bounding_radius_; }

 private:
  Obstacle() = default;
  void ComputeBounds();

  std::variant<Circle, Ellipse, Polygon> shape_;
  Polygon hull_;
  bool hull_is_shape_ = true;
  Box2 bounds_;
  Eigen::Vector2d bounding_center_ = Eigen::Vector2d::Zero();
  double bounding_radius_ = 0.0;
};

// Closest point on the boundary of an axis-aligned ellipse x^2/a^2 + y^2/b^2 = 1 (centred, local frame).
Eigen::Vector2d ClosestPointOnEllipse(double a, double b, const Eigen::Vector2d& point);

// Polygon helpers (vertices in order, closed implicitly).
double SignedArea(const std::vector<Eigen::Vector2d>& vertices);
bool PointInPolygon(const std::vector<Eigen::Vector2d>& vertices, const Eigen::Vector2d& point);
BoundaryPoint PolygonBoundaryQuery(const std::vector<Eigen::Vector2d>& vertices, const Eigen::Vector2d& point);
// The parts of `polygon` inside `window` (Boost.Geometry's intersection; both simple and
// counter-clockwise), each as a polygon; none when they do not overlap.
std::vector<Polygon> IntersectPolygons(const Polygon& polygon, const Polygon& window);
// The union of two sets of polygons (Boost.Geometry's union_; each simple and counter-clockwise,
// and the parts of `a` apart from each other), each part as its outer ring: a hole in the union is
// filled. Simplified within 1e-5 m, slivers left out. Throws what Boost.Geometry throws on input it
// finds invalid (boost::geometry::exception, a std::exception).
std::vector<Polygon> UnitePolygons(const std::vector<Polygon>& a, const std::vector<Polygon>& b);

}  // namespace carrot
