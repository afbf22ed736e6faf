// A verified warm start for a sequence of closely related QPs (the LMPC re-solves at 20 Hz).
//
// Between two re-solves the optimal active set rarely changes. Given the rows that were active
// at the previous optimum, the equality-constrained QP on those rows is one small KKT solve;
// if its answer is feasible for every row and every multiplier has the sign of its bound, it
// satisfies the KKT conditions of the convex QP and is therefore its optimum (unique, as the
// LMPC's Hessian is positive definite). Otherwise the wrapped solver runs as usual and its
// active set is remembered for the next call. The shortcut never returns an unverified point.
#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "carrot/mpc/qp_solvers.h"

namespace carrot {
namespace {

constexpr double kActiveTolerance = 1e-7;   // a row within this of a bound is active
constexpr double kFeasibleTolerance = 1e-9; // accepted row violation of the shortcut answer
constexpr double kSignTolerance = 1e-9;     // accepted wrong-sign multiplier
constexpr int kMaxKkt = 32;                 // KKT systems up to this size live on the stack

using KktMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxKkt, kMaxKkt>;
using KktVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxKkt, 1>;

struct ActiveRow {
  int index;    // row index, or -(variable + 1) for a variable bound
  bool upper;   // at its upper bound (else lower)
};

class ActiveSetShortcut final : public QpSolver {
 public:
  explicit ActiveSetShortcut(std::unique_ptr<QpSolver> inner) : inner_(std::move(inner)) {}

  QpResult Solve(const QpProblem& problem, bool warm_start, Eigen::VectorXd* solution) override {
    if (warm_start && have_active_ && TryActiveSet(problem, solution)) {
      QpResult result;
      result.status = QpStatus::kSolved;
      result.detail = "previous active set verified (KKT)";
      return result;
    }
    const QpResult result = inner_->Solve(problem, warm_start, solution);
    have_active_ = result.status == QpStatus::kSolved;
    if (have_active_) RecordActiveSet(problem, *solution);
    return result;
  }

 private:
  void RecordActiveSet(const QpProblem& p, const Eigen::VectorXd& z) {
    active_.clear();
    for (int r = 0; r < p.rows; ++r) {
      const double value = p.constraints.row(r).dot(z);
      const double scale = 1.0 + std::abs(value);
      if (std::isfinite(p.lower(r)) && std::abs(value - p.lower(r)) <= kActiveTolerance * scale) {
        active_.push_back({r, false});
      } else if (std::isfinite(p.upper(r)) && std::abs(value - p.upper(r)) <= kActiveTolerance * scale) {
        active_.push_back({r, true});
      }
    }
    for (int i = 0; i < p.variables(); ++i) {
      if (std::isfinite(p.variable_lower(i)) && std::abs(z(i) - p.variable_lower(i)) <= kActiveTolerance) {
        active_.push_back({-(i + 1), false});
      } else if (std::isfinite(p.variable_upper(i)) && std::abs(z(i) - p.variable_upper(i)) <= kActiveTolerance) {
        active_.push_back({-(i + 1), true});
      }
    }
  }

  bool TryActiveSet(const QpProblem& p, Eigen::VectorXd* solution) {
    const int n = p.variables();
    const int m = static_cast<int>(active_.size());
    if (n + m > kMaxKkt) return false;
    for (const ActiveRow& a : active_) {
      if (a.index >= p.rows) return false;  // the problem has fewer rows now
    }
    kkt_.setZero(n + m, n + m);
    rhs_.setZero(n + m);
    kkt_.topLeftCorner(n, n) = p.hessian;
    rhs_.head(n) = -p.gradient;
    for (int k = 0; k < m; ++k) {
      const ActiveRow& a = active_[k];
      if (a.index >= 0) {
        kkt_.block(n + k, 0, 1, n) = p.constraints.row(a.index);
        rhs_(n + k) = a.upper ? p.upper(a.index) : p.lower(a.index);
      } else {
        const int i = -a.index - 1;
        kkt_(n + k, i) = 1.0;
        rhs_(n + k) = a.upper ? p.variable_upper(i) : p.variable_lower(i);
      }
      if (!std::isfinite(rhs_(n + k))) return false;
    }
    kkt_.topRightCorner(n, m) = kkt_.bottomLeftCorner(m, n).transpose();
    lu_.compute(kkt_);
    if (lu_.rank() < n + m) return false;
    x_ = lu_.solve(rhs_);
    const auto z = x_.head(n);
    // Multipliers of H z + g + A_W^T lambda = 0: lambda <= 0 at a lower bound, >= 0 at an upper one.
    for (int k = 0; k < m; ++k) {
      const double lambda = x_(n + k);
      if (active_[k].upper ? lambda < -kSignTolerance : lambda > kSignTolerance) return false;
    }
    candidate_ = z;  // the warm start in *solution stays untouched unless the answer is verified
    if (p.MaxViolation(candidate_) > kFeasibleTolerance) return false;
    *solution = candidate_;
    return true;
  }

  std::unique_ptr<QpSolver> inner_;
  std::vector<ActiveRow> active_;
  bool have_active_ = false;
  KktMatrix kkt_;
  KktVector rhs_, x_;
  Eigen::VectorXd candidate_;
  Eigen::FullPivLU<KktMatrix> lu_;
};

}  // namespace

std::unique_ptr<QpSolver> MakeActiveSetShortcut(std::unique_ptr<QpSolver> inner) {
  return std::make_unique<ActiveSetShortcut>(std::move(inner));
}

}  // namespace carrot
