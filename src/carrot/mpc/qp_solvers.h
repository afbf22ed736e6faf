#pragma once
// QP solvers behind one small interface; library headers stay in the .cc files.
#include <memory>

#include "carrot/mpc/qp_problem.h"

namespace carrot {

class QpSolver {
 public:
  virtual ~QpSolver() = default;
  // Solves `problem`; `solution` holds the warm start on entry (when `warm_start`) and the result on exit.
  virtual QpResult Solve(const QpProblem& problem, bool warm_start, Eigen::VectorXd* solution) = 0;
};

enum class AlglibAlgorithm { kBleic, kDenseIpm };

struct AlglibQpSettings {
  AlglibAlgorithm algorithm = AlglibAlgorithm::kBleic;  // active set: warm-startable
  double step_tolerance = 1e-9;                         // BLEIC epsx
  double ipm_tolerance = 1e-9;                          // DENSE-IPM eps
  int max_iterations = 200;                             // iteration budget per solve
};

// ALGLIB minqp (BLEIC active set, or dense interior point).
std::unique_ptr<QpSolver> MakeAlglibQpSolver(const AlglibQpSettings& settings = {});

// Wraps `inner`: first tries the previous call's active set with one KKT solve and returns it
// only when the KKT conditions verify it as the optimum; otherwise runs `inner`.
std::unique_ptr<QpSolver> MakeActiveSetShortcut(std::unique_ptr<QpSolver> inner);

struct IpoptQpSettings {
  double tolerance = 1e-8;
  int max_iterations = 200;
};

// IPOPT on the same QP with exact (constant) derivatives; the reference in `carrot bench`.
std::unique_ptr<QpSolver> MakeIpoptQpSolver(const IpoptQpSettings& settings = {});

}  // namespace carrot
