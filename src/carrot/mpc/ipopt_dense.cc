#include "carrot/mpc/ipopt_dense.h"

namespace carrot::ipopt_dense {

bool NlpInfo(int variables, int rows, Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_hess,
             Ipopt::TNLP::IndexStyleEnum& style) {
  n = variables;
  m = rows;
  nnz_jac = n * m;
  nnz_hess = n * (n + 1) / 2;
  style = Ipopt::TNLP::C_STYLE;
  return true;
}

void JacobianStructure(int m, int n, Ipopt::Index* rows, Ipopt::Index* cols) {
  for (int r = 0, k = 0; r < m; ++r) {
    for (int j = 0; j < n; ++j, ++k) {
      rows[k] = r;
      cols[k] = j;
    }
  }
}

void JacobianValues(const Eigen::Ref<const Eigen::MatrixXd>& jacobian, Ipopt::Number* values) {
  for (int r = 0, k = 0; r < jacobian.rows(); ++r)
    for (int j = 0; j < jacobian.cols(); ++j, ++k) values[k] = jacobian(r, j);
}

void HessianStructure(int n, Ipopt::Index* rows, Ipopt::Index* cols) {
  for (int i = 0, k = 0; i < n; ++i) {
    for (int j = 0; j <= i; ++j, ++k) {
      rows[k] = i;
      cols[k] = j;
    }
  }
}

void HessianValues(const Eigen::Ref<const Eigen::MatrixXd>& hessian, double scale, Ipopt::Number* values) {
  for (int i = 0, k = 0; i < hessian.rows(); ++i)
    for (int j = 0; j <= i; ++j, ++k) values[k] = scale * hessian(i, j);
}

}  // namespace carrot::ipopt_dense
