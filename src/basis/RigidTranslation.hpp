#pragma once
// Basis stage: the weights r of a rigid unit horizontal translation, sum_k r_k xi_k(z) = 1 and
// sum_k r_k xi_k'(z) = 0 on 0 <= z <= L (issue 20: the ground's motion in the basis). Exact on elastic soil,
// where the basis holds {1, z} (paper sets) or the Hermite node values (elements); found by least squares at
// 4Q + 8 heights and checked (NumericalError above 1e-8); on rigid soil (W(0) = W'(0) = 0) there is none:
// InputError naming `origin` and `key`.
#include <Eigen/Dense>
#include <string>

#include "basis/BeamBasis.hpp"

namespace monotower {

Eigen::VectorXd rigid_translation(const BeamBasis& basis, bool rigid_soil, const std::string& origin,
                                  const std::string& key);

}  // namespace monotower
