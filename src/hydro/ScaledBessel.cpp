// Exponentially scaled modified Bessel functions of orders 0 and 1 for the Trefftz solutions (64), (66):
// the radial functions I_1(s r), K_1(K_j r) of the internal and external potentials are formed from
// e^-x I(x) and e^x K(x) so that no ratio overflows.
#include "hydro/ScaledBessel.hpp"

#include <math.h>

#include <algorithm>
#include <cmath>

#include "core/Constants.hpp"
#include "core/Errors.hpp"

namespace monotower {
namespace waves {
namespace {
constexpr double kEuler = 0.57721566490153286061;
}  // namespace

namespace {
// Steed's continued fraction CF2 with Temme's normalisation (Numerical Recipes 6.7, bessik, mu = 0):
// e^x K_0 and e^x K_1 together, converging for x >= 2 (used to build the Chebyshev tables below).
void k01_cf2(double x, double& k0e, double& k1e) {
  double b = 2.0 * (1.0 + x), dd = 1.0 / b, h = dd, delh = dd, q1 = 0.0, q2 = 1.0;
  const double a1 = 0.25;
  double q = a1, c = a1, a = -a1, s = 1.0 + q * delh;
  for (int i = 2; i < 100000; ++i) {
    a -= 2.0 * (i - 1);
    c = -a * c / i;
    const double qnew = (q1 - b * q2) / a;
    q1 = q2;
    q2 = qnew;
    q += c * qnew;
    b += 2.0;
    dd = 1.0 / (b + a * dd);
    delh = (b * dd - 1.0) * delh;
    h += delh;
    const double dels = q * delh;
    s += dels;
    if (std::abs(dels) < 1e-17 * std::abs(s)) break;
  }
  h = a1 * h;
  k0e = std::sqrt(kPi / (2.0 * x)) / s;
  k1e = k0e * (x + 0.5 - h) / x;
}

// Chebyshev tables of sqrt(x) f_{0,1}(x) for a pair of scaled Bessel functions on [2,4], [4,8], [8,16],
// [16,32] (degree 26 each: the nearest singularity, x = 0, puts the Bernstein ellipse at rho = 5.8, so the
// error is ~5.8^-26 ~ 1e-20), built once from the slower reference evaluation `pair`.
struct ChebyshevPairTables {
  static constexpr int kPieces = 4, kDegree = 27;
  double c0[kPieces][kDegree], c1[kPieces][kDegree];
  explicit ChebyshevPairTables(void (*pair)(double, double&, double&)) {
    for (int p = 0; p < kPieces; ++p) {
      const double a = 2.0 * std::ldexp(1.0, p), b = 2.0 * a;
      double f0[kDegree], f1[kDegree];
      for (int k = 0; k < kDegree; ++k) {
        const double t = std::cos(kPi * (k + 0.5) / kDegree), x = 0.5 * (a + b) + 0.5 * (b - a) * t;
        double v0, v1;
        pair(x, v0, v1);
        f0[k] = std::sqrt(x) * v0;
        f1[k] = std::sqrt(x) * v1;
      }
      for (int j = 0; j < kDegree; ++j) {
        double s0 = 0.0, s1 = 0.0;
        for (int k = 0; k < kDegree; ++k) {
          const double w = std::cos(kPi * j * (k + 0.5) / kDegree);
          s0 += f0[k] * w;
          s1 += f1[k] * w;
        }
        c0[p][j] = 2.0 * s0 / kDegree;
        c1[p][j] = 2.0 * s1 / kDegree;
      }
    }
  }
  // Clenshaw on the table of the piece [2^(p+1), 2^(p+2)] holding x (2 <= x < 32); undoes the sqrt(x).
  void evaluate(double x, double& v0, double& v1) const {
    const int p = std::min(kPieces - 1, std::max(0, static_cast<int>(std::log2(x * 0.5))));
    const double a = 2.0 * std::ldexp(1.0, p), b = 2.0 * a, t = (2.0 * x - a - b) / (b - a), t2 = 2.0 * t;
    double b0 = 0.0, b1 = 0.0, d0 = 0.0, d1 = 0.0;
    for (int j = kDegree - 1; j >= 1; --j) {
      const double nb = t2 * b0 - b1 + c0[p][j];
      b1 = b0;
      b0 = nb;
      const double nd = t2 * d0 - d1 + c1[p][j];
      d1 = d0;
      d0 = nd;
    }
    const double sx = 1.0 / std::sqrt(x);
    v0 = (t * b0 - b1 + 0.5 * c0[p][0]) * sx;
    v1 = (t * d0 - d1 + 0.5 * c1[p][0]) * sx;
  }
};

// Hankel's asymptotic sums for nu = 0, 1 (A&S 9.7.1, 9.7.2): s_nu = sum_k sign^k a_k(nu) / x^k with
// a_k(nu) = prod_{i=1..k} (4 nu^2 - (2i-1)^2) / (k! 8^k); sign = +1 for e^x K_nu, -1 for e^-x I_nu.
// At x >= 32 the terms reach 1e-17 long before the series starts to diverge (k ~ 2x).
void hankel_series(double x, double sign, double& s0, double& s1) {
  double t0 = 1.0, t1 = 1.0;
  s0 = 1.0;
  s1 = 1.0;
  for (int k = 1; k < 60; ++k) {
    const double o = (2.0 * k - 1.0) * (2.0 * k - 1.0), den = k * 8.0 * x;
    t0 *= sign * (0.0 - o) / den;
    t1 *= sign * (4.0 - o) / den;
    s0 += t0;
    s1 += t1;
    if (std::abs(t0) < 1e-17 && std::abs(t1) < 1e-17) break;
  }
}
using K01Tables = ChebyshevPairTables;  // sqrt(x) e^x K_{0,1}(x), from Steed's continued fraction

const K01Tables& k01_tables() {
  static const K01Tables tables(k01_cf2);
  return tables;
}
}  // namespace

void bessel_k01_scaled(double x, double& k0e, double& k1e) {
  if (!(x > 0.0)) throw NumericalError("bessel_k01_scaled: x must be > 0");
  if (x <= 2.0) {
    // A&S 9.6.13 and 9.6.11 (n = 1): with t = x^2/4,
    //   K_0 = -(ln(x/2) + gamma) I_0 + sum_{k>=1} H_k t^k/(k!)^2,
    //   K_1 = 1/x + ln(x/2) I_1 - (x/4) sum_{k>=0} (psi(k+1) + psi(k+2)) t^k/(k!(k+1)!),
    //   psi(k+1) = -gamma + H_k.
    const double t = 0.25 * x * x, lx = std::log(0.5 * x);
    double term0 = 1.0, term1 = 1.0;  // t^k/(k!)^2, t^k/(k!(k+1)!)
    double i0 = 1.0, i1s = 1.0, s0 = 0.0, s1 = -2.0 * kEuler + 1.0, H = 0.0;
    for (int k = 1; k < 40; ++k) {
      term0 *= t / (static_cast<double>(k) * k);
      term1 *= t / (static_cast<double>(k) * (k + 1));
      H += 1.0 / k;
      i0 += term0;
      i1s += term1;
      s0 += H * term0;
      s1 += (-2.0 * kEuler + 2.0 * H + 1.0 / (k + 1)) * term1;
      if (term0 < 1e-18 * i0) break;
    }
    const double i1 = 0.5 * x * i1s;
    const double K0 = -(lx + kEuler) * i0 + s0;
    const double K1 = 1.0 / x + lx * i1 - 0.25 * x * s1;
    const double e = std::exp(x);
    k0e = K0 * e;
    k1e = K1 * e;
    return;
  }
  if (x < 32.0) {
    k01_tables().evaluate(x, k0e, k1e);
    return;
  }
  // Hankel's asymptotic series (A&S 9.7.2): e^x K_nu(x) ~ sqrt(pi/2x) sum_k a_k(nu) / x^k,
  // a_k = prod_{i=1..k} (4 nu^2 - (2i-1)^2) / (k! 8^k); at x >= 32 the terms reach 1e-17 long before
  // the series starts to diverge (k ~ 2x).
  hankel_series(x, 1.0, k0e, k1e);
  const double f = std::sqrt(kPi / (2.0 * x));
  k0e *= f;
  k1e *= f;
}

namespace {
// e^{-x} I_0(x), e^{-x} I_1(x) by their power series (all terms positive: no cancellation), for the tables.
void i01_series(double x, double& i0e, double& i1e) {
  const double t = 0.25 * x * x;
  double term0 = 1.0, term1 = 1.0, s0 = 1.0, s1 = 1.0;
  for (int k = 1; k < 400; ++k) {
    term0 *= t / (static_cast<double>(k) * k);
    term1 *= t / (static_cast<double>(k) * (k + 1));
    s0 += term0;
    s1 += term1;
    if (term0 < 1e-18 * s0 && term1 < 1e-18 * s1) break;
  }
  const double e = std::exp(-x);
  i0e = s0 * e;
  i1e = 0.5 * x * s1 * e;
}

using I01Tables = ChebyshevPairTables;  // sqrt(x) e^{-x} I_{0,1}(x), from the power series

const I01Tables& i01_tables() {
  static const I01Tables tables(i01_series);
  return tables;
}
}  // namespace

void bessel_i01_scaled(double x, double& i0e, double& i1e) {
  if (!(x >= 0.0)) throw NumericalError("bessel_i01_scaled: x must be >= 0");
  if (x <= 2.0) {
    i01_series(x, i0e, i1e);
    return;
  }
  if (x < 32.0) {
    i01_tables().evaluate(x, i0e, i1e);
    return;
  }
  // A&S 9.7.1: e^{-x} I_nu(x) ~ (2 pi x)^{-1/2} sum_k (-1)^k a_k(nu) / x^k.
  hankel_series(x, -1.0, i0e, i1e);
  const double f = 1.0 / std::sqrt(2.0 * kPi * x);
  i0e *= f;
  i1e *= f;
}

void hankel_pair(int m, double x, std::complex<double>& h, std::complex<double>& hd) {
  // glibc's j0, j1, y0, y1 (POSIX <math.h>; a few ulp, glibc manual "Errors in Math Functions"): the
  // general-order std::cyl_bessel_j / cyl_neumann cost ~5x more and were a fifth of a Trefftz solve.
  const std::complex<double> h0(::j0(x), ::y0(x));
  const std::complex<double> h1(::j1(x), ::y1(x));
  if (m == 0) {
    h = h0;
    hd = -h1;
  } else {
    h = h1;
    hd = h0 - h1 / x;
  }
}

void bessel_k_scaled_pair(int m, double x, double& k, double& kd) {
  double k0e, k1e;
  bessel_k01_scaled(x, k0e, k1e);
  if (m == 0) {
    k = k0e;
    kd = -k1e;  // K_0' = -K_1
  } else {
    k = k1e;
    kd = -k0e - k1e / x;  // K_1' = -K_0 - K_1/x
  }
}

}  // namespace waves
}  // namespace monotower
