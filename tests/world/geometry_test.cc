// Obstacle shapes: signed distance, closest boundary point and outward normal against hand-computed
// values and a brute-force reference; convex hulls; refusal of degenerate shapes.
#include "carrot/world/geometry.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <vector>

#include "carrot/core/angles.h"

namespace carrot {
namespace {

constexpr double kTol = 1e-9;

#define EXPECT_VEC_NEAR(actual, expected, tol)          \
  do {                                                  \
    const Eigen::Vector2d actual_ = (actual);           \
    const Eigen::Vector2d expected_ = (expected);       \
    EXPECT_NEAR(actual_.x(), expected_.x(), tol) << #actual; \
    EXPECT_NEAR(actual_.y(), expected_.y(), tol) << #actual; \
  } while (0)

Obstacle MakeCircle(Eigen::Vector2d center, double radius) {
  auto made = Obstacle::MakeCircle({center, radius});
  EXPECT_TRUE(made.ok()) << made.status().message();
  return made.value();
}

Obstacle MakeEllipse(Eigen::Vector2d center, Eigen::Vector2d radii, double angle) {
  Ellipse ellipse;
  ellipse.center = center;
  ellipse.radii = radii;
  ellipse.angle = angle;
  auto made = Obstacle::MakeEllipse(ellipse);
  EXPECT_TRUE(made.ok()) << made.status().message();
  return made.value();
}

Obstacle MakePolygon(std::vector<Eigen::Vector2d> vertices) {
  auto made = Obstacle::MakePolygon(Polygon{std::move(vertices)});
  EXPECT_TRUE(made.ok()) << made.status().message();
  return made.value();
}

// ---------------------------------------------------------------------------------------------
// Circle

// Fuzz finding: a vertex at 1e308 made Boost.Geometry's validity check throw
// boost::numeric::positive_overflow, which ended carrot run with std::terminate.
TEST(PolygonTest, HugeVertexIsRefusedWithAMessage) {
  const auto made = Obstacle::MakePolygon(Polygon{{{1e308, 4.764}, {2.837, 5.307}, {2.348, 4.649}}});
  ASSERT_FALSE(made.ok());
  EXPECT_EQ(made.status().message(), "polygon vertex 0 beyond 1e6 m");
  EXPECT_TRUE(Obstacle::MakePolygon(Polygon{{{1e5, 0}, {1e5 + 1, 0}, {1e5, 1}}}).ok());
}

TEST(CircleTest, OutsidePointDistanceClosestAndNormal) {
  const Obstacle circle = MakeCircle({1.0, 2.0}, 0.5);
  EXPECT_EQ(circle.type(), ShapeType::kCircle);
  // (4, 6) is 5 m from the centre along (0.6, 0.8).
  const BoundaryPoint q = circle.Query({4.0, 6.0});
  EXPECT_NEAR(q.signed_distance, 4.5, kTol);
  EXPECT_VEC_NEAR(q.closest, Eigen::Vector2d(1.3, 2.4), kTol);
  EXPECT_VEC_NEAR(q.normal, Eigen::Vector2d(0.6, 0.8), kTol);
  EXPECT_NEAR(circle.SignedDistance({4.0, 6.0}), 4.5, kTol);
}

TEST(CircleTest, InsidePointIsNegativeWithOutwardNormal) {
  const Obstacle circle = MakeCircle({1.0, 2.0}, 0.5);
  const BoundaryPoint q = circle.Query({1.0, 1.8});
  EXPECT_NEAR(q.signed_distance, -0.3, kTol);
  EXPECT_VEC_NEAR(q.closest, Eigen::Vector2d(1.0, 1.5), kTol);
  EXPECT_VEC_NEAR(q.normal, Eigen::Vector2d(0.0, -1.0), kTol);
  // On the boundary the distance is zero.
  EXPECT_NEAR(circle.SignedDistance({1.5, 2.0}), 0.0, kTol);
  // The centre is one radius deep; the normal is still a unit vector.
  const BoundaryPoint centre = circle.Query({1.0, 2.0});
  EXPECT_NEAR(centre.signed_distance, -0.5, kTol);
  EXPECT_NEAR(centre.normal.norm(), 1.0, kTol);
  EXPECT_NEAR((centre.closest - Eigen::Vector2d(1.0, 2.0)).norm(), 0.5, kTol);
}

TEST(CircleTest, HullQueryEqualsQueryAndBoundsAreTight) {
  const Obstacle circle = MakeCircle({-1.0, 3.0}, 0.7);
  EXPECT_TRUE(circle.is_convex());
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(2.0, 1.0), Eigen::Vector2d(-1.2, 3.1)}) {
    const BoundaryPoint a = circle.Query(p), b = circle.HullQuery(p);
    EXPECT_DOUBLE_EQ(a.signed_distance, b.signed_distance);
    EXPECT_VEC_NEAR(a.closest, b.closest, 0.0);
  }
  EXPECT_VEC_NEAR(circle.bounds().min, Eigen::Vector2d(-1.7, 2.3), kTol);
  EXPECT_VEC_NEAR(circle.bounds().max, Eigen::Vector2d(-0.3, 3.7), kTol);
  EXPECT_NEAR(circle.bounding_radius(), 0.7, kTol);
}

// ---------------------------------------------------------------------------------------------
// Ellipse

TEST(EllipseTest, AxisPointsOfAxisAlignedEllipse) {
  const Obstacle ellipse = MakeEllipse({0.0, 0.0}, {2.0, 1.0}, 0.0);
  EXPECT_EQ(ellipse.type(), ShapeType::kEllipse);

  const BoundaryPoint major = ellipse.Query({3.0, 0.0});
  EXPECT_NEAR(major.signed_distance, 1.0, kTol);
  EXPECT_VEC_NEAR(major.closest, Eigen::Vector2d(2.0, 0.0), kTol);
  EXPECT_VEC_NEAR(major.normal, Eigen::Vector2d(1.0, 0.0), kTol);

  const BoundaryPoint minor = ellipse.Query({0.0, 2.0});
  EXPECT_NEAR(minor.signed_distance, 1.0, kTol);
  EXPECT_VEC_NEAR(minor.closest, Eigen::Vector2d(0.0, 1.0), kTol);
  EXPECT_VEC_NEAR(minor.normal, Eigen::Vector2d(0.0, 1.0), kTol);

  const BoundaryPoint negative = ellipse.Query({-2.5, 0.0});
  EXPECT_NEAR(negative.signed_distance, 0.5, kTol);
  EXPECT_VEC_NEAR(negative.closest, Eigen::Vector2d(-2.0, 0.0), kTol);
  EXPECT_VEC_NEAR(negative.normal, Eigen::Vector2d(-1.0, 0.0), kTol);
}

TEST(EllipseTest, InsidePointsAreNegative) {
  const Obstacle ellipse = MakeEllipse({0.0, 0.0}, {2.0, 1.0}, 0.0);
  // Centre: the nearest boundary is the end of the minor axis, 1 m away.
  const BoundaryPoint centre = ellipse.Query({0.0, 0.0});
  EXPECT_NEAR(centre.signed_distance, -1.0, kTol);
  EXPECT_NEAR(std::abs(centre.closest.y()), 1.0, kTol);
  EXPECT_NEAR(centre.closest.x(), 0.0, kTol);
  // (0.5, 0): minimise (x - 0.5)^2 + 1 - x^2/4 -> x = 2/3, y = sqrt(8)/3, distance sqrt(11/12).
  const BoundaryPoint inner = ellipse.Query({0.5, 0.0});
  EXPECT_NEAR(inner.signed_distance, -std::sqrt(11.0 / 12.0), 1e-9);
  EXPECT_NEAR(inner.closest.x(), 2.0 / 3.0, 1e-9);
  EXPECT_NEAR(std::abs(inner.closest.y()), std::sqrt(8.0) / 3.0, 1e-9);
  // The normal is the outward gradient direction (x / a^2, y / b^2) at the closest point.
  const Eigen::Vector2d gradient =
      Eigen::Vector2d(inner.closest.x() / 4.0, inner.closest.y() / 1.0).normalized();
  EXPECT_VEC_NEAR(inner.normal, gradient, 1e-9);
  // Inside, the closest point lies along the outward normal from the query point.
  EXPECT_VEC_NEAR(inner.closest, Eigen::Vector2d(0.5, 0.0) - inner.signed_distance * inner.normal, 1e-9);
}

TEST(EllipseTest, RotatedAndTranslatedEllipse) {
  // Quarter turn: the 2 m semi-axis points along world y.
  const Obstacle upright = MakeEllipse({5.0, -1.0}, {2.0, 1.0}, kPi / 2);
  const BoundaryPoint along_major = upright.Query({5.0, 2.0});
  EXPECT_NEAR(along_major.signed_distance, 1.0, kTol);
  EXPECT_VEC_NEAR(along_major.closest, Eigen::Vector2d(5.0, 1.0), kTol);
  EXPECT_VEC_NEAR(along_major.normal, Eigen::Vector2d(0.0, 1.0), kTol);
  const BoundaryPoint along_minor = upright.Query({7.0, -1.0});
  EXPECT_NEAR(along_minor.signed_distance, 1.0, kTol);
  EXPECT_VEC_NEAR(along_minor.closest, Eigen::Vector2d(6.0, -1.0), kTol);
  EXPECT_VEC_NEAR(along_minor.normal, Eigen::Vector2d(1.0, 0.0), kTol);
  // Rotated bounding box: half extents swap.
  EXPECT_VEC_NEAR(upright.bounds().min, Eigen::Vector2d(4.0, -3.0), kTol);
  EXPECT_VEC_NEAR(upright.bounds().max, Eigen::Vector2d(6.0, 1.0), kTol);

  // Generic angle: a point 3 m along the rotated major axis.
  const double angle = kPi / 6;
  const Eigen::Vector2d axis(std::cos(angle), std::sin(angle));
  const Obstacle tilted = MakeEllipse({1.0, 2.0}, {2.0, 1.0}, angle);
  const BoundaryPoint q = tilted.Query(Eigen::Vector2d(1.0, 2.0) + 3.0 * axis);
  EXPECT_NEAR(q.signed_distance, 1.0, kTol);
  EXPECT_VEC_NEAR(q.closest, Eigen::Vector2d(1.0, 2.0) + 2.0 * axis, kTol);
  EXPECT_VEC_NEAR(q.normal, axis, kTol);
  // And 0.5 m inside along the rotated minor axis.
  const Eigen::Vector2d minor_axis(-std::sin(angle), std::cos(angle));
  const BoundaryPoint inside = tilted.Query(Eigen::Vector2d(1.0, 2.0) - 0.5 * minor_axis);
  EXPECT_NEAR(inside.signed_distance, -0.5, kTol);
  EXPECT_VEC_NEAR(inside.closest, Eigen::Vector2d(1.0, 2.0) - minor_axis, kTol);
  EXPECT_VEC_NEAR(inside.normal, -minor_axis, kTol);
  EXPECT_TRUE(tilted.is_convex());
  EXPECT_DOUBLE_EQ(tilted.HullQuery({4.0, 4.0}).signed_distance, tilted.Query({4.0, 4.0}).signed_distance);
}

// Brute-force closest point on x^2/a^2 + y^2/b^2 = 1: dense sampling of the parameter, then a
// golden-section refinement around the best sample.
struct BruteForceResult {
  Eigen::Vector2d closest;
  double distance;
};

BruteForceResult BruteForceClosest(double a, double b, const Eigen::Vector2d& p) {
  constexpr int kSamples = 20000;
  auto point_at = [&](double t) { return Eigen::Vector2d(a * std::cos(t), b * std::sin(t)); };
  auto d2 = [&](double t) { return (point_at(t) - p).squaredNorm(); };
  const double step = 2.0 * kPi / kSamples;
  int best = 0;
  double best_d2 = d2(0.0);
  for (int i = 1; i < kSamples; ++i) {
    const double value = d2(i * step);
    if (value < best_d2) best_d2 = value, best = i;
  }
  double lo = (best - 1) * step, hi = (best + 1) * step;
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int i = 0; i < 100; ++i) {
    const double m1 = hi - ratio * (hi - lo), m2 = lo + ratio * (hi - lo);
    if (d2(m1) < d2(m2)) {
      hi = m2;
    } else {
      lo = m1;
    }
  }
  const double t = 0.5 * (lo + hi);
  return {point_at(t), std::sqrt(d2(t))};
}

TEST(EllipseTest, ClosestPointMatchesBruteForceOnRandomPoints) {
  std::mt19937_64 rng(12345);
  // Includes a near-circle, a circle and a tall ellipse (b > a swaps the axes internally).
  const std::vector<Eigen::Vector2d> shapes = {{2.0, 1.0}, {0.5, 1.5}, {1.0, 1.0}, {1.0, 0.999}, {1.2, 0.2}};
  int checked = 0;
  for (const auto& radii : shapes) {
    const double a = radii.x(), b = radii.y();
    std::uniform_real_distribution<double> ux(-3.0 * a, 3.0 * a), uy(-3.0 * b, 3.0 * b);
    for (int i = 0; i < 40; ++i) {
      Eigen::Vector2d p(ux(rng), uy(rng));
      if (i == 0) p.y() = 0.0;  // on the axes, where the quadrant reduction has special cases
      if (i == 1) p.x() = 0.0;
      if (i == 2) p = {0.3 * a, 0.0};  // inside, on the major axis
      const Eigen::Vector2d q = ClosestPointOnEllipse(a, b, p);
      const BruteForceResult reference = BruteForceClosest(a, b, p);
      // The result lies on the ellipse ...
      EXPECT_NEAR((q.x() / a) * (q.x() / a) + (q.y() / b) * (q.y() / b), 1.0, 1e-9) << "p = " << p.transpose();
      // ... at the brute-force distance (ties inside can pick either point, so compare distances).
      EXPECT_NEAR((q - p).norm(), reference.distance, 1e-6) << "a=" << a << " b=" << b << " p=" << p.transpose();
      const bool outside = (p.x() / a) * (p.x() / a) + (p.y() / b) * (p.y() / b) > 1.0;
      // Outside a convex shape the closest point is unique: compare it too.
      if (outside) {
        EXPECT_LT((q - reference.closest).norm(), 1e-6) << "a=" << a << " b=" << b << " p=" << p.transpose();
      }
      // Obstacle::Query agrees, with the sign telling inside from outside.
      const Obstacle ellipse = MakeEllipse({0.0, 0.0}, radii, 0.0);
      EXPECT_NEAR(ellipse.SignedDistance(p), outside ? reference.distance : -reference.distance, 1e-6);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 200);
}

TEST(EllipseTest, RotatedQueryMatchesBruteForceInTheWorldFrame) {
  std::mt19937_64 rng(777);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  const Eigen::Vector2d center(3.0, -2.0), radii(1.5, 0.6);
  const double angle = 2.2;
  const Obstacle ellipse = MakeEllipse(center, radii, angle);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector2d p = center + Eigen::Vector2d(u(rng), u(rng));
    const Eigen::Vector2d local = ToLocal(p - center, angle);
    const BruteForceResult reference = BruteForceClosest(radii.x(), radii.y(), local);
    const bool outside = std::pow(local.x() / radii.x(), 2) + std::pow(local.y() / radii.y(), 2) > 1.0;
    const BoundaryPoint q = ellipse.Query(p);
    EXPECT_NEAR(q.signed_distance, outside ? reference.distance : -reference.distance, 1e-6);
    EXPECT_NEAR(q.normal.norm(), 1.0, 1e-12);
    if (outside) {
      EXPECT_LT((q.closest - (center + Rotate(reference.closest, angle))).norm(), 1e-6);
      // Outside, the normal points from the closest point to the query point.
      EXPECT_VEC_NEAR(q.normal, (p - q.closest).normalized(), 1e-6);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Polygon

TEST(PolygonTest, SquareDistancesInsideAndOutside) {
  const Obstacle square = MakePolygon({{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  EXPECT_EQ(square.type(), ShapeType::kPolygon);
  EXPECT_TRUE(square.is_convex());

  const BoundaryPoint right = square.Query({3.0, 1.0});
  EXPECT_NEAR(right.signed_distance, 1.0, kTol);
  EXPECT_VEC_NEAR(right.closest, Eigen::Vector2d(2.0, 1.0), kTol);
  EXPECT_VEC_NEAR(right.normal, Eigen::Vector2d(1.0, 0.0), kTol);

  const BoundaryPoint corner = square.Query({3.0, 3.0});
  EXPECT_NEAR(corner.signed_distance, std::sqrt(2.0), kTol);
  EXPECT_VEC_NEAR(corner.closest, Eigen::Vector2d(2.0, 2.0), kTol);
  EXPECT_VEC_NEAR(corner.normal, Eigen::Vector2d(1.0, 1.0).normalized(), kTol);

  const BoundaryPoint below = square.Query({0.5, -0.25});
  EXPECT_NEAR(below.signed_distance, 0.25, kTol);
  EXPECT_VEC_NEAR(below.closest, Eigen::Vector2d(0.5, 0.0), kTol);
  EXPECT_VEC_NEAR(below.normal, Eigen::Vector2d(0.0, -1.0), kTol);

  const BoundaryPoint inside = square.Query({1.5, 1.2});
  EXPECT_NEAR(inside.signed_distance, -0.5, kTol);
  EXPECT_VEC_NEAR(inside.closest, Eigen::Vector2d(2.0, 1.2), kTol);
  EXPECT_VEC_NEAR(inside.normal, Eigen::Vector2d(1.0, 0.0), kTol);

  // On an edge: zero distance, the edge's outward normal.
  const BoundaryPoint on_edge = square.Query({1.0, 2.0});
  EXPECT_NEAR(on_edge.signed_distance, 0.0, kTol);
  EXPECT_VEC_NEAR(on_edge.normal, Eigen::Vector2d(0.0, 1.0), kTol);

  EXPECT_TRUE(PointInPolygon(square.polygon().vertices, {1.0, 1.0}));
  EXPECT_FALSE(PointInPolygon(square.polygon().vertices, {2.5, 1.0}));
  EXPECT_FALSE(PointInPolygon(square.polygon().vertices, {1.0, -0.1}));
  EXPECT_NEAR(SignedArea(square.polygon().vertices), 4.0, kTol);
}

TEST(PolygonTest, ClockwiseInputIsNormalisedToCounterClockwise) {
  const Obstacle square = MakePolygon({{0, 0}, {0, 2}, {2, 2}, {2, 0}});
  EXPECT_GT(SignedArea(square.polygon().vertices), 0.0);
  EXPECT_NEAR(SignedArea(square.polygon().vertices), 4.0, kTol);
  const BoundaryPoint right = square.Query({3.0, 1.0});
  EXPECT_NEAR(right.signed_distance, 1.0, kTol);
  EXPECT_VEC_NEAR(right.normal, Eigen::Vector2d(1.0, 0.0), kTol);
  // The edge normal on the boundary must point outward too (it depends on the orientation).
  EXPECT_VEC_NEAR(square.Query({2.0, 1.0}).normal, Eigen::Vector2d(1.0, 0.0), kTol);
  EXPECT_VEC_NEAR(square.Query({0.0, 1.0}).normal, Eigen::Vector2d(-1.0, 0.0), kTol);
}

TEST(PolygonTest, TriangleDistanceToSlantedEdge) {
  const Obstacle triangle = MakePolygon({{0, 0}, {4, 0}, {0, 3}});
  // Hypotenuse 3x + 4y = 12; from the origin side the point (2, 2) is (6 + 8 - 12) / 5 = 0.4 outside.
  const BoundaryPoint q = triangle.Query({2.0, 2.0});
  EXPECT_NEAR(q.signed_distance, 0.4, kTol);
  EXPECT_VEC_NEAR(q.normal, Eigen::Vector2d(0.6, 0.8), kTol);
  EXPECT_VEC_NEAR(q.closest, Eigen::Vector2d(2.0, 2.0) - 0.4 * Eigen::Vector2d(0.6, 0.8), kTol);
  // (1, 1): 1 m from both legs, (3 + 4 - 12) / 5 = -1 from the hypotenuse -> depth 1.
  EXPECT_NEAR(triangle.SignedDistance({1.0, 1.0}), -1.0, kTol);
  EXPECT_NEAR(triangle.SignedDistance({0.5, 1.0}), -0.5, kTol);
}

// L shape: the unit square at (1, 1)-(2, 2) is cut out of the 2 x 2 square.
std::vector<Eigen::Vector2d> LShape() { return {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}; }

bool SameVertexSet(const std::vector<Eigen::Vector2d>& actual, const std::vector<Eigen::Vector2d>& expected) {
  if (actual.size() != expected.size()) return false;
  for (const auto& e : expected) {
    const bool found =
        std::any_of(actual.begin(), actual.end(), [&](const Eigen::Vector2d& a) { return (a - e).norm() < 1e-12; });
    if (!found) return false;
  }
  return true;
}

std::string Describe(const std::vector<Eigen::Vector2d>& vertices) {
  std::ostringstream text;
  for (const auto& v : vertices) text << "(" << v.x() << ", " << v.y() << ") ";
  return text.str();
}

TEST(PolygonTest, NonConvexLShapeHullAndQueries) {
  const Obstacle l_shape = MakePolygon(LShape());
  EXPECT_FALSE(l_shape.is_convex());
  EXPECT_NEAR(SignedArea(l_shape.polygon().vertices), 3.0, kTol);
  const std::vector<Eigen::Vector2d> expected_hull = {{0, 0}, {2, 0}, {2, 1}, {1, 2}, {0, 2}};
  EXPECT_TRUE(SameVertexSet(l_shape.hull().vertices, expected_hull)) << Describe(l_shape.hull().vertices);
  EXPECT_NEAR(SignedArea(l_shape.hull().vertices), 3.5, kTol);  // counter-clockwise

  // (1.4, 1.4) is in the notch: outside the L (0.4 from both notch edges) but inside the hull,
  // 0.2 / sqrt(2) behind the hull edge x + y = 3.
  const Eigen::Vector2d notch(1.4, 1.4);
  EXPECT_FALSE(PointInPolygon(l_shape.polygon().vertices, notch));
  const BoundaryPoint shape_query = l_shape.Query(notch);
  EXPECT_NEAR(shape_query.signed_distance, 0.4, kTol);
  const BoundaryPoint hull_query = l_shape.HullQuery(notch);
  EXPECT_NEAR(hull_query.signed_distance, -0.2 / std::sqrt(2.0), kTol);
  EXPECT_LT(hull_query.signed_distance, shape_query.signed_distance);
  EXPECT_VEC_NEAR(hull_query.normal, Eigen::Vector2d(1.0, 1.0).normalized(), kTol);
  EXPECT_VEC_NEAR(hull_query.closest, Eigen::Vector2d(1.5, 1.5), kTol);

  // Inside the L: the nearest boundary is a notch edge 0.2 m away.
  EXPECT_NEAR(l_shape.SignedDistance({0.8, 1.5}), -0.2, kTol);
  EXPECT_NEAR(l_shape.SignedDistance({1.5, 0.5}), -0.5, kTol);
  // Far away, hull and shape agree.
  EXPECT_NEAR(l_shape.HullQuery({-1.0, 1.0}).signed_distance, 1.0, kTol);
  EXPECT_NEAR(l_shape.Query({-1.0, 1.0}).signed_distance, 1.0, kTol);
}

TEST(PolygonTest, ArrowHullIsItsTriangle) {
  // Chevron with the reflex vertex at (1, 1).
  const Obstacle arrow = MakePolygon({{0, 0}, {2, 1}, {0, 2}, {1, 1}});
  EXPECT_FALSE(arrow.is_convex());
  EXPECT_TRUE(SameVertexSet(arrow.hull().vertices, {{0, 0}, {2, 1}, {0, 2}})) << Describe(arrow.hull().vertices);
  // (0.5, 1) lies in the notch: outside the arrow, inside the hull triangle.
  const Eigen::Vector2d notch(0.5, 1.0);
  EXPECT_GT(arrow.SignedDistance(notch), 0.0);
  EXPECT_LT(arrow.HullQuery(notch).signed_distance, 0.0);
  // Distance to the hull edge x = 0 is 0.5.
  EXPECT_NEAR(arrow.HullQuery(notch).signed_distance, -0.5, kTol);
}

TEST(PolygonTest, ConvexPolygonsAreTheirOwnHull) {
  const Obstacle square = MakePolygon({{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  EXPECT_TRUE(square.is_convex());
  EXPECT_TRUE(SameVertexSet(square.hull().vertices, square.polygon().vertices));
  const Obstacle pentagon = MakePolygon({{1, 0}, {0.309, 0.951}, {-0.809, 0.588}, {-0.809, -0.588}, {0.309, -0.951}});
  EXPECT_TRUE(pentagon.is_convex());
  EXPECT_DOUBLE_EQ(pentagon.HullQuery({2.0, 0.5}).signed_distance, pentagon.Query({2.0, 0.5}).signed_distance);
}

// ---------------------------------------------------------------------------------------------
// Degenerate shapes

TEST(DegenerateShapeTest, CirclesAndEllipsesRefused) {
  EXPECT_FALSE(Obstacle::MakeCircle({{0, 0}, 0.0}).ok());
  EXPECT_FALSE(Obstacle::MakeCircle({{0, 0}, -1.0}).ok());
  EXPECT_FALSE(Obstacle::MakeCircle({{std::nan(""), 0}, 1.0}).ok());
  EXPECT_FALSE(Obstacle::MakeCircle({{0, 0}, std::numeric_limits<double>::infinity()}).ok());
  EXPECT_NE(Obstacle::MakeCircle({{0, 0}, 0.0}).status().message().find("radius"), std::string::npos);

  Ellipse ellipse;
  ellipse.radii = {0.0, 1.0};
  EXPECT_FALSE(Obstacle::MakeEllipse(ellipse).ok());
  ellipse.radii = {1.0, -0.5};
  EXPECT_FALSE(Obstacle::MakeEllipse(ellipse).ok());
  ellipse.radii = {-1.0, -1.0};
  EXPECT_FALSE(Obstacle::MakeEllipse(ellipse).ok());
  ellipse.radii = {1.0, 1.0};
  ellipse.angle = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(Obstacle::MakeEllipse(ellipse).ok());
  ellipse.angle = 0.3;
  EXPECT_TRUE(Obstacle::MakeEllipse(ellipse).ok());
}

TEST(DegenerateShapeTest, PolygonsRefused) {
  auto refused = [](std::vector<Eigen::Vector2d> vertices) {
    const auto made = Obstacle::MakePolygon(Polygon{std::move(vertices)});
    if (made.ok()) return false;
    EXPECT_NE(made.status().message().find("degenerate"), std::string::npos) << made.status().message();
    return true;
  };
  EXPECT_TRUE(refused({}));
  EXPECT_TRUE(refused({{0, 0}, {1, 0}}));                               // two vertices
  EXPECT_TRUE(refused({{0, 0}, {1, 0}, {2, 0}}));                       // collinear: zero area
  EXPECT_TRUE(refused({{0, 0}, {1, 1}, {1, 0}, {0, 1}}));               // symmetric bow-tie (area 0)
  EXPECT_TRUE(refused({{0, 0}, {2, 2}, {2, 0}, {0, 1}}));               // bow-tie with non-zero area
  EXPECT_TRUE(refused({{0, 0}, {1, 0}, {1, 0}, {0, 1}}));               // repeated consecutive vertex
  EXPECT_TRUE(refused({{0, 0}, {1, 0}, {0, 1}, {0, 0}}));               // closing vertex repeated
  EXPECT_TRUE(refused({{0, 0}, {2, 0}, {1, 1}, {2, 2}, {0, 2}, {1, 1}}));  // ring touches itself
  EXPECT_FALSE(Obstacle::MakePolygon(Polygon{{{0, 0}, {1, 0}, {0, std::nan("")}}}).ok());
  // A thin but real triangle is accepted.
  EXPECT_TRUE(Obstacle::MakePolygon(Polygon{{{0, 0}, {1, 0}, {0.5, 0.01}}}).ok());
}

TEST(ShapeTypeTest, Names) {
  EXPECT_STREQ(ShapeTypeName(ShapeType::kCircle), "circle");
  EXPECT_STREQ(ShapeTypeName(ShapeType::kEllipse), "ellipse");
  EXPECT_STREQ(ShapeTypeName(ShapeType::kPolygon), "polygon");
}

TEST(PolygonTest, IntersectionCutsAWallToTheWindow) {
  // A 6 m wall 0.3 m thick across a 2 x 2 m window centred on the origin.
  const Polygon wall{{{-3.0, -0.15}, {3.0, -0.15}, {3.0, 0.15}, {-3.0, 0.15}}};
  const Polygon window{{{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}};
  const std::vector<Polygon> parts = IntersectPolygons(wall, window);
  ASSERT_EQ(parts.size(), 1u);
  // Counter-clockwise, 2 m of the wall. Boost.Geometry computes the cut points on a rescaled
  // integer grid, so they are off by up to about 1e-7 m (measured: area 0.59999988).
  EXPECT_NEAR(SignedArea(parts[0].vertices), 2.0 * 0.3, 1e-6);
  for (const Eigen::Vector2d& v : parts[0].vertices) EXPECT_LE(std::abs(v.x()), 1.0 + 1e-6);
  EXPECT_TRUE(Obstacle::MakePolygon(parts[0]).ok());
  const Polygon far{{{5.0, 5.0}, {6.0, 5.0}, {6.0, 6.0}}};
  EXPECT_TRUE(IntersectPolygons(far, window).empty());
}

// What the seen view (planners/rrt_expert.h) keeps of a polygon: the union of its cuts.
TEST(Geometry, UnitePolygonsMergesOverlapsKeepsDisjointPartsAndFillsHoles) {
  const auto square = [](double x, double y, double side) {
    return Polygon{{{x, y}, {x + side, y}, {x + side, y + side}, {x, y + side}}};
  };
  // Two 2 x 2 squares overlapping by 1 x 2: one part of area 6.
  const std::vector<Polygon> merged = UnitePolygons({square(0, 0, 2)}, {square(1, 0, 2)});
  ASSERT_EQ(merged.size(), 1u);
  EXPECT_NEAR(SignedArea(merged[0].vertices), 6.0, 1e-6);
  EXPECT_TRUE(Obstacle::MakePolygon(merged[0]).ok());
  // Apart, they stay two parts; from nothing, the union is the new part.
  EXPECT_EQ(UnitePolygons({square(0, 0, 1)}, {square(5, 5, 1)}).size(), 2u);
  const std::vector<Polygon> first = UnitePolygons({}, {square(0, 0, 1)});
  ASSERT_EQ(first.size(), 1u);
  EXPECT_NEAR(SignedArea(first[0].vertices), 1.0, 1e-9);
  // A ring of four bars around a 1 x 1 hole: one part, the hole filled (area 9, not 8).
  const std::vector<Polygon> ring =
      UnitePolygons({}, {Polygon{{{0, 0}, {3, 0}, {3, 1}, {0, 1}}}, Polygon{{{0, 2}, {3, 2}, {3, 3}, {0, 3}}},
                         Polygon{{{0, 0}, {1, 0}, {1, 3}, {0, 3}}}, Polygon{{{2, 0}, {3, 0}, {3, 3}, {2, 3}}}});
  ASSERT_EQ(ring.size(), 1u);
  EXPECT_NEAR(SignedArea(ring[0].vertices), 9.0, 1e-6);
}

// Found in the first guided training with the seen view: the unions of a wall's cuts by windows
// moving along it came back with the first vertex repeated (and near-repeated cut points), so
// every one failed Obstacle::MakePolygon, the parts piled up and a step took 12 ms instead of
// 0.1. Sixty cuts by a window sliding and turning along a 10 m wall unite into one valid part
// with a handful of vertices.
TEST(Geometry, UnitingManyCutsOfAWallStaysOneValidPart) {
  const Polygon wall{{{-5.0, 2.0}, {5.0, 2.0}, {5.0, 2.3}, {-5.0, 2.3}}};
  std::vector<Polygon> seen;
  for (int step = 0; step < 60; ++step) {
    const double x = -4.0 + 0.13 * step, turn = 0.05 * std::sin(0.7 * step);
    Polygon window;
    for (const Eigen::Vector2d& c : {Eigen::Vector2d(4.5, 3.0), Eigen::Vector2d(-1.5, 3.0), Eigen::Vector2d(-1.5, -3.0),
                                     Eigen::Vector2d(4.5, -3.0)}) {
      window.vertices.push_back(Eigen::Vector2d(x, 0.3) + Eigen::Rotation2Dd(turn) * c);
    }
    seen = UnitePolygons(seen, IntersectPolygons(wall, window));
    ASSERT_EQ(seen.size(), 1u) << step;
    ASSERT_TRUE(Obstacle::MakePolygon(seen[0]).ok()) << step;
    EXPECT_LE(seen[0].vertices.size(), 12u) << step;
  }
  // The windows reached from x = -5.5 to x = 8.2: the whole wall is seen by the end.
  EXPECT_NEAR(SignedArea(seen[0].vertices), 10.0 * 0.3, 1e-3);
}

}  // namespace
}  // namespace carrot
