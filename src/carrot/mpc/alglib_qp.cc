#include <optimization.h>

#include <cmath>
#include <limits>
#include <string>

#include "carrot/mpc/qp_solvers.h"

namespace carrot {
namespace {

double ToAlglibBound(double value) {
  if (value == std::numeric_limits<double>::infinity()) return alglib::fp_posinf;
  if (value == -std::numeric_limits<double>::infinity()) return alglib::fp_neginf;
  return value;
}

class AlglibQpSolver final : public QpSolver {
 public:
  explicit AlglibQpSolver(const AlglibQpSettings& settings) : settings_(settings) {}

  QpResult Solve(const QpProblem& problem, bool warm_start, Eigen::VectorXd* solution) override {
    const int n = problem.variables();
    const int m = problem.rows;
    if (n != variables_) Allocate(n);
    if (m > capacity_) {
      capacity_ = m;
      a_.setlength(capacity_, n);
      al_.setlength(capacity_);
      au_.setlength(capacity_);
    }
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) h_(i, j) = problem.hessian(i, j);
      g_(i) = problem.gradient(i);
      lower_(i) = ToAlglibBound(problem.variable_lower(i));
      upper_(i) = ToAlglibBound(problem.variable_upper(i));
    }
    for (int r = 0; r < m; ++r) {
      for (int j = 0; j < n; ++j) a_(r, j) = problem.constraints(r, j);
      al_(r) = ToAlglibBound(problem.lower(r));
      au_(r) = ToAlglibBound(problem.upper(r));
    }
    const bool started = warm_start && solution->size() == n;
    // Always a starting point: without one, the state keeps an earlier call's.
    auto optimise_from = [&](bool warm) {
      for (int i = 0; i < n; ++i) x_(i) = warm ? (*solution)(i) : 0.0;
      alglib::minqpsetstartingpoint(state_, x_);
      alglib::minqpoptimize(state_);
      alglib::minqpresultsbuf(state_, x_, report_);
    };
    std::string retried;
    try {
      alglib::minqpsetquadraticterm(state_, h_, /*isupper=*/true);
      alglib::minqpsetlinearterm(state_, g_);
      alglib::minqpsetbc(state_, lower_, upper_);
      alglib::minqpsetlc2dense(state_, a_, al_, au_, m);
      optimise_from(started);
      // BLEIC can report "no feasible point" (-3) after starting from an infeasible warm start
      // on a problem that has one (a recorded LMPC case is in tests/mpc/data): once more from zero.
      if (started && report_.terminationtype == -3) {
        retried = " (after terminationtype -3 from the warm start)";
        optimise_from(false);
      }
    } catch (const alglib::ap_error& error) {
      // ALGLIB refuses non-finite or overflowing data with an exception: a failed solve, not a crash.
      QpResult result;
      result.status = QpStatus::kFailed;
      result.detail = "alglib error: " + error.msg;
      return result;
    }
    solution->resize(n);
    for (int i = 0; i < n; ++i) (*solution)(i) = x_(i);

    QpResult result;
    result.iterations = static_cast<int>(report_.inneriterationscount + report_.outeriterationscount);
    const int code = static_cast<int>(report_.terminationtype);
    result.detail = "alglib terminationtype " + std::to_string(code) + retried;
    // ALGLIB minqp: 1, 2, 4 converged (function, step, gradient tests); 5 iteration limit; 7
    // stopping conditions too stringent; 8 stopped on request; -2, -3 no feasible point.
    if (code == -3 || code == -2) {
      result.status = QpStatus::kInfeasible;  // inconsistent constraints / no feasible point
    } else if (code == 1 || code == 2 || code == 4) {
      result.status = QpStatus::kSolved;
    } else if (code == 5 || code == 7) {
      result.status = QpStatus::kNotConverged;
    } else {
      result.status = QpStatus::kFailed;
    }
    return result;
  }

 private:
  void Allocate(int n) {
    variables_ = n;
    capacity_ = 0;
    alglib::minqpcreate(n, state_);
    h_.setlength(n, n);
    g_.setlength(n);
    lower_.setlength(n);
    upper_.setlength(n);
    x_.setlength(n);
    alglib::real_1d_array scale;
    scale.setlength(n);
    for (int i = 0; i < n; ++i) scale(i) = 1.0;
    alglib::minqpsetscale(state_, scale);
    if (settings_.algorithm == AlglibAlgorithm::kBleic) {
      alglib::minqpsetalgobleic(state_, 0.0, 0.0, settings_.step_tolerance, settings_.max_iterations);
    } else {
      alglib::minqpsetalgodenseipm(state_, settings_.ipm_tolerance);
    }
  }

  AlglibQpSettings settings_;
  int variables_ = -1;
  int capacity_ = 0;
  alglib::minqpstate state_;
  alglib::minqpreport report_;
  alglib::real_2d_array h_, a_;
  alglib::real_1d_array g_, lower_, upper_, al_, au_, x_;
};

}  // namespace

std::unique_ptr<QpSolver> MakeAlglibQpSolver(const AlglibQpSettings& settings) {
  return std::make_unique<AlglibQpSolver>(settings);
}

}  // namespace carrot
