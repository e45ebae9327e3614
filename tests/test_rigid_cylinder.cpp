// A rigid cylinder on soil springs in water against its two-degree-of-freedom closed form: the assembly of
// the structural mass and stiffness (with the top body and the effective-weight P-Delta term), the soil
// springs of eq. (3), the external added mass and damping, the wave force and the base reactions, each from
// a source outside src/:
//  - the tower is a bottom-mounted uniform cylinder of radius a (hollow, inner radius r_i = 1 m, no contained
//    liquid) made rigid (E x 1e6: its first bending mode is ~3000 times the rocking frequency, so the
//    flexible functions move the rigid-body results by ~(omega / omega_bend)^2 ~ 1e-7);
//  - with W(z) = u + theta z (translation u of the base, rotation theta about the seabed point O), rigid-body
//    kinematics give, for a beam of m = rho_s pi (a^2 - r_i^2) per length and a top body M_p whose centre
//    is z_Cp above the top, with radius of gyration r_g about it (I_p11 = M_p (r_g^2 + z_Cp^2), the Appendix
//    C rule, is the key's value),
//      M = m [L, L^2/2; L^2/2, L^3/3] + M_p [1, L + z_Cp; L + z_Cp, (L + z_Cp)^2 + r_g^2];
//  - the soil springs of a rigid disc on the half-space (eq. (3), Gazetas' table): k2 = 8 G r4 / (2 - nu),
//    k4 = 8 G r4^3 / (3 (1 - nu)); gravity softens the rocking by the effective weight above each section
//    (the tower's weight and the top body's minus the buoyancy of the displaced water, the beam model's
//    axial force; the water-plane term rho g pi a^4 / 4 of a floating body is outside beam theory):
//      K = [k2, 0; 0, k4 - g (m L^2/2 + M_p (L + z_Cp) - rho_w pi a^2 d^2 / 2)];
//  - the water's A(omega), B(omega) of the modes W = 1 and W = z from the eigenfunction series of
//    tests/reference/UniformCylinder (400 vertical modes, ~3e-7), its force X from MacCamy-Fuchs;
//  - the response per metre of wave amplitude q = (K - omega^2 (M + A) - i omega B)^{-1} X, the tip
//    W(L) = u + theta L, the base shear k2 u and the overturning moment k4 theta (the soil reactions);
//  - the undamped periods: K x = omega^2 (M + A(omega)) x, each mode iterated on its own omega.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <fstream>
#include <memory>

#include "eigen/EigenAnalysis.hpp"
#include "model/ModelFile.hpp"
#include "output/Hdf5File.hpp"
#include "reference/UniformCylinder.hpp"
#include "response/FrequencyResponse.hpp"
#include "support/CliRun.hpp"
#include "support/CylinderModel.hpp"
#include "support/SteadyState.hpp"

using namespace monotower;
using cd = std::complex<double>;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double a = 4.25, d = 45.0, L = 85.0, ri = 1.0, rho_s = 2450.0, rho_w = 1025.0, g = 9.81;
constexpr double G = 5.0e7, nu = 1.0 / 3.0, Mp = 1.0e6, zcp = 3.0, rg = 4.0;

Model rigid_cylinder() {
  Model m = load_model_text(test_models::cylinder_toml(a, a, 0.4 * d, d, L), "cylinder");
  for (auto& s : m.tower.segments) s.youngs_modulus *= 1e6;
  m.soil.shear_modulus = G;
  m.soil.poisson_ratio = nu;
  m.top_body.mass = Mp;
  m.top_body.centre_of_gravity = zcp;
  m.top_body.inertia = Mp * (rg * rg + zcp * zcp);
  m.discretisation.external_trefftz = 120;
  return m;
}

struct TwoDof {
  Eigen::Matrix2d M, K;
  double k2 = 0, k4 = 0;
  TwoDof() {
    const double m = rho_s * kPi * (a * a - ri * ri), r4 = a, h = L + zcp;
    M << m * L, m * L * L / 2, m * L * L / 2, m * L * L * L / 3;
    Eigen::Matrix2d top;
    top << 1.0, h, h, h * h + rg * rg;
    M += Mp * top;
    k2 = 8.0 * G * r4 / (2.0 - nu);
    k4 = 8.0 * G * r4 * r4 * r4 / (3.0 * (1.0 - nu));
    K << k2, 0.0, 0.0, k4 - g * (m * L * L / 2 + Mp * h - rho_w * kPi * a * a * d * d / 2);
  }
};

const std::vector<reference::ModeShape> kModes{reference::ModeShape::surge(),
                                               reference::ModeShape::pitch(1.0)};

double rel(cd x, cd y) { return std::abs(x - y) / std::abs(y); }

/// The Trefftz-level analysis of the rigid cylinder (both water levels Trefftz, as the CLI's default).
std::unique_ptr<EigenAnalysis> wet_analysis() {
  AnalysisOptions ao;
  ao.external = HydroLevel::Trefftz;
  ao.internal = HydroLevel::Trefftz;
  return std::make_unique<EigenAnalysis>(rigid_cylinder(), ao);
}

/// The closed-form response q = (u, theta) per metre of wave amplitude at omega, with constant base
/// dashpots C (zero: none): (K - omega^2 (M + A) - i omega (B + C)) q = X.
Eigen::Vector2cd closed_form_response(const TwoDof& s, const reference::UniformCylinder& ref, double w,
                                      const Eigen::Matrix2d& C = Eigen::Matrix2d::Zero()) {
  const auto c = ref.coefficients(w, kModes);
  const Eigen::Vector2cd X(ref.maccamy_fuchs_force(w, kModes[0]), ref.maccamy_fuchs_force(w, kModes[1]));
  const Eigen::Matrix2cd Z =
      s.K.cast<cd>() - w * w * (s.M + c.added_mass).cast<cd>() - cd(0.0, w) * (c.damping + C).cast<cd>();
  return Z.partialPivLu().solve(X);
}

}  // namespace

TEST_CASE("Rigid cylinder on springs in water: periods against the two-degree-of-freedom closed form",
          "[assembly][hydro][structure]") {
  // Tolerance 1e-6 on the periods: the rigid-tower approximation (~1e-7), the reference series (~3e-7)
  // and the Trefftz truncation (exact eigenfunctions on a uniform wall) are all below it. Measured: 1.1e-8
  // (rocking, 11.77 s), 8.1e-8 (translation, 0.399 s); in air 1.2e-8 and 4.4e-7 (the translation mode
  // nearest the bending modes).
  const TwoDof s;
  const reference::UniformCylinder ref(a, d, rho_w, g);
  const auto wet = wet_analysis();
  const EigenAnalysis& an = *wet;
  const auto modes = an.structural_modes(2);
  for (int j = 0; j < 2; ++j) {
    double omega = modes[j].omega;  // a start only: the closed form iterates to its own fixed point
    for (int it = 0; it < 60; ++it) {
      const Eigen::Matrix2d A = ref.coefficients(omega, kModes).added_mass;
      Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> es(s.K, s.M + 0.5 * (A + A.transpose()));
      const double next = std::sqrt(es.eigenvalues()(j));
      if (std::abs(next - omega) < 1e-14 * omega) break;
      omega = next;
    }
    INFO("mode " << j + 1 << ": monotower " << modes[j].period << " s, closed form " << 2 * kPi / omega
                 << " s");
    CHECK(modes[j].period == Approx(2 * kPi / omega).epsilon(1e-6));
  }
  // and the same system in air (the dry structural matrices, no water): a check of M and K alone
  Model dry = rigid_cylinder();
  dry.environment.sea_depth = 0.0;
  const EigenAnalysis da(dry, AnalysisOptions{});
  TwoDof air;
  air.K(1, 1) += -g * rho_w * kPi * a * a * d * d / 2;  // no buoyancy in air
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> es(air.K, air.M);
  const auto dm = da.structural_modes(2);
  for (int j = 0; j < 2; ++j)
    CHECK(dm[j].period == Approx(2 * kPi / std::sqrt(es.eigenvalues()(j))).epsilon(1e-6));
}

TEST_CASE("Rigid cylinder on springs in waves: tip and base loads against the closed form",
          "[assembly][waves][loads]") {
  // The frequency response (FrequencyResponse) against q = (K - omega^2 (M + A) - i omega B)^{-1} X with the
  // independent A, B, X; below, at and above the rocking resonance (omega_1 = 0.534 rad/s). Tolerance 1e-6
  // on the complex amplitudes off resonance (the closed form's inputs hold ~3e-7; measured <= 1.1e-7);
  // at resonance 1e-4: the response there is ~1000 times the static one, so the periods' 1.1e-8 (the
  // rigid-tower approximation) moves it by ~2 x 1000 x 1.1e-8 (measured 1.65e-5).
  const TwoDof s;
  const reference::UniformCylinder ref(a, d, rho_w, g);
  const auto wet = wet_analysis();
  const EigenAnalysis& an = *wet;
  const double w1 = an.structural_modes(1)[0].omega;
  Eigen::VectorXd omega(5);
  omega << 0.25, 0.9 * w1, w1, 1.2, 2.0;
  const FrequencyResponse r = frequency_response(an, omega);
  REQUIRE(r.base_loads);
  for (int k = 0; k < omega.size(); ++k) {
    const double w = omega(k);
    const Eigen::Vector2cd q = closed_form_response(s, ref, w);
    INFO("omega = " << w << ": tip " << r.tip(k) << " vs " << q(0) + L * q(1) << ", shear " << r.base_shear(k)
                    << " vs " << s.k2 * q(0) << ", moment " << r.overturning_moment(k) << " vs "
                    << s.k4 * q(1));
    const double tol = k == 2 ? 1e-4 : 1e-6;
    CHECK(rel(r.tip(k), q(0) + L * q(1)) < tol);
    CHECK(rel(r.base_shear(k), s.k2 * q(0)) < tol);
    CHECK(rel(r.overturning_moment(k), s.k4 * q(1)) < tol);
  }
}

TEST_CASE("Rigid cylinder on springs in waves: section loads along the tower against the closed form",
          "[assembly][waves][loads]") {
  // The shear V(z) and bending moment M(z) that the part above z puts on the part below, from the balance of
  // that part alone (rigid W = u + theta zeta, velocity amplitude -i omega q):
  //   V(z) = omega^2 [ int_z^L m W dzeta + M_p (u + theta (L + z_Cp)) ] + X_V(z)
  //          + omega^2 sum_n q_n (-rho_w pi a int_z^d phi_n(a, zeta) dzeta),
  //   M(z) = omega^2 [ int_z^L m (zeta - z) W dzeta + M_p ((L + z_Cp - z) (u + theta (L + z_Cp)) + r_g^2 theta) ]
  //          + X_M(z) + omega^2 sum_n q_n (-rho_w pi a int_z^d (zeta - z) phi_n dzeta)
  //          + g theta [ m (L - z)^2 / 2 + M_p (L + z_Cp - z) - rho_w pi a^2 (d - z)_+^2 / 2 ],
  // the last the tilted effective weight above z (at z = 0 these are the two rows of the 2-DOF system, so
  // V(0) = k2 u, M(0) = k4 theta); X_V, X_M the MacCamy-Fuchs force per height integrated above z,
  // phi_n the wall potential of W = 1 and W = zeta (tests/reference/UniformCylinder, per unit velocity).
  // Heights below, at mid-depth, near the surface and in air. Tolerance 2e-6: the reference's phi holds
  // ~3e-7, the rigid-tower approximation ~1e-7; measured <= 3.7e-7 (the shear 1 m below the surface).
  const TwoDof s;
  const reference::UniformCylinder ref(a, d, rho_w, g);
  const auto wet = wet_analysis();
  const EigenAnalysis& an = *wet;
  Eigen::VectorXd omega(3);
  omega << 0.3, 0.9, 1.6;
  ResponseOptions ro;
  ro.heights = {0.0, 12.0, 30.0, 43.0, 60.0};
  const FrequencyResponse r = frequency_response(an, omega, ro);
  const double m = rho_s * kPi * (a * a - ri * ri), h = L + zcp;
  for (int k = 0; k < omega.size(); ++k) {
    const double w = omega(k), w2 = w * w;
    const Eigen::Vector2cd q = closed_form_response(s, ref, w);
    const cd u = q(0), th = q(1);
    const double kw = reference::detail::propagating_root(w2 / g, d);
    for (std::size_t i = 0; i < ro.heights.size(); ++i) {
      const double z = ro.heights[i], l = L - z;
      // int_z^L m W dzeta and int_z^L m (zeta - z) W dzeta in closed form, W = u + theta zeta
      const cd IV = m * (u * l + th * (L * L - z * z) / 2.0);
      const cd IM = m * (u * l * l / 2.0 + th * (l * l * l / 3.0 + z * l * l / 2.0));
      const cd wtop = u + th * h;
      cd V = w2 * (IV + Mp * wtop);
      cd M = w2 * (IM + Mp * ((h - z) * wtop + rg * rg * th)) + g * th * (m * l * l / 2.0 + Mp * (h - z));
      if (z < d) {
        M -= g * th * rho_w * kPi * a * a * (d - z) * (d - z) / 2.0;
        const auto qd = reference::detail::composite_gauss(z, d, 5.0, kw);
        const auto p1 = ref.wall_potential(w, kModes[0], qd.z), p2 = ref.wall_potential(w, kModes[1], qd.z);
        for (std::size_t j = 0; j < qd.z.size(); ++j) {
          const double lever = qd.z[j] - z;
          const cd f = ref.maccamy_fuchs_distribution(w, qd.z[j]);
          const cd rad = w2 * (-rho_w * kPi * a) * (p1[j] * u + p2[j] * th);
          V += qd.w[j] * (f + rad);
          M += qd.w[j] * lever * (f + rad);
        }
      }
      const int hi = static_cast<int>(i);
      INFO("omega = " << w << ", z = " << z << ": V " << r.section_shear(k, hi) << " vs " << V << ", M "
                      << r.section_moment(k, hi) << " vs " << M);
      CHECK(rel(r.section_shear(k, hi), V) < 2e-6);
      CHECK(rel(r.section_moment(k, hi), M) < 2e-6);
    }
  }
}

TEST_CASE("Rigid cylinder in a regular wave: the time-domain steady state against the closed form",
          "[assembly][waves][timedomain][cli]") {
  // `simulate` end to end (model file, Cummins time-domain model: M, K, A(inf), the retardation kernel's
  // state-space fit, the Trefftz wave force, CVODE) on the rigid cylinder with constant base dashpots
  // ([soil] base_stiffness = diag(k2, k4) of eq. (3), base_damping = diag(c11, c55), ~5 % of critical on
  // both modes, so that the start-up transient has died out by the fitted window), T = 8 s (omega = 0.785,
  // between the rocking 0.534 and the translation 15.8 rad/s), H = 2 m, no structural damping. The steady
  // state y = Re{a z e^{-i omega t}} fitted over the last third (tests/support/SteadyState.hpp) against
  // the closed form q = (K - omega^2 (M + A) - i omega (B + C))^{-1} X with the independent A, B, X.
  // Measured: tip and overturning moment 5.6e-5 in amplitude, base shear 6.0e-4, all -0.013 deg; held at
  // 5e-4 (tip, moment), 2e-3 (shear: the translation mode at 0.4 s, nearer the kernel fit's and the
  // sampling's limits) and 0.1 deg, ten times tighter than verify --waves' 0.5 % and 1 deg.
  const TwoDof s;
  const double c11 = 1.2e7, c55 = 2.0e9, period = 8.0, w = 2 * kPi / period, amp = 1.0;
  const auto n = [](double x) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", x);
    return std::string(b);
  };
  std::string model = test_models::cylinder_toml(a, a, 0.4 * d, d, L);
  model = cli_run::replaced(model, "youngs_modulus = 3.0e10", "youngs_modulus = 3.0e16");
  model = cli_run::replaced(model, "shear_modulus = 5.0e8\npoisson_ratio = 0.3333333333333333\n",
                            "base_stiffness = [[" + n(s.k2) + ", 0.0], [0.0, " + n(s.k4) + "]]\n" +
                                "base_damping = [[" + n(c11) + ", 0.0], [0.0, " + n(c55) + "]]\n");
  model = cli_run::replaced(model, "foundation_radius = " + n(a) + "\n", "");
  model = cli_run::replaced(model, "[top_body]\nmass = 0.0\n",
                            "[top_body]\nmass = " + n(Mp) + "\ncentre_of_gravity = " + n(zcp) +
                                "\nradius_of_gyration = " + n(rg) + "\n");
  model += "external_trefftz = 120\n";
  const auto dir = cli_run::work_dir("rigid_cylinder_wave");
  std::ofstream(dir / "cylinder.toml") << model;
  std::ofstream(dir / "wave.toml") << "name = \"rigid-cylinder-wave\"\nmodel = \"cylinder.toml\"\n"
                                   << "[waves]\nkind = \"regular\"\nheight = " << n(2 * amp)
                                   << "\nperiod = " << n(period) << "\nramp = 60.0\n"
                                   << "[simulation]\nduration = 600.0\nsample_interval = 0.05\n"
                                   << "integrator = \"cvode-bdf\"\nrtol = 1e-8\nradiation = \"state-space\"\n"
                                   << "[damping]\nstructural_ratio = 0.0\n"
                                   << "[output]\nfile = \"" << (dir / "wave.h5").string() << "\"\n";
  const cli_run::Run sim = cli_run::run("simulate", dir / "wave.toml");
  INFO(sim.err);
  REQUIRE(sim.code == 0);
  const reference::UniformCylinder ref(a, d, rho_w, g);
  Eigen::Matrix2d C;
  C << c11, 0.0, 0.0, c55;
  const Eigen::Vector2cd q = closed_form_response(s, ref, w, C);
  Hdf5Reader f((dir / "wave.h5").string());
  const auto t = f.read("/time");
  const double start = t.back() - period * std::floor(t.back() / 3 / period);
  for (const auto& [dataset, expected] : std::vector<std::pair<std::string, cd>>{
           {"/tip/displacement", q(0) + L * q(1)},
           {"/loads/base_shear", (s.k2 - cd(0.0, w) * c11) * q(0)},
           {"/loads/overturning_moment", (s.k4 - cd(0.0, w) * c55) * q(1)}}) {
    const cd fitted = testing::steady_amplitude(t, f.read(dataset), w, start, amp);
    INFO(dataset << ": fitted " << fitted << ", closed form " << expected);
    CHECK(std::abs(std::abs(fitted) / std::abs(expected) - 1) <
          (dataset == "/loads/base_shear" ? 2e-3 : 5e-4));
    CHECK(std::abs(std::arg(fitted / expected)) * 180 / kPi < 0.1);
  }
}
