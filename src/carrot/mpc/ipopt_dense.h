#pragma once
// Dense problems in IPOPT's triplet format, shared by the QP adapter (ipopt_qp.cc) and the NMPC
// (nmpc.cc): every entry of the constraint Jacobian and of the Hessian's lower triangle is a
// structural non-zero, listed row by row. Internal to the mpc module (it includes IPOPT).
#include <IpTNLP.hpp>

#include <Eigen/Core>

namespace carrot::ipopt_dense {

// get_nlp_info for n variables and m constraint rows.
bool NlpInfo(int variables, int rows, Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_hess,
             Ipopt::TNLP::IndexStyleEnum& style);
// eval_jac_g's structure (values == nullptr) for an m x n Jacobian.
void JacobianStructure(int m, int n, Ipopt::Index* rows, Ipopt::Index* cols);
void JacobianValues(const Eigen::Ref<const Eigen::MatrixXd>& jacobian, Ipopt::Number* values);
// eval_h's structure for an n x n Hessian, and scale times its lower triangle.
void HessianStructure(int n, Ipopt::Index* rows, Ipopt::Index* cols);
void HessianValues(const Eigen::Ref<const Eigen::MatrixXd>& hessian, double scale, Ipopt::Number* values);

}  // namespace carrot::ipopt_dense
