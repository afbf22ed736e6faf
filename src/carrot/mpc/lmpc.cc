#include "carrot/mpc/lmpc.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "carrot/core/angles.h"

namespace carrot {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Row over the footstep variables: coefficient gains[j] * direction[axis] on z[2j + axis].
void AddGainRow(const std::array<double, kMaxHorizon>& gains, int steps, const Eigen::Vector2d& direction,
                double scale, Eigen::Ref<Eigen::RowVectorXd> row) {
  for (int j = 0; j < steps; ++j) {
    row(2 * j) += scale * gains[j] * direction.x();
    row(2 * j + 1) += scale * gains[j] * direction.y();
  }
}

}  // namespace

const char* FootstepStatusName(FootstepStatus status) {
  switch (status) {
    case FootstepStatus::kOptimal: return "optimal";
    case FootstepStatus::kObstacleRelaxed: return "obstacle_relaxed";
    case FootstepStatus::kInfeasible: return "infeasible";
    case FootstepStatus::kSolverFailure: return "solver_failure";
    case FootstepStatus::kNotConverged: return "not_converged";
  }
  return "unknown";
}

Lmpc::Lmpc(const LmpcParams& params, const LipParams& lip) : params_(params), lip_(lip) {
  params_.horizon = std::clamp(params_.horizon, 1, kMaxHorizon);
  const double c = lip_.cosh_step(), s = lip_.sinh_step(), b = lip_.beta();
  Eigen::Matrix2d step;
  step << c, s / b, b * s, c;
  const Eigen::Vector2d input(1.0 - c, -b * s);
  free_response_[0].setIdentity();
  for (int k = 1; k <= params_.horizon; ++k) free_response_[k] = step * free_response_[k - 1];
  for (int k = 1; k <= params_.horizon; ++k) {
    for (int j = 0; j < k; ++j) {
      const Eigen::Vector2d gain = free_response_[k - 1 - j] * input;  // effect of f_j on x_k
      position_gain_[k][j] = gain.x();
      velocity_gain_[k][j] = gain.y();
    }
  }
  solver_ = MakeAlglibQpSolver(params_.solver);
  if (params_.active_set_shortcut) solver_ = MakeActiveSetShortcut(std::move(solver_));
  relaxed_solver_ = MakeAlglibQpSolver(params_.solver);
  recovery_solver_ = MakeAlglibQpSolver(params_.solver);
  problem_.Resize(2 * params_.horizon + 1, 4 * params_.horizon + 16 * params_.horizon);
  in_range_.reserve(64);
  Reset();
}

Lmpc::~Lmpc() = default;

void Lmpc::Reset() {
  has_solution_ = false;
  solution_.setZero(2 * params_.horizon + 1);
  plan_ = FootstepPlan();
  last_layout_ = SlackLayout::kShared;
}

double Lmpc::ForwardVelocityLimit(double turn_rate) const {
  // Maneuverability: v_x <= v_x,max - (alpha / pi) |omega|, never above v_x,max.
  return std::min(params_.forward_velocity_max,
                  params_.forward_velocity_max - params_.maneuver_alpha / kPi * std::abs(turn_rate));
}

std::array<double, kMaxHorizon> Lmpc::GovernTurnRates(const std::array<double, kMaxHorizon>& commanded,
                                                      const ComState& x0, double heading0) const {
  // The slowest forward speed reachable at the end of step k follows from the LIP step map
  // v_{k+1} = C v_k - beta S (f_k - p_k) with the foot at most l_max ahead: C u_k - beta S l_max.
  // A turn whose maneuverability bound lies below that speed has no feasible footstep, so it is
  // slowed to the fastest turn the bound still admits (with a small speed margin).
  std::array<double, kMaxHorizon> rates = commanded;
  if (!params_.turn_governor) return rates;
  const double c = lip_.cosh_step(), bs = lip_.beta() * lip_.sinh_step();
  double slowest = Eigen::Vector2d(std::cos(heading0), std::sin(heading0)).dot(x0.velocity);
  for (int k = 0; k < params_.horizon; ++k) {
    slowest = std::max(params_.forward_velocity_min, c * slowest - bs * params_.reach);
    const double headroom = params_.forward_velocity_max - params_.turn_governor_margin - slowest;
    const double cap = std::max(0.0, headroom * kPi / params_.maneuver_alpha);
    rates[k] = std::clamp(rates[k], -cap, cap);
  }
  return rates;
}

void Lmpc::BuildProblem(const FootstepInput& input, QpProblem* problem, FootstepPlan* plan,
                        double velocity_margin, SlackLayout slacks) const {
  const int steps = params_.horizon;
  const double remaining = std::max(0.0, lip_.step_duration() - input.time_in_step);

  // x_0: predicted state at the end of the step in progress (SPEC 5).
  const ComState x0 = lip_.Evolve(input.com, input.stance_foot, remaining);
  const double heading0 = input.heading + remaining * input.current_turn_rate;

  // Free responses (all footsteps zero) of position and velocity at each step boundary.
  std::array<Eigen::Vector2d, kMaxHorizon + 1> free_position, free_velocity;
  for (int k = 0; k <= steps; ++k) {
    for (int axis = 0; axis < 2; ++axis) {
      const Eigen::Vector2d state = free_response_[k] * Eigen::Vector2d(x0.position[axis], x0.velocity[axis]);
      free_position[k][axis] = state.x();
      free_velocity[k][axis] = state.y();
    }
  }
  const std::array<double, kMaxHorizon> turn_rates = GovernTurnRates(input.turn_rates, x0, heading0);
  std::array<double, kMaxHorizon + 1> heading{};
  heading[0] = heading0;
  for (int k = 0; k < steps; ++k) heading[k + 1] = heading[k] + lip_.step_duration() * turn_rates[k];

  // Obstacles in range and their hull boundary points (queried once: ellipses need a root search).
  in_range_.clear();
  in_range_clearance_ = params_.robot_radius + params_.cbf_margin + std::max(0.0, input.extra_clearance);
  if (input.obstacles) {
    for (const auto& obstacle : *input.obstacles) {
      if ((obstacle.bounding_center() - input.com.position).norm() - obstacle.bounding_radius() > params_.obstacle_range)
        continue;
      const BoundaryPoint boundary = obstacle.HullQuery(input.com.position);
      if (boundary.signed_distance <= params_.obstacle_range) in_range_.push_back(boundary);
    }
  }
  const int in_range = static_cast<int>(in_range_.size());
  const int rows = 4 * steps + in_range * steps;
  // Variables: footsteps f_0..f_{N-1} at 2k, 2k + 1, then the slacks: one at 2N, or obstacle i's at 2N + i.
  const int slack_count = slacks == SlackLayout::kShared ? 1 : in_range;
  const int n = 2 * steps + slack_count;
  problem->Resize(n, std::max<int>(rows, static_cast<int>(problem->constraints.rows())));
  problem->rows = rows;
  problem->constraints.topRows(rows).setZero();

  // Cost: sum_k |p_k - c|^2 (SPEC 5) plus the exact penalty on every slack.
  problem->hessian.setZero();
  problem->gradient.setZero();
  for (int k = 1; k <= steps; ++k) {
    for (int i = 0; i < k; ++i) {
      for (int j = 0; j < k; ++j) {
        const double h = 2.0 * position_gain_[k][i] * position_gain_[k][j];
        problem->hessian(2 * i, 2 * j) += h;
        problem->hessian(2 * i + 1, 2 * j + 1) += h;
      }
      const Eigen::Vector2d error = free_position[k] - input.target;
      problem->gradient(2 * i) += 2.0 * position_gain_[k][i] * error.x();
      problem->gradient(2 * i + 1) += 2.0 * position_gain_[k][i] * error.y();
    }
  }
  problem->variable_lower.setConstant(-kInf);
  problem->variable_upper.setConstant(kInf);
  for (int slack = 2 * steps; slack < n; ++slack) {
    problem->hessian(slack, slack) = params_.slack_regularisation;
    problem->gradient(slack) = params_.slack_penalty;
    problem->variable_lower(slack) = 0.0;
  }

  int row = 0;
  const std::array<double, kMaxHorizon> no_gain{};
  double stance_sign = -StanceSign(input.stance);  // step 0 stands on the foot placed next
  for (int k = 0; k < steps; ++k, stance_sign = -stance_sign) {
    const double th = heading[k];
    const Eigen::Vector2d forward(std::cos(th), std::sin(th));
    const Eigen::Vector2d lateral(-std::sin(th), std::cos(th));

    // Walking velocity and maneuverability on v_{k+1}, heading frame of step k.
    AddGainRow(velocity_gain_[k + 1], steps, forward, 1.0, problem->constraints.row(row));
    double offset = forward.dot(free_velocity[k + 1]);
    const double forward_max = ForwardVelocityLimit(turn_rates[k]);
    // A tightening never empties a band: at most half its width.
    double margin = std::clamp(velocity_margin, 0.0, 0.5 * std::max(0.0, forward_max - params_.forward_velocity_min));
    problem->lower(row) = params_.forward_velocity_min + margin - offset;
    problem->upper(row) = forward_max - margin - offset;
    ++row;
    AddGainRow(velocity_gain_[k + 1], steps, lateral, stance_sign, problem->constraints.row(row));
    offset = stance_sign * lateral.dot(free_velocity[k + 1]);
    margin = std::clamp(velocity_margin, 0.0, 0.5 * (params_.lateral_velocity_max - params_.lateral_velocity_min));
    problem->lower(row) = params_.lateral_velocity_min + margin - offset;
    problem->upper(row) = params_.lateral_velocity_max - margin - offset;
    ++row;

    // Leg reachability: -l <= R(th_k)^T (f_k - p_k) <= l.
    for (const Eigen::Vector2d& axis : {forward, lateral}) {
      auto r = problem->constraints.row(row);
      r(2 * k) += axis.x();
      r(2 * k + 1) += axis.y();
      AddGainRow(k > 0 ? position_gain_[k] : no_gain, k, axis, -1.0, r);
      offset = -axis.dot(free_position[k]);
      problem->lower(row) = -params_.reach - offset;
      problem->upper(row) = params_.reach - offset;
      ++row;
    }
  }

  // Linear discrete CBF per obstacle in range: h(p_{k+1}) + (gamma - 1) h(p_k) + slack >= 0,
  // obstacle i's N rows at 4N + iN.
  int obstacles_used = 0;
  {
    const double clearance = in_range_clearance_;
    for (const BoundaryPoint& boundary : in_range_) {
      const int slack = 2 * steps + (slacks == SlackLayout::kShared ? 0 : obstacles_used);
      ++obstacles_used;
      const Eigen::Vector2d& normal = boundary.normal;
      auto h_free = [&](int k) { return normal.dot(free_position[k] - boundary.closest) - clearance; };
      for (int k = 0; k < steps; ++k) {
        auto r = problem->constraints.row(row);
        AddGainRow(position_gain_[k + 1], k + 1, normal, 1.0, r);
        if (k > 0) AddGainRow(position_gain_[k], k, normal, params_.cbf_gamma - 1.0, r);
        r(slack) = 1.0;
        problem->lower(row) = -(h_free(k + 1) + (params_.cbf_gamma - 1.0) * h_free(k));
        problem->upper(row) = kInf;
        ++row;
      }
    }
  }

  plan->horizon = steps;
  plan->obstacle_constraints = obstacles_used;
  plan->predicted[0] = x0;
  for (int k = 0; k <= steps; ++k) plan->predicted_heading[k] = heading[k];
  for (int k = 0; k < steps; ++k) plan->turn_rates[k] = turn_rates[k];
}

void Lmpc::RolloutWarmStart(const FootstepInput& input, const FootstepPlan& plan, int keep, const QpProblem& problem,
                            Eigen::VectorXd* z) const {
  // Footsteps from the LIP step map solved for a target end-of-step velocity that lies inside
  // the velocity box: v_{k+1} = beta S (p_k - f_k) + C v_k  =>  f_k = p_k + (C v_k - v*) / (beta S).
  const int steps = params_.horizon;
  const double c = lip_.cosh_step(), bs = lip_.beta() * lip_.sinh_step();
  ComState state = plan.predicted[0];
  double stance_sign = -StanceSign(input.stance);
  for (int k = 0; k < steps; ++k, stance_sign = -stance_sign) {
    Eigen::Vector2d foot;
    if (k < keep) {
      foot = z->segment<2>(2 * k);
    } else {
      const double th = plan.predicted_heading[k];
      const Eigen::Vector2d forward(std::cos(th), std::sin(th)), lateral(-std::sin(th), std::cos(th));
      const double forward_max = ForwardVelocityLimit(plan.turn_rates[k]);
      const double forward_target = std::clamp(forward.dot(state.velocity), params_.forward_velocity_min, forward_max);
      const double lateral_target =
          stance_sign * std::clamp(std::abs(lateral.dot(state.velocity)), params_.lateral_velocity_min,
                                   0.5 * (params_.lateral_velocity_min + params_.lateral_velocity_max));
      const Eigen::Vector2d target = forward_target * forward + lateral_target * lateral;
      Eigen::Vector2d offset = (c * state.velocity - target) / bs;  // f_k - p_k
      const double along = std::clamp(forward.dot(offset), -params_.reach, params_.reach);
      const double across = std::clamp(lateral.dot(offset), -params_.reach, params_.reach);
      foot = state.position + along * forward + across * lateral;
    }
    z->segment<2>(2 * k) = foot;
    state = lip_.Evolve(state, foot, lip_.step_duration());
  }
  FitSlacks(problem, z);
}

void Lmpc::FitSlacks(const QpProblem& problem, Eigen::VectorXd* z) const {
  const int steps = params_.horizon;
  const int slack_count = problem.variables() - 2 * steps;
  z->conservativeResize(problem.variables());
  z->tail(slack_count).setZero();
  for (int r = 4 * steps; r < problem.rows; ++r) {
    const int slack = 2 * steps + (slack_count == 1 ? 0 : (r - 4 * steps) / steps);
    const double footsteps = problem.constraints.row(r).head(2 * steps).dot(z->head(2 * steps));
    (*z)(slack) = std::max((*z)(slack), problem.lower(r) - footsteps);  // each row's slack coefficient is 1
  }
}

void Lmpc::Evaluate(const QpProblem& problem, const Eigen::VectorXd& z, FootstepPlan* plan) const {
  const int steps = params_.horizon;
  ComState state = plan->predicted[0];
  for (int k = 0; k < steps; ++k) {
    plan->footsteps[k] = Eigen::Vector2d(z(2 * k), z(2 * k + 1));
    state = lip_.Evolve(state, plan->footsteps[k], lip_.step_duration());
    plan->predicted[k + 1] = state;
  }
  const int slack_count = problem.variables() - 2 * steps;
  plan->slack = slack_count > 0 ? std::max(0.0, z.tail(slack_count).maxCoeff()) : 0.0;
  plan->relaxed_obstacles = 0;
  if (plan->slack > params_.slack_tolerance) {
    // A shared slack may loosen every obstacle's rows; a per-obstacle one only its own.
    plan->relaxed_obstacles = slack_count == 1 ? plan->obstacle_constraints
                                               : static_cast<int>((z.tail(slack_count).array() > params_.slack_tolerance).count());
  }
  // Hard (kinematic) rows are the first 4N rows of the problem.
  double violation = 0.0;
  for (int r = 0; r < 4 * steps; ++r) {
    const double value = problem.constraints.row(r).dot(z);
    violation = std::max({violation, problem.lower(r) - value, value - problem.upper(r)});
  }
  plan->max_violation = violation;
}

const FootstepPlan& Lmpc::Solve(const FootstepInput& input) {
  const auto begin = std::chrono::steady_clock::now();
  SolveWithMargin(input, params_.velocity_margin);
  if (params_.velocity_margin > 0.0 && plan_.status == FootstepStatus::kInfeasible) {
    SolveWithMargin(input, 0.0);  // SPEC 5's bounds
  }
  plan_.solve_time_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - begin).count();
  return plan_;
}

void Lmpc::SolveWithMargin(const FootstepInput& input, double velocity_margin) {
  FootstepPlan plan;
  BuildProblem(input, &problem_, &plan, velocity_margin, SlackLayout::kShared);
  // Warm start (BLEIC is fast from a feasible point and slow from an infeasible one):
  // within a step, the previous answer; at a new step, the previous answer shifted by one
  // footstep with a kinematically consistent last footstep; else a feasible-by-construction rollout.
  if (!has_solution_) {
    RolloutWarmStart(input, plan, 0, problem_, &solution_);
  } else {
    if (input.stance != last_stance_) {
      for (int k = 0; k + 1 < params_.horizon; ++k) solution_.segment<2>(2 * k) = solution_.segment<2>(2 * k + 2);
      RolloutWarmStart(input, plan, params_.horizon - 1, problem_, &solution_);
    }
    const double violation = problem_.MaxViolation(solution_);
    if (violation > params_.feasibility_tolerance) {
      rollout_ = solution_;
      RolloutWarmStart(input, plan, 0, problem_, &rollout_);
      if (problem_.MaxViolation(rollout_) < violation) solution_.swap(rollout_);
    }
  }
  last_stance_ = input.stance;
  last_layout_ = SlackLayout::kShared;
  const QpResult result = solver_->Solve(problem_, /*warm_start=*/true, &solution_);
  Evaluate(problem_, solution_, &plan);
  plan.iterations = result.iterations;
  plan.status = Classify(result, problem_, solution_, plan);
  // The shared slack first: with slack 0 its answer is also the per-obstacle problem's optimum
  // (its KKT multipliers satisfy the per-obstacle KKT conditions: each obstacle's row multipliers
  // sum to at most their total, which the shared slack's condition keeps <= the penalty). A plan
  // that needed slack is solved again with one slack per obstacle.
  if (plan.status == FootstepStatus::kObstacleRelaxed) SolvePerObstacle(input, velocity_margin, &plan);
  has_solution_ = IsUsable(plan.status);
  if (!has_solution_) solution_.setZero(problem_.variables());
  plan_ = plan;
}

void Lmpc::SolvePerObstacle(const FootstepInput& input, double velocity_margin, FootstepPlan* plan) {
  FootstepPlan relaxed;
  BuildProblem(input, &relaxed_problem_, &relaxed, velocity_margin, SlackLayout::kPerObstacle);
  // From the shared answer's footsteps, each slack the least its rows need: a feasible start.
  // Should ALGLIB still find no answer there, once more from the rollout (feasible by construction).
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (attempt == 0) {
      relaxed_solution_ = solution_.head(2 * params_.horizon);
      FitSlacks(relaxed_problem_, &relaxed_solution_);
    } else {
      RolloutWarmStart(input, relaxed, 0, relaxed_problem_, &relaxed_solution_);
    }
    const QpResult result = relaxed_solver_->Solve(relaxed_problem_, /*warm_start=*/true, &relaxed_solution_);
    Evaluate(relaxed_problem_, relaxed_solution_, &relaxed);
    relaxed.status = Classify(result, relaxed_problem_, relaxed_solution_, relaxed);
    relaxed.iterations = plan->iterations + result.iterations;
    if (IsUsable(relaxed.status)) {
      *plan = relaxed;
      last_layout_ = SlackLayout::kPerObstacle;
      // The next solve warm-starts from these footsteps (in the shared layout).
      solution_.head(2 * params_.horizon) = relaxed_solution_.head(2 * params_.horizon);
      FitSlacks(problem_, &solution_);
      return;
    }
  }
  // Kept: the shared answer (kinematics hold, every obstacle counted as relaxed).
}

bool Lmpc::Recover(const FootstepInput& input, FootstepPlan* out) {
  const auto begin = std::chrono::steady_clock::now();
  const int steps = params_.horizon;
  FootstepPlan plan;
  BuildProblem(input, &recovery_base_, &plan, 0.0, SlackLayout::kPerObstacle);
  // The start: the rollout (every footstep within reach), each obstacle slack the least its rows need.
  recovery_solution_.setZero(recovery_base_.variables());
  RolloutWarmStart(input, plan, 0, recovery_base_, &recovery_solution_);

  // Each walking-velocity row lower <= a z <= upper (rows 4k and 4k + 1) becomes the pair
  // a z + e >= lower and a z - e <= upper with its own e >= 0, paid at the exact-penalty weight.
  const int base_variables = recovery_base_.variables(), base_rows = recovery_base_.rows;
  const int soft = 2 * steps;
  QpProblem& problem = recovery_problem_;
  problem.Resize(base_variables + soft, base_rows + soft);
  problem.rows = base_rows + soft;
  problem.hessian.setZero();
  problem.hessian.topLeftCorner(base_variables, base_variables) = recovery_base_.hessian;
  problem.gradient.head(base_variables) = recovery_base_.gradient;
  problem.variable_lower.head(base_variables) = recovery_base_.variable_lower;
  problem.variable_upper.head(base_variables) = recovery_base_.variable_upper;
  problem.constraints.setZero();
  problem.constraints.topLeftCorner(base_rows, base_variables) = recovery_base_.constraints.topRows(base_rows);
  problem.lower.head(base_rows) = recovery_base_.lower.head(base_rows);
  problem.upper.head(base_rows) = recovery_base_.upper.head(base_rows);
  recovery_solution_.conservativeResize(base_variables + soft);
  for (int i = 0; i < soft; ++i) {
    const int row = 4 * (i / 2) + i % 2, pair = base_rows + i, slack = base_variables + i;
    problem.constraints.row(pair) = problem.constraints.row(row);
    problem.constraints(row, slack) = 1.0;
    problem.constraints(pair, slack) = -1.0;
    problem.lower(pair) = -kInf;
    problem.upper(pair) = problem.upper(row);
    problem.upper(row) = kInf;
    problem.hessian(slack, slack) = params_.slack_regularisation;
    problem.gradient(slack) = params_.recovery_velocity_penalty;
    problem.variable_lower(slack) = 0.0;
    problem.variable_upper(slack) = kInf;
    const double value = recovery_base_.constraints.row(row).head(base_variables).dot(recovery_solution_.head(base_variables));
    recovery_solution_(slack) = std::max({0.0, recovery_base_.lower(row) - value, value - recovery_base_.upper(row)});
  }

  const QpResult result = recovery_solver_->Solve(problem, /*warm_start=*/true, &recovery_solution_);
  if (!Answered(result, problem, recovery_solution_)) return false;
  const Eigen::VectorXd z = recovery_solution_.head(base_variables);
  Evaluate(recovery_base_, z, &plan);  // max_violation: the walking-velocity rows' violation
  plan.status = FootstepStatus::kInfeasible;
  plan.iterations = result.iterations;
  plan.solve_time_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - begin).count();
  *out = plan;
  return true;
}

bool Lmpc::Answered(const QpResult& result, const QpProblem& problem, const Eigen::VectorXd& z) const {
  return result.status == QpStatus::kSolved ||
         (result.status == QpStatus::kNotConverged && problem.MaxViolation(z) <= params_.feasibility_tolerance);
}

FootstepStatus Lmpc::Classify(const QpResult& result, const QpProblem& problem, const Eigen::VectorXd& z,
                              const FootstepPlan& plan) const {
  if (result.status == QpStatus::kInfeasible || plan.max_violation > params_.feasibility_tolerance * 100.0) {
    return FootstepStatus::kInfeasible;
  }
  if (!Answered(result, problem, z)) return FootstepStatus::kSolverFailure;
  // Solved, or stopped early at a point whose every row (obstacle rows included) is re-checked.
  if (plan.slack > params_.slack_tolerance) return FootstepStatus::kObstacleRelaxed;
  return result.status == QpStatus::kSolved ? FootstepStatus::kOptimal : FootstepStatus::kNotConverged;
}

const QpProblem& Lmpc::last_problem() const {
  return last_layout_ == SlackLayout::kShared ? problem_ : relaxed_problem_;
}

const Eigen::VectorXd& Lmpc::last_solution() const {
  return last_layout_ == SlackLayout::kShared ? solution_ : relaxed_solution_;
}

void Lmpc::LastHalfPlanes(std::vector<CbfHalfPlane>* out) const {
  out->clear();
  for (const BoundaryPoint& boundary : in_range_) out->push_back({boundary.closest, boundary.normal, in_range_clearance_});
}

}  // namespace carrot
