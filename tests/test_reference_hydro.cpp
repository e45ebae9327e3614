// Self-checks of the independent reference solvers for the external added mass and radiation damping
// (tests/reference/UniformCylinder, SteppedCylinder; conventions in UniformCylinder.hpp). Each case names its
// reference and tolerance; the last case compares SteppedCylinder with the spectral-element reference
// (tests/reference/AxisymmetricFem), which shares no method with it.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "reference/AxisymmetricFem.hpp"
#include "reference/SteppedCylinder.hpp"

using namespace monotower::reference;

namespace {
constexpr double kPi = 3.14159265358979323846;  // this test checks the reference solvers alone
constexpr double kRho = 1025.0;
constexpr double kG = 9.81;
const std::vector<double> kOmegas{0.2, 0.5, 1.0, 2.0, 3.0};  // rad/s, the project's comparison range

struct Case {
  const char* name;
  double a, b, c, d, L;
};
// Draugen-like caisson (paper App. C: r1 = 22.5, r2 = 52.1, l2 = 38, d = 250, L = 280.1), its variant with a
// slender column, and the sample monopile (App. B: r3 = 4.25, r2 = 5, l2 = 10, d = 45, L = 130).
const Case kDraugen{"Draugen a=22.5 b=52.1 c=38 d=250", 22.5, 52.1, 38.0, 250.0, 280.1};
const Case kDraugenSlender{"Draugen a=8.2 b=52.1 c=38 d=250", 8.2, 52.1, 38.0, 250.0, 280.1};
const Case kMonopile{"monopile a=4.25 b=5 c=10 d=45", 4.25, 5.0, 10.0, 45.0, 130.0};

double max_rel_diff(const Eigen::MatrixXd& x, const Eigen::MatrixXd& ref) {
  double e = 0.0;
  for (int i = 0; i < ref.rows(); ++i)
    for (int j = 0; j < ref.cols(); ++j) e = std::max(e, std::abs(x(i, j) - ref(i, j)) / std::abs(ref(i, j)));
  return e;
}
// Off-diagonal asymmetry scaled by sqrt(X11 X22).
double asymmetry(const Eigen::MatrixXd& x) {
  return std::abs(x(0, 1) - x(1, 0)) / std::sqrt(x(0, 0) * x(1, 1));
}
}  // namespace

// ---------------------------------------------------------------------------------------------------------
TEST_CASE("dispersion roots and vertical eigenfunctions are orthonormal", "[reference][hydro]") {
  // Reference: the dispersion relations themselves and (1/H) \int Z_i Z_j = delta_ij (Sturm-Liouville).
  // Tolerance 1e-12 (roots to round-off, 20-point Gauss panels).
  constexpr double kTol = 1e-12;
  for (double H : {45.0, 212.0, 250.0}) {
    for (double omega : {0.0, 0.2, 1.0, 3.0, 1e9}) {
      const SurfaceCondition sc = omega == 0.0  ? SurfaceCondition::kRigidLid
                                  : omega > 1e8 ? SurfaceCondition::kZeroPotential
                                                : SurfaceCondition::kWaves;
      const double K = sc == SurfaceCondition::kWaves ? omega * omega / kG : 0.0;
      const auto modes = detail::vertical_modes(sc, K, 10.0, H, 60);
      if (sc == SurfaceCondition::kWaves) {
        const double k = modes[0].k;
        CHECK(std::abs(k * std::tanh(k * H) - K) < kTol * K);
        for (int j = 1; j < 60; ++j) CHECK(std::abs(modes[j].k * std::tan(modes[j].k * H) + K) < 1e-9 * K);
      }
      const double top = (sc == SurfaceCondition::kWaves) ? 2.0 * modes[0].k : 0.0;
      const auto q =
          detail::composite_gauss(10.0, 10.0 + H, std::min(H / 8.0, 2.0 * kPi / modes.back().k), top);
      double worst = 0.0;
      for (int i = 0; i < 60; i += 7)
        for (int j = 0; j < 60; ++j) {
          double s = 0.0;
          for (std::size_t p = 0; p < q.z.size(); ++p) s += q.w[p] * modes[i](q.z[p]) * modes[j](q.z[p]);
          worst = std::max(worst, std::abs(s / H - (i == j ? 1.0 : 0.0)));
        }
      INFO("H = " << H << ", omega = " << omega);
      CHECK(worst < kTol);
    }
  }
}

TEST_CASE("scaled modified Bessel functions are continuous at the asymptotic switch", "[reference][hydro]") {
  // Reference: std::cyl_bessel_i/k at x = 500.5 (below overflow) against the asymptotic series used above
  // 500. Tolerance 1e-13 relative.
  const double x = 500.5;
  for (double nu : {0.0, 1.0, 2.0}) {
    const double i_direct = std::cyl_bessel_i(nu, x) * std::exp(-x);
    const double k_direct = std::cyl_bessel_k(nu, x) * std::exp(x);
    CHECK(detail::bessel_i_scaled(nu, x) == Approx(i_direct).epsilon(1e-13));
    CHECK(detail::bessel_k_scaled(nu, x) == Approx(k_direct).epsilon(1e-13));
  }
}

// ---------------------------------------------------------------------------------------------------------
TEST_CASE("uniform cylinder: damping equals Haskind with the MacCamy-Fuchs force", "[reference][hydro]") {
  // Reference: MacCamy & Fuchs (1954) diffraction force X = 4 rho g tanh(kd) / (k^2 H_1'(ka)) and the finite-
  // depth Haskind relation B = k |X|^2 / (8 rho g c_g) (Newman 1962), both derived in UniformCylinder.hpp;
  // the closed form B_11 = 8 rho omega sinh^2 kd / (k^3 (2kd + sinh 2kd) |H_1'|^2). Tolerance 1e-9 relative
  // (the brief asked for ~1e-6; the body integral and the closed forms are independent up to quadrature).
  constexpr double kTol = 1e-9;
  const UniformCylinder cyl(8.2, 250.0, kRho, kG);
  const auto modes = SteppedCylinder::rigid_modes(280.1);
  for (double omega : kOmegas) {
    const auto r = cyl.coefficients(omega, modes);
    const Eigen::MatrixXd haskind = cyl.haskind_damping(omega, modes);
    INFO("omega = " << omega);
    CHECK(r.damping(0, 0) == Approx(cyl.surge_damping_closed_form(omega)).epsilon(kTol));
    CHECK(max_rel_diff(r.damping, haskind) < kTol);
    // Quadrature of the MacCamy-Fuchs pressure against the closed-form force and seabed moment.
    const auto X1 = cyl.maccamy_fuchs_force(omega, ModeShape::surge());
    const auto X2 = cyl.maccamy_fuchs_force(omega, ModeShape::pitch(1.0));
    CHECK(std::abs(X1 - cyl.maccamy_fuchs_surge_force(omega)) < kTol * std::abs(X1));
    CHECK(std::abs(X2 - cyl.maccamy_fuchs_seabed_moment(omega)) < kTol * std::abs(X2));
  }
  // Long-wave limit of MacCamy-Fuchs: |X| -> 2 pi rho g a^2 tanh(kd) (inertia coefficient 2); tolerance 1e-4
  // at omega = 0.01 rad/s, ka = 0.0017 (the correction is O((ka)^2 log ka); 1.5e-4 at ka = 0.008).
  const double omega = 0.01, k = detail::propagating_root(omega * omega / kG, 250.0);
  CHECK(std::abs(cyl.maccamy_fuchs_surge_force(omega)) ==
        Approx(2.0 * kPi * kRho * kG * 8.2 * 8.2 * std::tanh(k * 250.0)).epsilon(1e-4));
}

TEST_CASE("uniform cylinder: far-field energy flux equals the near-field damping", "[reference][hydro]") {
  // Reference: mean wave-energy flux (1/2) rho g c_g |eta|^2 through a large circle (UniformCylinder.hpp)
  // against B from the body-surface integral -rho pi omega Im I_mn. Tolerance 1e-10 relative.
  const UniformCylinder cyl(8.2, 250.0, kRho, kG);
  const auto modes = SteppedCylinder::rigid_modes(280.1);
  for (double omega : kOmegas) {
    const auto r = cyl.coefficients(omega, modes);
    INFO("omega = " << omega);
    CHECK(max_rel_diff(r.damping_far_field, r.damping) < 1e-10);
    Eigen::VectorXcd U(2);
    U << 1.0, std::complex<double>(0.3, -0.7);
    const double power = r.radiated_power(U, kRho, kG);
    const double from_B = 0.5 * std::real((U.adjoint() * r.damping.cast<std::complex<double>>() * U)(0));
    CHECK(power == Approx(from_B).epsilon(1e-10));
    CHECK(r.damping(0, 0) > 0.0);
    CHECK(r.damping.determinant() > -1e-9 * r.damping(0, 0) * r.damping(1, 1));  // rank one, PSD
  }
}

TEST_CASE("uniform cylinder: rigid-lid and zero-potential limits", "[reference][hydro]") {
  // Reference (exact): with a rigid lid and W = 1 the flow is two-dimensional, A_11(0) = rho pi a^2 d
  // (potential-flow added mass of a circle = displaced mass). Tolerance 1e-13.
  const UniformCylinder cyl(8.2, 250.0, kRho, kG);
  const auto modes = SteppedCylinder::rigid_modes(1.0);
  const auto zero = cyl.low_frequency_limit(modes);
  CHECK(zero.added_mass(0, 0) == Approx(kRho * kPi * 8.2 * 8.2 * 250.0).epsilon(1e-13));
  // A(omega) -> A(0) as omega -> 0 (difference O((ka)^2 log ka)); at omega = 0.001 rad/s (ka = 1.7e-4)
  // tolerance 1e-6 relative (measured 3e-7).
  const auto low = cyl.coefficients(0.001, modes);
  CHECK(max_rel_diff(low.added_mass, zero.added_mass) < 1e-6);
  CHECK(max_rel_diff(low.added_mass, zero.added_mass) <
        max_rel_diff(cyl.coefficients(0.01, modes).added_mass, zero.added_mass));

  // High frequency: A(omega) -> A(inf) like 1/(ka) (near-surface layer of thickness 1/k). Small geometry
  // a = 1, d = 4 so that 600 modes resolve k up to 80/m (1500 modes change the gaps by 1e-4 of themselves):
  // the gap A(inf) - A must halve (ratio 1.9..2.3, measured 2.05..2.11) as ka doubles, and be below 1 % at
  // ka = 80 (measured 0.41 %).
  UniformCylinder::Options many;
  many.modes = 600;
  const UniformCylinder small(1.0, 4.0, kRho, kG, many);
  const double a_inf = small.high_frequency_limit(modes).added_mass(0, 0);
  double previous_gap = 0.0;
  for (double ka : {10.0, 20.0, 40.0, 80.0}) {
    const double omega = std::sqrt(kG * ka * std::tanh(ka * 4.0));
    const double gap = a_inf - small.coefficients(omega, modes).added_mass(0, 0);
    CHECK(gap > 0.0);
    if (previous_gap > 0.0) {
      CHECK(previous_gap / gap > 1.9);
      CHECK(previous_gap / gap < 2.3);
    }
    previous_gap = gap;
  }
  CHECK(previous_gap < 0.01 * a_inf);
}

TEST_CASE("uniform cylinder: truncation convergence", "[reference][hydro]") {
  // Reference: the same solver with 2N modes. The series converge like j^-5; tolerance 1e-6 between
  // N = 400 (default) and 800 (measured <= 1e-7 at omega = 3 rad/s).
  UniformCylinder::Options twice;
  twice.modes = 800;
  const UniformCylinder cyl(8.2, 250.0, kRho, kG), fine(8.2, 250.0, kRho, kG, twice);
  const auto modes = SteppedCylinder::rigid_modes(280.1);
  for (double omega : kOmegas) {
    INFO("omega = " << omega);
    CHECK(max_rel_diff(cyl.coefficients(omega, modes).added_mass,
                       fine.coefficients(omega, modes).added_mass) < 1e-6);
  }
}

// ---------------------------------------------------------------------------------------------------------
TEST_CASE("stepped cylinder: c = 0 reproduces the uniform cylinder in surge", "[reference][hydro]") {
  // Reference: UniformCylinder(a). With the roof on the seabed (c = 0) and W = 1 the roof does not move and
  // region II is a fluid annulus a < r < b = 2a: the matching must reproduce the uniform solution (J, Y, I, K
  // annulus functions and the r = b matching all exercised). Tolerance 1e-5 relative (truncation N_I = 150).
  const UniformCylinder uni(8.2, 250.0, kRho, kG);
  const SteppedCylinder st(8.2, 16.4, 0.0, 250.0, kRho, kG);
  const std::vector<ModeShape> surge{ModeShape::surge()};
  for (double omega : kOmegas) {
    const auto u = uni.coefficients(omega, surge), s = st.coefficients(omega, surge);
    INFO("omega = " << omega);
    CHECK(s.added_mass(0, 0) == Approx(u.added_mass(0, 0)).epsilon(1e-5));
    CHECK(s.damping(0, 0) == Approx(u.damping(0, 0)).epsilon(1e-5));
  }
  const std::vector<ModeShape> surge_only{ModeShape::surge()};
  CHECK(st.low_frequency_limit(surge_only).added_mass(0, 0) ==
        Approx(uni.low_frequency_limit(surge_only).added_mass(0, 0)).epsilon(1e-5));
}

TEST_CASE("stepped cylinder: b -> a reproduces the uniform cylinder", "[reference][hydro]") {
  // Reference: UniformCylinder(a) for W = 1 and W = z/L. With b = a (1 + 1e-5) the step itself changes A and
  // B by O(1e-5); tolerance 5e-5 relative, all entries, at the comparison frequencies and for A(0) (measured
  // 1.5e-5: B scales with the step, A has a 1.5e-5 floor of the two truncations). A(inf) converges only like
  // N^-2 (the wall meets phi = 0 at the waterline): tolerance 3e-4 (measured 1.2e-4 at the default N_I =
  // 150).
  const Case c = kDraugenSlender;
  const UniformCylinder uni(c.a, c.d, kRho, kG);
  const SteppedCylinder st(c.a, c.a * (1.0 + 1e-5), c.c, c.d, kRho, kG);
  const auto modes = SteppedCylinder::rigid_modes(c.L);
  for (double omega : kOmegas) {
    const auto u = uni.coefficients(omega, modes), s = st.coefficients(omega, modes);
    INFO("omega = " << omega);
    CHECK(max_rel_diff(s.added_mass, u.added_mass) < 5e-5);
    CHECK(max_rel_diff(s.damping, u.damping) < 5e-5);
  }
  CHECK(max_rel_diff(st.low_frequency_limit(modes).added_mass, uni.low_frequency_limit(modes).added_mass) <
        5e-5);
  CHECK(max_rel_diff(st.high_frequency_limit(modes).added_mass, uni.high_frequency_limit(modes).added_mass) <
        3e-4);
}

TEST_CASE("stepped cylinder: truncation convergence N -> 2N", "[reference][hydro]") {
  // Reference: the same solver with N_I = 200 (N_II = N_I h/d). Tolerance 1e-3 relative on every entry of
  // A and B between N_I = 100 and 200 (measured <= 7e-5 at finite omega; the roof-edge corner limits the
  // rate; A(inf) converges like N^-2).
  SteppedCylinder::Options coarse, fine;
  coarse.region1_modes = 100;
  fine.region1_modes = 200;
  for (const Case& c : {kDraugen, kDraugenSlender, kMonopile}) {
    const SteppedCylinder s1(c.a, c.b, c.c, c.d, kRho, kG, coarse), s2(c.a, c.b, c.c, c.d, kRho, kG, fine);
    const auto modes = SteppedCylinder::rigid_modes(c.L);
    for (double omega : {0.2, 1.0, 3.0}) {
      const auto r1 = s1.coefficients(omega, modes), r2 = s2.coefficients(omega, modes);
      INFO(c.name << ", omega = " << omega);
      CHECK(max_rel_diff(r1.added_mass, r2.added_mass) < 1e-3);
      CHECK(max_rel_diff(r1.damping, r2.damping) < 1e-3);
    }
    CHECK(max_rel_diff(s1.low_frequency_limit(modes).added_mass, s2.low_frequency_limit(modes).added_mass) <
          1e-3);
    CHECK(max_rel_diff(s1.high_frequency_limit(modes).added_mass, s2.high_frequency_limit(modes).added_mass) <
          1e-3);
  }
}

TEST_CASE("stepped cylinder: Green symmetry, energy flux, B >= 0", "[reference][hydro]") {
  // Reference: Green's second identity (A_12 = A_21, B_12 = B_21; the truncated matching satisfies it only
  // approximately: tolerance 1e-5 of sqrt(X11 X22), measured <= 1.1e-6); far-field energy flux = near-field
  // damping (tolerance 1e-5 relative on B_11, B_22, 1e-4 of sqrt(B11 B22) on B_12); B positive
  // semi-definite (one propagating mode: rank one, the far-field amplitudes alpha_1, alpha_2 in phase).
  const SteppedCylinder::Options defaults;
  for (const Case& c : {kDraugen, kDraugenSlender, kMonopile}) {
    const SteppedCylinder st(c.a, c.b, c.c, c.d, kRho, kG, defaults);
    const auto modes = SteppedCylinder::rigid_modes(c.L);
    for (double omega : kOmegas) {
      const auto r = st.coefficients(omega, modes);
      INFO(c.name << ", omega = " << omega);
      CHECK(asymmetry(r.added_mass) < 1e-5);
      CHECK(asymmetry(r.damping) < 1e-5);
      CHECK(r.damping(0, 0) > 0.0);
      CHECK(r.damping(1, 1) > 0.0);
      CHECK(r.damping_far_field(0, 0) == Approx(r.damping(0, 0)).epsilon(1e-5));
      CHECK(r.damping_far_field(1, 1) == Approx(r.damping(1, 1)).epsilon(1e-5));
      CHECK(std::abs(r.damping_far_field(0, 1) - r.damping(0, 1)) <
            1e-4 * std::sqrt(r.damping(0, 0) * r.damping(1, 1)));
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(0.5 * (r.damping + r.damping.transpose()));
      CHECK(eig.eigenvalues()(0) > -1e-4 * eig.eigenvalues()(1));
      const auto a1 = r.far_field_amplitude(0), a2 = r.far_field_amplitude(1);
      CHECK(std::abs(std::imag(a1 * std::conj(a2))) < 1e-5 * std::abs(a1) * std::abs(a2));
    }
    const auto zero = st.low_frequency_limit(modes);
    CHECK(asymmetry(zero.added_mass) < 1e-5);
    CHECK(zero.damping.norm() == 0.0);
  }
}

TEST_CASE("stepped cylinder: low- and high-frequency limits", "[reference][hydro]") {
  // Reference: the same solver with the rigid-lid / zero-potential surface conditions and their own
  // particular solutions. A(0.001 rad/s) -> A(0) within 1e-5 relative (measured 2.5e-6); at high frequency
  // the gap to A(inf) halves as ka doubles (ratio 1.9..2.3, measured 2.07..2.11) on a small geometry a = 1, b
  // = 2, c = 1, d = 4 (default N_I = 150; 300 changes the gaps by < 1e-3 of themselves), below 1 % at ka = 40
  // (0.69 %).
  const SteppedCylinder draugen(kDraugen.a, kDraugen.b, kDraugen.c, kDraugen.d, kRho, kG);
  const auto modes = SteppedCylinder::rigid_modes(kDraugen.L);
  CHECK(max_rel_diff(draugen.coefficients(0.001, modes).added_mass,
                     draugen.low_frequency_limit(modes).added_mass) < 1e-5);

  const SteppedCylinder small(1.0, 2.0, 1.0, 4.0, kRho, kG);
  const auto rigid = SteppedCylinder::rigid_modes(4.0);
  const Eigen::MatrixXd a_inf = small.high_frequency_limit(rigid).added_mass;
  double previous_gap = 0.0;
  for (double ka : {5.0, 10.0, 20.0, 40.0}) {
    const double omega = std::sqrt(kG * ka * std::tanh(ka * 4.0));
    const double gap = a_inf(0, 0) - small.coefficients(omega, rigid).added_mass(0, 0);
    INFO("ka = " << ka);
    CHECK(gap > 0.0);
    if (previous_gap > 0.0) {
      CHECK(previous_gap / gap > 1.9);
      CHECK(previous_gap / gap < 2.3);
    }
    previous_gap = gap;
  }
  CHECK(previous_gap < 0.01 * a_inf(0, 0));
}

TEST_CASE("stepped cylinder: coefficients are bilinear in polynomial mode shapes", "[reference][hydro]") {
  // Reference: linearity of the radiation problem (roof particular solution included): for W = 1 + 2 z/d
  // - 3 (z/d)^2, A(W, W) = sum_ij c_i c_j A(z^i, z^j). Tolerance 1e-9 relative (round-off of the solve).
  const Case c = kMonopile;
  const SteppedCylinder st(c.a, c.b, c.c, c.d, kRho, kG);
  const double d = c.d;
  const std::vector<ModeShape> basis{ModeShape::polynomial({1.0}), ModeShape::polynomial({0.0, 1.0 / d}),
                                     ModeShape::polynomial({0.0, 0.0, 1.0 / (d * d)}),
                                     ModeShape::polynomial({1.0, 2.0 / d, -3.0 / (d * d)})};
  const Eigen::Vector3d coeff(1.0, 2.0, -3.0);
  for (double omega : {0.5, 2.0}) {
    const auto r = st.coefficients(omega, basis);
    const double a_direct = r.added_mass(3, 3), b_direct = r.damping(3, 3);
    const double a_sum = coeff.dot(r.added_mass.topLeftCorner(3, 3) * coeff);
    const double b_sum = coeff.dot(r.damping.topLeftCorner(3, 3) * coeff);
    CHECK(a_direct == Approx(a_sum).epsilon(1e-9));
    CHECK(b_direct == Approx(b_sum).epsilon(1e-9));
  }
}

// ---------------------------------------------------------------------------------------------------------
TEST_CASE("SteppedCylinder against the spectral-element reference for the comparison cases",
          "[reference][hydro]") {
  // Two references that share no method: eigenfunction matching (SteppedCylinder, default N_I = 150) and the
  // spectral-element solution with a DtN closure (AxisymmetricFem, p = 5, its own error <= 5e-6,
  // tests/test_fem_radiation.cpp). The three comparison cases at the band's ends and the two limits.
  // Measured (relative to the diagonal scale): A <= 2.9e-5, B <= 1.4e-5, A(0) <= 3.5e-5 (the slender
  // column a = 8.2 is the worst; 4e-6 and 7e-7 for the other two); A(inf) 5.7e-5, 9.5e-5, 5.9e-5: the
  // series' N^-2 tail at the waterline (SteppedCylinder.hpp). Tolerances: A, B, A(0) 5e-5 (the header's
  // "A, B to ~3e-5"), A(inf) 2e-4.
  // (This replaces a hidden "[.samples]" case that printed the tables and asserted nothing.)
  auto scaled = [](const Eigen::MatrixXd& x, const Eigen::MatrixXd& r) {
    double e = 0.0;
    for (int i = 0; i < r.rows(); ++i)
      for (int j = 0; j < r.cols(); ++j)
        e = std::max(e, std::abs(x(i, j) - r(i, j)) / std::sqrt(std::abs(r(i, i) * r(j, j))));
    return e;
  };
  for (const Case& c : {kDraugen, kDraugenSlender, kMonopile}) {
    INFO(c.name);
    const SteppedCylinder st(c.a, c.b, c.c, c.d, kRho, kG);
    const auto modes = SteppedCylinder::rigid_modes(c.L);
    const AxisymmetricBody body = AxisymmetricBody::stepped(c.a, c.b, c.c, c.d);
    for (double omega : {kOmegas.front(), kOmegas.back()}) {
      INFO("omega = " << omega);
      AxisymmetricFem::Options o;
      o.degree = 5;
      o.grading_layers = 5;
      o.grading_ratio = 0.25;
      o.max_omega = std::max(omega, 0.5);
      const RadiationCoefficients f = AxisymmetricFem(body, kRho, kG, o).coefficients(omega, modes);
      const RadiationCoefficients r = st.coefficients(omega, modes);
      CHECK(scaled(r.added_mass, f.added_mass) < 5e-5);
      CHECK(scaled(r.damping, f.damping) < 5e-5);
    }
    AxisymmetricFem::Options o;
    o.degree = 5;
    o.grading_layers = 5;
    o.grading_ratio = 0.25;
    const AxisymmetricFem fem(body, kRho, kG, o);
    CHECK(scaled(st.low_frequency_limit(modes).added_mass, fem.low_frequency_limit(modes).added_mass) < 5e-5);
    CHECK(scaled(st.high_frequency_limit(modes).added_mass, fem.high_frequency_limit(modes).added_mass) <
          2e-4);
  }
}
