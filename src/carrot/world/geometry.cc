#include "carrot/world/geometry.h"

#include <algorithm>
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <cmath>
#include <limits>
#include <string>

#include "carrot/core/angles.h"

namespace carrot {
namespace {

namespace bg = boost::geometry;
using BgPoint = bg::model::d2::point_xy<double>;
using BgPolygon = bg::model::polygon<BgPoint, /*clockwise=*/false, /*closed=*/false>;

BgPolygon ToBoost(const std::vector<Eigen::Vector2d>& vertices) {
  BgPolygon polygon;
  for (const auto& v : vertices) bg::append(polygon.outer(), BgPoint(v.x(), v.y()));
  return polygon;
}

bool Finite(const Eigen::Vector2d& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }


// Minimum polygon area and edge length accepted, to refuse slivers and repeated vertices.
constexpr double kMinArea = 1e-4;        // m^2
constexpr double kMinEdgeLength = 1e-4;  // m
// UnitePolygons' simplification: above Boost.Geometry's rounding of cut points (about 1e-7 m), so
// the collinear vertices that earlier cuts leave on an edge go, and small enough that applying it
// again at every step of a 150-step episode moves no edge by more than 1.5 mm.
constexpr double kUnionTolerance = 1e-5;  // m

// Root of F(s) = (n0/(s+r0))^2 + (z1/(s+1))^2 - 1 by bisection (distance to an ellipse).
double EllipseRoot(double r0, double z0, double z1, double g) {
  const double n0 = r0 * z0;
  double s0 = z1 - 1.0;
  double s1 = g < 0.0 ? 0.0 : std::hypot(n0, z1) - 1.0;
  double s = 0.0;
  for (int i = 0; i < 200; ++i) {
    s = 0.5 * (s0 + s1);
    if (s == s0 || s == s1) break;
    const double ratio0 = n0 / (s + r0), ratio1 = z1 / (s + 1.0);
    const double value = ratio0 * ratio0 + ratio1 * ratio1 - 1.0;
    if (value > 0.0) {
      s0 = s;
    } else if (value < 0.0) {
      s1 = s;
    } else {
      break;
    }
  }
  return s;
}

// First-quadrant closest point for e0 >= e1 > 0 and y >= 0 (Eberly's formulation).
Eigen::Vector2d EllipseQuadrant(double e0, double e1, double y0, double y1) {
  if (y1 > 0.0) {
    if (y0 > 0.0) {
      const double z0 = y0 / e0, z1 = y1 / e1, g = z0 * z0 + z1 * z1 - 1.0;
      if (g == 0.0) return {y0, y1};
      const double r0 = (e0 / e1) * (e0 / e1);
      const double s = EllipseRoot(r0, z0, z1, g);
      return {r0 * y0 / (s + r0), y1 / (s + 1.0)};
    }
    return {0.0, e1};
  }
  const double numer = e0 * y0, denom = e0 * e0 - e1 * e1;
  if (numer < denom) {
    const double x0 = e0 * numer / denom;
    return {x0, e1 * std::sqrt(std::max(0.0, 1.0 - (x0 / e0) * (x0 / e0)))};
  }
  return {e0, 0.0};
}

BoundaryPoint CircleQuery(const Circle& circle, const Eigen::Vector2d& point) {
  BoundaryPoint result;
  const Eigen::Vector2d offset = point - circle.center;
  const double distance = offset.norm();
  result.normal = distance > 1e-12 ? Eigen::Vector2d(offset / distance) : Eigen::Vector2d::UnitX();
  result.closest = circle.center + circle.radius * result.normal;
  result.signed_distance = distance - circle.radius;
  return result;
}

BoundaryPoint EllipseQuery(const Ellipse& ellipse, const Eigen::Vector2d& point) {
  const Eigen::Vector2d local = ToLocal(point - ellipse.center, ellipse.angle);
  const double a = ellipse.radii.x(), b = ellipse.radii.y();
  const Eigen::Vector2d closest_local = ClosestPointOnEllipse(a, b, local);
  // Outward normal of x^2/a^2 + y^2/b^2 = 1 is the gradient direction.
  Eigen::Vector2d normal_local(closest_local.x() / (a * a), closest_local.y() / (b * b));
  normal_local.normalize();
  const double inside = (local.x() / a) * (local.x() / a) + (local.y() / b) * (local.y() / b) - 1.0;
  BoundaryPoint result;
  result.closest = ellipse.center + Rotate(closest_local, ellipse.angle);
  result.normal = Rotate(normal_local, ellipse.angle);
  const double distance = (local - closest_local).norm();
  result.signed_distance = inside < 0.0 ? -distance : distance;
  return result;
}

}  // namespace

const char* ShapeTypeName(ShapeType type) {
  switch (type) {
    case ShapeType::kCircle: return "circle";
    case ShapeType::kEllipse: return "ellipse";
    case ShapeType::kPolygon: return "polygon";
  }
  return "unknown";
}

Eigen::Vector2d ClosestPointOnEllipse(double a, double b, const Eigen::Vector2d& point) {
  // Reduce to the first quadrant with the larger semi-axis first, then restore signs and order.
  const bool swap = b > a;
  const double e0 = swap ? b : a, e1 = swap ? a : b;
  const double y0 = std::abs(swap ? point.y() : point.x());
  const double y1 = std::abs(swap ? point.x() : point.y());
  Eigen::Vector2d q = EllipseQuadrant(e0, e1, y0, y1);
  if (swap) std::swap(q.x(), q.y());
  q.x() = std::copysign(q.x(), point.x());
  q.y() = std::copysign(q.y(), point.y());
  return q;
}

double SignedArea(const std::vector<Eigen::Vector2d>& vertices) {
  double twice_area = 0.0;
  for (size_t i = 0, n = vertices.size(); i < n; ++i) {
    const auto& p = vertices[i];
    const auto& q = vertices[(i + 1) % n];
    twice_area += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * twice_area;
}

bool PointInPolygon(const std::vector<Eigen::Vector2d>& vertices, const Eigen::Vector2d& point) {
  // Even-odd crossing rule; exact for simple polygons.
  bool inside = false;
  for (size_t i = 0, n = vertices.size(), j = n - 1; i < n; j = i++) {
    const auto& a = vertices[i];
    const auto& b = vertices[j];
    if ((a.y() > point.y()) != (b.y() > point.y())) {
      const double x_cross = a.x() + (point.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (point.x() < x_cross) inside = !inside;
    }
  }
  return inside;
}

BoundaryPoint PolygonBoundaryQuery(const std::vector<Eigen::Vector2d>& vertices, const Eigen::Vector2d& point) {
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector2d best_point = vertices.front();
  Eigen::Vector2d best_edge_normal = Eigen::Vector2d::UnitX();
  for (size_t i = 0, n = vertices.size(); i < n; ++i) {
    const Eigen::Vector2d& a = vertices[i];
    const Eigen::Vector2d edge = vertices[(i + 1) % n] - a;
    const double t = std::clamp((point - a).dot(edge) / edge.squaredNorm(), 0.0, 1.0);
    const Eigen::Vector2d candidate = a + t * edge;
    const double d2 = (point - candidate).squaredNorm();
    if (d2 < best) {
      best = d2;
      best_point = candidate;
      // Counter-clockwise vertices: the outward normal of an edge points to its right.
      best_edge_normal = Eigen::Vector2d(edge.y(), -edge.x()).normalized();
    }
  }
  BoundaryPoint result;
  result.closest = best_point;
  const double distance = std::sqrt(best);
  const bool inside = PointInPolygon(vertices, point);
  result.signed_distance = inside ? -distance : distance;
  if (distance > 1e-9) {
    result.normal = (point - best_point) / distance;
    if (inside) result.normal = -result.normal;
  } else {
    result.normal = best_edge_normal;
  }
  return result;
}

StatusOr<Obstacle> Obstacle::MakeCircle(const Circle& circle) {
  if (!Finite(circle.center) || !std::isfinite(circle.radius)) return Status::Error("non-finite number");
  if (circle.radius <= 0.0) return Status::Error("degenerate circle: radius must be > 0");
  Obstacle obstacle;
  obstacle.shape_ = circle;
  obstacle.ComputeBounds();
  return obstacle;
}

StatusOr<Obstacle> Obstacle::MakeEllipse(const Ellipse& ellipse) {
  if (!Finite(ellipse.center) || !Finite(ellipse.radii) || !std::isfinite(ellipse.angle))
    return Status::Error("non-finite number");
  if (ellipse.radii.x() <= 0.0 || ellipse.radii.y() <= 0.0)
    return Status::Error("degenerate ellipse: both radii must be > 0");
  Obstacle obstacle;
  obstacle.shape_ = ellipse;
  obstacle.ComputeBounds();
  return obstacle;
}

StatusOr<Obstacle> Obstacle::MakePolygon(const Polygon& polygon) {
  if (polygon.vertices.size() < 3) return Status::Error("degenerate polygon: needs at least 3 vertices");
  for (const auto& v : polygon.vertices)
    if (!Finite(v)) return Status::Error("non-finite number");
  // Boost.Geometry's validity check converts coordinates to integers and throws
  // boost::numeric::positive_overflow near 1e308 (a fuzz finding): refuse such vertices first.
  for (size_t i = 0; i < polygon.vertices.size(); ++i)
    if (polygon.vertices[i].cwiseAbs().maxCoeff() > kMaxPolygonCoordinate)
      return Status::Error("polygon vertex " + std::to_string(i) + " beyond 1e6 m");
  for (size_t i = 0, n = polygon.vertices.size(); i < n; ++i) {
    if ((polygon.vertices[(i + 1) % n] - polygon.vertices[i]).norm() < kMinEdgeLength)
      return Status::Error("degenerate polygon: repeated vertex " + std::to_string(i));
  }
  Polygon normalised = polygon;
  const double area = SignedArea(normalised.vertices);
  if (std::abs(area) < kMinArea) return Status::Error("degenerate polygon: zero area");
  if (area < 0.0) std::reverse(normalised.vertices.begin(), normalised.vertices.end());

  const BgPolygon boost_polygon = ToBoost(normalised.vertices);
  std::string reason;
  if (!bg::is_valid(boost_polygon, reason)) return Status::Error("degenerate polygon: " + reason);

  BgPolygon boost_hull;
  bg::convex_hull(boost_polygon, boost_hull);
  Polygon hull;
  for (const auto& p : boost_hull.outer()) hull.vertices.emplace_back(p.x(), p.y());
  if (SignedArea(hull.vertices) < 0.0) std::reverse(hull.vertices.begin(), hull.vertices.end());

  Obstacle obstacle;
  obstacle.hull_is_shape_ = hull.vertices.size() == normalised.vertices.size();
  obstacle.shape_ = std::move(normalised);
  obstacle.hull_ = std::move(hull);
  obstacle.ComputeBounds();
  return obstacle;
}

ShapeType Obstacle::type() const { return static_cast<ShapeType>(shape_.index()); }

double Obstacle::SignedDistance(const Eigen::Vector2d& point) const { return Query(point).signed_distance; }

BoundaryPoint Obstacle::Query(const Eigen::Vector2d& point) const {
  switch (type()) {
    case ShapeType::kCircle: return CircleQuery(circle(), point);
    case ShapeType::kEllipse: return EllipseQuery(ellipse(), point);
    case ShapeType::kPolygon: return PolygonBoundaryQuery(polygon().vertices, point);
  }
  return {};
}

BoundaryPoint Obstacle::HullQuery(const Eigen::Vector2d& point) const {
  if (type() != ShapeType::kPolygon || hull_is_shape_) return Query(point);
  return PolygonBoundaryQuery(hull_.vertices, point);
}

void Obstacle::ComputeBounds() {
  switch (type()) {
    case ShapeType::kCircle: {
      const Circle& c = circle();
      bounds_ = {c.center.array() - c.radius, c.center.array() + c.radius};
      bounding_center_ = c.center;
      bounding_radius_ = c.radius;
      break;
    }
    case ShapeType::kEllipse: {
      const Ellipse& e = ellipse();
      const double c = std::cos(e.angle), s = std::sin(e.angle);
      const Eigen::Vector2d half(std::hypot(e.radii.x() * c, e.radii.y() * s),
                                 std::hypot(e.radii.x() * s, e.radii.y() * c));
      bounds_ = {e.center - half, e.center + half};
      bounding_center_ = e.center;
      bounding_radius_ = e.radii.maxCoeff();
      break;
    }
    case ShapeType::kPolygon: {
      const auto& vertices = polygon().vertices;
      bounds_ = {vertices.front(), vertices.front()};
      for (const auto& v : vertices) {
        bounds_.min = bounds_.min.cwiseMin(v);
        bounds_.max = bounds_.max.cwiseMax(v);
      }
      bounding_center_ = 0.5 * (bounds_.min + bounds_.max);
      bounding_radius_ = 0.0;
      for (const auto& v : vertices) bounding_radius_ = std::max(bounding_radius_, (v - bounding_center_).norm());
      break;
    }
  }
}

namespace {
using BgMultiPolygon = bg::model::multi_polygon<BgPolygon>;

// Each part's outer ring; with `tolerance` > 0 simplified first (Douglas-Peucker), which drops
// the near-repeated and near-collinear vertices that a union leaves where cuts met.
std::vector<Polygon> OuterRings(const BgMultiPolygon& parts, double tolerance = 0.0) {
  std::vector<Polygon> result;
  for (const BgPolygon& part : parts) {
    BgPolygon::ring_type ring = part.outer();
    if (tolerance > 0.0) {
      BgPolygon::ring_type simplified;
      bg::simplify(ring, simplified, tolerance);
      ring = std::move(simplified);
    }
    Polygon piece;
    for (const BgPoint& p : ring) {
      const Eigen::Vector2d v(p.x(), p.y());
      // Simplified rings come back closed (the first point repeated) whatever the ring type.
      if (tolerance > 0.0 && !piece.vertices.empty() && (v - piece.vertices.back()).norm() < kMinEdgeLength) continue;
      piece.vertices.push_back(v);
    }
    if (tolerance > 0.0 && piece.vertices.size() > 1 && (piece.vertices.back() - piece.vertices.front()).norm() < kMinEdgeLength)
      piece.vertices.pop_back();
    if (tolerance > 0.0 && std::abs(SignedArea(piece.vertices)) < kMinArea) continue;  // a sliver
    result.push_back(std::move(piece));
  }
  return result;
}

BgMultiPolygon ToBoost(const std::vector<Polygon>& polygons) {
  BgMultiPolygon parts;
  for (const Polygon& polygon : polygons) parts.push_back(ToBoost(polygon.vertices));
  return parts;
}
}  // namespace

std::vector<Polygon> IntersectPolygons(const Polygon& polygon, const Polygon& window) {
  BgMultiPolygon parts;
  bg::intersection(ToBoost(polygon.vertices), ToBoost(window.vertices), parts);
  return OuterRings(parts);
}

std::vector<Polygon> UnitePolygons(const std::vector<Polygon>& a, const std::vector<Polygon>& b) {
  // Union the parts of `b` into `a` one at a time: a multi-polygon whose own parts overlap is
  // not valid input to union_.
  BgMultiPolygon united = ToBoost(a);
  for (const Polygon& polygon : b) {
    BgMultiPolygon next;
    bg::union_(united, ToBoost(polygon.vertices), next);
    united = std::move(next);
  }
  return OuterRings(united, kUnionTolerance);
}

}  // namespace carrot
