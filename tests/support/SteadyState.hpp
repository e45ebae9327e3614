#pragma once
// Shared by the regular-wave tests: the steady-state complex amplitude of a sampled history, and the
// relative mismatch of two histories.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

namespace monotower::testing {

/// Least-squares fit y = A cos wt + B sin wt + C over t >= start; returns (A + i B) / a, so that
/// y ~ a Re{z e^{-i w t}} (the transfer function of `rao` for a wave of amplitude a).
template <class Values>
std::complex<double> steady_amplitude(const std::vector<double>& t, const Values& y, double w, double start,
                                      double a) {
  Eigen::Matrix3d n = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < start) continue;
    const Eigen::Vector3d row(std::cos(w * t[i]), std::sin(w * t[i]), 1.0);
    n += row * row.transpose();
    rhs += row * y[static_cast<Eigen::Index>(i)];
  }
  const Eigen::Vector3d c = n.ldlt().solve(rhs);
  return std::complex<double>(c(0) / a, c(1) / a);  // Re{z e^{-i w t}} = Re z cos + Im z sin
}

/// max_i |y_i - ref_i| / max_i |ref_i|.
template <class Values>
double relative_mismatch(const Values& y, const std::vector<double>& ref) {
  double num = 0, den = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    num = std::max(num, std::abs(y[static_cast<Eigen::Index>(i)] - ref[i]));
    den = std::max(den, std::abs(ref[i]));
  }
  return num / den;
}

}  // namespace monotower::testing
