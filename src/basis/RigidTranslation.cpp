// The rigid unit translation in the basis; see RigidTranslation.hpp.
#include "basis/RigidTranslation.hpp"

#include <fmt/core.h>

#include "core/Errors.hpp"

namespace monotower {

Eigen::VectorXd rigid_translation(const BeamBasis& basis, bool rigid_soil, const std::string& origin,
                                  const std::string& key) {
  if (rigid_soil)
    throw InputError(origin, key, "soil.rigid = true",
                     "ground motion needs elastic soil: on rigid soil the basis holds no rigid translation");
  const int q = basis.size(), points = 4 * q + 8;
  const double L = basis.length();
  Eigen::MatrixXd V(2 * points, q);
  Eigen::VectorXd target = Eigen::VectorXd::Zero(2 * points), v, d1, d2;
  for (int i = 0; i < points; ++i) {
    basis.evaluate_all(L * i / (points - 1), v, d1, d2);
    V.row(2 * i) = v.transpose();
    V.row(2 * i + 1) = L * d1.transpose();  // the slope rows scaled to metres over the tower
    target[2 * i] = 1;
  }
  const Eigen::VectorXd r = V.colPivHouseholderQr().solve(target);
  const double residual = (V * r - target).cwiseAbs().maxCoeff();
  if (!(residual < 1e-8))
    throw NumericalError(fmt::format("the basis represents a rigid translation only to {:.3g}", residual));
  return r;
}

}  // namespace monotower
