// Contained liquid, Trefftz level: the generalised Stokes-Joukowski potential (44) by (64)-(65), its
// added mass (56b) and the sloshing coupling (54).
//
// ---- Derivation choices (for README) ---------------------------------------------------------------
// Problem. With v2 = cos(sigma t) W(z) and phi_i = -sigma sin(sigma t) sin(theta) Omega_W(r, z), the
// frozen-lid potential solves, in the meridional section h1 < z < h1 + h, 0 < r < R_i(z),
//   Omega_rr + Omega_r / r - Omega / r^2 + Omega_zz = 0,
//   dOmega/dz = 0 on the lid L0 (z = h1 + h),  -dOmega/dz = r W'(h1) on the bottom L2 (z = h1, r < R0),
//   (Omega_r - R_i' Omega_z) = W(z) on the wall L1 (r = R_i(z)), i.e. dOmega/dn = W / sqrt(1 + R_i'^2).
// The sin(theta) problem has no null space (the -Omega/r^2 term), so no compatibility condition.
// W = 1 gives Omega = r exactly for any R_i(z): the frozen-lid liquid translates rigidly.
//
// Trefftz space (64). P = W'(h1) (2h)^-1 [(z - h1 - h)^2 r - r^3/4] solves the equation with the exact
// bottom and lid data; phi_0 = r and phi_k = I1(s_k r) cos(s_k (z - h1)), s_k = pi k / h, solve it with zero
// Neumann data on both horizontal planes for every r. Hence Omega = P + sum_k b_k phi_k satisfies L0 and
// L2 exactly for any shaft and only the wall condition is approximated.
//
// Errata 4 (normalisation). The Fourier coefficients printed under (64) assume d(phi_k)/dr = cos(...) at
// r = r0, i.e. phi_0 = r and phi_k = I1(s_k r) / (s_k I1'(s_k r0)) cos(...); with the printed r/r0 and
// I1/I1' they are off by r0 and by s_k. The projective system does not care: the coefficients adapt to
// any scaling. We use phi_k = I1(s_k r) / I1(s_k rho) cos(...), rho = max R_i over the shaft, so that
// |phi_k| <= 1 in the liquid and the columns of (65a) have comparable size even for a shaft much wider at
// the bottom than at the top (Draugen: 20.85 m vs 7.5 m). Ratios I1(x)/I1(y), I1'(x)/I1(y), I2(x)/I1(y)
// are formed from e^-x I_nu(x) (bessel_i_scaled) times e^(x - y): no overflow for any s_k r.
// The tests' closed-form cylinder series uses the errata-4 normalisation independently of this code.
//
// Projective system (65). Galerkin on L1 with the test functions phi_n:
//   sum_k [int_L1 r dphi_k/dn phi_n ds] b_k = int_L1 r (xi/sqrt(1+R'^2) - dP/dn) phi_n ds,
// i.e. (65a)-(65b) with r ds = R_i sqrt(1+R'^2) dz. Because every phi_k has zero Neumann data on L0 and
// L2, (65a) equals the energy form a(phi_n, phi_k) = int r (grad phi_n . grad phi_k + phi_n phi_k / r^2):
// symmetric positive definite, and the scheme is the Ritz method in the harmonic (Trefftz) subspace.
// Numerically (65a) is symmetrised, Jacobi-scaled and solved by a symmetric eigen-decomposition that drops
// directions below 1e-14 of the largest eigenvalue (Trefftz bases grow ill-conditioned with q1; errata 10;
// the diagnostics report the condition number and the kept rank).
// Quadrature: composite Gauss on L1 split at every geometry breakpoint, pieces at most h / q1 long so
// that the highest products cos(s_q1 z) cos(s_q1 z) are integrated to round-off.
//
// Added mass (56b). m_B^int(xi_i, xi_j) = pi rho_l [int R_i Omega_j(R_i, z) xi_i dz + xi_i'(h1) int_0^R0
// r^2 Omega_j(r, h1) dr] = pi rho_l (boundary integral of r Omega_j dOmega_i/dn with the *exact* Neumann
// data of xi_i), the shaft-bottom moment (12) included. By Green's second identity the exact form is
// symmetric; with the approximate Omega_j its asymmetry is a measure of the truncation error (it comes only
// from functions with xi'(h1) != 0, whose particular part P is not in the test space). We measure it
// (TrefftzDiagnostics::added_mass_asymmetry) and return (A + A^T)/2. The bottom and lid integrals are in
// closed form: int_0^R0 r^2 I1(s r) dr = R0^2 I2(s R0)/s, and Lommel's integral
//   int_0^r0 r J1(K r) I1(s r) dr = r0 [s J1(K r0) I1'(s r0) - K J1'(K r0) I1(s r0)] / (K^2 + s^2).
//
// Coupling (54), errata 5. D_kj = rho_l pi kappa_k int_0^r0 r f_k Omega_j(r, h1 + h) dr with f_k(r0) = 1
// (the modes of SloshingModes, (63)); D is in kg/m. Evaluated on the lid it converges slowly, because the
// lid meets the wall in a corner where the Trefftz solution is least accurate. We evaluate the same
// quantity through Green's second identity with the mode Phi_k = f_k(r) cosh(K_k (z - h1)) / cosh(K_k h)
// (harmonic, dPhi/dz = 0 on L2 and = kappa_k Phi on L0, kappa_k = K_k tanh(K_k h)) and dOmega/dz = 0 on L0:
//   kappa_k int_L0 r f_k Omega_j dr = int_{L1+L2} r Phi_k dOmega_j/dn ds - int_L1 r Omega_j dPhi_k/dn ds.
// The first term uses only the exact Neumann data of xi_j (it is the identity printed under (56b)); the
// second is a smooth weighted wall integral of Omega_j and vanishes wherever the wall is an upright
// cylinder of radius r0 (dPhi/dn = 0 there), so D is exact for any q1 in an upright shaft and converges
// like the added mass otherwise (Draugen, |dD|/|D| from q1 = 40 to 80: 2.5e-6 this way, 4.5e-4 on the lid).
// The lid form is kept as a diagnostic (coupling_lid_difference) and used if the modes are not the cosh
// modes. Together with E_B = rho_l pi diag(kappa_k ||f_k||^2) (the Robin condition projected on
// rho pi kappa_k r f_k gives ||f_k||^2, not ||f_k||), a translating upright tank gives the classical
// sloshing mass m_n = D_n1^2 / E_B,n = M_l 2 r0 tanh(alpha_n h/r0) / (alpha_n (alpha_n^2 - 1) h);
// tests/test_internal_liquid.cpp checks it to 1e-6 (measured 3e-14) and shows that ||f|| fails it.
//
// Convergence and its limit. Where the wall meets the bottom or the lid at a right angle the Neumann data
// are incompatible unless xi' = 0 there (the wall asks d2Omega/dzdr = xi', the planes ask -xi'(h1) at the
// bottom and 0 at the lid), so Omega has weak r^2 log r corner singularities and every function of (64)
// has d2phi/dzdr = 0 on both planes: the wall data's cosine coefficients decay like k^-2 and the added mass
// converges like q1^-3 (upright cylinder, rotation about the bottom: relative error 6.0e-7 at q1 = 40,
// 7.8e-8 at 80). The highest Legendre degrees of (59), with a large slope at the free surface, converge
// slowest (Draugen, xi59_15: 1e-3 of its diagonal at q1 = 40, 4e-5 at 80, 7e-7 at 120). A shaft much
// wider below than at the top makes (65a) ill-conditioned (the narrow part sees I1(s_k r)/I1(s_k rho) ~
// exp(-s_k (rho - r))): Draugen keeps full rank to q1 = 80 (condition 9e9), drops a direction from about
// q1 = 120; a steep 10 -> 4 m taper over 8 m loses rank from q1 = 40 and stalls near 1e-6. Cost for
// Draugen (Q = 25, Q_s = 6): 24 ms at q1 = 40, 83 ms at 80, 170 ms at 120 (one core).
// -------------------------------------------------------------------------------------------------
#include "hydro/InternalTrefftz.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "basis/BeamBasis.hpp"
#include "core/Constants.hpp"
#include "core/Errors.hpp"
#include "core/Quadrature.hpp"
#include "core/SymmetricPart.hpp"
#include "geometry/TowerGeometry.hpp"
#include "hydro/ScaledBessel.hpp"
#include "sloshing/SloshingModes.hpp"

namespace monotower {
namespace {
constexpr double kDropBelow = 1e-14;  // relative eigenvalue cut of the scaled (65a)

// I1(x) / I1(y) and I1'(x) / I1(y) for 0 < x, 0 < y, from the scaled functions.
struct BesselRatios {
  double value, derivative;
};
BesselRatios i1_ratios(double x, double ie1_y, double y) {
  const double e = std::exp(x - y);
  const double ie1 = bessel_i_scaled(1, x);
  const double ie0 = bessel_i_scaled(0, x);
  const double dd = x > 1e-8 ? ie0 - ie1 / x : 0.5;  // e^-x I1'(x), I1' = I0 - I1/x
  return {ie1 / ie1_y * e, dd / ie1_y * e};
}

double rms_ratio(double num2, double den2) { return den2 > 0 ? std::sqrt(num2 / den2) : std::sqrt(num2); }
}  // namespace

double bessel_i_scaled(int nu, double x) {
  if (!(x >= 0)) throw NumericalError("bessel_i_scaled: negative or NaN argument " + std::to_string(x));
  if (nu < 0 || nu > 2)
    throw NumericalError("bessel_i_scaled: order " + std::to_string(nu) + " is not 0, 1 or 2");
  if (nu == 2 && x < 2.0) return std::cyl_bessel_i(2.0, x) * std::exp(-x);
  double i0e, i1e;
  waves::bessel_i01_scaled(x, i0e, i1e);
  if (nu == 0) return i0e;
  if (nu == 1) return i1e;
  return i0e - 2.0 * i1e / x;  // I_2 = I_0 - (2/x) I_1 (A&S 9.6.26); x >= 2 loses under 2 bits
}

StokesJoukowskiTrefftz::StokesJoukowskiTrefftz(const TowerGeometry& geometry, const BeamBasis& basis, int q1,
                                               int quadrature_points, const ExtraFields* extra) {
  const auto& m = geometry.model();
  const int nb = basis.size(), ne = extra ? extra->count : 0, nq = nb + ne;
  q1_ = std::max(q1, 0);
  const int nt = q1_ + 1;
  slope_h1_ = Eigen::VectorXd::Zero(nq);
  b_ = Eigen::MatrixXd::Zero(nt, nq);
  form_ = Eigen::MatrixXd::Zero(nq, nq);
  diag_.q1 = q1_;
  if (!m.has_liquid()) return;
  empty_ = false;
  h1_ = m.tower.shaft_bottom;
  zf_ = m.tower.inner_liquid_level;
  h_ = zf_ - h1_;
  R0_ = geometry.R0();
  r0_ = geometry.r0();

  double piece = m.discretisation.quadrature_max_piece;
  if (q1_ > 0) piece = std::min(piece, h_ / q1_);
  const auto rule = composite_gauss(h1_, zf_, with_breakpoints(geometry.breakpoints(), extra),
                                    std::max(quadrature_points, 2), piece);
  const std::size_t nodes = rule.nodes.size();
  diag_.wall_nodes = static_cast<int>(nodes);

  rho_ = std::max(R0_, r0_);
  for (double z : rule.nodes) rho_ = std::max(rho_, geometry.inner_radius(z));
  for (double z : geometry.breakpoints())
    if (z > h1_ && z < zf_)
      rho_ = std::max({rho_, geometry.inner_radius(z, Side::Below), geometry.inner_radius(z, Side::Above)});
  if (!(rho_ > 0))
    throw NumericalError("internal Trefftz: the shaft has zero radius on " + std::to_string(h1_) + " < z < " +
                         std::to_string(zf_));
  diag_.normalisation_radius = rho_;

  Eigen::VectorXd v, d1, d2, t(ne);
  basis.evaluate_all(h1_, v, d1, d2);
  slope_h1_.head(nb) = d1;
  if (ne > 0) {
    extra->slope(h1_, t.data());
    slope_h1_.tail(ne) = t;
  }

  std::vector<double> s(static_cast<std::size_t>(nt)), ie1_rho(static_cast<std::size_t>(nt));
  for (int k = 1; k < nt; ++k) {
    s[k] = kPi * k / h_;
    ie1_rho[k] = bessel_i_scaled(1, s[k] * rho_);
  }

  // Node data: phi_n(R_i, z), r dphi_n/dn ds/dz / R_i = phi_r - R' phi_z, the wall data g_j and xi_j.
  Eigen::MatrixXd phi(nt, static_cast<Eigen::Index>(nodes)), dphi(nt, static_cast<Eigen::Index>(nodes));
  Eigen::MatrixXd data(nq, static_cast<Eigen::Index>(nodes)), xi(nq, static_cast<Eigen::Index>(nodes));
  std::vector<double> radius(nodes), pnorm(nodes);
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(nt, nt), rhs = Eigen::MatrixXd::Zero(nt, nq);
  for (std::size_t a = 0; a < nodes; ++a) {
    const auto col = static_cast<Eigen::Index>(a);
    const double z = rule.nodes[a], w = rule.weights[a];
    const double R = geometry.inner_radius(z), Rp = geometry.inner_slope(z);
    const double zeta = z - zf_, zl = z - h1_;
    radius[a] = R;
    phi(0, col) = R;
    dphi(0, col) = 1.0;
    for (int k = 1; k < nt; ++k) {
      const auto rat = i1_ratios(s[k] * R, ie1_rho[k], s[k] * rho_);
      const double c = std::cos(s[k] * zl), sn = std::sin(s[k] * zl);
      phi(k, col) = rat.value * c;
      dphi(k, col) = s[k] * rat.derivative * c + Rp * s[k] * rat.value * sn;  // phi_r - R' phi_z
    }
    // dP/dn sqrt(1+R'^2) = P_r - R' P_z = xi'(h1) [(zeta^2 - 3 R^2/4) - 2 R' zeta R] / (2h)   (65b)
    pnorm[a] = ((zeta * zeta - 0.75 * R * R) - 2.0 * Rp * zeta * R) / (2.0 * h_);
    basis.evaluate_all(z, v, d1, d2);
    xi.col(col).head(nb) = v;
    if (ne > 0) {
      extra->value(z, t.data());
      xi.col(col).tail(ne) = t;
    }
    data.col(col) = xi.col(col) - slope_h1_ * pnorm[a];
    M.noalias() += (w * R) * phi.col(col) * dphi.col(col).transpose();    // (65a): row n tests, column k
    rhs.noalias() += (w * R) * phi.col(col) * data.col(col).transpose();  // (65b)
  }

  // Solve (65): symmetrise, Jacobi-scale, symmetric eigen-decomposition with a relative cut.
  const double mnorm = M.norm();
  diag_.gram_asymmetry = mnorm > 0 ? (M - M.transpose()).norm() / mnorm : 0.0;
  const Eigen::MatrixXd Ms = symmetric_part(M);
  Eigen::VectorXd scale(nt);
  for (int k = 0; k < nt; ++k) scale[k] = Ms(k, k) > 0 ? 1.0 / std::sqrt(Ms(k, k)) : 1.0;
  const Eigen::MatrixXd S = scale.asDiagonal() * Ms * scale.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(S);
  if (eig.info() != Eigen::Success)
    throw NumericalError("internal Trefftz: eigen-decomposition of (65a) failed");
  const Eigen::VectorXd& lam = eig.eigenvalues();
  const double lmax = lam.maxCoeff();
  const double lmin = lam.minCoeff();
  diag_.condition = lmin > 0 ? lmax / lmin : std::numeric_limits<double>::infinity();
  Eigen::VectorXd inv = Eigen::VectorXd::Zero(nt);
  int rank = 0;
  for (int k = 0; k < nt; ++k)
    if (lam[k] > kDropBelow * lmax) {
      inv[k] = 1.0 / lam[k];
      ++rank;
    }
  diag_.rank = rank;
  const Eigen::MatrixXd& V = eig.eigenvectors();
  b_ = scale.asDiagonal() * (V * (inv.asDiagonal() * (V.transpose() * (scale.asDiagonal() * rhs))));

  // Wall potential, Neumann residual and the boundary form of (56b).
  nodes_z_ = rule.nodes;
  nodes_w_ = rule.weights;
  nodes_r_ = radius;
  nodes_slope_.resize(nodes);
  wall_omega_.resize(nq, static_cast<Eigen::Index>(nodes));
  wall_xi_ = xi;
  double worst = 0;
  Eigen::VectorXd res2 = Eigen::VectorXd::Zero(nq), dat2 = Eigen::VectorXd::Zero(nq);
  for (std::size_t a = 0; a < nodes; ++a) {
    const auto col = static_cast<Eigen::Index>(a);
    const double w = rule.weights[a], R = radius[a], zeta = rule.nodes[a] - zf_;
    nodes_slope_[a] = geometry.inner_slope(rule.nodes[a]);
    const double pw = (zeta * zeta * R - 0.25 * R * R * R) / (2.0 * h_);  // P / xi'(h1) on the wall
    wall_omega_.col(col) = slope_h1_ * pw + b_.transpose() * phi.col(col);
    const Eigen::VectorXd dn = slope_h1_ * pnorm[a] + b_.transpose() * dphi.col(col);  // Omega_r - R' Omega_z
    res2.array() += w * (dn - xi.col(col)).array().square();
    dat2.array() += w * xi.col(col).array().square();
    form_.noalias() +=
        (w * R) * xi.col(col) * wall_omega_.col(col).transpose();  // row i: xi_i, column j: Omega_j
  }
  for (int j = 0; j < nq; ++j) worst = std::max(worst, rms_ratio(res2[j], dat2[j]));
  diag_.wall_residual = worst;
  form_.noalias() += slope_h1_ * bottom_moments().transpose();  // xi_i'(h1) int_0^R0 r^2 Omega_j(r, h1) dr
}

double StokesJoukowskiTrefftz::potential(int j, double r, double z) const {
  if (empty_) return 0.0;
  const double zeta = z - zf_, zl = z - h1_;
  double o = slope_h1_[j] * (zeta * zeta * r - 0.25 * r * r * r) / (2.0 * h_) + b_(0, j) * r;
  for (int k = 1; k <= q1_; ++k) {
    const double s = kPi * k / h_;
    if (r > 0)
      o += b_(k, j) * i1_ratios(s * r, bessel_i_scaled(1, s * rho_), s * rho_).value * std::cos(s * zl);
  }
  return o;
}

void StokesJoukowskiTrefftz::gradient(int j, double r, double z, double& d_r, double& d_z) const {
  d_r = d_z = 0;
  if (empty_) return;
  const double zeta = z - zf_, zl = z - h1_;
  d_r = slope_h1_[j] * (zeta * zeta - 0.75 * r * r) / (2.0 * h_) + b_(0, j);
  d_z = slope_h1_[j] * zeta * r / h_;
  for (int k = 1; k <= q1_; ++k) {
    const double s = kPi * k / h_;
    const auto rat = i1_ratios(std::max(s * r, 1e-300), bessel_i_scaled(1, s * rho_), s * rho_);
    d_r += b_(k, j) * s * rat.derivative * std::cos(s * zl);
    d_z -= b_(k, j) * s * rat.value * std::sin(s * zl);
  }
}

Eigen::VectorXd StokesJoukowskiTrefftz::bottom_moments() const {
  if (empty_) return Eigen::VectorXd::Zero(size());
  const double R0 = R0_, R2 = R0 * R0, R4 = R2 * R2;
  // int_0^R0 r^2 phi_k(r, h1) dr: r^3 -> R0^4/4;  I1(s r)/I1(s rho) -> R0^2 I2(s R0) / (s I1(s rho)).
  Eigen::VectorXd t(q1_ + 1);
  t[0] = R4 / 4.0;
  for (int k = 1; k <= q1_; ++k) {
    const double s = kPi * k / h_;
    t[k] = R2 / s * bessel_i_scaled(2, s * R0) / bessel_i_scaled(1, s * rho_) * std::exp(s * (R0 - rho_));
  }
  // int_0^R0 r^2 P(r, h1) dr = xi'(h1) (h^2 R0^4/4 - R0^6/24) / (2h)
  return slope_h1_ * ((h_ * h_ * R4 / 4.0 - R4 * R2 / 24.0) / (2.0 * h_)) + b_.transpose() * t;
}

Eigen::VectorXd StokesJoukowskiTrefftz::lid_projections(double K) const {
  if (empty_) return Eigen::VectorXd::Zero(size());
  const double r0 = r0_, al = K * r0;
  const double j1 = std::cyl_bessel_j(1.0, al), j2 = std::cyl_bessel_j(2.0, al),
               j3 = std::cyl_bessel_j(3.0, al);
  const double dj1 = std::cyl_bessel_j(0.0, al) - j1 / al;
  // int_0^r0 r f phi_k(r, h1 + h) dr with f = J1(K r)/J1(al): r^2 J1(K r) -> r0^2 J2(al)/K; Lommel for I1:
  // r0 [s J1(al) I1'(s r0) - K J1'(al) I1(s r0)] / (K^2 + s^2), times cos(s_k h) = (-1)^k / I1(s rho).
  Eigen::VectorXd t(q1_ + 1);
  t[0] = r0 * r0 * j2 / (K * j1);
  for (int k = 1; k <= q1_; ++k) {
    const double s = kPi * k / h_;
    const double ie1r = bessel_i_scaled(1, s * r0), ie0r = bessel_i_scaled(0, s * r0);
    const double e = std::exp(s * (r0 - rho_)) / bessel_i_scaled(1, s * rho_);
    const double i1 = ie1r * e, di1 = (ie0r - ie1r / (s * r0)) * e;
    const double sign = (k % 2 == 0) ? 1.0 : -1.0;
    t[k] = sign * r0 * (s * j1 * di1 - K * dj1 * i1) / ((K * K + s * s) * j1);
  }
  // P(r, h1 + h) = -xi'(h1) r^3 / (8h);  int_0^r0 r^4 J1(K r) dr = (al^4 J2(al) - 2 al^3 J3(al)) / K^5.
  const double k5 = K * K * K * K * K;
  const double p = -(al * al * al * al * j2 - 2.0 * al * al * al * j3) / (8.0 * h_ * k5 * j1);
  return slope_h1_ * p + b_.transpose() * t;
}

Eigen::VectorXd StokesJoukowskiTrefftz::lid_projections_green(double K) const {
  if (empty_) return Eigen::VectorXd::Zero(size());
  // Phi = J1(K r)/J1(K r0) V(z), V = cosh(K (z - h1)) / cosh(K h) (overflow-safe), dPhi/dz = 0 on L2 and
  // dPhi/dz = K tanh(K h) Phi on L0. Green's second identity with Omega_j (dOmega/dz = 0 on L0):
  //   kappa int_L0 r f Omega_j = int_{L1+L2} r Phi dOmega_j/dn ds - int_L1 r Omega_j dPhi/dn ds.
  const double al = K * r0_, j1a = std::cyl_bessel_j(1.0, al), e2h = std::exp(-2.0 * K * h_);
  auto vert = [&](double s, double& v, double& dv) {
    const double e = std::exp(K * (s - h_)) / (1.0 + e2h), es = std::exp(-2.0 * K * s);
    v = e * (1.0 + es);
    dv = K * e * (1.0 - es);
  };
  const auto n = static_cast<Eigen::Index>(nodes_z_.size());
  Eigen::VectorXd wphi(n), wdn(n);
  double v, dv;
  for (Eigen::Index a = 0; a < n; ++a) {
    const auto i = static_cast<std::size_t>(a);
    const double R = nodes_r_[i], x = K * R, w = nodes_w_[i] * R;
    vert(nodes_z_[i] - h1_, v, dv);
    const double j1 = std::cyl_bessel_j(1.0, x), dj1 = std::cyl_bessel_j(0.0, x) - (x > 0 ? j1 / x : 0.5);
    wphi[a] = w * j1 / j1a * v;
    wdn[a] = w * (K * dj1 / j1a * v - nodes_slope_[i] * j1 / j1a * dv);  // R (Phi_r - R' Phi_z)
  }
  vert(0.0, v, dv);
  // xi_j'(h1) int_0^R0 r^2 Phi(r, h1) dr = xi_j'(h1) V(h1) R0^2 J2(K R0) / (K J1(al))
  const double bottom = v * R0_ * R0_ * std::cyl_bessel_j(2.0, K * R0_) / (K * j1a);
  return slope_h1_ * bottom + wall_xi_ * wphi - wall_omega_ * wdn;
}

InternalLiquid internal_trefftz(const TowerGeometry& geometry, const BeamBasis& basis,
                                const SloshingModes& modes, int q1, int quadrature_points,
                                TrefftzDiagnostics* diagnostics, const ExtraFields* extra) {
  const auto& m = geometry.model();
  const int nq = basis.size() + (extra ? extra->count : 0), ns = modes.count();
  InternalLiquid out;
  out.level = HydroLevel::Trefftz;
  out.added_mass = Eigen::MatrixXd::Zero(nq, nq);
  out.coupling = Eigen::MatrixXd::Zero(ns, nq);
  StokesJoukowskiTrefftz t(geometry, basis, q1, quadrature_points, extra);
  TrefftzDiagnostics diag = t.diagnostics();
  if (!t.empty()) {
    const double rho = m.tower.liquid_density;
    const Eigen::MatrixXd a = kPi * rho * t.boundary_form();
    const double an = a.norm();
    diag.added_mass_asymmetry = an > 0 ? (a - a.transpose()).norm() / an : 0.0;
    out.added_mass = symmetric_part(a);
    // (54) through Green's identity when the modes are the cosh modes of (63) (kappa = K tanh(K h)),
    // else (and for the diagnostics) directly on the lid.
    Eigen::MatrixXd lid(ns, nq);
    for (int k = 0; k < ns; ++k) {
      const double K = modes.wavenumber(k), kap = modes.kappa(k);
      const bool cosh_mode = std::abs(kap - K * std::tanh(K * m.tower.liquid_depth())) <= 1e-12 * kap;
      lid.row(k) = (rho * kPi * kap) * t.lid_projections(K).transpose();
      if (cosh_mode)
        out.coupling.row(k) = (rho * kPi) * t.lid_projections_green(K).transpose();
      else
        out.coupling.row(k) = lid.row(k);
    }
    const double dn = out.coupling.norm();
    diag.coupling_lid_difference = dn > 0 ? (out.coupling - lid).norm() / dn : 0.0;
  }
  if (diagnostics) *diagnostics = diag;
  return out;
}

}  // namespace monotower
