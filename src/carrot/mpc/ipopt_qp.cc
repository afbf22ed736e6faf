#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <cmath>
#include <limits>

#include "carrot/mpc/ipopt_dense.h"
#include "carrot/mpc/qp_solvers.h"

namespace carrot {
namespace {

constexpr double kIpoptInfinity = 2e19;  // IPOPT reads |bound| >= 1e19 as no bound

double ToIpoptBound(double value) {
  if (value == std::numeric_limits<double>::infinity()) return kIpoptInfinity;
  if (value == -std::numeric_limits<double>::infinity()) return -kIpoptInfinity;
  return value;
}

// The QP as an IPOPT problem: constant Jacobian (the rows of A) and constant Hessian (H).
class QpNlp final : public Ipopt::TNLP {
 public:
  QpNlp(const QpProblem& problem, const Eigen::VectorXd* start, Eigen::VectorXd* solution)
      : problem_(problem), start_(start), solution_(solution) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_hess,
                    IndexStyleEnum& style) override {
    return ipopt_dense::NlpInfo(problem_.variables(), problem_.rows, n, m, nnz_jac, nnz_hess, style);
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override {
    for (int i = 0; i < n; ++i) {
      x_l[i] = ToIpoptBound(problem_.variable_lower(i));
      x_u[i] = ToIpoptBound(problem_.variable_upper(i));
    }
    for (int r = 0; r < m; ++r) {
      g_l[r] = ToIpoptBound(problem_.lower(r));
      g_u[r] = ToIpoptBound(problem_.upper(r));
    }
    return true;
  }

  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool, Ipopt::Number*, Ipopt::Number*,
                          Ipopt::Index, bool, Ipopt::Number*) override {
    if (init_x) {
      for (int i = 0; i < n; ++i) x[i] = (start_ && start_->size() == n) ? (*start_)(i) : 0.0;
    }
    return true;
  }

  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& value) override {
    const Eigen::Map<const Eigen::VectorXd> z(x, n);
    value = problem_.Objective(z);
    return true;
  }

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad) override {
    const Eigen::Map<const Eigen::VectorXd> z(x, n);
    Eigen::Map<Eigen::VectorXd>(grad, n) = problem_.hessian * z + problem_.gradient;
    return true;
  }

  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Number* g) override {
    const Eigen::Map<const Eigen::VectorXd> z(x, n);
    Eigen::Map<Eigen::VectorXd>(g, m) = problem_.constraints.topRows(m) * z;
    return true;
  }

  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number*, bool, Ipopt::Index m, Ipopt::Index, Ipopt::Index* rows,
                  Ipopt::Index* cols, Ipopt::Number* values) override {
    if (values == nullptr) {
      ipopt_dense::JacobianStructure(m, n, rows, cols);
    } else {
      ipopt_dense::JacobianValues(problem_.constraints.topRows(m), values);
    }
    return true;
  }

  bool eval_h(Ipopt::Index n, const Ipopt::Number*, bool, Ipopt::Number obj_factor, Ipopt::Index, const Ipopt::Number*,
              bool, Ipopt::Index, Ipopt::Index* rows, Ipopt::Index* cols, Ipopt::Number* values) override {
    if (values == nullptr) {
      ipopt_dense::HessianStructure(n, rows, cols);
    } else {
      ipopt_dense::HessianValues(problem_.hessian, obj_factor, values);
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    *solution_ = Eigen::Map<const Eigen::VectorXd>(x, n);
  }

 private:
  const QpProblem& problem_;
  const Eigen::VectorXd* start_;
  Eigen::VectorXd* solution_;
};

class IpoptQpSolver final : public QpSolver {
 public:
  explicit IpoptQpSolver(const IpoptQpSettings& settings) : app_(new Ipopt::IpoptApplication()) {
    app_->Options()->SetIntegerValue("print_level", 0);
    app_->Options()->SetStringValue("sb", "yes");
    app_->Options()->SetNumericValue("tol", settings.tolerance);
    app_->Options()->SetIntegerValue("max_iter", settings.max_iterations);
    app_->Options()->SetStringValue("hessian_constant", "yes");
    app_->Options()->SetStringValue("jac_c_constant", "yes");
    app_->Options()->SetStringValue("jac_d_constant", "yes");
    app_->Options()->SetStringValue("mu_strategy", "adaptive");
    initialised_ = app_->Initialize() == Ipopt::Solve_Succeeded;
  }

  QpResult Solve(const QpProblem& problem, bool warm_start, Eigen::VectorXd* solution) override {
    QpResult result;
    if (!initialised_) {
      result.detail = "ipopt failed to initialise";
      return result;
    }
    const Eigen::VectorXd start = warm_start ? *solution : Eigen::VectorXd();
    Ipopt::SmartPtr<Ipopt::TNLP> nlp = new QpNlp(problem, warm_start ? &start : nullptr, solution);
    const Ipopt::ApplicationReturnStatus status = app_->OptimizeTNLP(nlp);
    result.detail = "ipopt status " + std::to_string(static_cast<int>(status));
    Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app_->Statistics();
    if (Ipopt::IsValid(stats)) result.iterations = stats->IterationCount();
    if (status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level) {
      result.status = QpStatus::kSolved;
    } else if (status == Ipopt::Infeasible_Problem_Detected) {
      result.status = QpStatus::kInfeasible;
    } else {
      result.status = QpStatus::kFailed;
    }
    return result;
  }

 private:
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
  bool initialised_ = false;
};

}  // namespace

std::unique_ptr<QpSolver> MakeIpoptQpSolver(const IpoptQpSettings& settings) {
  return std::make_unique<IpoptQpSolver>(settings);
}

}  // namespace carrot
