#include "eigen/SymmetricDefinite.hpp"

#include <cmath>

#include "model/InputError.hpp"

namespace monotower {

EigenPairs solve_symmetric_definite(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  const Eigen::Index n = A.rows();
  Eigen::VectorXd s(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(B(i, i) > 0))
      throw NumericalError("mass matrix M_B is not positive definite (diagonal entry " + std::to_string(i) +
                           " = " + std::to_string(B(i, i)) + ")");
    s[i] = 1.0 / std::sqrt(B(i, i));
  }
  const Eigen::MatrixXd As = s.asDiagonal() * (0.5 * (A + A.transpose())) * s.asDiagonal();
  const Eigen::MatrixXd Bs = s.asDiagonal() * (0.5 * (B + B.transpose())) * s.asDiagonal();
  Eigen::LLT<Eigen::MatrixXd> llt(Bs);
  if (llt.info() != Eigen::Success)
    throw NumericalError("mass matrix M_B is not positive definite (Cholesky failed)");
  // C = L^-1 As L^-T
  Eigen::MatrixXd C = llt.matrixL().solve(As);
  C = llt.matrixL().solve(C.transpose()).transpose();
  C = 0.5 * (C + C.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(C);
  if (es.info() != Eigen::Success) throw NumericalError("symmetric eigen-solver did not converge");
  EigenPairs out;
  out.values = es.eigenvalues();
  Eigen::MatrixXd Y = llt.matrixU().solve(es.eigenvectors());  // L^-T y
  out.vectors = s.asDiagonal() * Y;
  return out;
}

}  // namespace monotower
