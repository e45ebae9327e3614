// The Trefftz external hydrodynamics (src/hydro/ExternalTrefftz, HeaveRadiation) against independent
// references: the exact eigenfunction solution of a uniform bottom-mounted cylinder and the MacCamy-Fuchs /
// Haskind surge damping (tests/reference/UniformCylinder), eigenfunction matching for a stepped cylinder
// (tests/reference/SteppedCylinder), and, for heave, an eigenfunction-matching solution of the stepped
// cylinder written in this file (HeaveMatching below, no src/ code). Conventions: time factor
// e^{-i omega t}, A + (i/omega) B = -rho pi \int_Gamma phi_k g_i r dl, basis weights in m (xi_1 = 1,
// xi_2 = z / L, so the reference modes are surge() and pitch(L)). Every case names its reference and its
// tolerance; the numbers quoted in comments are the measured ones (q2 = 40, 16 Gauss points per <= 10 m).
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "basis/BeamBasis.hpp"
#include "core/Constants.hpp"
#include "core/Errors.hpp"
#include "eigen/HeaveEigen.hpp"
#include "geometry/TowerGeometry.hpp"
#include "hydro/ExternalTrefftz.hpp"
#include "hydro/HeaveRadiation.hpp"
#include "model/ModelFile.hpp"
#include "reference/SteppedCylinder.hpp"
#include "reference/UniformCylinder.hpp"
#include "support/CylinderModel.hpp"

using namespace monotower;
using test_models::cylinder_toml;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kRho = 1025.0, kG = 9.81;
// The comparison band, rad/s (periods 2.1 .. 31 s; the paper's structural periods are 1.5 .. 4.2 s).
const std::vector<double> kBand{0.2, 0.3, 0.4, 0.6, 0.8, 1.0, 1.5, 2.0, 2.5, 3.0};

struct Setup {
  Model model;
  std::unique_ptr<TowerGeometry> geometry;
  std::unique_ptr<BeamBasis> basis;
  explicit Setup(const std::string& toml) : Setup(load_model_text(toml, "test")) {}
  explicit Setup(Model m) : model(std::move(m)) {
    geometry = std::make_unique<TowerGeometry>(model);
    basis = std::make_unique<BeamBasis>(model);
  }
  Setup(const Setup&) = delete;  // geometry refers to model
  TrefftzExternal external(int q2 = 40, const std::string& variant = "outgoing") const {
    TrefftzOptions o;
    o.q2 = q2;
    o.variant = variant;
    return TrefftzExternal(*geometry, *basis, o);
  }
};

Setup draugen() { return Setup(load_model(MONOTOWER_SOURCE_DIR "/models/draugen.toml")); }

// max |x_ij - r_ij| / sqrt(r_ii r_jj) over the 2 x 2 rigid-mode block (relative to the diagonal scale, so
// that a small off-diagonal entry is not over-weighted).
double block_error(const Eigen::MatrixXd& x, const Eigen::MatrixXd& r) {
  double e = 0.0;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) e = std::max(e, std::abs(x(i, j) - r(i, j)) / std::sqrt(r(i, i) * r(j, j)));
  return e;
}

double min_eigenvalue_ratio(const Eigen::MatrixXd& m) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (m + m.transpose()));
  return es.eigenvalues().minCoeff() / es.eigenvalues().cwiseAbs().maxCoeff();
}

// ---------------------------------------------------------------------------------------------------------
// Heave reference for the stepped cylinder (column radius a on a caisson of radius b, roof at z = c, depth d)
// in the limit omega -> infinity (psi = 0 on z = d), which is where the heave period lies (K d ~ 5000 at
// T = 0.43 s; Trefftz A33 at T = 0.43 s and at omega = infinity differ by 1e-4 for Draugen).
//   Region I  (r > b):         phi = sum_j alpha_j cos(k_j z) K_0(k_j r)/K_0(k_j b),  k_j = (j - 1/2) pi / d;
//   Region II (a < r < b, c < z < d, h = d - c): phi = (z - d) + sum_l cos(m_l (z - c)) (beta_l I_0(m_l
//   r)/I_0(m_l b)
//     + gamma_l K_0(m_l r)/K_0(m_l a)),  m_l = (l - 1/2) pi / h; z - d meets the roof data d phi/dz = 1 and
//     phi = 0 on z = d; the column wall r = a is vertical (data 0): beta_l I_0'(m_l a)/I_0(m_l b) + gamma_l
//     K_0'(m_l a)/K_0(m_l a) = 0; continuity of phi on r = b projected on cos(m_l (z - c)); d phi/dr on r = b
//     (0 on the caisson wall z < c, d phi_II/dr above) projected on cos(k_j z). A33 = -2 pi rho \int_a^b r
//     phi(r, c) dr with \int r I_0 = r I_1 / m, \int r K_0 = -r K_1 / m. Converges to 1e-5 with N_I = 400.
double heave_matching_infinity(double a, double b, double c, double d, int NI) {
  using reference::detail::bessel_i_scaled;
  using reference::detail::bessel_k_scaled;
  const double h = d - c;
  const int NII = std::max(8, static_cast<int>(std::lround(NI * h / d)));
  auto cc = [](double k1, double k2, double z0, double z1, double shift) {
    // \int_z0^z1 cos(k1 z) cos(k2 (z - shift)) dz
    auto F = [&](double z) {
      const double A = k1 - k2, B = k1 + k2;
      const double t1 = std::abs(A) > 1e-13 ? std::sin(A * z + k2 * shift) / A : z * std::cos(k2 * shift);
      return 0.5 * (t1 + std::sin(B * z - k2 * shift) / B);
    };
    return F(z1) - F(z0);
  };
  const int n = NI + 2 * NII;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  std::vector<double> kj(NI), ml(NII);
  for (int j = 0; j < NI; ++j) kj[j] = (j + 0.5) * kPi / d;
  for (int l = 0; l < NII; ++l) ml[l] = (l + 0.5) * kPi / h;
  for (int j = 0; j < NI; ++j) {
    const double x = kj[j] * b;
    M(j, j) = -kj[j] * bessel_k_scaled(1, x) / bessel_k_scaled(0, x) * d / 2;
  }
  for (int l = 0; l < NII; ++l) {
    const double m = ml[l], xa = m * a, xb = m * b, e = std::exp(-m * (b - a));
    const double I0b = bessel_i_scaled(0, xb), K0a = bessel_k_scaled(0, xa);
    const double dFb = m * bessel_i_scaled(1, xb) / I0b, dFa = m * e * bessel_i_scaled(1, xa) / I0b;
    const double dGa = -m * bessel_k_scaled(1, xa) / K0a, Gb = e * bessel_k_scaled(0, xb) / K0a;
    const double dGb = -m * e * bessel_k_scaled(1, xb) / K0a;
    M(NI + l, NI + l) = dFa;
    M(NI + l, NI + NII + l) = dGa;
    for (int j = 0; j < NI; ++j) {
      const double L = cc(kj[j], m, c, d, c);
      M(NI + NII + l, j) = L;
      M(j, NI + l) = -L * dFb;
      M(j, NI + NII + l) = -L * dGb;
    }
    M(NI + NII + l, NI + l) = -h / 2;
    M(NI + NII + l, NI + NII + l) = -Gb * h / 2;
    rhs(NI + NII + l) = (std::cos(m * h) - 1.0) / (m * m);  // \int_c^d (z - d) cos(m (z - c)) dz
  }
  const Eigen::VectorXd x = M.partialPivLu().solve(rhs);
  double s = (c - d) * (b * b - a * a) / 2;
  for (int l = 0; l < NII; ++l) {
    const double m = ml[l], xa = m * a, xb = m * b, e = std::exp(-m * (b - a));
    const double I0b = bessel_i_scaled(0, xb), K0a = bessel_k_scaled(0, xa);
    s += x(NI + l) * (b * bessel_i_scaled(1, xb) - a * e * bessel_i_scaled(1, xa)) / (m * I0b);
    s += x(NI + NII + l) * (a * bessel_k_scaled(1, xa) - b * e * bessel_k_scaled(1, xb)) / (m * K0a);
  }
  return -2.0 * kPi * kRho * s;
}
}  // namespace

// ---------------------------------------------------------------------------------------------------------
TEST_CASE("Trefftz external: uniform cylinder against the exact eigenfunction solution", "[trefftz][hydro]") {
  // Reference: UniformCylinder (400 vertical modes) and the closed-form MacCamy-Fuchs/Haskind surge damping.
  // Tolerances over 0.2 <= omega <= 3: A 0.3 % of the diagonal scale (measured worst 1.0e-3 relative on
  // A_22 at omega = 3, d = 250: the q2 = 40 truncation near the free surface); B and the far-field B 1e-7
  // (the modes are orthogonal on a uniform wall, so the propagating coefficient is exact). Limits: A(0)
  // 1e-6 (the rigid-lid solution is two-dimensional), A(inf) 0.3 % (measured 1.8e-3 on A_22).
  struct Geo {
    double a, d;
  };
  for (const Geo& geo : {Geo{8.2, 250.0}, Geo{4.25, 45.0}}) {
    const double L = geo.d + 50.0;
    const Setup s(cylinder_toml(geo.a, geo.a, 0.4 * geo.d, geo.d, L));
    const TrefftzExternal ext = s.external(40);
    const reference::UniformCylinder ref(geo.a, geo.d, kRho, kG);
    const std::vector<reference::ModeShape> modes{reference::ModeShape::surge(),
                                                  reference::ModeShape::pitch(L)};
    INFO("a = " << geo.a << ", d = " << geo.d);
    for (double w : kBand) {
      INFO("omega = " << w);
      const RadiationResult r = ext.radiation(w);
      const reference::RadiationCoefficients rr = ref.coefficients(w, modes);
      CHECK(block_error(r.added_mass, rr.added_mass) < 3e-3);
      CHECK(block_error(r.damping, rr.damping) < 1e-7);
      CHECK(block_error(r.damping_far_field, rr.damping) < 1e-7);
      CHECK(std::abs(r.damping(0, 0) / ref.surge_damping_closed_form(w) - 1.0) < 1e-7);
      CHECK(r.backward_error < 1e-13);
    }
    const Eigen::MatrixXd A0 = ext.added_mass_zero(), Ainf = ext.added_mass_infinity();
    CHECK(block_error(A0, ref.low_frequency_limit(modes).added_mass) < 1e-6);
    CHECK(std::abs(A0(0, 0) / (kRho * kPi * geo.a * geo.a * geo.d) - 1.0) < 1e-9);  // displaced mass
    CHECK(block_error(Ainf, ref.high_frequency_limit(modes).added_mass) < 3e-3);
  }
}

TEST_CASE("Trefftz external: A(omega) tends to A(0) and A(infinity)", "[trefftz][hydro]") {
  // Reference: the limit problems solved with their own bases. Rate: A(omega) - A(0) = O((K a)^2 log K a)
  // (0.05 % at omega = 0.02), A(omega) - A(inf) = O(1/(K a)) (measured 0.13 %, 0.04 %, 0.01 % of A_11 at
  // omega = 5, 10, 20 for the Draugen-like caisson). Tolerances: 0.2 % at omega = 0.02 and at omega = 20,
  // and the distance to A(inf) must shrink from omega = 5 to 10 to 20.
  for (const std::string& toml :
       {cylinder_toml(8.2, 8.2, 100.0, 250.0, 300.0), cylinder_toml(22.5, 52.1, 38.0, 250.0, 280.1)}) {
    const Setup s(toml);
    const TrefftzExternal ext = s.external(40);
    const Eigen::MatrixXd A0 = ext.added_mass_zero(), Ainf = ext.added_mass_infinity();
    CHECK(block_error(ext.added_mass(0.02), A0) < 2e-3);
    double last = kInf;
    for (double w : {5.0, 10.0, 20.0}) {
      const double e = block_error(ext.added_mass(w), Ainf);
      CHECK(e < last);
      last = e;
    }
    CHECK(last < 2e-3);
  }
}

TEST_CASE("Trefftz external: stepped Draugen-like caisson against eigenfunction matching",
          "[trefftz][hydro]") {
  // Reference: SteppedCylinder (120 + 102 modes; converged to 1e-5) for r1 = 22.5, r2 = 52.1, l2 = 38,
  // d = 250. The single-domain Trefftz sum (66a) is an expansion about the axis valid for r > r2; above the
  // roof it converges only weakly (the corner (r2, l2)), so A converges slowly in q2. Measured worst over the
  // band (relative to the diagonal scale): A 2.3 % (q2 = 20), 1.44 % (40), 0.97 % (80); B 0.93 % at
  // omega = 0.2 (q2 = 40, less than 3e-4 above omega = 0.4). Tolerances: A 2 %, B 1.5 %; the error must
  // shrink with q2. Near- vs far-field B: they differ by the truncation (0.94 % at omega = 0.2, 0.18 % at
  // 0.4); tolerance 2 % over the band, 0.3 % for omega >= 0.4.
  const double a = 22.5, b = 52.1, c = 38.0, d = 250.0, L = 280.1;
  const Setup s(cylinder_toml(a, b, c, d, L));
  const reference::SteppedCylinder ref(a, b, c, d, kRho, kG);
  const auto modes = reference::SteppedCylinder::rigid_modes(L);
  const TrefftzExternal ext = s.external(40);
  double worstA = 0.0, worstB = 0.0;
  for (double w : kBand) {
    INFO("omega = " << w);
    const RadiationResult r = ext.radiation(w);
    const reference::RadiationCoefficients rr = ref.coefficients(w, modes);
    const double eA = block_error(r.added_mass, rr.added_mass), eB = block_error(r.damping, rr.damping);
    worstA = std::max(worstA, eA);
    worstB = std::max(worstB, eB);
    CHECK(eA < 0.02);
    CHECK(eB < 0.015);
    const double nf = block_error(r.damping_far_field, r.damping);
    CHECK(nf < (w >= 0.4 ? 3e-3 : 0.02));
  }
  INFO("worst A " << worstA << ", worst B " << worstB);
  CHECK(block_error(ext.added_mass_zero(), ref.low_frequency_limit(modes).added_mass) < 0.02);
  CHECK(block_error(ext.added_mass_infinity(), ref.high_frequency_limit(modes).added_mass) < 0.02);
  // convergence in q2 at omega = 0.6 (the caisson still radiates)
  const reference::RadiationCoefficients r06 = ref.coefficients(0.6, modes);
  double last = kInf;
  for (int q2 : {20, 40, 80}) {
    const double e = block_error(s.external(q2).added_mass(0.6), r06.added_mass);
    INFO("q2 = " << q2 << ": error " << e);
    CHECK(e < last);
    last = e;
  }
}

TEST_CASE("Trefftz external: the paper's shared-c0 variant", "[trefftz][hydro]") {
  // Errata 7: (66a)/(66b) share a real c0 between psi and psibar, exact only when the vertical modes are
  // orthogonal on the wetted surface. Uniform cylinder: the variants agree to round-off (tolerance 1e-9).
  // Stepped caisson: A agrees to 1e-4 (measured 8e-5 at omega = 0.2) but the paper's B is too small where
  // the caisson radiates: measured -11.2 % at omega = 0.2, -0.35 % at 0.4, < 5e-5 from 0.6 up (against
  // the reference the outgoing B errs by -0.93 %, -0.03 %). Tolerances: |dA| < 1e-3; dB < -5 % at
  // omega = 0.2, |dB| < 1e-3 at omega >= 0.6.
  {
    const Setup s(cylinder_toml(8.2, 8.2, 100.0, 250.0, 300.0));
    const TrefftzExternal out = s.external(40), pap = s.external(40, "paper");
    for (double w : {0.2, 1.0, 3.0}) {
      const RadiationResult a = out.radiation(w), p = pap.radiation(w);
      CHECK(block_error(p.added_mass, a.added_mass) < 1e-9);
      CHECK(block_error(p.damping, a.damping) < 1e-9);
    }
  }
  const double a = 22.5, b = 52.1, c = 38.0, d = 250.0, L = 280.1;
  const Setup s(cylinder_toml(a, b, c, d, L));
  const TrefftzExternal out = s.external(40), pap = s.external(40, "paper");
  const reference::SteppedCylinder ref(a, b, c, d, kRho, kG);
  for (double w : kBand) {
    INFO("omega = " << w);
    const RadiationResult o = out.radiation(w), p = pap.radiation(w);
    CHECK(block_error(p.added_mass, o.added_mass) < 1e-3);
    const double dB = p.damping(0, 0) / o.damping(0, 0) - 1.0;
    if (w == 0.2) CHECK(dB < -0.05);
    if (w >= 0.6) CHECK(std::abs(dB) < 1e-3);
  }
  // the outgoing solution is the closer one to the reference at omega = 0.2
  const auto rr = ref.coefficients(0.2, reference::SteppedCylinder::rigid_modes(L));
  CHECK(block_error(out.damping(0.2), rr.damping) < block_error(pap.damping(0.2), rr.damping));
}

TEST_CASE("Trefftz external, matched variant: stepped caisson against eigenfunction matching",
          "[trefftz][hydro][matched]") {
  // The two-subdomain solution (trefftz::MatchedSolver) for the same Draugen-like stepped cylinder; its
  // algorithm is the reference's (eigenfunction matching), implemented independently on the project's
  // quadrature and Bessel routines, so this checks the implementation; the tapered Draugen case below checks
  // its convergence. Measured at q2 = 40 (region I 41, region II 35 functions): A worst 4.5e-4 (omega = 3),
  // B 1.3e-4 (omega = 0.2), near/far B 2.2e-6, A(0) 1.8e-4, A(inf) 7.6e-4, condition < 10. Tolerances:
  // A 1e-3, B 5e-4, near/far 1e-5, limits 1e-3; the uniform cylinder (no roof) falls back to "outgoing".
  const double a = 22.5, b = 52.1, c = 38.0, d = 250.0, L = 280.1;
  const Setup s(cylinder_toml(a, b, c, d, L));
  const reference::SteppedCylinder ref(a, b, c, d, kRho, kG);
  const auto modes = reference::SteppedCylinder::rigid_modes(L);
  const TrefftzExternal ext = s.external(40, "matched");
  for (double w : kBand) {
    INFO("omega = " << w);
    const RadiationResult r = ext.radiation(w);
    const reference::RadiationCoefficients rr = ref.coefficients(w, modes);
    CHECK(block_error(r.added_mass, rr.added_mass) < 1e-3);
    CHECK(block_error(r.damping, rr.damping) < 5e-4);
    CHECK(block_error(r.damping_far_field, r.damping) < 1e-5);
    CHECK(r.condition < 1e3);
  }
  CHECK(block_error(ext.added_mass_zero(), ref.low_frequency_limit(modes).added_mass) < 1e-3);
  CHECK(block_error(ext.added_mass_infinity(), ref.high_frequency_limit(modes).added_mass) < 1e-3);
  const HydroProfile p = ext.hydro_profile(0, 1.0, 40);
  CHECK(p.z.size() == 42);

  const Setup u(cylinder_toml(8.2, 8.2, 100.0, 250.0, 300.0));
  const TrefftzExternal um = u.external(40, "matched"), uo = u.external(40, "outgoing");
  CHECK((um.added_mass(1.0) - uo.added_mass(1.0)).norm() == 0.0);
}

TEST_CASE("Trefftz external, matched variant: Draugen convergence and smoothness",
          "[trefftz][hydro][matched]") {
  // models/draugen.toml (tapered tower on the caisson roof). Measured at T = 4.05 s: A_11 = 3.8932e8 (q2 =
  // 40), 3.8939e8 (80), 3.8941e8 (120); the largest relative change of a diagonal entry 3.1e-3 (30 ->
  // 40), 1.2e-3 (40 -> 60), 2.3e-4 (60 -> 80); A(omega) changes by 2e-12 between omega and omega (1 + 1e-10)
  // (the single-domain sum: 1e-10 at q2 = 40, up to 1e-4 at q2 = 80 without the filter); the single-domain
  // A_11 at q2 = 40 is 2.0 % lower, its tower entries agree to 1e-5. Tolerances: rigid block q2 = 40 vs 80
  // within 5e-4, smoothness 1e-10, A and B positive semi-definite, single-domain A_11 within 3 %.
  const Setup s = draugen();
  const double w = 2.0 * kPi / 4.05;
  TrefftzOptions o = TrefftzOptions::from_model(s.model);
  o.variant = "matched";
  const TrefftzExternal m40(*s.geometry, *s.basis, o);
  o.q2 = 80;
  const TrefftzExternal m80(*s.geometry, *s.basis, o);
  const RadiationResult r40 = m40.radiation(w), r80 = m80.radiation(w);
  CHECK(block_error(r40.added_mass, r80.added_mass) < 5e-4);
  const RadiationResult r40b = m40.radiation(w * (1.0 + 1e-10));
  CHECK((r40b.added_mass - r40.added_mass).norm() < 1e-10 * r40.added_mass.norm());
  CHECK(min_eigenvalue_ratio(r40.added_mass) > -1e-12);
  CHECK(min_eigenvalue_ratio(r40.damping) > -1e-9);
  for (int i = 0; i < 25; ++i) CHECK(std::abs(r40.damping_far_field(i, i) / r40.damping(i, i) - 1.0) < 1e-4);
  TrefftzOptions so = TrefftzOptions::from_model(s.model);
  so.variant = "outgoing";  // the single-domain sum
  const TrefftzExternal single(*s.geometry, *s.basis, so);
  const RadiationResult rs = single.radiation(w);
  CHECK(std::abs(rs.added_mass(0, 0) / r40.added_mass(0, 0) - 1.0) < 0.03);
  CHECK(std::abs(rs.added_mass(17, 17) / r40.added_mass(17, 17) - 1.0) < 1e-5);  // README: "to 1e-5"
}

TEST_CASE("Trefftz external: Draugen model, conditioning and definiteness", "[trefftz][hydro]") {
  // models/draugen.toml (Q = 25, q2 = 40), single-domain sum. The Galerkin systems are scaled to unit
  // diagonal and solved by the SVD with a Tikhonov filter (lambda = 1e-11 s_max; no direction is filtered at
  // q2 = 40, where the condition is 1e9): backward error below 1e-13; A(omega), A(0), A(inf) symmetric
  // positive semi-definite to round-off (smallest eigenvalue > -1e-12 of the largest; the caisson entries are
  // ~1e5 times the tower's); the near-field B of the truncated sum is positive semi-definite to 1e-8
  // (measured -7.8e-9 at T = 1.55 s; tolerance 1e-6); near- and far-field B agree on every diagonal entry to
  // 1 % (measured < 1e-3 at T = 1.55 .. 6 s).
  const Setup s = draugen();
  REQUIRE(s.basis->size() == 25);
  TrefftzOptions so = TrefftzOptions::from_model(s.model);
  so.variant = "outgoing";  // the single-domain sum (the matched default is tested above)
  const TrefftzExternal ext(*s.geometry, *s.basis, so);
  CHECK(min_eigenvalue_ratio(ext.added_mass_zero()) > -1e-12);
  CHECK(min_eigenvalue_ratio(ext.added_mass_infinity()) > -1e-12);
  for (double T : {1.55, 4.12, 6.0}) {
    INFO("T = " << T);
    const RadiationResult r = ext.radiation(2.0 * kPi / T);
    CHECK(r.backward_error < 1e-13);
    CHECK((r.added_mass - r.added_mass.transpose()).norm() == 0.0);
    CHECK(min_eigenvalue_ratio(r.added_mass) > -1e-12);
    CHECK(min_eigenvalue_ratio(r.damping) > -1e-6);  // near-field B of a truncated sum: PSD to ~1e-8
    for (int i = 0; i < 25; ++i) CHECK(std::abs(r.damping_far_field(i, i) / r.damping(i, i) - 1.0) < 0.01);
    // the caisson (xi_1) entry against the tower's highest function: the 1e5 dynamic range
    CHECK(r.added_mass(0, 0) / r.added_mass(17, 17) > 1e3);
  }
}

TEST_CASE("Trefftz external: hydro-profile curves of figures 4-5", "[trefftz][hydro]") {
  // Draugen, xi_1 = 1 at T = 4 s: l2 appears twice (below with R_e = r2, above with r1); the strip curve is
  // R_e xi exactly; mid-tower (100 < z < 200 m) -psi follows strip theory within 5 % (figure 4a: the
  // differences sit at the seabed/caisson and at the free surface).
  const Setup s = draugen();
  const TrefftzExternal ext(*s.geometry, *s.basis, TrefftzOptions::from_model(s.model));
  const HydroProfile p = ext.hydro_profile(0, 2.0 * kPi / 4.0, 100);
  REQUIRE(p.z.size() == 102);
  int at_l2 = 0;
  for (std::size_t i = 0; i < p.z.size(); ++i) {
    CHECK(p.z[i] > 0.0);
    CHECK(p.z[i] < 250.0);
    if (p.z[i] == 38.0) {
      CHECK(p.radius[i] == (at_l2 == 0 ? 52.1 : 22.5));
      ++at_l2;
    }
    CHECK(p.strip[i] == Approx(p.radius[i]).epsilon(1e-12));
    if (p.z[i] > 100.0 && p.z[i] < 200.0) CHECK(std::abs(p.trefftz[i] / p.strip[i] - 1.0) < 0.05);
  }
  CHECK(at_l2 == 2);
  CHECK_THROWS_AS(ext.hydro_profile(25, 1.0), InputError);
}

TEST_CASE("Heave: stepped cylinder against eigenfunction matching", "[trefftz][hydro][heave]") {
  // Reference: heave_matching_infinity above (psi = 0 on z = d), N_I = 400: A33 = 2.0641e8 kg for r1 = 22.5,
  // r2 = 52.1, l2 = 38, d = 250. The Trefftz sum (35a) with q3 exterior terms represents the flow above the
  // roof poorly (body-condition error 80 % rms) and converges slowly from below: measured -30.6 % (q3 = 10),
  // -16.1 % (20), -14.8 % (30), -11.2 % (40), -9.0 % (60), -7.6 % (80). So the paper's "five digits for
  // q3 >= 30" (errata 10) does not hold for a Draugen-like caisson. Tested: the reference's own convergence
  // (1e-4 between N_I = 200 and 400), the Trefftz error below 18 % at q3 = 30 and shrinking from q3 = 20 to
  // 40 to 80, and A33(T = 0.43 s) within 0.5 % of A33(inf) (measured 0.19 %).
  const double a = 22.5, b = 52.1, c = 38.0, d = 250.0;
  const double ref400 = heave_matching_infinity(a, b, c, d, 400);
  CHECK(std::abs(heave_matching_infinity(a, b, c, d, 200) / ref400 - 1.0) < 1e-4);
  const Setup s(cylinder_toml(a, b, c, d, 280.1));
  double last = kInf;
  for (int q3 : {20, 30, 40, 80}) {
    HeaveOptions o;
    o.q3 = q3;
    const HeaveRadiation h(*s.geometry, o);
    const double e = std::abs(h.added_mass(kInf) / ref400 - 1.0);
    INFO("q3 = " << q3 << ": A33(inf) error " << e);
    if (q3 == 30) {
      CHECK(e < 0.18);
      CHECK(std::abs(h.added_mass(2.0 * kPi / 0.43) / h.added_mass(kInf) - 1.0) < 5e-3);
    } else {
      CHECK(e < last);
      last = e;
    }
  }
}

TEST_CASE("Heave: uniform cylinder has no heave added mass, near- and far-field B33",
          "[trefftz][hydro][heave]") {
  // A vertical wall moving vertically displaces no water: A33 = B33 = 0 exactly (data 0 everywhere).
  // Draugen at T = 10 s: B33 from the pressure integral and from the energy flux agree to 1 % (measured
  // 5e-4).
  {
    const Setup s(cylinder_toml(8.2, 8.2, 100.0, 250.0, 300.0));
    const HeaveRadiation h(*s.geometry, {});
    CHECK(h.added_mass(1.0) == 0.0);
    CHECK(h.damping(1.0) == 0.0);
  }
  const Setup s = draugen();
  const HeaveRadiation h(*s.geometry, HeaveOptions::from_model(s.model));
  const HeaveRadiationResult r = h.radiation(2.0 * kPi / 10.0);
  CHECK(r.damping > 0.0);
  CHECK(std::abs(r.damping_far_field / r.damping - 1.0) < 0.01);
  CHECK_THROWS_AS(h.radiation(0.0), NumericalError);
}

TEST_CASE("Heave: Draugen added mass ratio and periods against the paper", "[trefftz][hydro][heave]") {
  // Paper section 3: A33/(M_p + M_b + M_l) ~ 0.31, weakly T-dependent for 0.1 < T < 0.6 s; T0 = 0.375 s,
  // T_c0 = 0.43 s. models/draugen.toml (q3 = 30, r4 = r2 = 52.1 m): measured A33/M = 0.2960 (0.29606 at
  // T = 0.1 s, 0.29604 at 0.6 s), T0 = 0.4067 s (the foundation radius is not stated; r4 = r2 gives the
  // longer T0, geometry.md), T_c0 = 0.4630 s (+7.7 %). Tolerances from the issue: A33/M within 0.03, T_c0
  // within 10 %; the T-variation of A33 below 1 % on 0.1..0.6 s. The stepped-caisson test above shows the
  // q3 = 30 Trefftz value is itself ~15 % low for the roof part: the agreement with the paper is that of
  // the same truncated method, not of converged physics (reported, not hidden).
  const Setup s = draugen();
  HeaveOptions single = HeaveOptions::from_model(s.model);
  single.method = "single";  // the paper's method (35a)/(38); the default (matched) is tested below
  const HeavePeriod hp = heave_period(*s.geometry, single);
  REQUIRE(hp.available);
  const HeaveRadiation h(*s.geometry, single);
  const double M = hp.mass;
  double lo = kInf, hi = 0.0;
  for (double T : {0.1, 0.2, 0.3, 0.4, 0.5, 0.6}) {
    const double ratio = h.added_mass(2.0 * kPi / T) / M;
    lo = std::min(lo, ratio);
    hi = std::max(hi, ratio);
    CHECK(std::abs(ratio - 0.31) < 0.03);
  }
  CHECK(hi / lo - 1.0 < 0.01);
  CHECK(std::abs(hp.added_mass_ratio - 0.31) < 0.03);
  CHECK(std::abs(hp.period / 0.43 - 1.0) < 0.10);
  CHECK(hp.period > hp.dry_period);
  // the root of (40): sigma^2 (M + A33(sigma)) = k_v
  const double sig = 2.0 * kPi / hp.period;
  CHECK(sig * sig * (M + h.added_mass(sig)) ==
        Approx(hp.soil_stiffness + hp.hydrostatic_stiffness).epsilon(1e-9));
  // errata 12: the corrected quasi-static force lowers the stiffness by pi rho g (r2^2 - r3^2)
  const double f = kPi * kRho * kG * (52.1 * 52.1 - 8.2 * 8.2);
  CHECK(hp.hydrostatic_stiffness == Approx(-f).epsilon(1e-12));
  Model paper = s.model;
  paper.physics.heave_hydrostatic = HeaveHydrostatic::Paper;
  const TowerGeometry gp(paper);
  const HeavePeriod pp = heave_period(gp, single);
  CHECK(pp.hydrostatic_stiffness == Approx(f).epsilon(1e-12));
  CHECK(pp.dry_period < hp.dry_period);
  CHECK(pp.dry_period / hp.dry_period ==
        Approx(std::sqrt((hp.soil_stiffness - f) / (hp.soil_stiffness + f))).epsilon(1e-12));
}

TEST_CASE("Heave, matched method: stepped cylinder and Draugen", "[trefftz][hydro][heave][matched]") {
  // Reference: heave_matching_infinity (N_I = 400). The two-subdomain solution converges: measured +0.30 %
  // (q3 = 30), +0.05 % (40), +0.01 % (60). Draugen (models/draugen.toml): A33/M = 0.3456 (q3 = 30), 0.3448
  // (80), nearly T-independent (0.34564 at T = 0.1 s, 0.34562 at 0.6 s); T0 = 0.4067 s, T_c0 = 0.4718 s. So
  // the converged heave added mass of our Draugen reading is 11 % above the paper's 0.31 and T_c0 is 9.7 %
  // above 0.43 s (the single-domain q3 = 30 value 0.296 is the one that sits near the paper). Tolerances:
  // 3.5e-3 at q3 = 30 (README: 0.3 %; 3.03e-3 against the spectral-element reference, test_fem_radiation),
  // 3e-4 at q3 = 60; Draugen q3 = 30 vs 80 within 0.5 %, T-variation below 0.1 % on 0.1..0.6 s.
  const double a = 22.5, b = 52.1, c = 38.0, d = 250.0;
  const double ref400 = heave_matching_infinity(a, b, c, d, 400);
  const Setup st(cylinder_toml(a, b, c, d, 280.1));
  HeaveOptions o;
  o.method = "matched";
  o.q3 = 30;
  CHECK(std::abs(HeaveRadiation(*st.geometry, o).added_mass(kInf) / ref400 - 1.0) < 3.5e-3);
  o.q3 = 60;
  CHECK(std::abs(HeaveRadiation(*st.geometry, o).added_mass(kInf) / ref400 - 1.0) < 3e-4);

  const Setup s = draugen();
  HeaveOptions od = HeaveOptions::from_model(s.model);
  od.method = "matched";
  const HeavePeriod hp = heave_period(*s.geometry, od);
  REQUIRE(hp.available);
  INFO("A33/M = " << hp.added_mass_ratio << ", T0 = " << hp.dry_period << ", T_c0 = " << hp.period);
  const HeaveRadiation h30(*s.geometry, od);
  od.q3 = 80;
  const HeaveRadiation h80(*s.geometry, od);
  const double w = 2.0 * kPi / hp.period;
  CHECK(std::abs(h30.added_mass(w) / h80.added_mass(w) - 1.0) < 5e-3);
  CHECK(std::abs(h30.added_mass(2.0 * kPi / 0.1) / h30.added_mass(2.0 * kPi / 0.6) - 1.0) < 1e-3);
  CHECK(hp.added_mass_ratio > 0.33);  // above the single-domain value (0.296): the roof flow is resolved
  CHECK(hp.period > hp.dry_period);
}

TEST_CASE("Heave: rigid soil has no heave period", "[trefftz][hydro][heave]") {
  Model m = load_model(MONOTOWER_SOURCE_DIR "/models/draugen.toml");
  m.soil.rigid = true;
  const TowerGeometry g(m);
  const HeavePeriod hp = heave_period(g, HeaveOptions::from_model(m));
  CHECK_FALSE(hp.available);
  CHECK(std::isnan(hp.period));
  CHECK(hp.note.find("rigid") != std::string::npos);
}
