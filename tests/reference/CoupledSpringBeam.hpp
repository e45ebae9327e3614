#pragma once
// @file CoupledSpringBeam.hpp
// @brief Independent reference (tests only, includes nothing from src/): the closed-form frequency
//        equation of a uniform Euler-Bernoulli cantilever on a coupled lateral-rocking base, with a tip mass.
//
// PROBLEM (z up from the base z = 0 to the free top z = L; no axial force)
//   EI W'''' = m omega^2 W,  W = a cos(b z) + c sin(b z) + e cosh(b z) + f sinh(b z),  b^4 = m omega^2 / EI.
//   Energy: U = 1/2 int EI W''^2 + 1/2 [W0 W0'] K [W0 W0']^T, T = 1/2 int m W_t^2 + 1/2 [W0 W0']_t S
//   [W0 W0']_t^T + 1/2 M W(L)_t^2, with K = [[K11, K15], [K15, K55]] and S = [[S11, S15], [S15, S55]] the
//   base's mass matrix (support mass, inertia, added mass). Its boundary terms give, with D = K - omega^2 S,
//     z = 0:  EI W'''(0) + D11 W(0) + D15 W'(0) = 0,    -EI W''(0) + D15 W(0) + D55 W'(0) = 0,
//     z = L:  W''(L) = 0,                                  EI W'''(L) + omega^2 M W(L) = 0.
//   The four rows in (a, c, e, f) form a 4 x 4 matrix; omega is an eigenfrequency where its determinant
//   vanishes.
// METHOD
//   A scan of the determinant's sign on a fine grid of b L (0.02 steps up to the requested count), then
//   bisection of each sign change to the last bit (~60 halvings). Spurious sign changes at poles do not
//   occur: every entry is finite for finite b.
#include <cmath>
#include <vector>

namespace reference {

struct CoupledSpringBeam {
  double length = 0, mass_per_length = 0, bending_stiffness = 0, tip_mass = 0;  // L, m, EI, M
  double k11 = 0, k15 = 0, k55 = 0;  // base stiffness, N/m, N/rad, N m/rad
  double s11 = 0, s15 = 0, s55 = 0;  // base mass matrix, kg, kg m, kg m^2
};

/// The first `count` angular frequencies (rad/s).
inline std::vector<double> coupled_spring_frequencies(const CoupledSpringBeam& p, int count) {
  const double L = p.length, EI = p.bending_stiffness, m = p.mass_per_length;
  const auto det = [&](double bl) {
    const double b = bl / L, w2 = EI * std::pow(b, 4) / m;
    const double d11 = p.k11 - w2 * p.s11, d15 = p.k15 - w2 * p.s15, d55 = p.k55 - w2 * p.s55;
    // Columns: cos, sin, cosh, sinh; rows: the four boundary conditions above. Values and derivatives at 0:
    //   cos: (1, 0, -b^2, 0)  sin: (0, b, 0, -b^3)  cosh: (1, 0, b^2, 0)  sinh: (0, b, 0, b^3)
    const double b2 = b * b, b3 = b2 * b, c = std::cos(bl), s = std::sin(bl), ch = std::cosh(bl),
                 sh = std::sinh(bl);
    long double a[4][4] = {{d11, EI * (-b3) + d15 * b, d11, EI * b3 + d15 * b},
                           {EI * b2 + d15, d55 * b, -EI * b2 + d15, d55 * b},
                           {-b2 * c, -b2 * s, b2 * ch, b2 * sh},
                           {EI * b3 * s + w2 * p.tip_mass * c, -EI * b3 * c + w2 * p.tip_mass * s,
                            EI * b3 * sh + w2 * p.tip_mass * ch, EI * b3 * ch + w2 * p.tip_mass * sh}};
    // Gaussian elimination with partial pivoting: the determinant.
    long double d = 1;
    for (int k = 0; k < 4; ++k) {
      int piv = k;
      for (int i = k + 1; i < 4; ++i)
        if (std::fabs(a[i][k]) > std::fabs(a[piv][k])) piv = i;
      if (a[piv][k] == 0) return 0.0L;
      if (piv != k) {
        for (int j = 0; j < 4; ++j) std::swap(a[k][j], a[piv][j]);
        d = -d;
      }
      d *= a[k][k];
      for (int i = k + 1; i < 4; ++i) {
        const long double f = a[i][k] / a[k][k];
        for (int j = k; j < 4; ++j) a[i][j] -= f * a[k][j];
      }
    }
    return d;
  };
  std::vector<double> out;
  double lo = 1e-3, dlo = static_cast<double>(det(lo));
  for (double bl = lo + 0.02; static_cast<int>(out.size()) < count && bl < 200; bl += 0.02) {
    const double dhi = static_cast<double>(det(bl));
    if ((dlo < 0) != (dhi < 0)) {
      double a = lo, b = bl, da = dlo;
      for (int it = 0; it < 200 && b - a > 1e-15 * b; ++it) {
        const double mid = 0.5 * (a + b), dm = static_cast<double>(det(mid));
        if ((dm < 0) == (da < 0))
          a = mid, da = dm;
        else
          b = mid;
      }
      const double beta = 0.5 * (a + b) / L;
      out.push_back(beta * beta * std::sqrt(EI / m));
    }
    lo = bl, dlo = dhi;
  }
  return out;
}

}  // namespace reference
