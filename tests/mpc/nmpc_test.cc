#include "carrot/mpc/nmpc.h"

#include <gtest/gtest.h>

#include <cmath>

#include "carrot/core/angles.h"
#include "carrot/planners/goal_direct.h"
#include "carrot/sim/episode.h"
#include "carrot/sim/lip_walker.h"

namespace carrot {
namespace {

std::vector<Obstacle> MixedObstacles() {
  return {Obstacle::MakeCircle({{1.6, 0.5}, 0.4}).value(),
          Obstacle::MakeEllipse({{1.2, -1.3}, {0.6, 0.3}, 0.4}).value(),
          Obstacle::MakePolygon({{{2.4, -0.6}, {3.0, -0.4}, {2.7, 0.1}}}).value()};
}

FootstepInput WalkingInput(const std::vector<Obstacle>* obstacles) {
  FootstepInput input;
  input.com.position = {0.1, 0.05};
  input.com.velocity = {0.5, -0.12};
  input.heading = 0.1;
  input.current_turn_rate = 0.05;
  input.stance = Stance::kLeft;
  input.stance_foot = {0.05, 0.12};
  input.time_in_step = 0.15;
  input.target = {6.0, 2.0};
  input.obstacles = obstacles;
  return input;
}

// A point away from every kink: footsteps near the rollout, turning rates inside their bounds.
Eigen::VectorXd SomePoint(const NmpcProblem& problem) {
  Eigen::VectorXd z(problem.variables());
  const Eigen::Vector2d steps[3] = {{0.45, -0.1}, {0.75, 0.2}, {1.05, -0.1}};
  for (int k = 0; k < 3; ++k) {
    z.segment<2>(2 * k) = steps[k];
    z(problem.turn_index(k)) = 0.1 * (k + 1) - 0.15;
  }
  z(problem.slack_index()) = 0.02;
  return z;
}

TEST(Nmpc, DerivativesMatchFiniteDifferences) {
  const auto obstacles = MixedObstacles();
  const LipModel lip;
  NmpcProblem problem(NmpcParams{}, lip);
  problem.Build(WalkingInput(&obstacles));
  ASSERT_EQ(problem.obstacles(), 3);
  const Eigen::VectorXd z = SomePoint(problem);
  const int n = problem.variables(), m = problem.rows();
  const double h = 1e-6;
  Eigen::VectorXd lambda(m);
  for (int r = 0; r < m; ++r) lambda(r) = std::sin(1.0 + r);  // any weights
  const double sigma = 0.7;
  auto lagrangian_gradient = [&](const Eigen::VectorXd& x) {
    return Eigen::VectorXd(sigma * problem.Gradient(x) + problem.Jacobian(x).transpose() * lambda);
  };
  const Eigen::VectorXd gradient = problem.Gradient(z);
  const Eigen::MatrixXd jacobian = problem.Jacobian(z);
  const Eigen::MatrixXd hessian = problem.LagrangianHessian(z, sigma, lambda);
  EXPECT_LT((hessian - hessian.transpose()).cwiseAbs().maxCoeff(), 1e-12);
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd plus = z, minus = z;
    plus(i) += h;
    minus(i) -= h;
    const double fd = (problem.Objective(plus) - problem.Objective(minus)) / (2 * h);
    EXPECT_NEAR(gradient(i), fd, 1e-5 * std::max(1.0, std::abs(fd))) << "objective, variable " << i;
    const Eigen::VectorXd fd_rows = (problem.Constraints(plus) - problem.Constraints(minus)) / (2 * h);
    for (int r = 0; r < m; ++r) EXPECT_NEAR(jacobian(r, i), fd_rows(r), 1e-5) << "row " << r << ", variable " << i;
    const Eigen::VectorXd fd_hessian = (lagrangian_gradient(plus) - lagrangian_gradient(minus)) / (2 * h);
    for (int j = 0; j < n; ++j)
      EXPECT_NEAR(hessian(j, i), fd_hessian(j), 1e-4 * std::max(1.0, std::abs(fd_hessian(j))))
          << "Hessian " << j << ", " << i;
  }
}

TEST(Nmpc, InflatedObstaclesAreExactForCirclesAndContainEllipses) {
  const InflatedEllipse circle = InflateObstacle(Obstacle::MakeCircle({{1.0, 2.0}, 0.5}).value(), 0.3);
  EXPECT_NEAR(circle.Value({3.0, 2.0}), 2.0 - 0.8, 1e-12);  // distance to the centre - r - inflation
  const Obstacle ellipse = Obstacle::MakeEllipse({{0.0, 0.0}, {0.8, 0.3}, 0.6}).value();
  const InflatedEllipse inflated = InflateObstacle(ellipse, 0.3);
  for (int i = 0; i < 360; ++i) {  // points 0.3 m from the ellipse lie inside the inflated one
    const double a = i * kPi / 180.0;
    const Eigen::Vector2d direction(std::cos(a), std::sin(a));
    double lo = 0.0, hi = 5.0;  // find the point along the ray at distance 0.3
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (ellipse.SignedDistance(mid * direction) < 0.3 ? lo : hi) = mid;
    }
    EXPECT_LE(inflated.Value(lo * direction), 1e-9) << "angle " << i;
  }
}

TEST(Nmpc, SolutionSatisfiesEveryConstraintAndIsWarmStarted) {
  const auto obstacles = MixedObstacles();
  Nmpc nmpc;
  const FootstepInput input = WalkingInput(&obstacles);
  const FootstepPlan& plan = nmpc.Solve(input);
  ASSERT_EQ(plan.status, FootstepStatus::kOptimal) << FootstepStatusName(plan.status);
  const NmpcProblem& problem = nmpc.problem();
  const Eigen::VectorXd rows = problem.Constraints(nmpc.solution());
  for (int r = 0; r < problem.rows(); ++r) {
    EXPECT_GE(rows(r), problem.row_lower()(r) - 1e-6) << "row " << r;
    EXPECT_LE(rows(r), problem.row_upper()(r) + 1e-6) << "row " << r;
  }
  const NmpcParams p;
  for (int k = 0; k < plan.horizon; ++k) {
    EXPECT_LE(std::abs(plan.turn_rates[k]) * 0.4, p.max_turn_per_step + 1e-9);
    EXPECT_LE((plan.footsteps[k] - plan.predicted[k].position).norm(), p.reach + 1e-6);
    // Independent check of the velocity rows from the re-simulated plan.
    const Eigen::Vector2d v = ToLocal(plan.predicted[k + 1].velocity, plan.predicted_heading[k]);
    EXPECT_GE(v.x() + p.maneuver_alpha / kPi * std::abs(plan.turn_rates[k]), p.forward_velocity_min - 1e-4);
    EXPECT_LE(v.x() + p.maneuver_alpha / kPi * std::abs(plan.turn_rates[k]), p.forward_velocity_max + 1e-5);
  }
  EXPECT_LT(plan.slack, 1e-5);
  // The heading cost turns the robot toward the goal (at atan2(2, 6) = 0.32 rad, from 0.1 rad).
  EXPECT_GT(plan.predicted_heading[plan.horizon], input.heading + 0.05);
  // A re-solve of the same input from the previous answer needs few iterations.
  const int first = plan.iterations;
  const FootstepPlan& again = nmpc.Solve(input);
  EXPECT_EQ(again.status, FootstepStatus::kOptimal);
  EXPECT_LE(again.iterations, std::max(3, first / 2)) << "first " << first;
}

// The extra clearance of a pose estimate's uncertainty inflates every obstacle by that much more:
// a disc the plan keeps clear of becomes one the robot already stands inside.
TEST(Nmpc, AnExtraClearanceInflatesEveryObstacle) {
  const std::vector<Obstacle> disc = {Obstacle::MakeCircle({{1.3, 0.45}, 0.3}).value()};
  const Eigen::Vector2d centre(1.3, 0.45);
  auto nearest = [&](const FootstepPlan& plan) {  // smallest step-end CoM distance to the disc's edge, m
    double gap = 1e9;
    for (int k = 1; k <= plan.horizon; ++k) gap = std::min(gap, (plan.predicted[k].position - centre).norm() - 0.3);
    return gap;
  };
  const NmpcParams p;
  const double clearance = p.robot_radius + p.cbf_margin;
  FootstepInput input = WalkingInput(&disc);
  Nmpc plain, inflated;
  const FootstepPlan near = plain.Solve(input);
  ASSERT_EQ(near.status, FootstepStatus::kOptimal) << FootstepStatusName(near.status);
  EXPECT_GE(nearest(near), clearance - 1e-5);
  EXPECT_LT(plain.Solve(input).slack, 1e-5);
  // The CoM is 0.97 m from the disc's edge: with 0.7 m more clearance it is inside the inflated disc.
  input.extra_clearance = 0.7;
  const FootstepPlan inside = inflated.Solve(input);
  EXPECT_EQ(inside.status, FootstepStatus::kObstacleRelaxed) << FootstepStatusName(inside.status);
  EXPECT_GT(inside.slack, 1e-3);
}

EpisodeResult WalkNmpc(const Scenario& scenario) {
  GoalDirectParams goal;
  goal.name = "nmpc";
  GoalDirectPlanner planner(goal);
  Nmpc nmpc;
  LipWalker walker;
  return EpisodeRunner().Run(scenario, planner, nmpc, walker, 1);
}

TEST(Nmpc, ReachesTheGoalWithoutAndAroundObstacles) {
  Scenario open;
  open.name = "open";
  open.goal = {6.0, 4.0};
  const EpisodeResult free = WalkNmpc(open);
  EXPECT_EQ(free.outcome, Outcome::kSuccess);
  EXPECT_EQ(free.planner, "nmpc");
  EXPECT_EQ(free.solves_infeasible, 0);

  Scenario blocked = open;
  blocked.name = "blocked";
  blocked.goal = {6.0, 0.0};
  blocked.obstacles = {Obstacle::MakeCircle({{3.0, 0.2}, 0.6}).value()};
  const EpisodeResult around = WalkNmpc(blocked);
  EXPECT_EQ(around.outcome, Outcome::kSuccess) << OutcomeName(around.outcome);
  EXPECT_GT(around.min_clearance, 0.25);
}

}  // namespace
}  // namespace carrot
