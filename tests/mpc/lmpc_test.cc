#include "carrot/mpc/lmpc.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>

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
    auto h = [&](const Eigen::Vector2d& q) {
      return b.normal.dot(q - b.closest) - p.robot_radius - p.cbf_margin - input.extra_clearance;
    };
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
  DeterministicRng rng(3);
  int compared = 0;
  for (size_t i = 0; i < inputs_->size(); i += 37) {
    const FootstepPlan& plan = lmpc.Solve((*inputs_)[i]);
    if (plan.status != FootstepStatus::kOptimal) continue;
    const QpProblem& problem = lmpc.last_problem();
    const Eigen::VectorXd z = lmpc.last_solution();
    ASSERT_EQ(z.size(), problem.variables());
    for (int k = 0; k < plan.horizon; ++k) EXPECT_EQ(Eigen::Vector2d(z.segment<2>(2 * k)), plan.footsteps[k]);
    const double optimum = problem.Objective(z);
    for (int trial = 0; trial < 200; ++trial) {
      Eigen::VectorXd perturbed = z;
      for (int j = 0; j < z.size(); ++j) perturbed(j) += rng.Uniform(-0.02, 0.02);
      for (int j = 2 * plan.horizon; j < z.size(); ++j) perturbed(j) = std::max(0.0, perturbed(j));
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
    Eigen::VectorXd z = Eigen::VectorXd::Zero(problem.variables());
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
  Eigen::VectorXd a, b;
  int shortcuts = 0, solved = 0, not_converged = 0;
  for (const auto& input : *inputs_) {
    builder.BuildProblem(input, &problem, &scratch);
    if (a.size() != problem.variables()) a = b = Eigen::VectorXd::Zero(problem.variables());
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
  auto ipopt = MakeIpoptQpSolver();
  int compared = 0;
  for (size_t i = 0; i < inputs_->size(); i += 53) {
    const FootstepPlan& plan = lmpc.Solve((*inputs_)[i]);
    if (plan.status != FootstepStatus::kOptimal) continue;
    const QpProblem& problem = lmpc.last_problem();
    const Eigen::VectorXd& z = lmpc.last_solution();
    Eigen::VectorXd reference;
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

// Largest violation of the CBF rows of obstacle `i` (of `input.obstacles`) by a plan, without slack.
double ObstacleCbfViolation(const FootstepInput& input, const FootstepPlan& plan, const LmpcParams& p, size_t i) {
  const BoundaryPoint b = (*input.obstacles)[i].HullQuery(input.com.position);
  auto h = [&](const Eigen::Vector2d& q) {
      return b.normal.dot(q - b.closest) - p.robot_radius - p.cbf_margin - input.extra_clearance;
    };
  double worst = 0.0;
  for (int k = 0; k < plan.horizon; ++k)
    worst = std::max(worst, -(h(plan.predicted[k + 1].position) + (p.cbf_gamma - 1.0) * h(plan.predicted[k].position)));
  return worst;
}

// The answer of the shared-slack QP for `input` (what the LMPC solves first) and the largest
// violation it allows, without slack, of the CBF rows of an obstacle whose own slack in the
// per-obstacle answer z is zero.
double SharedSlackLoosening(const Lmpc& lmpc, const FootstepInput& input, const Eigen::VectorXd& z) {
  QpProblem shared;
  FootstepPlan plan;
  lmpc.BuildProblem(input, &shared, &plan, 0.0, SlackLayout::kShared);
  const int steps = plan.horizon;
  Eigen::VectorXd y = Eigen::VectorXd::Zero(shared.variables());
  y(2 * steps) = 1.0;  // feasible start: every CBF row holds with a slack of 1 m
  EXPECT_EQ(MakeAlglibQpSolver()->Solve(shared, true, &y).status, QpStatus::kSolved);
  double worst = 0.0;
  for (int i = 0; i < plan.obstacle_constraints; ++i) {
    if (z(2 * steps + i) > lmpc.params().slack_tolerance) continue;
    for (int k = 0; k < steps; ++k) {
      const int r = 4 * steps + i * steps + k;
      worst = std::max(worst, shared.lower(r) - (shared.constraints.row(r).dot(y) - y(2 * steps)));
    }
  }
  return worst;
}

// One slack per obstacle: an obstacle that needs relaxing does not loosen the CBF of another.
// With one shared slack (what the LMPC solves first), the neighbour's rows are violated for free.
TEST(Lmpc, EachObstacleHasItsOwnSlack) {
  std::vector<Obstacle> obstacles = {Obstacle::MakeCircle({{0.42, 0.30}, 0.26}).value(),    // too close: needs slack
                                     Obstacle::MakeCircle({{0.51, -0.83}, 0.41}).value()};  // on the way round it
  FootstepInput input = WalkingInput(&obstacles);
  Lmpc lmpc;
  const FootstepPlan& plan = lmpc.Solve(input);
  ASSERT_EQ(plan.status, FootstepStatus::kObstacleRelaxed);
  ASSERT_EQ(lmpc.last_slack_layout(), SlackLayout::kPerObstacle);
  const QpProblem& problem = lmpc.last_problem();
  const Eigen::VectorXd& z = lmpc.last_solution();
  const int steps = plan.horizon, in_range = static_cast<int>(obstacles.size());
  ASSERT_EQ(problem.variables(), 2 * steps + in_range);
  ASSERT_EQ(problem.rows, 4 * steps + in_range * steps);
  EXPECT_LE(problem.MaxViolation(z), 1e-6);
  EXPECT_GT(z(2 * steps), 1e-3);  // the close obstacle's slack
  EXPECT_NEAR(plan.slack, z.tail(in_range).maxCoeff(), 1e-12);
  EXPECT_EQ(plan.relaxed_obstacles, 1);
  EXPECT_LE(KinematicViolation(input, plan, lmpc.params()), 1e-5);
  for (int i = 1; i < in_range; ++i) {
    EXPECT_LE(z(2 * steps + i), lmpc.params().slack_tolerance);
    EXPECT_LE(ObstacleCbfViolation(input, plan, lmpc.params(), i), 1e-5) << "obstacle " << i;
  }

  // The shared-slack answer lets the neighbour's CBF give way (by about 7 cm here).
  EXPECT_GT(SharedSlackLoosening(lmpc, input, z), 0.03);
}

// Fitted slacks make every obstacle row hold with the least slack, in both layouts.
TEST_F(RecordedInputs, FittedSlacksAreTheLeastThatHoldEveryObstacleRow) {
  Lmpc lmpc;
  QpProblem problem;
  FootstepPlan plan;
  DeterministicRng rng(5);
  int checked = 0;
  for (size_t i = 0; i < inputs_->size(); i += 11) {
    for (SlackLayout layout : {SlackLayout::kShared, SlackLayout::kPerObstacle}) {
      lmpc.BuildProblem((*inputs_)[i], &problem, &plan, 0.0, layout);
      if (plan.obstacle_constraints < 2) continue;
      const int steps = plan.horizon;
      Eigen::VectorXd z(2 * steps);
      for (int k = 0; k < steps; ++k) {
        z.segment<2>(2 * k) = (*inputs_)[i].com.position + Eigen::Vector2d(rng.Uniform(-0.5, 1.0), rng.Uniform(-0.5, 0.5));
      }
      lmpc.FitSlacks(problem, &z);
      ASSERT_EQ(z.size(), problem.variables());
      const int slacks = problem.variables() - 2 * steps;
      std::vector<double> tightest(slacks, std::numeric_limits<double>::infinity());
      for (int r = 4 * steps; r < problem.rows; ++r) {
        const double margin = problem.constraints.row(r).dot(z) - problem.lower(r);
        EXPECT_GE(margin, -1e-12) << "row " << r;
        const int s = layout == SlackLayout::kShared ? 0 : (r - 4 * steps) / steps;
        tightest[s] = std::min(tightest[s], margin);
      }
      // Least: a positive slack leaves some row of its own exactly at its bound.
      for (int s = 0; s < slacks; ++s) {
        EXPECT_GE(z(2 * steps + s), 0.0);
        if (z(2 * steps + s) > 0.0) {
          EXPECT_NEAR(tightest[s], 0.0, 1e-12) << "slack " << s;
        }
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 50);
}

// Random close obstacle fields: every plan that needed slack is the optimum of the per-obstacle
// QP (IPOPT on the same problem), and every optimal plan keeps every CBF without slack.
TEST(Lmpc, RelaxedPlansAreThePerObstacleOptimum) {
  DeterministicRng rng(11);
  auto ipopt = MakeIpoptQpSolver();
  int relaxed = 0, optimal = 0, loosened = 0;
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<Obstacle> obstacles;
    const int count = 2 + trial % 4;
    for (int i = 0; i < count; ++i) {
      const Eigen::Vector2d centre(rng.Uniform(0.3, 2.5), rng.Uniform(-1.5, 1.5));
      obstacles.push_back(Obstacle::MakeCircle({centre, rng.Uniform(0.15, 0.45)}).value());
    }
    FootstepInput input = WalkingInput(&obstacles);
    Lmpc lmpc;
    const FootstepPlan& plan = lmpc.Solve(input);
    if (plan.status == FootstepStatus::kOptimal) {
      ++optimal;
      EXPECT_LE(CbfViolation(input, plan, lmpc.params()), 1e-5);
      continue;
    }
    if (plan.status != FootstepStatus::kObstacleRelaxed) continue;
    ++relaxed;
    ASSERT_EQ(lmpc.last_slack_layout(), SlackLayout::kPerObstacle) << "trial " << trial;
    const QpProblem& problem = lmpc.last_problem();
    const Eigen::VectorXd& z = lmpc.last_solution();
    Eigen::VectorXd reference;
    ASSERT_EQ(ipopt->Solve(problem, false, &reference).status, QpStatus::kSolved);
    EXPECT_NEAR(problem.Objective(z), problem.Objective(reference), 1e-5 * std::max(1.0, std::abs(problem.Objective(reference))))
        << "trial " << trial;
    EXPECT_LE(KinematicViolation(input, plan, lmpc.params()), 1e-5);
    EXPECT_GE(plan.relaxed_obstacles, 1);
    loosened += SharedSlackLoosening(lmpc, input, z) > 1e-3;
  }
  EXPECT_GE(relaxed, 10);
  EXPECT_GE(optimal, 5);
  EXPECT_GE(loosened, 2) << "a shared slack loosens some neighbours' CBFs";
  std::printf("%d relaxed (%d where one shared slack would loosen an obstacle that needs none), %d optimal of 60\n",
              relaxed, loosened, optimal);
}

// Reads tests/mpc/data/bleic-spurious-infeasible.txt (its layout is in its header).
void ReadRecordedQp(QpProblem* problem, Eigen::VectorXd* start) {
  std::ifstream in(std::string(CARROT_MPC_TEST_DATA) + "/bleic-spurious-infeasible.txt");
  ASSERT_TRUE(in.good());
  std::vector<double> numbers;
  std::string token;
  while (in >> token) {
    if (token[0] == '#') {
      std::getline(in, token);
      continue;
    }
    numbers.push_back(std::stod(token));  // strtod reads "inf" and "-inf"
  }
  ASSERT_GE(numbers.size(), 2u);
  const int n = static_cast<int>(numbers[0]), rows = static_cast<int>(numbers[1]);
  ASSERT_EQ(numbers.size(), static_cast<size_t>(2 + n * n + 3 * n + rows * (n + 2) + n));
  size_t at = 2;
  problem->Resize(n, rows);
  problem->rows = rows;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) problem->hessian(i, j) = numbers[at++];
  for (int i = 0; i < n; ++i) {
    problem->gradient(i) = numbers[at++];
    problem->variable_lower(i) = numbers[at++];
    problem->variable_upper(i) = numbers[at++];
  }
  for (int r = 0; r < rows; ++r) {
    for (int j = 0; j < n; ++j) problem->constraints(r, j) = numbers[at++];
    problem->lower(r) = numbers[at++];
    problem->upper(r) = numbers[at++];
  }
  start->resize(n);
  for (int i = 0; i < n; ++i) (*start)(i) = numbers[at++];
}

// A feasible LMPC QP on which BLEIC, started from an infeasible warm start, reports "no feasible
// point": the solver retries from zero, so the LMPC does not report the step infeasible (a fall).
TEST(AlglibQp, ANoFeasiblePointVerdictFromAWarmStartIsRetried) {
  QpProblem problem;
  Eigen::VectorXd start;
  ReadRecordedQp(&problem, &start);
  ASSERT_GT(problem.MaxViolation(start), 0.01);  // an infeasible start
  Eigen::VectorXd z = start;
  const QpResult result = MakeAlglibQpSolver()->Solve(problem, /*warm_start=*/true, &z);
  EXPECT_NE(result.detail.find("after terminationtype -3"), std::string::npos)
      << "this ALGLIB no longer reports -3 here, so the case does not test the retry: " << result.detail;
  ASSERT_EQ(result.status, QpStatus::kSolved) << result.detail;
  EXPECT_LE(problem.MaxViolation(z), 1e-8);
  Eigen::VectorXd reference;
  ASSERT_EQ(MakeIpoptQpSolver()->Solve(problem, false, &reference).status, QpStatus::kSolved);
  EXPECT_NEAR(problem.Objective(z), problem.Objective(reference), 1e-6 * std::abs(problem.Objective(reference)));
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

// A disc ahead, in the way to the target: the plan keeps the CBF clearance at every step end;
// an extra clearance moves every half-plane out by that much, and the plan with it.
TEST(Lmpc, AnExtraClearanceKeepsEveryStepEndThatMuchFurtherFromTheObstacle) {
  const std::vector<Obstacle> obstacles = {Obstacle::MakeCircle({{1.2, 0.1}, 0.3}).value()};
  FootstepInput input = WalkingInput(&obstacles);  // the target is behind the disc
  const BoundaryPoint b = obstacles[0].HullQuery(input.com.position);
  auto smallest_gap = [&](const FootstepPlan& plan) {  // of the step-end CoM to the disc's half-plane, m
    double gap = 1e9;
    for (int k = 1; k <= plan.horizon; ++k) gap = std::min(gap, b.normal.dot(plan.predicted[k].position - b.closest));
    return gap;
  };
  const double extra = 0.1;
  Lmpc plain, wide;
  const FootstepPlan near = plain.Solve(input);
  ASSERT_EQ(near.status, FootstepStatus::kOptimal);
  const double clearance = plain.params().robot_radius + plain.params().cbf_margin;
  EXPECT_GE(smallest_gap(near), clearance - 1e-6);

  input.extra_clearance = extra;
  const FootstepPlan far = wide.Solve(input);
  ASSERT_EQ(far.status, FootstepStatus::kOptimal);
  EXPECT_LE(CbfViolation(input, far, wide.params()), 1e-6);
  EXPECT_GE(smallest_gap(far), clearance + extra - 1e-6);
  EXPECT_GT(smallest_gap(far), smallest_gap(near) + 0.02);  // the CBF rows act on the plan: it stays back
  std::vector<CbfHalfPlane> half_planes;
  wide.LastHalfPlanes(&half_planes);
  ASSERT_EQ(half_planes.size(), 1u);
  EXPECT_DOUBLE_EQ(half_planes[0].clearance, clearance + extra);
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

// Recover (the capture step of full-body walkers): past the edge of the feasible set it still
// answers, with every footstep within reach and every obstacle row kept, and the least walking-
// velocity violation it can; inside the set it is Solve's plan (the penalty is exact).
TEST(Lmpc, RecoverTakesTheLeastViolatingReachableStepPastTheFeasibleSet) {
  const std::vector<Obstacle> obstacles = {Obstacle::MakeCircle({{2.2, 0.0}, 0.3}).value()};  // ahead, in range
  LmpcParams reach_only;  // KinematicViolation with the velocity bounds out of play: reach only
  reach_only.forward_velocity_min = reach_only.lateral_velocity_min = -1e9;
  reach_only.forward_velocity_max = reach_only.lateral_velocity_max = 1e9;
  reach_only.maneuver_alpha = 0.0;
  int infeasible = 0, agreed = 0;
  double last_violation = 0.0;
  for (double vy = 0.0; vy <= 0.8; vy += 0.02) {
    FootstepInput input = WalkingInput(&obstacles);
    input.com.velocity.y() = vy * StanceSign(input.stance);  // toward the side the next step must turn back
    Lmpc lmpc;
    const FootstepPlan plan = lmpc.Solve(input);
    FootstepPlan capture;
    ASSERT_TRUE(lmpc.Recover(input, &capture)) << "vy " << vy;
    EXPECT_FALSE(IsUsable(capture.status));
    EXPECT_EQ(capture.obstacle_constraints, 1);
    EXPECT_LE(KinematicViolation(input, capture, reach_only), 1e-6) << "vy " << vy;
    EXPECT_LE(CbfViolation(input, capture, lmpc.params()), 1e-6) << "vy " << vy;
    if (IsUsable(plan.status)) {
      EXPECT_LE(capture.max_violation, 1e-6) << "vy " << vy;
      for (int k = 0; k < plan.horizon; ++k) EXPECT_LT((capture.footsteps[k] - plan.footsteps[k]).norm(), 1e-3) << k;
      ++agreed;
      continue;
    }
    ++infeasible;
    // The violation left is what the sway beyond the edge forces: positive, growing with it.
    const double violation = KinematicViolation(input, capture, lmpc.params());
    EXPECT_NEAR(violation, capture.max_violation, 1e-6);
    EXPECT_GT(violation, 0.0);
    EXPECT_GE(violation, last_violation - 1e-6) << "vy " << vy;
    if (infeasible == 1) {
      EXPECT_LT(violation, 0.05);  // just past the edge: a little
    }
    last_violation = violation;
    // The first footstep goes as far out as the leg reaches, to catch the sway.
    const LipModel lip;
    const ComState end = lip.Evolve(input.com, input.stance_foot, lip.step_duration() - input.time_in_step);
    EXPECT_NEAR(std::abs(capture.footsteps[0].y() - end.position.y()), lmpc.params().reach, 1e-4) << "vy " << vy;
  }
  EXPECT_GT(agreed, 5);
  EXPECT_GT(infeasible, 5);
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
