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
#include "hydro/ScaledBessel.hpp"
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
// Solve M X = P after the symmetric diagonal scaling Ms = S M S (unit diagonal) by the singular value
// decomposition with a Tikhonov filter: X = S V diag(s_k / (s_k^2 + lambda^2)) U^H S P, lambda = tau s_max.
// The Trefftz functions become nearly dependent on the wetted surface as q grows (condition 1e8 at q2 = 40
// for Draugen, 1e16 at q2 = 80): a plain solve then returns coefficients whose huge cancelling components
// make A(omega) jitter from one omega to the next by up to 1e-4, which the sigma^2 iteration of (57) cannot
// tolerate. The filter leaves every component with s_k >> lambda unchanged (relative change (lambda/s_k)^2,
// below 1e-14 for a well-conditioned system), damps the directions that round-off dominates, and is a smooth
// function of omega. For a complex symmetric M the filtered inverse stays symmetric (Takagi factorisation),
// so A + (i/omega) B = -pi rho P^T X keeps its reciprocity.
template <class Matrix>
Matrix scaled_solve(const Matrix& M, const Matrix& P, double tau, double& residual, double& condition,
                    double& backward, int& filtered) {
  const int n = static_cast<int>(M.rows());
  Eigen::VectorXd s(n);
  for (int k = 0; k < n; ++k) {
    const double a = std::abs(M(k, k));
    s(k) = a > 0.0 ? 1.0 / std::sqrt(a) : 1.0;
  }
  const Matrix Ms = s.asDiagonal() * M * s.asDiagonal();
  const Matrix Ps = s.asDiagonal() * P;
  Eigen::BDCSVD<Matrix> svd(Ms, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd sv = svd.singularValues();
  const double smax = sv.size() ? sv(0) : 0.0, lambda = tau * smax;
  Eigen::VectorXd filter(sv.size());
  filtered = 0;
  for (int k = 0; k < sv.size(); ++k) {
    filter(k) = sv(k) / (sv(k) * sv(k) + lambda * lambda);
    if (sv(k) < 10.0 * lambda) ++filtered;
  }
  condition = smax / std::max(sv.size() ? sv(sv.size() - 1) : 0.0, 1e-300);
  const Matrix Y = svd.matrixV() * (filter.asDiagonal() * (svd.matrixU().adjoint() * Ps));
  const Matrix X = s.asDiagonal() * Y;
  const double rn = (M * X - P).norm();
  residual = rn / std::max(P.norm(), 1e-300);
  backward = rn / std::max(M.norm() * X.norm() + P.norm(), 1e-300);
  return X;
}

// The filtered solve leaves a residual only in the damped directions; a residual of the order of the data
// means the system carries no information (or the numbers are not finite).
void check_solution(const GalerkinSolution& s, const std::string& what) {
  if (!(s.residual <= 1e-3) || !s.coefficients.allFinite()) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "Trefftz Galerkin system %s: backward error %.3g, residual %.3g, condition %.3g",
                  what.c_str(), s.backward_error, s.residual, s.condition);
    throw NumericalError(buf);
  }
}
}  // namespace

GalerkinSolution solve_galerkin(const Assembly& a, const Eigen::MatrixXd& data, double tau) {
  // (67a), (67b): M = Phi^T diag(w) dPhi/dn, P = Phi^T diag(w) data (test functions not conjugated).
  // Real products; the complex j = 0 column enters as a rank-one correction of row and column 0.
  const Eigen::MatrixXd wphi = a.weight.asDiagonal() * a.phi;
  const Eigen::MatrixXd Mre = wphi.transpose() * a.dphi_dn;
  GalerkinSolution out;
  out.rhs = project(a, data);
  if (!a.complex0) {
    const Eigen::MatrixXd Mr = 0.5 * (Mre + Mre.transpose());  // symmetric by Green's identity
    const Eigen::MatrixXd X = scaled_solve<Eigen::MatrixXd>(Mr, out.rhs.real(), tau, out.residual,
                                                            out.condition, out.backward_error, out.filtered);
    out.coefficients = X.cast<cd>();
  } else {
    Eigen::MatrixXcd M = Mre.cast<cd>();
    const Eigen::VectorXd wim = a.weight.cwiseProduct(a.phi0_im);
    const Eigen::RowVectorXd row = wim.transpose() * a.dphi_dn;  // Im phi_0 against Re dphi_k/dn
    const Eigen::VectorXd col = wphi.transpose() * a.dphi0_im;   // Re phi_n against Im dphi_0/dn
    M.row(0) += cd(0, 1) * row.cast<cd>();
    M.col(0) += cd(0, 1) * col.cast<cd>();
    M(0, 0) -= wim.dot(a.dphi0_im);
    out.coefficients = scaled_solve<Eigen::MatrixXcd>(M, out.rhs, tau, out.residual, out.condition,
                                                      out.backward_error, out.filtered);
  }
  check_solution(out, "(67)");
  return out;
}

GalerkinSolution solve_galerkin_paper(const Assembly& a, const FunctionSet& f, const Eigen::MatrixXd& data,
                                      double tau) {
  if (f.surface() != Surface::Waves) return solve_galerkin(a, data, tau);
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
  int f1, f2;
  const Eigen::MatrixXd c = scaled_solve<Eigen::MatrixXd>(M, P, tau, res1, cond1, be1, f1);
  // (39): sum_{k>=1} cbar_k m_nk = -c0 \int phi_n d phibar_0/dn r dl, n = 1..q.
  const Eigen::MatrixXd Mbar = M.bottomRightCorner(n - 1, n - 1);
  const Eigen::VectorXd pbar_unit = -(wphi.rightCols(n - 1).transpose() * bar_dn);
  const Eigen::MatrixXd pbar = pbar_unit * c.row(0);
  const Eigen::MatrixXd cbar = scaled_solve<Eigen::MatrixXd>(Mbar, pbar, tau, res2, cond2, be2, f2);
  out.coefficients.resize(n, modes);
  for (int i = 0; i < modes; ++i) {
    out.coefficients(0, i) = c(0, i) * beta;  // c0 Z_0 H(Kr)/H'(Kr3) = c0 beta phi_0
    for (int j = 1; j < n; ++j) out.coefficients(j, i) = cd(c(j, i), -cbar(j - 1, i));
  }
  out.rhs = project(a, data);
  out.residual = std::max(res1, res2);
  out.condition = std::max(cond1, cond2);
  out.backward_error = std::max(be1, be2);
  out.filtered = std::max(f1, f2);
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

// ------------------------------------------------------------------------------------------------------------
// Two-subdomain ("matched") solution; see ExternalTrefftz.hpp. Conventions as above: data = g * stretch,
// F_ik = \int_Gamma phi_k g_i r dl, phi = psi - i psibar.
bool MatchedSolver::applicable(const TowerGeometry& g) {
  const Model& m = g.model();
  const double d = m.environment.sea_depth, l2 = m.tower.caisson_height;
  if (!(l2 > 0.0 && l2 < d)) return false;
  const double r1 = g.r1(), r2 = g.r2();
  if (!(r1 < r2 * (1.0 - 1e-9))) return false;
  // the caisson wall is the cylinder r = r2 on 0 < z < l2, the tower stays inside r2 above it
  for (int k = 0; k <= 64; ++k) {
    const double z = l2 * k / 64.0;
    if (std::abs(g.outer_radius(z, Side::Below) - r2) > 1e-9 * r2) return false;
    if (std::abs(g.outer_slope(z, Side::Below)) > 1e-12) return false;
  }
  for (int k = 0; k <= 256; ++k) {
    const double z = l2 + (d - l2) * k / 256.0;
    if (g.outer_radius(z, Side::Above) >= r2) return false;
  }
  return true;
}

MatchedSolver::MatchedSolver(const TowerGeometry& geometry, int order, Surface surface, double omega, int q,
                             int points, double max_piece)
    : geometry_(geometry),
      m_(order),
      points_(points),
      surface_(surface),
      omega_(omega),
      d_(geometry.model().environment.sea_depth),
      l2_(geometry.model().tower.caisson_height),
      h_(d_ - l2_),
      r1_(geometry.r1()),
      r2_(geometry.r2()),
      ra_(0),
      max_piece_(max_piece),
      // region I: full depth, normalised at r2 (R_j(r2) = 1)
      exterior_(order, surface, omega, geometry.model().environment.gravity, d_, q, r2_),
      // region II: the layer of depth h above the roof (only its vertical functions are used)
      layer_(order, surface, omega, geometry.model().environment.gravity, d_ - l2_,
             std::max(8, static_cast<int>(std::lround((q + 1) * (d_ - l2_) / d_))) - 1, r2_) {
  if (!applicable(geometry)) throw NumericalError("MatchedSolver: the geometry has no caisson roof");
  K_ = exterior_.wave_number();
  ra_ = r2_;
  for (int k = 0; k <= 2048; ++k)
    ra_ = std::min(ra_, geometry.outer_radius(l2_ + h_ * k / 2048.0, Side::Above));
  prop0_ = surface == Surface::Waves || surface == Surface::RigidLid;
  if (surface == Surface::Waves) {
    cd hb, hdb, ha, hda;
    const double kap = layer_.wave_number();
    hankel_pair(m_, kap * r2_, hb, hdb);
    hankel_pair(m_, kap * ra_, ha, hda);
    nF0_ = std::abs(hb);  // F_0 = J_m(kappa r) / |H_m(kappa r2)|
    nG0_ = std::abs(ha);  // G_0 = Y_m(kappa r) / |H_m(kappa ra)|
  }
  for (double k : layer_.wave_numbers()) {
    double i0, i1, k0, k1;
    waves::bessel_i01_scaled(k * r2_, i0, i1);
    waves::bessel_k01_scaled(k * ra_, k0, k1);
    ie_ref_.push_back(m_ == 0 ? i0 : i1);
    ke_ref_.push_back(m_ == 0 ? k0 : k1);
  }
}

void MatchedSolver::layer_radial(double r, double* F, double* dF, double* G, double* dG) const {
  int l = 0;
  if (surface_ == Surface::Waves) {
    const double kap = layer_.wave_number();
    cd h, hd;
    hankel_pair(m_, kap * r, h, hd);
    F[0] = h.real() / nF0_;
    dF[0] = kap * hd.real() / nF0_;
    G[0] = h.imag() / nG0_;
    dG[0] = kap * hd.imag() / nG0_;
    l = 1;
  } else if (surface_ == Surface::RigidLid) {  // m = 1
    F[0] = r / r2_;
    dF[0] = 1.0 / r2_;
    G[0] = ra_ / r;
    dG[0] = -ra_ / (r * r);
    l = 1;
  }
  const auto& kk = layer_.wave_numbers();
  for (std::size_t i = 0; i < kk.size(); ++i, ++l) {
    const double k = kk[i], x = k * r;
    double i0, i1, k0, k1;
    waves::bessel_i01_scaled(x, i0, i1);
    waves::bessel_k01_scaled(x, k0, k1);
    const double ei = std::exp(k * (r - r2_)) / ie_ref_[i], ek = std::exp(-k * (r - ra_)) / ke_ref_[i];
    if (m_ == 0) {  // I_0' = I_1, K_0' = -K_1
      F[l] = i0 * ei;
      dF[l] = k * i1 * ei;
      G[l] = k0 * ek;
      dG[l] = -k * k1 * ek;
    } else {  // I_1' = I_0 - I_1/x, K_1' = -K_0 - K_1/x
      F[l] = i1 * ei;
      dF[l] = k * (i0 - i1 / x) * ei;
      G[l] = k1 * ek;
      dG[l] = -k * (k0 + k1 / x) * ek;
    }
  }
}

void MatchedSolver::particular(double r, double z, double& p, double& pr, double& pz) const {
  // Laplace for the order-m harmonic, d p/dz = q_m(r) on the roof z = l2 (q_1 = -r, q_0 = 1), the surface
  // condition on z = d (Waves: p_z = K p; RigidLid: p_z = 0; ZeroPotential: p = 0), per unit roof scale.
  // (Waves: the surface condition is p_z = (omega^2 / g) p, with omega^2 / g, not the wave number K.)
  const double u = z - d_;
  const double c =
      surface_ == Surface::Waves ? geometry_.model().environment.gravity / (omega_ * omega_) : 0.0;
  if (m_ == 0) {
    p = u + c;
    pr = 0.0;
    pz = 1.0;
  } else if (surface_ == Surface::RigidLid) {
    p = -(r * r * r - 4.0 * r * u * u) / (8.0 * h_);
    pr = -(3.0 * r * r - 4.0 * u * u) / (8.0 * h_);
    pz = r * u / h_;
  } else {
    p = -r * (u + c);
    pr = -(u + c);
    pz = -r;
  }
}

namespace {
// Real times complex matrix product as two real products (Eigen would otherwise promote A to complex).
Eigen::MatrixXcd rc_mul(const Eigen::MatrixXd& A, const Eigen::MatrixXcd& X) {
  Eigen::MatrixXcd out(A.rows(), X.cols());
  out.real() = A * X.real();
  out.imag() = A * X.imag();
  return out;
}
}  // namespace

MatchedSolver::Result MatchedSolver::solve(const WallData& wall, int modes,
                                           const Eigen::VectorXd& roof_scale) const {
  using Mat = Eigen::MatrixXd;
  using Vec = Eigen::VectorXd;
  const int NI = exterior_.size(), NII = layer_.size(), n = NI + 2 * NII;
  const double kmax = std::max(exterior_.max_rate(), layer_.max_rate());
  const double hmax = std::min(max_piece_, points_ / (2.0 * std::max(kmax, 1e-12)));
  // graded towards the surface for Z_0, Y_0 ~ e^{K (z - d)}
  std::vector<double> grade;
  if (K_ > 0.0)
    for (double s = 1.0 / K_; s < h_; s *= 2.0) grade.push_back(d_ - s);
  std::sort(grade.begin(), grade.end());  // composite_gauss needs ascending breakpoints
  std::vector<double> tw_breaks = geometry_.breakpoints();
  tw_breaks.insert(tw_breaks.end(), grade.begin(), grade.end());
  std::sort(tw_breaks.begin(), tw_breaks.end());
  const QuadratureRule cw = composite_gauss(0.0, l2_, geometry_.breakpoints(), points_, hmax);
  const QuadratureRule itf = composite_gauss(l2_, d_, grade, points_, hmax);
  const QuadratureRule tw = composite_gauss(l2_, d_, tw_breaks, points_, hmax);
  double hface = hmax;
  if (K_ > 0.0 && K_ * h_ < 40.0) hface = std::min(hface, points_ / (2.0 * K_));
  const QuadratureRule roof = composite_gauss(r1_, r2_, {}, points_, hface);
  const int Ncw = static_cast<int>(cw.nodes.size()), Ni = static_cast<int>(itf.nodes.size());
  const int Ntw = static_cast<int>(tw.nodes.size()), Nr = static_cast<int>(roof.nodes.size());

  // Region I radial factors at r2 (R_j(r2) = 1; dR_0 complex), region II radial factors at r2.
  std::vector<cd> R(static_cast<std::size_t>(NI)), dR(R);
  exterior_.radial(r2_, R.data(), dR.data());
  Eigen::VectorXcd dRv(NI);
  for (int j = 0; j < NI; ++j) dRv(j) = dR[static_cast<std::size_t>(j)];
  Vec F2(NII), dF2(NII), G2(NII), dG2(NII);
  layer_radial(r2_, F2.data(), dF2.data(), G2.data(), dG2.data());

  // Node tables (rows: nodes). Z: region-I vertical functions, Y: layer functions; g: wall data.
  Mat Zc(Ncw, NI), Zi(Ni, NI), Yi(Ni, NII), gc(Ncw, modes), gt(Ntw, modes);
  Vec wc(Ncw), wi(Ni), pi_(Ni), pri(Ni);
  std::vector<double> dZ(static_cast<std::size_t>(NI)), dY(static_cast<std::size_t>(NII));
  for (int p = 0; p < Ncw; ++p) {
    const double z = cw.nodes[static_cast<std::size_t>(p)];
    wc(p) = cw.weights[static_cast<std::size_t>(p)];
    Eigen::RowVectorXd zrow(NI);
    exterior_.vertical(z, zrow.data(), dZ.data());
    Zc.row(p) = zrow;
    Eigen::RowVectorXd grow(modes);
    wall(z, grow.data());
    gc.row(p) = grow;
  }
  for (int p = 0; p < Ni; ++p) {
    const double z = itf.nodes[static_cast<std::size_t>(p)];
    wi(p) = itf.weights[static_cast<std::size_t>(p)];
    Eigen::RowVectorXd zrow(NI), yrow(NII);
    exterior_.vertical(z, zrow.data(), dZ.data());
    layer_.vertical(z - l2_, yrow.data(), dY.data());
    Zi.row(p) = zrow;
    Yi.row(p) = yrow;
    double pz;
    particular(r2_, z, pi_(p), pri(p), pz);
  }
  // Tower wall: potential (V) and normal derivative times stretch (D) of the F and G families.
  Mat VtF(Ntw, NII), VtG(Ntw, NII), DtF(Ntw, NII), DtG(Ntw, NII), Yt(Ntw, NII);
  Vec wt(Ntw), st(Ntw), ptw(Ntw), pntw(Ntw);
  {
    Vec Y(NII), F(NII), dF(NII), G(NII), dG(NII), dYv(NII);
    for (int p = 0; p < Ntw; ++p) {
      const double z = tw.nodes[static_cast<std::size_t>(p)], Re = geometry_.outer_radius(z);
      const double Rp = geometry_.outer_slope(z);
      wt(p) = tw.weights[static_cast<std::size_t>(p)] * Re;
      st(p) = std::sqrt(1.0 + Rp * Rp);
      layer_.vertical(z - l2_, Y.data(), dYv.data());
      layer_radial(Re, F.data(), dF.data(), G.data(), dG.data());
      Yt.row(p) = Y.transpose();
      VtF.row(p) = Y.cwiseProduct(F).transpose();
      VtG.row(p) = Y.cwiseProduct(G).transpose();
      DtF.row(p) = (dF.cwiseProduct(Y) - Rp * F.cwiseProduct(dYv)).transpose();
      DtG.row(p) = (dG.cwiseProduct(Y) - Rp * G.cwiseProduct(dYv)).transpose();
      double pp, ppr, ppz;
      particular(Re, z, pp, ppr, ppz);
      ptw(p) = pp;
      pntw(p) = ppr - Rp * ppz;
      Eigen::RowVectorXd grow(modes);
      wall(z, grow.data());
      gt.row(p) = grow;
    }
  }

  // The matching system (rows: flux on r = r2 tested with Z_j; continuity tested with Y_l; tower wall
  // tested with Y_l R_e dz). Unknowns [alpha; beta; gamma].
  Eigen::MatrixXcd A = Eigen::MatrixXcd::Zero(n, n), rhs = Eigen::MatrixXcd::Zero(n, modes);
  const Mat ZZ =
      Zc.transpose() * wc.asDiagonal() * Zc + Zi.transpose() * wi.asDiagonal() * Zi;  // \int_0^d Z_j Z_k
  const Mat ZY = Zi.transpose() * wi.asDiagonal() * Yi;                               // \int Z_j Y_l
  const Mat YY = Yi.transpose() * wi.asDiagonal() * Yi;                               // \int Y_l Y_k
  A.topLeftCorner(NI, NI) = ZZ.cast<cd>() * dRv.asDiagonal();
  A.block(0, NI, NI, NII) = -(ZY * dF2.asDiagonal()).cast<cd>();
  A.block(0, NI + NII, NI, NII) = -(ZY * dG2.asDiagonal()).cast<cd>();
  rhs.topRows(NI) = (Zc.transpose() * wc.asDiagonal() * gc +
                     (Zi.transpose() * wi.cwiseProduct(pri)) * roof_scale.transpose())
                        .cast<cd>();
  A.block(NI, 0, NII, NI) = ZY.transpose().cast<cd>();  // R_k(r2) = 1
  A.block(NI, NI, NII, NII) = -(YY * F2.asDiagonal()).cast<cd>();
  A.block(NI, NI + NII, NII, NII) = -(YY * G2.asDiagonal()).cast<cd>();
  rhs.middleRows(NI, NII) = ((Yi.transpose() * wi.cwiseProduct(pi_)) * roof_scale.transpose()).cast<cd>();
  const Mat WY = wt.asDiagonal() * Yt;
  A.block(NI + NII, NI, NII, NII) = (WY.transpose() * DtF).cast<cd>();
  A.block(NI + NII, NI + NII, NII, NII) = (WY.transpose() * DtG).cast<cd>();
  rhs.bottomRows(NII) = (WY.transpose() * (gt - pntw * roof_scale.transpose())).cast<cd>();

  // Row and column equilibration, column-pivoted QR.
  Vec rs(n), cs(n);
  for (int i = 0; i < n; ++i) {
    const double mx = A.row(i).cwiseAbs().maxCoeff();
    rs(i) = mx > 0.0 ? 1.0 / mx : 1.0;
  }
  const Eigen::MatrixXcd Ar = rs.asDiagonal() * A;
  for (int j = 0; j < n; ++j) {
    const double mx = Ar.col(j).cwiseAbs().maxCoeff();
    cs(j) = mx > 0.0 ? 1.0 / mx : 1.0;
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXcd> qr(Ar * cs.asDiagonal());
  Result out;
  out.roof_scale = roof_scale;
  out.coefficients = cs.asDiagonal() * qr.solve(rs.asDiagonal() * rhs);
  {
    const auto Rm = qr.matrixR();
    out.condition = std::abs(Rm(0, 0)) / std::max(std::abs(Rm(n - 1, n - 1)), 1e-300);
  }
  out.residual = (A * out.coefficients - rhs).norm() / std::max(rhs.norm(), 1e-300);
  if (!out.coefficients.allFinite() || !(out.residual <= 1e-6))
    throw NumericalError("matched Trefftz system: residual " + std::to_string(out.residual));
  const Eigen::MatrixXcd& X = out.coefficients;
  const Eigen::MatrixXcd Xa = X.topRows(NI), Xb = X.middleRows(NI, NII), Xg = X.bottomRows(NII);

  // Generalised forces F_ik = \int_Gamma phi_k g_i r dl: caisson wall (region I at r2), tower wall and
  // roof (region II with the particular part s_k p).
  const Eigen::MatrixXcd phic = rc_mul(Zc, Xa);  // R_j(r2) = 1
  const Eigen::MatrixXcd phit = rc_mul(VtF, Xb) + rc_mul(VtG, Xg) + (ptw * roof_scale.transpose()).cast<cd>();
  out.form =
      rc_mul(gc.transpose() * (r2_ * wc).asDiagonal(), phic) + rc_mul(gt.transpose() * wt.asDiagonal(), phit);
  Vec Yr(NII), dYr(NII);
  layer_.vertical(0.0, Yr.data(), dYr.data());  // Y_l on the roof
  Mat VrF(Nr, NII), VrG(Nr, NII);
  Vec wr(Nr), pr_(Nr), qr_(Nr);
  {
    Vec F(NII), dF(NII), G(NII), dG(NII);
    for (int p = 0; p < Nr; ++p) {
      const double r = roof.nodes[static_cast<std::size_t>(p)];
      wr(p) = roof.weights[static_cast<std::size_t>(p)] * r;
      layer_radial(r, F.data(), dF.data(), G.data(), dG.data());
      VrF.row(p) = Yr.cwiseProduct(F).transpose();
      VrG.row(p) = Yr.cwiseProduct(G).transpose();
      double ppr, ppz;
      particular(r, l2_, pr_(p), ppr, ppz);
      qr_(p) = m_ == 0 ? 1.0 : -r;  // roof data per unit roof scale
    }
  }
  const Eigen::MatrixXcd phir = rc_mul(VrF, Xb) + rc_mul(VrG, Xg) + (pr_ * roof_scale.transpose()).cast<cd>();
  out.form += rc_mul(roof_scale * (wr.cwiseProduct(qr_)).transpose(), phir);

  // Body-condition error on the walls (the roof condition holds exactly), relative to the data.
  const Eigen::MatrixXcd ec = rc_mul(Zc, dRv.asDiagonal() * Xa) - gc.cast<cd>();
  const Eigen::MatrixXcd et =
      rc_mul(DtF, Xb) + rc_mul(DtG, Xg) + (pntw * roof_scale.transpose() - gt).cast<cd>();
  out.boundary_error = Vec(modes);
  const Vec wts = wt.cwiseQuotient(st);
  for (int i = 0; i < modes; ++i) {
    const double err =
        (r2_ * wc.array() * ec.col(i).array().abs2()).sum() + (wts.array() * et.col(i).array().abs2()).sum();
    const double nrm = (r2_ * wc.array() * gc.col(i).array().square()).sum() +
                       (wts.array() * gt.col(i).array().square()).sum() +
                       roof_scale(i) * roof_scale(i) * (wr.array() * qr_.array().square()).sum();
    out.boundary_error(i) = nrm > 0.0 ? std::sqrt(err / nrm) : 0.0;
  }
  out.far_field_amplitude = Eigen::VectorXcd::Zero(modes);
  if (surface_ == Surface::Waves) out.far_field_amplitude = X.row(0).transpose() / exterior_.hankel_ref();
  return out;
}

std::complex<double> MatchedSolver::wall_potential(const Result& res, int mode, double z, Side side) const {
  const int NI = exterior_.size(), NII = layer_.size();
  if (z < l2_ || (z == l2_ && side == Side::Below)) {
    std::vector<double> Z(static_cast<std::size_t>(NI)), dZ(Z);
    exterior_.vertical(z, Z.data(), dZ.data());
    cd phi = 0.0;
    for (int k = 0; k < NI; ++k) phi += res.coefficients(k, mode) * Z[k];  // R_k(r2) = 1
    return phi;
  }
  const double Re = geometry_.outer_radius(z, Side::Above);
  std::vector<double> Y(static_cast<std::size_t>(NII)), dY(Y), F(Y), dF(Y), G(Y), dG(Y);
  layer_.vertical(z - l2_, Y.data(), dY.data());
  layer_radial(Re, F.data(), dF.data(), G.data(), dG.data());
  double pp, ppr, ppz;
  particular(Re, z, pp, ppr, ppz);
  cd phi = res.roof_scale(mode) * pp;
  for (int k = 0; k < NII; ++k)
    phi += Y[k] * (res.coefficients(NI + k, mode) * F[k] + res.coefficients(NI + NII + k, mode) * G[k]);
  return phi;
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
  if (options_.variant != "outgoing" && options_.variant != "paper" && options_.variant != "matched")
    throw InputError("TrefftzOptions", "variant", options_.variant,
                     "must be \"outgoing\", \"paper\" or \"matched\"");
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
  trefftz::GalerkinSolution sol = (options_.variant == "paper")
                                      ? trefftz::solve_galerkin_paper(a, f, data, options_.regularisation)
                                      : trefftz::solve_galerkin(a, data, options_.regularisation);
  RadiationResult r;
  r.omega = omega;
  r.wave_number = K;
  r.functions = f.size();
  r.nodes = static_cast<int>(nodes.size());
  r.residual = sol.residual;
  r.backward_error = sol.backward_error;
  r.filtered = sol.filtered;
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

bool TrefftzExternal::matched() const {
  return options_.variant == "matched" && trefftz::MatchedSolver::applicable(geometry_);
}

RadiationResult TrefftzExternal::radiation(double omega) const {
  if (!matched()) return solve(omega).result;
  Eigen::VectorXd roof;
  const auto [solver, res] = solve_matched(omega, roof);
  const int Q = basis_.size();
  RadiationResult r;
  r.omega = omega;
  r.wave_number = solver->exterior().wave_number();
  r.functions = solver->region1() + 2 * solver->region2();
  r.residual = res.residual;
  r.condition = res.condition;
  const Eigen::MatrixXcd Z = -kPi * rho_ * 0.5 * (res.form + res.form.transpose());  // (56b)
  r.added_mass = Z.real();
  r.damping = Eigen::MatrixXd::Zero(Q, Q);
  r.damping_far_field = Eigen::MatrixXd::Zero(Q, Q);
  r.far_field_amplitude = res.far_field_amplitude;
  if (solver->exterior().surface() == trefftz::Surface::Waves) {
    r.damping = omega * Z.imag();
    const double N0 = waves::propagating_norm(r.wave_number, d_);
    r.damping_far_field =
        (2.0 * rho_ * omega * N0) * (r.far_field_amplitude * r.far_field_amplitude.adjoint()).real();
  }
  r.boundary_error = res.boundary_error;
  return r;
}

std::pair<std::unique_ptr<trefftz::MatchedSolver>, trefftz::MatchedSolver::Result>
TrefftzExternal::solve_matched(double omega, Eigen::VectorXd& roof) const {
  using trefftz::Surface;
  if (!(omega >= 0.0)) throw NumericalError("TrefftzExternal: omega must be >= 0");
  const Surface surface = omega == 0.0        ? Surface::RigidLid
                          : std::isinf(omega) ? Surface::ZeroPotential
                                              : Surface::Waves;
  auto solver = std::make_unique<trefftz::MatchedSolver>(geometry_, 1, surface, omega, options_.q2,
                                                         options_.quadrature_points, options_.max_piece);
  const int Q = basis_.size();
  Eigen::VectorXd v, d1, d2;
  basis_.evaluate_all(model_.tower.caisson_height, v, roof, d2);  // roof data -r xi_i'(l2): scale xi_i'(l2)
  const auto wall = [this, Q, a = Eigen::VectorXd(), b = Eigen::VectorXd(), c = Eigen::VectorXd()](
                        double z, double* out) mutable {
    basis_.evaluate_all(z, a, b, c);
    for (int i = 0; i < Q; ++i) out[i] = a(i);  // (46c) times stretch: W on the walls
  };
  auto res = solver->solve(wall, Q, roof);
  return {std::move(solver), std::move(res)};
}

Eigen::MatrixXd TrefftzExternal::added_mass(double omega) const { return radiation(omega).added_mass; }
Eigen::MatrixXd TrefftzExternal::damping(double omega) const { return radiation(omega).damping; }
Eigen::MatrixXd TrefftzExternal::added_mass_zero() const { return a_zero_; }
Eigen::MatrixXd TrefftzExternal::added_mass_infinity() const { return a_inf_; }

HydroProfile TrefftzExternal::hydro_profile(int function, double omega, int points) const {
  if (function < 0 || function >= basis_.size())
    throw InputError("hydro-profile", "function", std::to_string(function),
                     "must be a basis index in 0.." + std::to_string(basis_.size() - 1));
  if (points < 2) points = 2;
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
  std::function<cd(double, Side)> potential;
  std::unique_ptr<trefftz::MatchedSolver> msolver;
  trefftz::MatchedSolver::Result mres;
  std::unique_ptr<Solved> ssolved;
  if (matched()) {
    Eigen::VectorXd roof;
    auto [sv, rs] = solve_matched(omega, roof);
    msolver = std::move(sv);
    mres = std::move(rs);
    potential = [&](double z, Side side) { return msolver->wall_potential(mres, function, z, side); };
  } else {
    ssolved = std::make_unique<Solved>(solve(omega));
    potential = [&](double z, Side side) {
      const int n = ssolved->functions.size();
      std::vector<cd> v(static_cast<std::size_t>(n)), vr(v), vz(v);
      ssolved->functions.evaluate(geometry_.outer_radius(z, side), z, v.data(), vr.data(), vz.data());
      cd phi = 0.0;
      for (int j = 0; j < n; ++j)
        phi += ssolved->solution.coefficients(j, function) * v[static_cast<std::size_t>(j)];
      return phi;
    };
  }
  double xi, d1, d2;
  for (const auto& [z, side] : grid) {
    const double R = geometry_.outer_radius(z, side);
    const cd phi = potential(z, side);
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
