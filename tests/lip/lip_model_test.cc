#include "carrot/lip/lip_model.h"

#include <gtest/gtest.h>

#include <cmath>

namespace carrot {
namespace {

// Fourth-order Runge-Kutta on p'' = beta^2 (p - f), independent of the closed form.
ComState IntegrateOde(const ComState& start, const Eigen::Vector2d& foot, double beta, double duration, int steps) {
  Eigen::Vector4d x(start.position.x(), start.position.y(), start.velocity.x(), start.velocity.y());
  auto f = [&](const Eigen::Vector4d& s) {
    Eigen::Vector4d d;
    d << s[2], s[3], beta * beta * (s[0] - foot.x()), beta * beta * (s[1] - foot.y());
    return d;
  };
  const double h = duration / steps;
  for (int i = 0; i < steps; ++i) {
    const Eigen::Vector4d k1 = f(x), k2 = f(x + 0.5 * h * k1), k3 = f(x + 0.5 * h * k2), k4 = f(x + h * k3);
    x += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return {{x[0], x[1]}, {x[2], x[3]}};
}

TEST(LipModel, BetaAndStepCoefficients) {
  const LipModel lip;
  EXPECT_NEAR(lip.beta(), std::sqrt(9.81), 1e-12);
  EXPECT_NEAR(lip.cosh_step(), std::cosh(std::sqrt(9.81) * 0.4), 1e-12);
  EXPECT_NEAR(lip.cosh_step(), 1.8930, 1e-3);
}

TEST(LipModel, ClosedFormMatchesNumericalIntegration) {
  const LipModel lip;
  const ComState start{{0.3, -0.2}, {0.5, 0.25}};
  const Eigen::Vector2d foot(0.35, -0.3);
  for (double t : {0.05, 0.13, 0.2, 0.4}) {
    const ComState closed = lip.Evolve(start, foot, t);
    const ComState numeric = IntegrateOde(start, foot, lip.beta(), t, 4000);
    EXPECT_NEAR((closed.position - numeric.position).norm(), 0.0, 1e-9) << "t=" << t;
    EXPECT_NEAR((closed.velocity - numeric.velocity).norm(), 0.0, 1e-9) << "t=" << t;
  }
}

TEST(LipModel, EvolutionComposes) {
  const LipModel lip;
  const ComState start{{1.0, 2.0}, {-0.3, 0.4}};
  const Eigen::Vector2d foot(1.1, 1.8);
  const ComState once = lip.Evolve(start, foot, 0.3);
  const ComState twice = lip.Evolve(lip.Evolve(start, foot, 0.1), foot, 0.2);
  EXPECT_NEAR((once.position - twice.position).norm(), 0.0, 1e-12);
  EXPECT_NEAR((once.velocity - twice.velocity).norm(), 0.0, 1e-12);
}

TEST(LipModel, StepMatricesMatchClosedForm) {
  const LipModel lip;
  Eigen::Matrix<double, 5, 1> x;
  x << 0.2, 0.6, -0.1, 0.2, 0.7;  // p_x, v_x, p_y, v_y, theta
  Eigen::Vector3d u(0.3, -0.2, 0.25);  // f_x, f_y, omega
  const Eigen::Matrix<double, 5, 1> next = lip.A() * x + lip.B() * u;
  const ComState closed = lip.Evolve({{x[0], x[2]}, {x[1], x[3]}}, u.head<2>(), 0.4);
  EXPECT_NEAR(next[0], closed.position.x(), 1e-12);
  EXPECT_NEAR(next[1], closed.velocity.x(), 1e-12);
  EXPECT_NEAR(next[2], closed.position.y(), 1e-12);
  EXPECT_NEAR(next[3], closed.velocity.y(), 1e-12);
  EXPECT_NEAR(next[4], 0.7 + 0.4 * 0.25, 1e-12);
}

TEST(LipModel, StanceAlternation) {
  EXPECT_EQ(Opposite(Stance::kLeft), Stance::kRight);
  EXPECT_EQ(Opposite(Stance::kRight), Stance::kLeft);
  EXPECT_EQ(StanceSign(Stance::kRight), 1.0);
  EXPECT_EQ(StanceSign(Stance::kLeft), -1.0);
}

}  // namespace
}  // namespace carrot
