// External sea water by the Trefftz method, Faltinsen & Timokha (2016) section 4.4.
//
// ============================================================================================================
// PROBLEM (eqs. 42c, 46, 47). Horizontal motion in Oyz, v2 = cos(sigma t) W(z) = Re{W e^{-i omega t}}
// (omega = sigma). With the time factor e^{-i omega t} and the velocity amplitude U = -i omega (per unit
// displacement), the sea-water potential is phi_e = Re{ U phi_W(r, z) sin(theta) e^{-i omega t} } with
//   r^2 (phi_rr + phi_zz) + r phi_r - phi = 0 in D_e                                            (46a)
//   g phi_z = omega^2 phi on S0 (z = d),  phi_z = 0 on S4 (z = 0)                               (46b)
//   d phi/dn = W / sqrt(1 + R_e'^2) on S1, S3 (the wall r = R_e(z));
//   d phi/dn = d phi/dz = -r W'(l2) on S2 (the caisson roof, r1 < r < r2, z = l2)             (46c)
//   outgoing waves (Sommerfeld) as r -> infinity (errata 6: the paper prints r -> 0)             (47)
// with n the normal out of the structure into the water. Comparing with (42c),
//   phi_W = psi_W - i psibar_W:
// psi is the added-mass component and psibar the damping component; the paper's Sommerfeld form (47)
// d psi/dr - K psibar -> 0 is the real part of d phi/dr - i K phi -> 0.
//
// FORCES (eqs. 13, 15, 28, 31, 56b). The virtual work of the pressure -rho phi_t on the wall and on the roof
// gives, for the Q basis functions xi_i with data g_i = d phi_i/dn,
//   A_ik + (i/omega) B_ik = -pi rho_w \int_Gamma phi_k g_i r dl
//                         = pi rho_w [ -\int_0^d R_e phi_k xi_i dz + xi_i'(l2) \int_{r1}^{r2} r^2 phi_k dr ],
// whose real part is the sea-water term of (56b) with psi_k and whose imaginary part is
// B_ik = pi rho_w omega \int_Gamma psibar_k g_i r dl (the cos(sigma t) part of (42c)). One complex solution
// gives A and B, and they are then the real and imaginary parts of one function of omega analytic in the
// upper half plane (a causal pair). Signs checked against (43): the wall term enters with -R_e psi and
// the roof term with +r^2 psi W'(l2); the roof data -r W'(l2) of (46c) is the vertical velocity of a roof
// point rotating with the section, and its virtual work is (31).
//
// TREFFTZ REPRESENTATION (66a), complex outgoing form (errata 7):
//   phi_W = sum_{j=0}^{q2} C_j phi_j,  phi_0 = Z_0(z) H1(K r)/H1(K r3),  phi_j = Z_j(z) K_1(K_j r)/K_1(K_j
//   r3), Z_0 = cosh(Kz)/cosh(Kd), K tanh(Kd) = omega^2/g (36a);  Z_j = cos(K_j z), -K_j tan(K_j d) =
//   omega^2/g (36b).
// Each function satisfies (46a), (46b), (47) exactly; the coefficients come from the projective (Galerkin)
// system on the wetted surface Gamma (wall 0 < z < d with R_e(z) varying, and the roof annulus):
//   sum_k C_k m_nk = p_n,  m_nk = \int_0^d R_e [d phi_k/dr - R_e' d phi_k/dz]_{r=R_e} phi_n dz
//                                 + \int_{r1}^{r2} r (d phi_k/dz)(r, l2) phi_n(r, l2) dr          (67a)
//                          p_n = \int_0^d R_e W phi_n dz - W'(l2) \int_{r1}^{r2} r^2 phi_n(r, l2) dr (67b)
// tested with phi_n itself, not its conjugate: by Green's second identity m_nk = m_kn (two outgoing
// functions have no flux between them at infinity), and A + (i/omega) B = -pi rho P^T M^{-1} P is
// complex symmetric, as reciprocity requires.
//
// THE PAPER'S VARIANT (variant = "paper"): (66a) with the real standing function
//   phi_0^P = Z_0 (J1'(Kr3) J1(Kr) + Y1'(Kr3) Y1(Kr)) / (J1'(Kr3)^2 + Y1'(Kr3)^2) = Z_0 Re[H1(Kr)/H1'(Kr3)],
// the real system (67) for psi = c0 phi_0^P + sum c_j phi_j, then (66b)
//   psibar = c0 phibar_0 + sum cbar_j phi_j,  phibar_0 = Z_0 (Y1'J1 - J1'Y1)/(...) = -Z_0
//   Im[H1(Kr)/H1'(Kr3)],
// with the same real c0 and cbar from (39): sum_k cbar_k m_nk = -c0 \int phi_n d phibar_0/dn r dl, n >= 1.
// In complex form this is phi = c0 H1(Kr)/H1'(Kr3) Z_0 + sum (c_j - i cbar_j) phi_j: the propagating
// coefficient is forced to be real relative to H1/H1'(Kr3). That is exact for a uniform cylinder (the
// Z_j are then orthogonal on the wall) and an approximation otherwise.
//
// DAMPING TWO WAYS. Near field: B = omega Im(A + (i/omega) B) from the pressure integral above. Far field:
// phi_k -> a_k Z_0(z) H1(K r) with a_k = C_0k / H1(K r3), and the mean energy flux through a large cylinder,
// P = \int <p u_r> dS = (1/2) rho omega K |U|^2 \int |phi|^2 sin^2(theta) R dtheta dz with
// |H1(KR)|^2 -> 2/(pi K R), equals (1/2) U^T B U for
//   B_ik = 2 rho omega N0 Re(a_i conj(a_k)),  N0 = \int_0^d Z_0^2 dz = d/(2 cosh^2 Kd) + tanh(Kd)/(2K).
// The two agree for the exact solution (Green's identity between phi_k and conj(phi_i)); their difference
// measures how well the truncated sum meets the body condition.
//
// LIMITS. omega -> 0 (rigid lid, d psi/dz = 0 on z = d): (66a) degenerates (K -> 0, the propagating term
// tends to the two-dimensional dipole), so A(0) uses its own Trefftz family r3/r and
// cos(j pi z/d) K_1(j pi r/d); omega -> infinity (psi = 0 on z = d): cos((j - 1/2) pi z/d) K_1(...).
// Both are real; -M is then the Gram matrix of the Dirichlet form over the fluid (Green's first identity:
// \int_Gamma phi_n d phi_k/dn r dl = -\int_fluid grad phi_n . grad phi_k dV / pi), so -M is positive definite
// and A = pi rho P^T (-M)^{-1} P is positive semi-definite.
//
// CONDITIONING. The functions are divided by their value at r3 (as the paper does) with exponentially
// scaled K_1 (K_1(x) = e^{-x} K1e(x)), so no term under- or overflows for any K_j r; the system is scaled
// symmetrically to unit diagonal and solved by column-pivoted QR (LDLT for the limits); the residual is
// checked and returned, with a condition estimate and the body-condition error. Each basis function is
// a separate right-hand side, so the caisson functions (whose A entries are ~1e5 times those of the
// tower functions) cannot pollute the small entries.
// ============================================================================================================
#include "hydro/ExternalTrefftz.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <type_traits>

#include "basis/Quadrature.hpp"
#include "model/InputError.hpp"

namespace monotower {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kEuler = 0.57721566490153286061;
using cd = std::complex<double>;

// Safeguarded Newton on [lo, hi] with f(lo), f(hi) of opposite signs.
template <class F, class DF>
double bracketed_newton(F f, DF df, double lo, double hi) {
  double flo = f(lo);
  double x = 0.5 * (lo + hi);
  for (int it = 0; it < 200; ++it) {
    const double fx = f(x);
    if (fx == 0.0) return x;
    if ((fx < 0.0) == (flo < 0.0)) {
      lo = x;
      flo = fx;
    } else {
      hi = x;
    }
    const double dfx = df(x);
    double xn = dfx != 0.0 ? x - fx / dfx : 0.5 * (lo + hi);
    if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);
    if (std::abs(xn - x) <= 2e-16 * std::abs(xn) || hi - lo <= 2e-16 * std::abs(hi)) return xn;
    x = xn;
  }
  return x;
}

// Z_0 = cosh(Kz)/cosh(Kd) and its derivative, without overflow for large Kd.
void z0_eval(double K, double d, double z, double& v, double& dv) {
  const double e = std::exp(K * (z - d)), a = std::exp(-2.0 * K * z), b = std::exp(-2.0 * K * d);
  v = e * (1.0 + a) / (1.0 + b);
  dv = K * e * (1.0 - a) / (1.0 + b);
}

// H_m(x) = J_m + i Y_m and H_m'(x) together. libstdc++ computes J, Y, J', Y' in one pass (Steed's method,
// std::__detail::__bessel_jn, the routine behind std::cyl_bessel_j and std::cyl_neumann); one call instead
// of four. Above x = 1000 (and on other libraries) the standard functions (with H0' = -H1, H1' = H0 - H1/x).
void hankel_pair(int m, double x, cd& h, cd& hd) {
#if defined(__GLIBCXX__)
  if (x < 1000.0) {
    double J, Y, Jp, Yp;
    std::__detail::__bessel_jn(static_cast<double>(m), x, J, Y, Jp, Yp);
    h = cd(J, Y);
    hd = cd(Jp, Yp);
    return;
  }
#endif
  const cd h0(std::cyl_bessel_j(0.0, x), std::cyl_neumann(0.0, x));
  const cd h1(std::cyl_bessel_j(1.0, x), std::cyl_neumann(1.0, x));
  if (m == 0) {
    h = h0;
    hd = -h1;
  } else {
    h = h1;
    hd = h0 - h1 / x;
  }
}

// e^x K_m(x) and the scaled derivative e^x K_m'(x).
void bessel_k_scaled_pair(int m, double x, double& k, double& kd) {
  double k0e, k1e;
  waves::bessel_k01_scaled(x, k0e, k1e);
  if (m == 0) {
    k = k0e;
    kd = -k1e;  // K_0' = -K_1
  } else {
    k = k1e;
    kd = -k0e - k1e / x;  // K_1' = -K_0 - K_1/x
  }
}
}  // namespace

// ------------------------------------------------------------------------------------------------------------
namespace waves {

double wave_number(double omega, double g, double d) {
  if (!(omega > 0.0) || std::isinf(omega)) throw NumericalError("wave_number: omega must be finite and > 0");
  const double y = omega * omega * d / g;  // x tanh x = y, x = K d   (36a)
  auto f = [y](double x) { return x * std::tanh(x) - y; };
  auto df = [](double x) {
    const double t = std::tanh(x);
    return t + x * (1.0 - t * t);
  };
  double hi = y + std::sqrt(y) + 1.0;
  while (f(hi) < 0.0) hi *= 2.0;
  return bracketed_newton(f, df, 0.0, hi) / d;
}

std::vector<double> evanescent_wave_numbers(double omega, double g, double d, int q) {
  std::vector<double> k(static_cast<std::size_t>(std::max(q, 0)));
  const double y = std::isinf(omega) ? std::numeric_limits<double>::infinity() : omega * omega * d / g;
  for (int j = 1; j <= q; ++j) {
    double x;
    if (y == 0.0) {
      x = j * kPi;
    } else if (std::isinf(y)) {
      x = (j - 0.5) * kPi;
    } else {
      // -x tan x = y on ((j - 1/2) pi, j pi)   (36b); g(x) = x sin x + y cos x has no poles there.
      auto f = [y](double t) { return t * std::sin(t) + y * std::cos(t); };
      auto df = [y](double t) { return std::sin(t) + t * std::cos(t) - y * std::sin(t); };
      x = bracketed_newton(f, df, (j - 0.5) * kPi, j * kPi);
    }
    k[static_cast<std::size_t>(j - 1)] = x / d;
  }
  return k;
}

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

// Chebyshev tables of sqrt(x) e^x K_{0,1}(x) on [2,4], [4,8], [8,16], [16,32] (degree 26 each: the nearest
// singularity, x = 0, puts the Bernstein ellipse at rho = 5.8, so the error is ~5.8^-26 ~ 1e-20), built once.
struct K01Tables {
  static constexpr int kPieces = 4, kDegree = 27;
  double c0[kPieces][kDegree], c1[kPieces][kDegree];
  K01Tables() {
    for (int p = 0; p < kPieces; ++p) {
      const double a = 2.0 * std::ldexp(1.0, p), b = 2.0 * a;
      double f0[kDegree], f1[kDegree];
      for (int k = 0; k < kDegree; ++k) {
        const double t = std::cos(kPi * (k + 0.5) / kDegree), x = 0.5 * (a + b) + 0.5 * (b - a) * t;
        double k0e, k1e;
        k01_cf2(x, k0e, k1e);
        f0[k] = std::sqrt(x) * k0e;
        f1[k] = std::sqrt(x) * k1e;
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
};

const K01Tables& k01_tables() {
  static const K01Tables tables;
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
    // Clenshaw on the Chebyshev table of the piece holding x.
    const K01Tables& tb = k01_tables();
    const int p = std::min(K01Tables::kPieces - 1, std::max(0, static_cast<int>(std::log2(x * 0.5))));
    const double a = 2.0 * std::ldexp(1.0, p), b = 2.0 * a, t = (2.0 * x - a - b) / (b - a), t2 = 2.0 * t;
    double b0 = 0.0, b1 = 0.0, d0 = 0.0, d1 = 0.0;
    for (int j = K01Tables::kDegree - 1; j >= 1; --j) {
      const double nb = t2 * b0 - b1 + tb.c0[p][j];
      b1 = b0;
      b0 = nb;
      const double nd = t2 * d0 - d1 + tb.c1[p][j];
      d1 = d0;
      d0 = nd;
    }
    const double sx = 1.0 / std::sqrt(x);
    k0e = (t * b0 - b1 + 0.5 * tb.c0[p][0]) * sx;
    k1e = (t * d0 - d1 + 0.5 * tb.c1[p][0]) * sx;
    return;
  }
  // Hankel's asymptotic series (A&S 9.7.2): e^x K_nu(x) ~ sqrt(pi/2x) sum_k a_k(nu) / x^k,
  // a_k = prod_{i=1..k} (4 nu^2 - (2i-1)^2) / (k! 8^k); at x >= 32 the terms reach 1e-17 long before
  // the series starts to diverge (k ~ 2x).
  double t0 = 1.0, t1 = 1.0, s0 = 1.0, s1 = 1.0;
  for (int k = 1; k < 60; ++k) {
    const double o = (2.0 * k - 1.0) * (2.0 * k - 1.0), den = k * 8.0 * x;
    t0 *= (0.0 - o) / den;
    t1 *= (4.0 - o) / den;
    s0 += t0;
    s1 += t1;
    if (std::abs(t0) < 1e-17 && std::abs(t1) < 1e-17) break;
  }
  const double f = std::sqrt(kPi / (2.0 * x));
  k0e = f * s0;
  k1e = f * s1;
}

double propagating_norm(double K, double d) {
  const double x = K * d;
  const double sech = 2.0 * std::exp(-x) / (1.0 + std::exp(-2.0 * x));
  return 0.5 * d * sech * sech + std::tanh(x) / (2.0 * K);
}

}  // namespace waves

// ------------------------------------------------------------------------------------------------------------
namespace trefftz {

std::vector<Node> wetted_surface(const TowerGeometry& geometry, int points, double max_piece, double k_osc,
                                 double K_surface) {
  const Model& m = geometry.model();
  const double d = m.environment.sea_depth, l2 = m.tower.caisson_height;
  double hmax = max_piece;
  if (k_osc > 0.0) hmax = std::min(hmax, points / (2.0 * k_osc));
  std::vector<double> breaks;
  for (double z : geometry.breakpoints())
    if (z > 0.0 && z < d) breaks.push_back(z);
  if (l2 > 0.0 && l2 < d) breaks.push_back(l2);
  if (K_surface > 0.0) {
    // Graded towards the free surface for Z_0 ~ e^{K (z - d)}.
    for (double s = 1.0 / K_surface; s < d; s *= 2.0) breaks.push_back(d - s);
  }
  std::sort(breaks.begin(), breaks.end());
  std::vector<Node> nodes;
  const QuadratureRule wall = composite_gauss(0.0, d, breaks, points, hmax);
  nodes.reserve(wall.nodes.size() + 64);
  for (std::size_t i = 0; i < wall.nodes.size(); ++i) {
    const double z = wall.nodes[i];
    const double R = geometry.outer_radius(z), Rp = geometry.outer_slope(z);
    Node n;
    n.r = R;
    n.z = z;
    n.weight = wall.weights[i] * R;
    n.n_r = 1.0;
    n.n_z = -Rp;
    n.stretch = std::sqrt(1.0 + Rp * Rp);
    nodes.push_back(n);
  }
  // The horizontal face at l2: the caisson roof S2 when r1 < r2.
  if (l2 > 0.0 && l2 < d) {
    const double r1 = geometry.r1(), r2 = geometry.r2();
    if (std::abs(r2 - r1) > 1e-12 * std::max(r1, r2)) {
      double hface = hmax;
      if (K_surface > 0.0 && K_surface * (d - l2) < 40.0) hface = std::min(hface, points / (2.0 * K_surface));
      const double ra = std::min(r1, r2), rb = std::max(r1, r2);
      const QuadratureRule face = composite_gauss(ra, rb, {}, points, hface);
      for (std::size_t i = 0; i < face.nodes.size(); ++i) {
        Node n;
        n.r = face.nodes[i];
        n.z = l2;
        n.weight = face.weights[i] * n.r;
        n.n_r = 0.0;
        n.n_z = r2 > r1 ? 1.0 : -1.0;
        n.stretch = 1.0;
        n.face = true;
        nodes.push_back(n);
      }
    }
  }
  return nodes;
}

FunctionSet::FunctionSet(int order, Surface surface, double omega, double g, double d, int q, double r_ref)
    : m_(order), q_(q), surface_(surface), omega_(omega), d_(d), r_ref_(r_ref) {
  if (order != 0 && order != 1) throw NumericalError("FunctionSet: order must be 0 or 1");
  if (q < 1) throw NumericalError("FunctionSet: q must be >= 1");
  switch (surface) {
    case Surface::Waves:
      K_ = waves::wave_number(omega, g, d);                 // (36a)
      k_ = waves::evanescent_wave_numbers(omega, g, d, q);  // (36b)
      hankel_pair(m_, K_ * r_ref_, h_ref_, hd_ref_);
      break;
    case Surface::RigidLid:
      if (order == 0) throw NumericalError("FunctionSet: no rigid-lid limit for the axisymmetric problem");
      k_ = waves::evanescent_wave_numbers(0.0, g, d, q);  // j pi / d
      break;
    case Surface::ZeroPotential:
      k_ = waves::evanescent_wave_numbers(std::numeric_limits<double>::infinity(), g, d, q + 1);
      break;
  }
  for (double k : k_) {
    double ke, kd;
    bessel_k_scaled_pair(m_, k * r_ref_, ke, kd);
    ke_ref_.push_back(ke);
  }
}

void FunctionSet::radial(double r, cd* R, cd* dR) const {
  int j = 0;
  if (surface_ == Surface::Waves) {
    // H_m(K r) / H_m(K r3)   (66a, complex outgoing form; (35a) for m = 0)
    cd h, hd;
    hankel_pair(m_, K_ * r, h, hd);
    R[0] = h / h_ref_;
    dR[0] = K_ * hd / h_ref_;
    j = 1;
  } else if (surface_ == Surface::RigidLid) {
    // the j = 0 term of the rigid-lid family: the two-dimensional dipole r3 / r
    R[0] = r_ref_ / r;
    dR[0] = -r_ref_ / (r * r);
    j = 1;
  }
  // K_m(k_j r) / K_m(k_j r3) = e^{-k_j (r - r3)} K_me(k_j r) / K_me(k_j r3)   (66a)
  for (std::size_t i = 0; i < k_.size(); ++i, ++j) {
    const double k = k_[i];
    double ke, kd;
    bessel_k_scaled_pair(m_, k * r, ke, kd);
    const double e = std::exp(-k * (r - r_ref_)) / ke_ref_[i];
    R[j] = ke * e;
    dR[j] = k * kd * e;
  }
}

void FunctionSet::vertical(double z, double* Z, double* dZ) const {
  int j = 0;
  if (surface_ == Surface::Waves) {
    z0_eval(K_, d_, z, Z[0], dZ[0]);  // Z_0 = cosh(Kz)/cosh(Kd)   (36a)
    j = 1;
  } else if (surface_ == Surface::RigidLid) {
    Z[0] = 1.0;
    dZ[0] = 0.0;
    j = 1;
  }
  for (std::size_t i = 0; i < k_.size(); ++i, ++j) {  // Z_j = cos(K_j z)   (36b)
    const double k = k_[i];
    Z[j] = std::cos(k * z);
    dZ[j] = -k * std::sin(k * z);
  }
}

void FunctionSet::evaluate(double r, double z, cd* phi, cd* phi_r, cd* phi_z) const {
  const int n = size();
  std::vector<cd> R(static_cast<std::size_t>(n)), dR(R);
  std::vector<double> Z(static_cast<std::size_t>(n)), dZ(Z);
  radial(r, R.data(), dR.data());
  vertical(z, Z.data(), dZ.data());
  for (std::size_t j = 0; j < static_cast<std::size_t>(n); ++j) {
    phi[j] = Z[j] * R[j];
    phi_r[j] = Z[j] * dR[j];
    phi_z[j] = dZ[j] * R[j];
  }
}

Assembly assemble(const FunctionSet& functions, const std::vector<Node>& nodes) {
  const int n = functions.size(), N = static_cast<int>(nodes.size());
  Assembly a;
  a.phi.resize(N, n);
  a.dphi_dn.resize(N, n);
  a.phi0_im = Eigen::VectorXd::Zero(N);
  a.dphi0_im = Eigen::VectorXd::Zero(N);
  a.weight.resize(N);
  a.stretch.resize(N);
  a.complex0 = functions.surface() == Surface::Waves;
  std::vector<cd> R(static_cast<std::size_t>(n)), dR(R);
  std::vector<double> Z(static_cast<std::size_t>(n)), dZ(Z);
  double last_r = -1.0, last_z = -1.0;
  for (int i = 0; i < N; ++i) {
    const Node& p = nodes[static_cast<std::size_t>(i)];
    // consecutive nodes share r on a wall of constant radius and z on the roof: evaluate once
    if (p.r != last_r) functions.radial(p.r, R.data(), dR.data());
    if (p.z != last_z) functions.vertical(p.z, Z.data(), dZ.data());
    last_r = p.r;
    last_z = p.z;
    for (int j = 0; j < n; ++j) {
      const std::size_t u = static_cast<std::size_t>(j);
      const cd v = Z[u] * R[u], dn = p.n_r * Z[u] * dR[u] + p.n_z * dZ[u] * R[u];
      a.phi(i, j) = v.real();
      a.dphi_dn(i, j) = dn.real();
      if (j == 0) {
        a.phi0_im(i) = v.imag();
        a.dphi0_im(i) = dn.imag();
      }
    }
    a.weight(i) = p.weight;
    a.stretch(i) = p.stretch;
  }
  return a;
}

Eigen::MatrixXcd project(const Assembly& a, const Eigen::MatrixXd& g) {
  // \int_Gamma phi_n g_i r dl for all n, i; only row 0 has an imaginary part.
  const Eigen::MatrixXd re = (a.weight.asDiagonal() * a.phi).transpose() * g;
  Eigen::MatrixXcd out = re.cast<cd>();
  if (a.complex0) {
    const Eigen::RowVectorXd im = (a.weight.cwiseProduct(a.phi0_im)).transpose() * g;
    out.row(0) += cd(0, 1) * im.cast<cd>();
  }
  return out;
}

namespace {
// Solve M X = P with symmetric diagonal scaling; real (LDLT of -M when definite) or complex (QR).
template <class Matrix>
Matrix scaled_solve(const Matrix& M, const Matrix& P, bool definite, double& residual, double& condition,
                    double& backward) {
  const int n = static_cast<int>(M.rows());
  Eigen::VectorXd s(n);
  for (int k = 0; k < n; ++k) {
    const double a = std::abs(M(k, k));
    s(k) = a > 0.0 ? 1.0 / std::sqrt(a) : 1.0;
  }
  const Matrix Ms = s.asDiagonal() * M * s.asDiagonal();
  const Matrix Ps = s.asDiagonal() * P;
  Matrix Y;
  bool done = false;
  if constexpr (std::is_same_v<typename Matrix::Scalar, double>) {
    if (definite) {
      Eigen::LDLT<Eigen::MatrixXd> ldlt(-Ms);
      if (ldlt.info() == Eigen::Success && ldlt.isPositive()) {
        Y = -ldlt.solve(Ps);
        const Eigen::VectorXd D = ldlt.vectorD().cwiseAbs();
        condition = D.maxCoeff() / std::max(D.minCoeff(), 1e-300);
        done = (Ms * Y - Ps).norm() <= 1e-12 * (Ms.norm() * Y.norm() + Ps.norm());
      }
    }
  }
  if (!done) {
    Eigen::ColPivHouseholderQR<Matrix> qr(Ms);
    Y = qr.solve(Ps);
    const auto R = qr.matrixR();
    const double r0 = std::abs(R(0, 0)), rn = std::abs(R(n - 1, n - 1));
    condition = r0 / std::max(rn, 1e-300);
  }
  const Matrix X = s.asDiagonal() * Y;
  const double rn = (M * X - P).norm();
  residual = rn / std::max(P.norm(), 1e-300);
  backward = rn / std::max(M.norm() * X.norm() + P.norm(), 1e-300);
  return X;
}

// A backward-stable solve leaves a backward error of a few epsilon whatever the conditioning; more means the
// factorisation failed (or produced non-finite numbers).
void check_solution(const GalerkinSolution& s, const std::string& what) {
  if (!(s.backward_error <= 1e-10) || !s.coefficients.allFinite()) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "Trefftz Galerkin system %s: backward error %.3g, residual %.3g, condition %.3g",
                  what.c_str(), s.backward_error, s.residual, s.condition);
    throw NumericalError(buf);
  }
}
}  // namespace

GalerkinSolution solve_galerkin(const Assembly& a, const Eigen::MatrixXd& data) {
  // (67a), (67b): M = Phi^T diag(w) dPhi/dn, P = Phi^T diag(w) data (test functions not conjugated).
  // Real products; the complex j = 0 column enters as a rank-one correction of row and column 0.
  const Eigen::MatrixXd wphi = a.weight.asDiagonal() * a.phi;
  const Eigen::MatrixXd Mre = wphi.transpose() * a.dphi_dn;
  GalerkinSolution out;
  out.rhs = project(a, data);
  if (!a.complex0) {
    const Eigen::MatrixXd Mr = 0.5 * (Mre + Mre.transpose());  // symmetric by Green's identity
    const Eigen::MatrixXd X = scaled_solve<Eigen::MatrixXd>(Mr, out.rhs.real(), true, out.residual,
                                                            out.condition, out.backward_error);
    out.coefficients = X.cast<cd>();
  } else {
    Eigen::MatrixXcd M = Mre.cast<cd>();
    const Eigen::VectorXd wim = a.weight.cwiseProduct(a.phi0_im);
    const Eigen::RowVectorXd row = wim.transpose() * a.dphi_dn;  // Im phi_0 against Re dphi_k/dn
    const Eigen::VectorXd col = wphi.transpose() * a.dphi0_im;   // Re phi_n against Im dphi_0/dn
    M.row(0) += cd(0, 1) * row.cast<cd>();
    M.col(0) += cd(0, 1) * col.cast<cd>();
    M(0, 0) -= wim.dot(a.dphi0_im);
    out.coefficients =
        scaled_solve<Eigen::MatrixXcd>(M, out.rhs, false, out.residual, out.condition, out.backward_error);
  }
  check_solution(out, "(67)");
  return out;
}

GalerkinSolution solve_galerkin_paper(const Assembly& a, const FunctionSet& f, const Eigen::MatrixXd& data) {
  if (f.surface() != Surface::Waves) return solve_galerkin(a, data);
  const int n = static_cast<int>(a.phi.cols());
  const int modes = static_cast<int>(data.cols());
  const cd beta = f.hankel_ref() / f.hankel_derivative_ref();  // H_m(K r3) / H_m'(K r3)
  // Real functions: column 0 = Re(beta phi_0) (the printed (66a) function), columns j >= 1 real already;
  // phibar_0 = -Im(beta phi_0) (66b).
  Eigen::MatrixXd phi = a.phi, dn = a.dphi_dn;
  phi.col(0) = beta.real() * a.phi.col(0) - beta.imag() * a.phi0_im;
  dn.col(0) = beta.real() * a.dphi_dn.col(0) - beta.imag() * a.dphi0_im;
  const Eigen::VectorXd bar = -(beta.imag() * a.phi.col(0) + beta.real() * a.phi0_im);
  const Eigen::VectorXd bar_dn = -(beta.imag() * a.dphi_dn.col(0) + beta.real() * a.dphi0_im);
  (void)bar;
  const Eigen::MatrixXd wphi = a.weight.asDiagonal() * phi;
  const Eigen::MatrixXd M = wphi.transpose() * dn;    // (67a)
  const Eigen::MatrixXd P = wphi.transpose() * data;  // (67b)
  GalerkinSolution out;
  double res1, cond1, res2, cond2, be1, be2;
  const Eigen::MatrixXd c = scaled_solve<Eigen::MatrixXd>(M, P, false, res1, cond1, be1);
  // (39): sum_{k>=1} cbar_k m_nk = -c0 \int phi_n d phibar_0/dn r dl, n = 1..q.
  const Eigen::MatrixXd Mbar = M.bottomRightCorner(n - 1, n - 1);
  const Eigen::VectorXd pbar_unit = -(wphi.rightCols(n - 1).transpose() * bar_dn);
  const Eigen::MatrixXd pbar = pbar_unit * c.row(0);
  const Eigen::MatrixXd cbar = scaled_solve<Eigen::MatrixXd>(Mbar, pbar, false, res2, cond2, be2);
  out.coefficients.resize(n, modes);
  for (int i = 0; i < modes; ++i) {
    out.coefficients(0, i) = c(0, i) * beta;  // c0 Z_0 H(Kr)/H'(Kr3) = c0 beta phi_0
    for (int j = 1; j < n; ++j) out.coefficients(j, i) = cd(c(j, i), -cbar(j - 1, i));
  }
  out.rhs = project(a, data);
  out.residual = std::max(res1, res2);
  out.condition = std::max(cond1, cond2);
  out.backward_error = std::max(be1, be2);
  check_solution(out, "(67)/(39), paper variant");
  return out;
}

Eigen::MatrixXcd boundary_form(const GalerkinSolution& s) {
  // F_ik = \int_Gamma phi_k g_i r dl = sum_n P_ni C_nk
  return s.rhs.transpose() * s.coefficients;
}

Eigen::VectorXd boundary_error(const Assembly& a, const Eigen::MatrixXd& data, const Eigen::MatrixXcd& C) {
  // d phi/dn * stretch at the nodes: Re/Im of (dPhi_re + i dPhi0_im e_0^T) C
  Eigen::MatrixXd er = a.dphi_dn * C.real() - data, ei = a.dphi_dn * C.imag();
  if (a.complex0) {
    er -= a.dphi0_im * C.row(0).imag();
    ei += a.dphi0_im * C.row(0).real();
  }
  const Eigen::VectorXd w = a.weight.cwiseQuotient(a.stretch);  // r dl / stretch^2
  Eigen::VectorXd out(data.cols());
  for (int i = 0; i < data.cols(); ++i) {
    const double num = (w.array() * (er.col(i).array().square() + ei.col(i).array().square())).sum();
    const double den = (w.array() * data.col(i).array().square()).sum();
    out(i) = den > 0.0 ? std::sqrt(num / den) : std::sqrt(num);
  }
  return out;
}

}  // namespace trefftz

// ------------------------------------------------------------------------------------------------------------
TrefftzOptions TrefftzOptions::from_model(const Model& model) {
  TrefftzOptions o;
  o.q2 = model.discretisation.external_trefftz;
  o.quadrature_points = model.discretisation.quadrature_points;
  o.max_piece = model.discretisation.quadrature_max_piece;
  return o;
}

struct TrefftzExternal::Solved {
  trefftz::Surface surface;
  double omega;
  trefftz::FunctionSet functions;
  trefftz::GalerkinSolution solution;
  RadiationResult result;
};

TrefftzExternal::TrefftzExternal(const TowerGeometry& geometry, const BeamBasis& basis,
                                 const TrefftzOptions& options)
    : model_(geometry.model()), geometry_(model_), basis_(basis), options_(options) {
  if (options_.variant != "outgoing" && options_.variant != "paper")
    throw InputError("TrefftzOptions", "variant", options_.variant, "must be \"outgoing\" or \"paper\"");
  if (options_.q2 < 1) throw InputError("TrefftzOptions", "q2", std::to_string(options_.q2), "must be >= 1");
  if (options_.quadrature_points < 2)
    throw InputError("TrefftzOptions", "quadrature_points", std::to_string(options_.quadrature_points),
                     "must be >= 2");
  if (!model_.has_sea()) throw InputError("TrefftzExternal", "environment.sea_depth", "0", "needs sea water");
  rho_ = model_.environment.water_density;
  g_ = model_.environment.gravity;
  d_ = model_.environment.sea_depth;
  r3_ = geometry_.r3();
  a_zero_ = radiation(0.0).added_mass;
  a_inf_ = radiation(std::numeric_limits<double>::infinity()).added_mass;
}

Eigen::MatrixXd TrefftzExternal::mode_data(const std::vector<trefftz::Node>& nodes) const {
  // (46c) times stretch: W on the wall, -face_sign r W'(l2) on the roof.
  const int Q = basis_.size(), N = static_cast<int>(nodes.size());
  Eigen::MatrixXd data(N, Q);
  Eigen::VectorXd v, d1, d2, s1;
  basis_.evaluate_all(model_.tower.caisson_height, v, s1, d2);  // xi'(l2) (C1: no side needed)
  for (int i = 0; i < N; ++i) {
    const auto& p = nodes[static_cast<std::size_t>(i)];
    if (p.face) {
      data.row(i) = (-p.n_z * p.r) * s1.transpose();
    } else {
      basis_.evaluate_all(p.z, v, d1, d2);
      data.row(i) = v.transpose();
    }
  }
  return data;
}

TrefftzExternal::Solved TrefftzExternal::solve(double omega) const {
  using trefftz::Surface;
  if (!(omega >= 0.0)) throw NumericalError("TrefftzExternal: omega must be >= 0");
  const Surface surface = omega == 0.0        ? Surface::RigidLid
                          : std::isinf(omega) ? Surface::ZeroPotential
                                              : Surface::Waves;
  trefftz::FunctionSet f(1, surface, omega, g_, d_, options_.q2, r3_);
  const double K = f.wave_number();
  const auto nodes =
      trefftz::wetted_surface(geometry_, options_.quadrature_points, options_.max_piece, f.max_rate(), K);
  const Eigen::MatrixXd data = mode_data(nodes);
  const trefftz::Assembly a = trefftz::assemble(f, nodes);
  trefftz::GalerkinSolution sol = (options_.variant == "paper") ? trefftz::solve_galerkin_paper(a, f, data)
                                                                : trefftz::solve_galerkin(a, data);
  RadiationResult r;
  r.omega = omega;
  r.wave_number = K;
  r.functions = f.size();
  r.nodes = static_cast<int>(nodes.size());
  r.residual = sol.residual;
  r.backward_error = sol.backward_error;
  r.condition = sol.condition;
  // A + (i/omega) B = -pi rho F   (56b)
  const Eigen::MatrixXcd F = trefftz::boundary_form(sol);
  const Eigen::MatrixXcd Z = -kPi * rho_ * 0.5 * (F + F.transpose());
  r.added_mass = Z.real();
  const int Q = basis_.size();
  r.damping = Eigen::MatrixXd::Zero(Q, Q);
  r.damping_far_field = Eigen::MatrixXd::Zero(Q, Q);
  r.far_field_amplitude = Eigen::VectorXcd::Zero(Q);
  if (surface == Surface::Waves) {
    r.damping = omega * Z.imag();
    // far field: phi_i -> a_i Z_0 H1(K r), a_i = C_0i / H1(K r3); B_ik = 2 rho omega N0 Re(a_i conj a_k)
    r.far_field_amplitude = sol.coefficients.row(0).transpose() / f.hankel_ref();
    const double N0 = waves::propagating_norm(K, d_);
    r.damping_far_field =
        (2.0 * rho_ * omega * N0) * (r.far_field_amplitude * r.far_field_amplitude.adjoint()).real();
  }
  r.boundary_error = trefftz::boundary_error(a, data, sol.coefficients);
  return Solved{surface, omega, std::move(f), std::move(sol), std::move(r)};
}

RadiationResult TrefftzExternal::radiation(double omega) const { return solve(omega).result; }

Eigen::MatrixXd TrefftzExternal::added_mass(double omega) const { return radiation(omega).added_mass; }
Eigen::MatrixXd TrefftzExternal::damping(double omega) const { return radiation(omega).damping; }
Eigen::MatrixXd TrefftzExternal::added_mass_zero() const { return a_zero_; }
Eigen::MatrixXd TrefftzExternal::added_mass_infinity() const { return a_inf_; }

HydroProfile TrefftzExternal::hydro_profile(int function, double omega, int points) const {
  if (function < 0 || function >= basis_.size())
    throw InputError("hydro-profile", "function", std::to_string(function),
                     "must be a basis index in 0.." + std::to_string(basis_.size() - 1));
  if (points < 2) points = 2;
  const Solved s = solve(omega);
  const double l2 = model_.tower.caisson_height;
  HydroProfile out;
  std::vector<std::pair<double, Side>> grid;
  bool l2_done = !(l2 > 0.0 && l2 < d_);
  for (int k = 0; k < points; ++k) {
    const double z = d_ * (k + 0.5) / points;
    if (!l2_done && z >= l2) {
      grid.emplace_back(l2, Side::Below);
      grid.emplace_back(l2, Side::Above);
      l2_done = true;
    }
    if (z != l2) grid.emplace_back(z, Side::Above);
  }
  const int n = s.functions.size();
  std::vector<cd> v(static_cast<std::size_t>(n)), vr(v), vz(v);
  double xi, d1, d2;
  for (const auto& [z, side] : grid) {
    const double R = geometry_.outer_radius(z, side);
    s.functions.evaluate(R, z, v.data(), vr.data(), vz.data());
    cd phi = 0.0;
    for (int j = 0; j < n; ++j) phi += s.solution.coefficients(j, function) * v[static_cast<std::size_t>(j)];
    basis_.evaluate(function, z, xi, d1, d2);
    out.z.push_back(z);
    out.radius.push_back(R);
    out.trefftz.push_back(-phi.real());           // -psi   (eq. 69/70 left side)
    out.damping_component.push_back(phi.imag());  // -psibar (phi = psi - i psibar)
    out.strip.push_back(R * xi);                  // R_e xi (eq. 70 right side)
  }
  return out;
}

std::unique_ptr<ExternalWater> make_trefftz_external(const TowerGeometry& geometry, const BeamBasis& basis,
                                                     const TrefftzOptions& options) {
  if (!geometry.model().has_sea()) return make_strip_external(geometry, basis);  // zero matrices
  return std::make_unique<TrefftzExternal>(geometry, basis, options);
}

}  // namespace monotower
