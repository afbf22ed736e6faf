#pragma once
// A small dense convex QP:  minimise 0.5 z^T H z + g^T z
//   subject to  lower <= A z <= upper  (rows), and  z_lower <= z <= z_upper.
// The LMPC builds one; ALGLIB solves it in the loop and IPOPT solves the same problem as a
// reference in the benchmark. Infinite bounds are +-infinity.
#include <Eigen/Core>
#include <string>

namespace carrot {

struct QpProblem {
  Eigen::MatrixXd hessian;          // n x n, symmetric positive semi-definite
  Eigen::VectorXd gradient;         // n
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> constraints;  // rows_capacity x n; first `rows` used
  Eigen::VectorXd lower;            // rows_capacity
  Eigen::VectorXd upper;            // rows_capacity
  Eigen::VectorXd variable_lower;   // n
  Eigen::VectorXd variable_upper;   // n
  int rows = 0;

  void Resize(int variables, int rows_capacity);
  int variables() const { return static_cast<int>(gradient.size()); }
  double Objective(const Eigen::VectorXd& z) const;
  // Largest violation of any row or bound at z (0 when feasible).
  double MaxViolation(const Eigen::VectorXd& z) const;
};

// kSolved: the solver's convergence test passed. kNotConverged: it stopped before that test
// (iteration limit, or tolerances it could not reach) with an answer that is not proven optimal.
enum class QpStatus { kSolved, kNotConverged, kInfeasible, kFailed };
const char* QpStatusName(QpStatus status);

struct QpResult {
  QpStatus status = QpStatus::kFailed;
  int iterations = 0;
  std::string detail;  // solver's own termination code / message
};

}  // namespace carrot
