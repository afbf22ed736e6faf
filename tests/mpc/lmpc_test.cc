#include "carrot/mpc/lmpc.h"

#include <gtest/gtest.h>

#include <cstdio>

#include <cmath>

#include "carrot/core/angles.h"
#include "carrot/eval/benchmarks.h"
#include "carrot/world/generator.h"

namespace carrot {
namespace {

// Independent check of every constraint family of SPEC 5 on a plan, from the plan's footsteps
// only (re-simulated with the closed form, turning at the plan's governed rates). Returns the largest violation of the hard constraints.
double KinematicViolation(const FootstepInput& input, const FootstepPlan& plan, const LmpcParams& p) {
  const LipModel lip;
  const double remaining = lip.step_duration() - input.time_in_step;
  ComState state = lip.Evolve(input.com, input.stance_foot, remaining);
  double heading = input.heading + remaining * input.current_turn_rate;
  double sign = -StanceSign(input.stance);
  double worst = 0.0;
  for (int k = 0; k < plan.horizon; ++k, sign = -sign) {
    const Eigen::Vector2d f = plan.footsteps[k];
    const Eigen::Vector2d rel = ToLocal(f - state.position, heading);
    worst = std::max({worst, std::abs(rel.x()) - p.reach, std::abs(rel.y()) - p.reach});
    const ComState next = lip.Evolve(state, f, lip.step_duration());
    const Eigen::Vector2d v = ToLocal(next.velocity, heading);
    const double vmax = p.forward_velocity_max - p.maneuver_alpha / kPi * std::abs(plan.turn_rates[k]);
    worst = std::max({worst, p.forward_velocity_min - v.x(), v.x() - std::min(vmax, p.forward_velocity_max)});
    worst = std::max({worst, p.lateral_velocity_min - sign * v.y(), sign * v.y() - p.lateral_velocity_max});
    state = next;
    heading += lip.step_duration() * plan.turn_rates[k];
  }
  return worst;
}

double CbfViolation(const FootstepInput& input, const FootstepPlan& plan, const LmpcParams& p) {
  double worst = 0.0;
  for (const auto& obstacle : *input.obstacles) {
    const BoundaryPoint b = obstacle.HullQuery(input.com.position);
    if (b.signed_distance > p.obstacle_range) continue;
    auto h = [&](const Eigen::Vector2d& q) { return b.normal.dot(q - b.closest) - p.robot_radius - p.cbf_margin; };
    for (int k = 0; k < plan.horizon; ++k) {
      const double condition = h(plan.predicted[k + 1].position) + (p.cbf_gamma - 1.0) * h(plan.predicted[k].position);
      worst = std::max(worst, -condition);
    }
  }
  return worst;
}

class RecordedInputs : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto suite = *EmbeddedSuite("unseen");
    suite.resize(4);
    scenarios_ = new std::vector<Scenario>(suite);
    inputs_ = new std::vector<FootstepInput>(RecordLmpcInputs(*scenarios_));
  }
  static void TearDownTestSuite() {
    delete inputs_;
    delete scenarios_;
  }
  static std::vector<Scenario>* scenarios_;
  static std::vector<FootstepInput>* inputs_;
};
std::vector<Scenario>* RecordedInputs::scenarios_ = nullptr;
std::vector<FootstepInput>* RecordedInputs::inputs_ = nullptr;

TEST_F(RecordedInputs, EveryConstraintHoldsOnSolvedQps) {
  const LmpcParams params;
  Lmpc lmpc(params);
  int optimal = 0, with_obstacles = 0;
  for (const auto& input : *inputs_) {
    const FootstepPlan& plan = lmpc.Solve(input);
    ASSERT_TRUE(IsUsable(plan.status)) << FootstepStatusName(plan.status);
    EXPECT_LE(KinematicViolation(input, plan, params), 1e-5);
    if (plan.status == FootstepStatus::kOptimal) {
      ++optimal;
      EXPECT_LE(CbfViolation(input, plan, params), 1e-5);
      if (plan.obstacle_constraints > 0) ++with_obstacles;
    }
  }
  EXPECT_GT(optimal, 0.95 * inputs_->size());
  EXPECT_GT(with_obstacles, 100);
}

TEST_F(RecordedInputs, ObjectiveNoWorseThanPerturbedFeasiblePoints) {
  Lmpc lmpc;
  QpProblem problem;
  FootstepPlan scratch;
  DeterministicRng rng(3);
  int compared = 0;
  for (size_t i = 0; i < inputs_->size(); i += 37) {
    const FootstepPlan& plan = lmpc.Solve((*inputs_)[i]);
    if (plan.status != FootstepStatus::kOptimal) continue;
    lmpc.BuildProblem((*inputs_)[i], &problem, &scratch);
    Eigen::VectorXd z(lmpc.variables());
    for (int k = 0; k < plan.horizon; ++k) z.segment<2>(2 * k) = plan.footsteps[k];
    z(2 * plan.horizon) = plan.slack;
    const double optimum = problem.Objective(z);
    for (int trial = 0; trial < 200; ++trial) {
      Eigen::VectorXd perturbed = z;
      for (int j = 0; j < z.size(); ++j) perturbed(j) += rng.Uniform(-0.02, 0.02);
      perturbed(z.size() - 1) = std::max(0.0, perturbed(z.size() - 1));
      if (problem.MaxViolation(perturbed) > 0.0) continue;
      ++compared;
      EXPECT_GE(problem.Objective(perturbed), optimum - 1e-7);
    }
  }
  EXPECT_GT(compared, 50);
}

TEST_F(RecordedInputs, AnIterationLimitIsNotReportedAsSolved) {
  // One iteration from a cold start: ALGLIB stops at its limit (terminationtype 5) on some QPs.
  Lmpc builder;
  QpProblem problem;
  FootstepPlan scratch;
  AlglibQpSettings one_iteration;
  one_iteration.max_iterations = 1;
  auto limited = MakeAlglibQpSolver(one_iteration);
  int not_converged = 0, solved = 0;
  for (size_t i = 0; i < inputs_->size(); i += 7) {
    builder.BuildProblem((*inputs_)[i], &problem, &scratch);
    Eigen::VectorXd z = Eigen::VectorXd::Zero(builder.variables());
    const QpResult r = limited->Solve(problem, false, &z);
    if (r.detail == "alglib terminationtype 5" || r.detail == "alglib terminationtype 7") {
      EXPECT_EQ(r.status, QpStatus::kNotConverged) << r.detail;
      ++not_converged;
    }
    if (r.status == QpStatus::kSolved) {
      ++solved;
      EXPECT_TRUE(r.detail == "alglib terminationtype 1" || r.detail == "alglib terminationtype 2" ||
                  r.detail == "alglib terminationtype 4")
          << r.detail;
    }
  }
  EXPECT_GT(not_converged, 0);
  EXPECT_STREQ(QpStatusName(QpStatus::kNotConverged), "not_converged");
  EXPECT_TRUE(IsUsable(FootstepStatus::kNotConverged));
  EXPECT_STREQ(FootstepStatusName(FootstepStatus::kNotConverged), "not_converged");
}

TEST_F(RecordedInputs, ActiveSetShortcutGivesTheAlglibAnswerAndUsuallyApplies) {
  // The same sequence of QPs, solved by ALGLIB alone and by ALGLIB behind the shortcut.
  Lmpc builder;
  QpProblem problem;
  FootstepPlan scratch;
  auto plain = MakeAlglibQpSolver();
  auto shortcut = MakeActiveSetShortcut(MakeAlglibQpSolver());
  Eigen::VectorXd a = Eigen::VectorXd::Zero(builder.variables()), b = a;
  int shortcuts = 0, solved = 0, not_converged = 0;
  for (const auto& input : *inputs_) {
    builder.BuildProblem(input, &problem, &scratch);
    const QpResult ra = plain->Solve(problem, true, &a);
    const QpResult rb = shortcut->Solve(problem, true, &b);
    // ALGLIB alone may stop at its iteration limit where the shortcut verifies the optimum.
    auto answered = [](const QpResult& r) { return r.status == QpStatus::kSolved || r.status == QpStatus::kNotConverged; };
    ASSERT_EQ(answered(ra), answered(rb));
    not_converged += ra.status == QpStatus::kNotConverged;
    if (ra.status != QpStatus::kSolved || rb.status != QpStatus::kSolved) continue;
    ++solved;
    shortcuts += rb.detail.find("KKT") != std::string::npos;
    EXPECT_LE(problem.MaxViolation(b), 1e-8);
    // The KKT answer is the exact optimum: never worse than ALGLIB's, and at most a millimetre
    // away along the cost's flat directions.
    EXPECT_LE(problem.Objective(b), problem.Objective(a) + 1e-9 * std::max(1.0, std::abs(problem.Objective(a))));
    EXPECT_NEAR(problem.Objective(b), problem.Objective(a), 1e-7 * std::max(1.0, std::abs(problem.Objective(a))));
    EXPECT_LE((a.head(6) - b.head(6)).norm(), 1e-3);
  }
  EXPECT_GT(solved, 0.95 * inputs_->size()) << not_converged << " stopped at ALGLIB's iteration limit";
  EXPECT_GT(shortcuts, solved / 2) << "the previous active set should usually still be optimal";
  std::printf("%d of %zu QPs stopped at ALGLIB's iteration limit\n", not_converged, inputs_->size());
}

TEST_F(RecordedInputs, AgreesWithIpoptOnTheSameQp) {
  Lmpc lmpc;
  QpProblem problem;
  FootstepPlan scratch;
  auto ipopt = MakeIpoptQpSolver();
  int compared = 0;
  for (size_t i = 0; i < inputs_->size(); i += 53) {
    const FootstepPlan& plan = lmpc.Solve((*inputs_)[i]);
    if (plan.status != FootstepStatus::kOptimal) continue;
    lmpc.BuildProblem((*inputs_)[i], &problem, &scratch);
    Eigen::VectorXd z(lmpc.variables()), reference;
    for (int k = 0; k < plan.horizon; ++k) z.segment<2>(2 * k) = plan.footsteps[k];
    z(2 * plan.horizon) = plan.slack;
    ASSERT_EQ(ipopt->Solve(problem, false, &reference).status, QpStatus::kSolved);
    EXPECT_NEAR(problem.Objective(z), problem.Objective(reference), 1e-5 * std::max(1.0, std::abs(problem.Objective(reference))));
    EXPECT_NEAR((z.head(6) - reference.head(6)).norm(), 0.0, 5e-3);  // flat cost directions: mm
    ++compared;
  }
  EXPECT_GT(compared, 5);
}

FootstepInput WalkingInput(const std::vector<Obstacle>* obstacles) {
  FootstepInput input;
  // Mid-step of a periodic LIP gait (0.5 m/s forward and 0.2 m/s sway at step ends):
  // the CoM is above the right foot's forward position and 0.096 m to its left, at rest laterally.
  input.com = {{0.0, 0.0}, {0.417, 0.0}};
  input.stance = Stance::kRight;
  input.stance_foot = {0.0, -0.096};
  input.time_in_step = 0.2;
  input.target = {5.0, 0.0};
  input.obstacles = obstacles;
  return input;
}

TEST(Lmpc, ImpossibleSpeedIsReportedInfeasible) {
  const std::vector<Obstacle> none;
  FootstepInput input = WalkingInput(&none);
  input.com.velocity = {4.0, 0.0};  // far beyond what one 0.17 m step can stop
  Lmpc lmpc;
  EXPECT_EQ(lmpc.Solve(input).status, FootstepStatus::kInfeasible);
}

TEST(Lmpc, ObstacleTooCloseUsesSlackButKeepsKinematics) {
  std::vector<Obstacle> obstacles = {Obstacle::MakeCircle({{0.6, 0.0}, 0.4}).value()};
  FootstepInput input = WalkingInput(&obstacles);
  Lmpc lmpc;
  const FootstepPlan& plan = lmpc.Solve(input);
  ASSERT_EQ(plan.status, FootstepStatus::kObstacleRelaxed);
  EXPECT_GT(plan.slack, 1e-3);
  EXPECT_LE(KinematicViolation(input, plan, lmpc.params()), 1e-5);
}

TEST(Lmpc, FreeWalkHeadsForTheTarget) {
  const std::vector<Obstacle> none;
  FootstepInput input = WalkingInput(&none);
  Lmpc lmpc;
  const FootstepPlan& plan = lmpc.Solve(input);
  ASSERT_EQ(plan.status, FootstepStatus::kOptimal);
  EXPECT_EQ(plan.obstacle_constraints, 0);
  // Walking forward: each boundary CoM moves toward the target.
  for (int k = 0; k < plan.horizon; ++k) EXPECT_GT(plan.predicted[k + 1].position.x(), plan.predicted[k].position.x());
  // Lateral sway alternates with the stance foot: right stance ends moving left (+y).
  const LipModel lip;
  EXPECT_GT(plan.predicted[1].velocity.y() * (-StanceSign(input.stance)), 0.0);
}

// The largest step-end velocity of a plan past SPEC 5's bounds shrunk by `margin` (negative: inside).
double VelocityBoundExcess(const FootstepInput& input, const FootstepPlan& plan, const LmpcParams& p, double margin) {
  LmpcParams tight = p;
  tight.forward_velocity_min += margin;
  tight.forward_velocity_max -= margin;
  tight.lateral_velocity_min += margin;
  tight.lateral_velocity_max -= margin;
  tight.reach = 1e9;  // velocities only
  return KinematicViolation(input, plan, tight);
}

TEST(Lmpc, AVelocityMarginKeepsThePlanInsideAndFallsBackToSpecBounds) {
  const std::vector<Obstacle> none;
  LmpcParams tightened;
  tightened.velocity_margin = 0.05;
  const LmpcParams spec;
  int fell_back = 0, inside = 0, feasible = 0;
  // Sweep the lateral velocity of the step in progress from a comfortable sway to one no step can catch.
  for (double vy = 0.0; vy <= 0.6; vy += 0.01) {
    FootstepInput input = WalkingInput(&none);
    input.com.velocity.y() = vy * StanceSign(input.stance);  // toward the side the next step must turn back
    Lmpc with_margin(tightened), without(spec);
    const FootstepPlan& plain = without.Solve(input);
    const FootstepPlan& plan = with_margin.Solve(input);
    // The margin never costs feasibility: what SPEC 5's bounds can solve, the tightened LMPC solves.
    EXPECT_EQ(IsUsable(plan.status), IsUsable(plain.status)) << "vy " << vy;
    if (!IsUsable(plan.status)) continue;
    ++feasible;
    EXPECT_LE(KinematicViolation(input, plan, spec), 1e-5) << "vy " << vy;
    if (VelocityBoundExcess(input, plan, spec, 0.05) <= 1e-5) ++inside;
    else ++fell_back;
  }
  EXPECT_GT(inside, 5);     // most states keep 0.05 m/s inside every bound
  EXPECT_GT(fell_back, 0);  // near the edge of the feasible set the solve used SPEC 5's bounds
  EXPECT_LT(feasible, 61);  // and the sweep reached states no step can catch
}

TEST(Lmpc, TurningLimitsForwardSpeed) {
  const std::vector<Obstacle> none;
  FootstepInput input = WalkingInput(&none);
  input.turn_rates.fill(0.0);
  for (int k = 0; k < 3; ++k) input.turn_rates[k] = 0.5;
  Lmpc lmpc;
  const FootstepPlan& plan = lmpc.Solve(input);
  ASSERT_TRUE(IsUsable(plan.status));
  const double limit = 0.8 - 3.6 / kPi * 0.5;
  for (int k = 1; k <= plan.horizon; ++k) {
    const double forward = ToLocal(plan.predicted[k].velocity, plan.predicted_heading[k - 1]).x();
    EXPECT_LE(forward, limit + 1e-6);
  }
}

}  // namespace
}  // namespace carrot

namespace carrot {
namespace {

// Fast walking and the sharpest subgoal turn (phi_c = pi/4 over N T = 1.2 s: 0.65 rad/s).
FootstepInput FastSharpTurn(const std::vector<Obstacle>* obstacles) {
  FootstepInput input = WalkingInput(obstacles);
  input.com.velocity = {0.62, input.com.velocity.y()};  // about 0.74 m/s at the step end
  input.turn_rates.fill(0.0);
  for (int k = 0; k < 3; ++k) input.turn_rates[k] = (kPi / 4) / 1.2;
  return input;
}

TEST(Lmpc, WithoutTheGovernorASharpTurnAtSpeedHasNoFootstep) {
  const std::vector<Obstacle> none;
  LmpcParams params;
  params.turn_governor = false;
  Lmpc lmpc(params);
  EXPECT_EQ(lmpc.Solve(FastSharpTurn(&none)).status, FootstepStatus::kInfeasible);
}

TEST(Lmpc, GovernorSlowsTheTurnToTheFastestFeasibleOne) {
  const std::vector<Obstacle> none;
  const FootstepInput input = FastSharpTurn(&none);
  Lmpc lmpc;
  const FootstepPlan& plan = lmpc.Solve(input);
  ASSERT_EQ(plan.status, FootstepStatus::kOptimal);
  EXPECT_LE(KinematicViolation(input, plan, lmpc.params()), 1e-5);
  // The first turn is slowed (it would be infeasible as commanded) but keeps the commanded sign,
  // and later steps, once the robot has slowed down, may turn faster.
  EXPECT_GT(plan.turn_rates[0], 0.0);
  EXPECT_LT(plan.turn_rates[0], input.turn_rates[0] - 0.05);
  EXPECT_GE(plan.turn_rates[2], plan.turn_rates[0]);
  for (int k = 0; k < plan.horizon; ++k) {
    const double forward = ToLocal(plan.predicted[k + 1].velocity, plan.predicted_heading[k]).x();
    EXPECT_LE(forward, 0.8 - 3.6 / kPi * std::abs(plan.turn_rates[k]) + 1e-6) << "step " << k;
  }
}

TEST(Lmpc, GovernorLeavesFeasibleTurnsAlone) {
  const std::vector<Obstacle> none;
  FootstepInput input = WalkingInput(&none);
  for (int k = 0; k < 3; ++k) input.turn_rates[k] = 0.2;
  Lmpc lmpc;
  const FootstepPlan& plan = lmpc.Solve(input);
  ASSERT_TRUE(IsUsable(plan.status));
  for (int k = 0; k < plan.horizon; ++k) EXPECT_DOUBLE_EQ(plan.turn_rates[k], 0.2);
}

}  // namespace
}  // namespace carrot
