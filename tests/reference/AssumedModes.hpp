#pragma once
// @file AssumedModes.hpp
// @brief Independent reference (tests only, includes nothing from src/): ElastoDyn's way of computing a
//        tower's bending frequencies, a Rayleigh-Ritz estimate on its assumed mode shapes.
//
// PROBLEM: the tower of section table (fraction x = z / L, m(x), EI(x), linear between stations) clamped at
//   z = 0 with a rigid top body (M, its c.m. z_c above the top, I about the top point) under gravity g.
//   Shapes phi_i(x) = sum_{k=2..6} c_ik x^k (ElastoDyn's TwFAM1Sh(2..6), TwFAM2Sh(..)); the generalised
//     K_ij = int EI phi_i'' phi_j'' dz - int N phi_i' phi_j' dz - M g z_c phi_i'(L) phi_j'(L),
//     M_ij = int m phi_i phi_j dz + M [phi_i phi_j + z_c (phi_i phi_j' + phi_i' phi_j)](L) + I phi_i' phi_j'(L),
//   N(z) = M g + int_z^L m g (the weight above z); the frequencies are those of K q = omega^2 M q.
//   By the Rayleigh-Ritz principle each is an upper bound of the beam's own (the admissible shapes span
//   less than the beam's function space).
// METHOD: composite Simpson rule on 20000 intervals (the integrands are smooth between stations; the rule's
//   error is below 1e-9 relative here), 2 x 2 eigenvalues in closed form.
#include <array>
#include <cmath>
#include <vector>

namespace reference {

struct AssumedModeTower {
  double length = 0, gravity = 0, top_mass = 0, top_cg = 0, top_inertia = 0;
  std::vector<double> fraction, mass_per_length, bending_stiffness;
  std::array<std::array<double, 5>, 2> shapes{};  // coefficients of x^2 .. x^6 of the two shapes
};

/// The two Rayleigh-Ritz frequencies (Hz), ascending.
inline std::array<double, 2> assumed_mode_frequencies(const AssumedModeTower& t) {
  const double L = t.length;
  const auto lin = [&](const std::vector<double>& y, double x) {
    if (x <= t.fraction.front()) return y.front();
    for (std::size_t i = 1; i < t.fraction.size(); ++i)
      if (x <= t.fraction[i]) {
        const double a = t.fraction[i - 1], b = t.fraction[i];
        return b > a ? y[i - 1] + (x - a) / (b - a) * (y[i] - y[i - 1]) : y[i];
      }
    return y.back();
  };
  const auto shape = [&](int i, int d, double x) {
    double s = 0;
    for (int k = 0; k < 5; ++k) {
      const int p = k + 2;
      const double c = t.shapes[i][k];
      if (d == 0) s += c * std::pow(x, p);
      if (d == 1) s += c * p * std::pow(x, p - 1) / L;
      if (d == 2) s += c * p * (p - 1) * std::pow(x, p - 2) / (L * L);
    }
    return s;
  };
  const int n = 20000;  // even
  const double h = L / n;
  // N at the nodes, from the top down (trapezoidal on a linear-by-part m is exact up to the station kinks)
  std::vector<double> N(n + 1);
  N[n] = t.top_mass * t.gravity;
  for (int j = n - 1; j >= 0; --j)
    N[j] = N[j + 1] + 0.5 * h * t.gravity *
                          (lin(t.mass_per_length, j * h / L) + lin(t.mass_per_length, (j + 1) * h / L));
  double K[2][2] = {}, M[2][2] = {};
  for (int j = 0; j <= n; ++j) {
    const double x = j * h / L, w = h / 3 * (j == 0 || j == n ? 1 : (j % 2 ? 4 : 2));
    const double m = lin(t.mass_per_length, x), ei = lin(t.bending_stiffness, x);
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) {
        K[a][b] += w * (ei * shape(a, 2, x) * shape(b, 2, x) - N[j] * shape(a, 1, x) * shape(b, 1, x));
        M[a][b] += w * m * shape(a, 0, x) * shape(b, 0, x);
      }
  }
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {
      const double pa = shape(a, 0, 1), pb = shape(b, 0, 1), sa = shape(a, 1, 1), sb = shape(b, 1, 1);
      K[a][b] -= t.top_mass * t.gravity * t.top_cg * sa * sb;
      M[a][b] += t.top_mass * (pa * pb + t.top_cg * (pa * sb + sa * pb)) + t.top_inertia * sa * sb;
    }
  // det(K - l M) = 0: a l^2 + b l + c = 0
  const double qa = M[0][0] * M[1][1] - M[0][1] * M[1][0];
  const double qb = -(K[0][0] * M[1][1] + K[1][1] * M[0][0] - K[0][1] * M[1][0] - K[1][0] * M[0][1]);
  const double qc = K[0][0] * K[1][1] - K[0][1] * K[1][0];
  const double disc = std::sqrt(qb * qb - 4 * qa * qc);
  const double l1 = (-qb - disc) / (2 * qa), l2 = (-qb + disc) / (2 * qa);
  const double twopi = 2 * 3.14159265358979323846;
  return {std::sqrt(l1) / twopi, std::sqrt(l2) / twopi};
}

}  // namespace reference
