#pragma once
// The generalised symmetric-definite eigenproblem A x = lambda B x (A symmetric, B SPD), solved so that
// it keeps its digits when the entries span many orders (caisson and soil terms 1e5 times the tower's,
// a top mass thousands of times the beam's): symmetric diagonal scaling, Cholesky of the scaled stiffness
// A and the inverted problem B x = (1/lambda) A x, so the longest periods keep full relative accuracy;
// a Cholesky of B is the fallback when A is indefinite (a buckled or unstable configuration).
#include <Eigen/Dense>

namespace monotower {

struct EigenPairs {
  Eigen::VectorXd values;   // lambda = sigma^2, ascending
  Eigen::MatrixXd vectors;  // columns, B-orthonormal
};

/// Throws NumericalError when B is not positive definite.
EigenPairs solve_symmetric_definite(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);

}  // namespace monotower
