#include "carrot/mpc/qp_problem.h"

#include <algorithm>

namespace carrot {

void QpProblem::Resize(int variables, int rows_capacity) {
  if (gradient.size() != variables) {
    hessian.setZero(variables, variables);
    gradient.setZero(variables);
    variable_lower.setZero(variables);
    variable_upper.setZero(variables);
  }
  if (constraints.rows() < rows_capacity || constraints.cols() != variables) {
    constraints.setZero(rows_capacity, variables);
    lower.setZero(rows_capacity);
    upper.setZero(rows_capacity);
  }
}

double QpProblem::Objective(const Eigen::VectorXd& z) const { return 0.5 * z.dot(hessian * z) + gradient.dot(z); }

double QpProblem::MaxViolation(const Eigen::VectorXd& z) const {
  double violation = 0.0;
  for (int i = 0; i < rows; ++i) {
    const double value = constraints.row(i).dot(z);
    violation = std::max({violation, lower[i] - value, value - upper[i]});
  }
  for (int j = 0; j < z.size(); ++j)
    violation = std::max({violation, variable_lower[j] - z[j], z[j] - variable_upper[j]});
  return violation;
}

const char* QpStatusName(QpStatus status) {
  switch (status) {
    case QpStatus::kSolved: return "solved";
    case QpStatus::kNotConverged: return "not_converged";
    case QpStatus::kInfeasible: return "infeasible";
    case QpStatus::kFailed: return "failed";
  }
  return "unknown";
}

}  // namespace carrot
