// Structural eigen-analysis (issue 2, "Tests"): the Legendre-basis Ritz solution of (57) against closed
// forms solved here, against an independent Hermite-cubic finite-element model (tests/reference/
// HermiteBeam.*), and against the values the paper prints. No expected value comes from the code under
// test: every reference is derived in this file (or in tests/reference/, which includes nothing from src/);
// the model loader is used only to build the inputs.
//
// Closed forms used (derivation from the weak form (17)-(25) with the N term entering as -N, errata 1):
//   EI W'''' + (N W')' - m sigma^2 W = 0 on 0 < z < L, N(z) = N(L) + q (L - z) (uniform beam, weight q/L),
//   base, clamped:  W(0) = W'(0) = 0;   on springs (2):  EI W''(0) = k4 W'(0),
//                                                         EI W'''(0) + N(0) W'(0) + k2 W(0) = 0;
//   top, from (24) with the top body (6) (M_p, z_Cp, I_p11 about the top point):
//     EI W''(L) - g z_Cp M_p W'(L) - sigma^2 (z_Cp M_p W(L) + I_p11 W'(L)) = 0,
//     EI W'''(L) + N(L) W'(L) + sigma^2 M_p (W(L) + z_Cp W'(L)) = 0.
//   Dimensionless (xi = z / L, Omega^2 = m sigma^2 L^4 / EI): p = N(L) L^2/EI, gamma = q L^3/EI,
//   K2 = k2 L^3/EI, K4 = k4 L/EI, aM = M_p/(m L), aZ = z_Cp M_p/(m L^2), aI = I_p11/(m L^3),
//   G = g z_Cp M_p L/EI. The "paper" sign (+N) is the same problem with p, gamma -> -p, -gamma.
//   The exact solution is the entire power series W = sum c_k xi^k with
//     c_{k+4} = [Omega^2 c_k + gamma (k+1)^2 c_{k+1} - (p + gamma)(k+1)(k+2) c_{k+2}] /
//     ((k+1)(k+2)(k+3)(k+4)),
//   two solutions satisfy the base conditions, and the 2 x 2 determinant of the top conditions is the
//   frequency equation. Without axial force the same determinant in cosh/cos form (the 4 x 4 determinant
//   of C1 cosh + C2 sinh + C3 cos + C4 sin with the clamped rows eliminated) is the classical closed form.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "core/Constants.hpp"
#include "core/Errors.hpp"
#include "eigen/EigenAnalysis.hpp"
#include "model/ModelFile.hpp"
#include "reference/HermiteBeam.hpp"
#include "support/UniformTowerClosedForms.hpp"

using namespace monotower;

// =====================================================================================================
TEST_CASE("structure: closed forms of this file agree with each other and with the tabulated beta_n L",
          "[structure]") {
  // Reference: beta_n L = 1.875104069, 4.694091133, 7.854757438, the roots of cos b cosh b = -1
  // (Blevins, Formulas for Natural Frequency and Mode Shape, table 8-1), to the 10 printed digits.
  const double table[3] = {1.875104069, 4.694091133, 7.854757438};
  auto f = [](double b) { return std::cos(b) + 1.0 / std::cosh(b); };  // cos b cosh b + 1, divided by cosh b
  const auto b = roots(f, 0.5, 20, 3);
  for (int k = 0; k < 3; ++k) CHECK(std::abs(b[k] - table[k]) < 1e-9);
  // The series determinant (no axial force, clamped, no top body) has the same roots to 1e-12.
  BeamCase c;
  auto g = [&](double x) { return series_determinant(c, x * x * x * x); };
  const auto s = roots(g, 0.5, 20, 3);
  for (int k = 0; k < 3; ++k) CHECK(rel(s[k], b[k]) < 1e-12);
  // Tip body: the trigonometric and series forms agree to 1e-12.
  c.aM = 0.8, c.aZ = 0.04, c.aI = 0.01;
  const auto t1 = roots([&](double x) { return trig_determinant(c, x); }, 0.05, 20, 3);
  const auto t2 = roots(g, 0.05, 20, 3);
  for (int k = 0; k < 3; ++k) CHECK(rel(t1[k], t2[k]) < 1e-12);
  // Greenhill: with Omega = 0 the clamped self-weight column buckles at gamma = q L^3/EI = (9/4) j^2,
  // j the first zero of J_{-1/3} (Timoshenko & Gere, Theory of Elastic Stability, 2.7: 7.837).
  auto j_minus_third = [](double x) {  // sum (-1)^k (x/2)^(2k - 1/3) / (k! Gamma(k + 2/3))
    double s = 0;
    for (int k = 0; k < 60; ++k)
      s += std::pow(-1.0, k) * std::pow(x / 2, 2 * k - 1.0 / 3) /
           (std::tgamma(k + 1.0) * std::tgamma(k + 2.0 / 3));
    return s;
  };
  const double j = roots(j_minus_third, 0.5, 4, 1)[0];
  const double gamma_cr = 2.25 * j * j;
  CHECK(std::abs(gamma_cr - 7.837) < 5e-4);
  BeamCase h;
  const double gamma_series = roots(
      [&](double gm) {
        h.gamma = gm;
        return series_determinant(h, 0.0);
      },
      1.0, 20, 1)[0];
  CHECK(rel(gamma_series, gamma_cr) < 1e-10);
  std::cout << std::setprecision(12) << "Greenhill gamma_cr: Bessel " << gamma_cr << ", series "
            << gamma_series << "\n";
}

// =====================================================================================================
TEST_CASE("structure: uniform cantilever in air: first three periods against beta_n L", "[structure]") {
  // Reference: T_n = 2 pi / (beta_n^2 sqrt(EI / (m L^4))), beta_n L = 1.875104069, 4.694091133, 7.854757438
  // (roots of cos b cosh b = -1). Tolerance 1e-6 relative (issue 2). Gravity 0, rigid soil, no sea, empty
  // shaft, no top body; EI and m from the tube's radii.
  // Basis: n2 >= 4 on the 20-m middle part is what 1e-6 needs here ([8, 4, 3] gives 2e-7 on T3, any n1
  // with n2 = 3 stalls at 9e-6); [12, 5, 4] leaves a margin.
  UniformTower u;
  u.n1 = 12, u.n2 = 5, u.n3 = 4;
  const double bl[3] = {1.875104069, 4.694091133, 7.854757438};
  const auto t = model_periods(u.toml(), 3);
  std::cout << "uniform cantilever, beam_functions = [" << u.n1 << ", " << u.n2 << ", " << u.n3 << "]\n";
  for (int k = 0; k < 3; ++k) {
    const double ref = 2 * kPi / (bl[k] * bl[k] * std::sqrt(u.EI() / (u.m() * std::pow(u.L, 4))));
    print_row("T" + std::to_string(k + 1), t[k], ref);
    CHECK(rel(t[k], ref) < kClosedFormRelTol);
  }
}

TEST_CASE("structure: uniform cantilever with a tip mass and rotary inertia against the closed form",
          "[structure]") {
  // Reference: roots of the trigonometric frequency determinant (header; top conditions from (24) with
  // M_p, z_Cp, I_p11 of (6)), bracketed to 1e-10. Tolerance 1e-6 relative (issue 2).
  UniformTower u;
  u.n1 = 12, u.n2 = 5, u.n3 = 4;
  const double beam = u.m() * u.L;
  u.Mp = 0.8 * beam, u.zc = 5.0, u.Ip = u.Mp * (4.0 * 4.0 + u.zc * u.zc);  // r_g = 4 m about the CG
  const auto ref = trig_periods(beam_case(u), u.EI(), u.m(), u.L, 3);
  const auto t = model_periods(u.toml(), 3);
  for (int k = 0; k < 3; ++k) {
    print_row("tip body T" + std::to_string(k + 1), t[k], ref[k]);
    CHECK(rel(t[k], ref[k]) < kClosedFormRelTol);
  }
}

TEST_CASE("structure: badly conditioned: tip mass 4000 times the beam mass against the closed form",
          "[structure]") {
  // Reference: the same closed form with M_p = 4000 m L (a peer tool once reported 0.103 Hz for 0.0436 Hz
  // in such a case; here, with z_Cp and I_p11, f1 = 0.0395 Hz). Tolerance 1e-6 relative (issue 2).
  UniformTower u;
  u.L = 32.6;
  u.h1 = 3.0, u.l2 = 9.0;
  u.n1 = 12, u.n2 = 5, u.n3 = 4;
  const double beam = u.m() * u.L;
  u.Mp = 4000 * beam, u.zc = 2.0, u.Ip = u.Mp * (3.0 * 3.0 + u.zc * u.zc);
  const auto ref = trig_periods(beam_case(u), u.EI(), u.m(), u.L, 3, 1e-3);
  const auto t = model_periods(u.toml(), 3);
  std::cout << std::setprecision(6) << "tip mass 4000 x beam: f1 = " << 1 / ref[0] << " Hz (closed form)\n";
  for (int k = 0; k < 3; ++k) {
    print_row("M_p = 4000 m L, T" + std::to_string(k + 1), t[k], ref[k]);
    CHECK(rel(t[k], ref[k]) < kClosedFormRelTol);
  }
  SECTION("the same on soil springs as stiff, relative to the tower, as Draugen's") {
    // Draugen's k2, k4 (G_s = 5e8, nu = 1/3, r4 = 52.1) under this slender tube: K2 = k2 L^3/EI ~ 1e3.
    u.rigid = false, u.G = 5e8, u.nu = 1.0 / 3.0, u.r4 = 52.1;
    const auto ref2 = series_periods(beam_case(u), u.EI(), u.m(), u.L, 3, 1e-3);
    const auto t2 = model_periods(u.toml(), 3);
    for (int k = 0; k < 3; ++k) {
      print_row("M_p = 4000 m L on springs, T" + std::to_string(k + 1), t2[k], ref2[k]);
      CHECK(rel(t2[k], ref2[k]) < kClosedFormRelTol);
    }
  }
}

// =====================================================================================================
TEST_CASE("structure: axial load: column with its own weight and a top load pins the sign of the N term",
          "[structure]") {
  // Reference: the series solution of EI W'''' + (N W')' - m sigma^2 W = 0 with the exact N(z) =
  // M_p g + m g (L - z) of a uniform column (weight-above, errata 2) and the top mass M_p (z_Cp = 0,
  // I_p11 = 0), bracketed to 1e-10. Tolerance 1e-6 relative. The top load is half the Euler load
  // pi^2 EI / (4 L^2), so the N term moves T1 by tens of per cent: the printed +N sign ("paper") must miss
  // the reference by far more than the tolerance (errata 1).
  UniformTower u;
  u.n1 = 12, u.n2 = 5, u.n3 = 4;
  u.gravity = 9.81;
  const double euler = kPi * kPi * u.EI() / (4 * u.L * u.L);
  u.Mp = 0.5 * euler / u.gravity;
  BeamCase c = beam_case(u);
  const auto ref = series_periods(c, u.EI(), u.m(), u.L, 3);
  const auto t = model_periods(u.toml(), 3);
  for (int k = 0; k < 3; ++k) {
    print_row("column under top load, T" + std::to_string(k + 1), t[k], ref[k]);
    CHECK(rel(t[k], ref[k]) < kClosedFormRelTol);
  }
  // No N term at all would be 1e-1 away: the load matters.
  BeamCase none = c;
  none.p = none.gamma = 0;
  const auto free = series_periods(none, u.EI(), u.m(), u.L, 1);
  CHECK(rel(free[0], ref[0]) > 0.05);
  // The printed sign: the model with physics.axial_sign = "paper" misses the reference ...
  const auto paper = model_periods(u.toml(), 3, {{"physics.axial_sign", "\"paper\""}});
  print_row("axial_sign = paper, T1 (vs correct reference)", paper[0], ref[0]);
  CHECK(rel(paper[0], ref[0]) > 100 * kClosedFormRelTol);
  CHECK(paper[0] < ref[0]);  // tension would stiffen
  // ... and does what it says: it solves the +N problem.
  BeamCase plus = c;
  plus.sign = +1;
  const auto ref_plus = series_periods(plus, u.EI(), u.m(), u.L, 1);
  CHECK(rel(paper[0], ref_plus[0]) < kClosedFormRelTol);
}

TEST_CASE("structure: axial load: Greenhill's self-weight column, frequency -> 0 at q L^3/EI = 7.837",
          "[structure]") {
  // Reference: the series solution with N(z) = q (L - z) (no top body), clamped, bracketed to 1e-10;
  // buckling at gamma_cr = (9/4) j_{-1/3,1}^2 = 7.8373 (Greenhill 1881; Timoshenko & Gere 2.7).
  // Tolerance 1e-6 relative on T1 at gamma = 0.5, 0.9, 0.99 gamma_cr (the gravity g is chosen to give the
  // load); at 0.99 gamma_cr sigma_1^2 is down to about 1 % of its weightless value.
  UniformTower u;
  u.n1 = 12, u.n2 = 5, u.n3 = 4;
  const double gamma_cr = 7.837347;  // checked against J_{-1/3} in the first test case
  double omega2_free = 0;
  for (double frac : {0.0, 0.5, 0.9, 0.99}) {
    u.gravity = frac * gamma_cr * u.EI() / (u.m() * std::pow(u.L, 3));
    BeamCase c = beam_case(u);
    const auto ref = series_periods(c, u.EI(), u.m(), u.L, 2);
    const auto t = model_periods(u.toml(), 2);
    if (frac == 0.0) omega2_free = std::pow(2 * kPi / ref[0], 2);
    std::ostringstream what;
    what << "Greenhill gamma/gamma_cr = " << frac << ", T1";
    print_row(what.str(), t[0], ref[0]);
    CHECK(rel(t[0], ref[0]) < kClosedFormRelTol);
    CHECK(rel(t[1], ref[1]) < kClosedFormRelTol);
    if (frac == 0.99) {
      const double ratio = std::pow(2 * kPi / t[0], 2) / omega2_free;
      std::cout << "  sigma1^2 / sigma1^2(weightless) at 0.99 gamma_cr: " << ratio << "\n";
      CHECK(ratio < 0.02);
    }
  }
  // Beyond the critical weight there is no oscillation: the analysis must not report a finite T1.
  u.gravity = 1.02 * gamma_cr * u.EI() / (u.m() * std::pow(u.L, 3));
  bool finite = true;
  try {
    finite = std::isfinite(model_periods(u.toml(), 1)[0]);
  } catch (const NumericalError&) {
    finite = false;
  }
  CHECK_FALSE(finite);
}

// =====================================================================================================
TEST_CASE("structure: rigid tower on soil springs against the two-degree-of-freedom closed form",
          "[structure]") {
  // Reference: W = u + theta z of a rigid bar (mass m per length, top body M_p, z_Cp, I_p11) on k2, k4:
  //   M = [[mL + M_p, mL^2/2 + M_p (L + z_Cp)], [., mL^3/3 + M_p L^2 + 2 M_p z_Cp L + I_p11]],
  //   K = diag(k2, k4 - int_0^L N dz - z_Cp M_p g), int_0^L N dz = M_p g L + m g L^2 / 2 (P-delta with
  //   the -N decision), det(K - sigma^2 M) = 0. E = 1e19 N/m^2 makes the tower's flexibility a 1e-9
  //   correction (k2 L^3 / (3 EI) ~ 7e-8; checked below against the flexible closed form). Tolerance 1e-6.
  UniformTower u;
  u.L = 50.0, u.Re = 4.0, u.Ri = 3.5, u.h1 = 5.0, u.l2 = 15.0, u.density = 2500.0, u.E = 1e19;
  u.rigid = false, u.G = 5e7, u.nu = 0.3, u.r4 = 6.0;
  u.Mp = 1e5, u.zc = 2.0, u.Ip = u.Mp * (1.0 + u.zc * u.zc);
  u.n1 = 8, u.n2 = 3, u.n3 = 2;
  for (double g : {0.0, 9.81}) {
    u.gravity = g;
    const double m = u.m(), L = u.L, M = u.Mp, zc = u.zc;
    const double m11 = m * L + M, m12 = m * L * L / 2 + M * (L + zc);
    const double m22 = m * L * L * L / 3 + M * L * L + 2 * M * zc * L + u.Ip;
    const double k11 = u.k2(), k22 = u.k4() - (M * g * L + m * g * L * L / 2) - zc * M * g;
    // det(K - l M) = a l^2 - b l + c
    const double a = m11 * m22 - m12 * m12, b = k11 * m22 + k22 * m11, c = k11 * k22;
    const double disc = std::sqrt(b * b - 4 * a * c);
    const double l2 = (b + disc) / (2 * a), l1 = c / (a * l2);  // stable pair
    const double ref[2] = {2 * kPi / std::sqrt(l1), 2 * kPi / std::sqrt(l2)};
    // The flexible closed form (series, springs, top body) at E = 1e19 differs from the rigid bar by < 1e-8.
    const auto flex = series_periods(beam_case(u), u.EI(), u.m(), u.L, 2, 1e-5, 1.0);
    const auto t = model_periods(u.toml(), 2);
    for (int k = 0; k < 2; ++k) {
      CHECK(rel(flex[k], ref[k]) < 1e-7);
      print_row("rigid bar, g = " + std::to_string(g).substr(0, 4) + ", T" + std::to_string(k + 1), t[k],
                ref[k]);
      CHECK(rel(t[k], ref[k]) < kClosedFormRelTol);
    }
  }
}

// =====================================================================================================
namespace {

// The tower's radii from the model's profile rows, independently of src/geometry: linear between rows,
// a repeated z is a jump, and at every other interior kink (not at h1, l2) the two lines are replaced on
// [zk - eps, zk + eps] by the C1 parabola r(zk) + s_a (z - zk) + (s_b - s_a)(z - zk + eps)^2 / (4 eps)
// (Appendix C: "cubic smoothing over eps keeping the first derivative continuous"; the cubic that matches
// two lines meeting in the middle of the interval is this parabola).
class ProfileRadii {
 public:
  ProfileRadii(const Model& m) : t_(m.tower) {
    const auto& p = t_.profile;
    for (std::size_t i = 1; i < p.size(); ++i)
      if (p[i].z > p[i - 1].z) pieces_.push_back({p[i - 1], p[i]});
    for (std::size_t k = 1; k < pieces_.size(); ++k) {
      const double zk = pieces_[k].a.z;
      if (pieces_[k - 1].b.z != zk || zk == t_.shaft_bottom || zk == t_.caisson_height) continue;
      kinks_.push_back(k);
    }
  }
  double outer(double z) const { return eval(z, true); }
  double inner(double z) const { return eval(z, false); }
  std::vector<double> breakpoints() const {
    std::vector<double> b;
    for (const auto& pc : pieces_) b.push_back(pc.a.z);
    for (std::size_t k : kinks_) {
      b.push_back(pieces_[k].a.z - t_.smoothing);
      b.push_back(pieces_[k].a.z + t_.smoothing);
    }
    return b;
  }

 private:
  struct Piece {
    ProfilePoint a, b;
  };
  static double val(const ProfilePoint& p, bool outer) { return outer ? p.outer_radius : p.inner_radius; }
  static double slope(const Piece& pc, bool outer) {
    return (val(pc.b, outer) - val(pc.a, outer)) / (pc.b.z - pc.a.z);
  }
  double eval(double z, bool outer) const {
    const double eps = t_.smoothing;
    for (std::size_t k : kinks_) {
      const double zk = pieces_[k].a.z;
      const Piece &lo = pieces_[k - 1], &hi = pieces_[k];
      if (eps > 0 && std::abs(z - zk) < eps && val(lo.b, outer) == val(hi.a, outer)) {
        const double sa = slope(lo, outer), sb = slope(hi, outer);
        return val(hi.a, outer) + sa * (z - zk) + (sb - sa) * (z - zk + eps) * (z - zk + eps) / (4 * eps);
      }
    }
    for (const auto& pc : pieces_)
      if (z <= pc.b.z) return val(pc.a, outer) + slope(pc, outer) * (z - pc.a.z);
    return val(pieces_.back().b, outer);
  }
  const Tower& t_;
  std::vector<Piece> pieces_;
  std::vector<std::size_t> kinks_;
};

double segment_value(const Model& m, double z, bool modulus) {
  for (const auto& s : m.tower.segments)
    if (z < s.z_to) return modulus ? s.youngs_modulus : s.density;
  return modulus ? m.tower.segments.back().youngs_modulus : m.tower.segments.back().density;
}

// The Hermite-FE problem of a model at the strip level: EI, m = rho_b S_b + rho_w pi R_e^2 (0 < z < d)
// + rho_l pi R_i^2 (h1 < z < h1 + h), q = g (rho_b S_b + rho_l S_i - rho_w S_e) (weight-above N, errata 2),
// soil (3), top body (6). Built from the loader's numbers only.
reference::HermiteBeamProblem fe_problem(const Model& m, const ProfileRadii& r, int elements) {
  reference::HermiteBeamProblem p;
  const double d = m.environment.sea_depth, h1 = m.tower.shaft_bottom, hf = m.tower.inner_liquid_level;
  const double rw = m.environment.water_density, rl = m.tower.liquid_density, g = m.environment.gravity;
  p.length = m.tower.length;
  p.breakpoints = r.breakpoints();
  for (const auto& s : m.tower.segments) p.breakpoints.push_back(s.z_from);
  for (double z : {h1, m.tower.caisson_height, d, hf}) p.breakpoints.push_back(z);
  p.bending_stiffness = [&m, &r](double z) {
    const double re = r.outer(z), ri = r.inner(z);
    return segment_value(m, z, true) * kPi / 4 * (re * re * re * re - ri * ri * ri * ri);
  };
  p.mass_per_length = [=, &m, &r](double z) {
    const double re = r.outer(z), ri = r.inner(z);
    double mass = segment_value(m, z, false) * kPi * (re * re - ri * ri);
    if (z < d) mass += rw * kPi * re * re;
    if (z > h1 && z < hf) mass += rl * kPi * ri * ri;
    return mass;
  };
  p.axial_load_per_length = [=, &m, &r](double z) {
    const double re = r.outer(z), ri = r.inner(z);
    double q = segment_value(m, z, false) * kPi * (re * re - ri * ri);
    if (z < d) q -= rw * kPi * re * re;
    if (z > h1 && z < hf) q += rl * kPi * ri * ri;
    return g * q;
  };
  p.top_axial_force = m.top_body.mass * g;
  p.clamped = m.soil.rigid;
  if (!m.soil.rigid) {
    const double G = m.soil.shear_modulus, nu = m.soil.poisson_ratio, r4 = m.soil.foundation_radius;
    p.horizontal_spring = 8 * G * r4 / (2 - nu);
    p.rocking_spring = 8 * G * r4 * r4 * r4 / (3 * (1 - nu));
  }
  p.top_mass = m.top_body.mass;
  p.top_cg = m.top_body.centre_of_gravity;
  p.top_inertia = m.top_body.inertia;
  p.gravity = g;
  p.elements = elements;
  return p;
}

}  // namespace

TEST_CASE("structure: the Hermite FE reference reproduces the closed forms", "[structure]") {
  // The FE of tests/reference is itself checked before it is used as a reference: the column with its own
  // weight, a top body (z_Cp, I_p11, g z_Cp M_p) and soil springs, against the series closed form.
  // Tolerance 1e-9 relative with 400 elements (Hermite cubics converge as h^4: T4 is 1.8e-9 off with 200).
  UniformTower u;
  u.gravity = 9.81, u.rigid = false, u.G = 5e8, u.r4 = 8.0;
  u.Mp = 0.2 * kPi * kPi * u.EI() / (4 * u.L * u.L) / u.gravity, u.zc = 3.0, u.Ip = u.Mp * (4.0 + 9.0);
  const auto ref = series_periods(beam_case(u), u.EI(), u.m(), u.L, 4);
  reference::HermiteBeamProblem p;
  p.length = u.L;
  const double EI = u.EI(), m = u.m(), g = u.gravity;
  p.bending_stiffness = [=](double) { return EI; };
  p.mass_per_length = [=](double) { return m; };
  p.axial_load_per_length = [=](double) { return m * g; };
  p.top_axial_force = u.Mp * g;
  p.clamped = false, p.horizontal_spring = u.k2(), p.rocking_spring = u.k4();
  p.top_mass = u.Mp, p.top_cg = u.zc, p.top_inertia = u.Ip, p.gravity = g;
  p.elements = 400;
  const auto fe = reference::hermite_beam_modes(p, 4);
  for (int k = 0; k < 4; ++k) {
    print_row("Hermite FE (400 el.) vs series, T" + std::to_string(k + 1), fe.periods[k], ref[k]);
    CHECK(rel(fe.periods[k], ref[k]) < 1e-9);
  }
}

TEST_CASE("structure: Draugen: Legendre basis against the Hermite-cubic FE model at the strip level",
          "[structure]") {
  // Reference: tests/reference/HermiteBeam with the Draugen profile (C1 smoothing, jumps at h1 and l2),
  // strip added masses, weight-above N with -N, soil springs, top body; its own convergence is measured by
  // doubling the element count (printed; the change must be below 1e-7, so the FE is a reference to 1e-4).
  // Tolerance: first 4 periods within 1e-4 relative (issue 2 / brief) with beam_functions = [40, 10, 8]
  // (the Ritz values at [40, 10, 8] are 0.4e-5..1.3e-5 from this FE, and 3e-7 (T1), 8e-7 (T2) at
  // [60, 15, 12]; at [24, 6, 5] T2..T4 are still 2e-4 away: the 6-m smoothing zones need degree
  // ~ 40 on the 242-m interval (l2, L), see test_eigen_convergence).
  Model m = load_model(std::string(MONOTOWER_SOURCE_DIR) + "/models/draugen.toml",
                       {{"discretisation.beam_functions", "[40, 10, 8]"}});
  ProfileRadii radii(m);
  const auto fe1 = reference::hermite_beam_modes(fe_problem(m, radii, 200), 4);
  const auto fe2 = reference::hermite_beam_modes(fe_problem(m, radii, 400), 4);
  std::cout << "Draugen Hermite FE: " << fe1.elements << " and " << fe2.elements << " elements\n";
  for (int k = 0; k < 4; ++k) {
    std::cout << std::setprecision(10) << "  T" << k + 1 << " = " << fe1.periods[k] << " / " << fe2.periods[k]
              << "  (change " << std::setprecision(3) << rel(fe1.periods[k], fe2.periods[k]) << ")\n";
    CHECK(rel(fe1.periods[k], fe2.periods[k]) < 1e-7);
  }
  const auto t = model_periods(m, 4);
  for (int k = 0; k < 4; ++k) {
    print_row("Draugen strip, Legendre [40,10,8] vs FE, T" + std::to_string(k + 1), t[k], fe2.periods[k]);
    CHECK(rel(t[k], fe2.periods[k]) < kFeRelTol);
  }
}

// =====================================================================================================
TEST_CASE("structure: natural sloshing periods against the paper's printed values", "[structure]") {
  // Reference: Faltinsen & Timokha (2016), section 5.1 (Draugen: T_s = 4.05, 2.38, 1.88, 1.61, 1.42 s) and
  // Appendix B (monopile: T_s1 = 3.0262 s). Tolerance: half a unit of the last printed digit.
  {
    Model m = load_model(std::string(MONOTOWER_SOURCE_DIR) + "/models/draugen.toml");
    EigenAnalysis an(m, AnalysisOptions{});
    const double paper[5] = {4.05, 2.38, 1.88, 1.61, 1.42};
    REQUIRE(an.sloshing().count() >= 5);
    for (int k = 0; k < 5; ++k) {
      print_row("Draugen T_s" + std::to_string(k + 1), an.sloshing().period(k), paper[k]);
      CHECK(std::abs(an.sloshing().period(k) - paper[k]) <= 0.005);
    }
  }
  {
    Model m = load_model(std::string(MONOTOWER_SOURCE_DIR) + "/models/monopile.toml");
    EigenAnalysis an(m, AnalysisOptions{});
    REQUIRE(an.sloshing().count() >= 1);
    print_row("monopile T_s1", an.sloshing().period(0), 3.0262);
    CHECK(std::abs(an.sloshing().period(0) - 3.0262) <= 0.00005);
  }
}

TEST_CASE("structure: Draugen dry heave period T0 (40)", "[structure]") {
  // (a) Against the left side of (40) evaluated here: sigma0^2 = (k3 - pi rho_w g (r2^2 - r3^2)) /
  //     (M_p + M_b + M_l), k3 = 4 G_s r4 / (1 - nu_s) (3), the hydrostatic term destabilising (errata 12),
  //     the masses integrated here from the profile. Tolerance 1e-8 relative (quadrature of exact
  //     polynomials; only round-off).
  // (b) Against the paper's 0.375 s (section 3): tolerance 10 %. Why: r4 is not stated for Draugen; our
  //     reading r4 = r2 = 52.1 m gives about 0.407 s, and T0 ~ r4^(-1/2), so 0.375 s needs r4 ~ 61 m (the
  //     skirts and the cells' outer envelope make a larger r4 plausible). 10 % covers r4 from about 51 to 76
  //     m.
  Model m = load_model(std::string(MONOTOWER_SOURCE_DIR) + "/models/draugen.toml");
  EigenAnalysis an(m, AnalysisOptions{});
  ProfileRadii r(m);
  // Masses by a 16-point Gauss rule on 1-m (or shorter) pieces between every breakpoint.
  auto bps = r.breakpoints();
  for (double z :
       {m.tower.shaft_bottom, m.tower.caisson_height, m.environment.sea_depth, m.tower.inner_liquid_level})
    bps.push_back(z);
  bps.push_back(0), bps.push_back(m.tower.length);
  std::sort(bps.begin(), bps.end());
  std::vector<double> gx, gw;
  {
    // 16-point Gauss-Legendre on [0, 1] by Newton (independent of src/basis/Quadrature).
    const int n = 16;
    for (int i = 0; i < n; ++i) {
      double t = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 1;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1, p1 = t;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2 * k - 1) * t * p1 - (k - 1) * p0) / k;
          p0 = p1, p1 = p2;
        }
        dp = n * (t * p1 - p0) / (t * t - 1);
        const double dt = p1 / dp;
        t -= dt;
        if (std::abs(dt) < 1e-16) break;
      }
      gx.push_back(0.5 * (1 - t));
      gw.push_back(1 / ((1 - t * t) * dp * dp));
    }
  }
  double mb = 0, ml = 0;
  for (std::size_t i = 1; i < bps.size(); ++i) {
    const double a = bps[i - 1], b = bps[i];
    if (!(b > a)) continue;
    const int sub = static_cast<int>(std::ceil(b - a));
    for (int s = 0; s < sub; ++s) {
      const double za = a + (b - a) * s / sub, h = (b - a) / sub;
      for (std::size_t k = 0; k < gx.size(); ++k) {
        const double z = za + h * gx[k], w = gw[k] * h, re = r.outer(z), ri = r.inner(z);
        mb += w * segment_value(m, z, false) * kPi * (re * re - ri * ri);
        if (z > m.tower.shaft_bottom && z < m.tower.inner_liquid_level)
          ml += w * m.tower.liquid_density * kPi * ri * ri;
      }
    }
  }
  print_row("Draugen beam mass M_b", an.geometry().beam_mass(), mb);
  print_row("Draugen liquid mass M_l", an.geometry().liquid_mass(), ml);
  CHECK(rel(an.geometry().beam_mass(), mb) < 1e-8);
  CHECK(rel(an.geometry().liquid_mass(), ml) < 1e-8);
  const double k3 = 4 * m.soil.shear_modulus * m.soil.foundation_radius / (1 - m.soil.poisson_ratio);
  const double r2 = r.outer(0.0), r3 = r.outer(m.environment.sea_depth);
  const double hs = kPi * m.environment.water_density * m.environment.gravity * (r2 * r2 - r3 * r3);
  const double mass = m.top_body.mass + mb + ml;
  const double t0 = 2 * kPi * std::sqrt(mass / (k3 - hs));
  print_row("Draugen T0 vs (40) evaluated here", an.heave_dry_period(), t0);
  CHECK(rel(an.heave_dry_period(), t0) < 1e-8);
  // The restoring sign printed in (16) gives a different T0 (errata 12 is pinned).
  const double t0_paper_sign = 2 * kPi * std::sqrt(mass / (k3 + hs));
  CHECK(rel(t0_paper_sign, t0) > 1e-4);
  print_row("Draugen T0 vs the paper's 0.375 s", an.heave_dry_period(), 0.375);
  CHECK(rel(an.heave_dry_period(), 0.375) < 0.10);
}

// =====================================================================================================
TEST_CASE("structure: breakpoints h1 and l2 where nothing jumps do not change any result", "[structure]") {
  // A uniform tube (empty shaft, no jumps) with elastic soil, gravity (N term) and a top body: moving h1
  // and l2 changes the basis (59)-(61) but not the structure. Reference: the same model with other h1, l2;
  // tolerance 1e-8 relative on the first 5 periods (brief), 1e-12 on the masses and T0. Basis [24, 16, 12]:
  // every set must resolve 5 modes on its own interval, which may now be most of the tower (converged to
  // about 1e-11 in all three placements when the eigenproblem is solved through the Cholesky factor of M_A).
  UniformTower u;
  u.gravity = 9.81, u.rigid = false, u.G = 5e8, u.r4 = 8.0;
  u.Mp = 2e5, u.zc = 3.0, u.Ip = u.Mp * (9.0 + 4.0);
  u.n1 = 24, u.n2 = 16, u.n3 = 12;
  const double pos[3][2] = {{10.0, 30.0}, {2.0, 60.0}, {45.0, 50.0}};
  std::vector<std::vector<double>> t;
  std::vector<double> mb, t0;
  for (const auto& hl : pos) {
    u.h1 = hl[0], u.l2 = hl[1];
    Model m = load_model_text(u.toml(), "test.toml");
    EigenAnalysis an(m, AnalysisOptions{});
    std::vector<double> ti;
    for (const auto& mode : an.structural_modes(5)) ti.push_back(mode.period);
    t.push_back(ti);
    mb.push_back(an.geometry().beam_mass());
    t0.push_back(an.heave_dry_period());
  }
  for (int i = 1; i < 3; ++i) {
    for (int k = 0; k < 5; ++k) {
      INFO("h1 = " << pos[i][0] << ", l2 = " << pos[i][1] << ", T" << k + 1 << " = " << t[i][k] << " vs "
                   << t[0][k]);
      CHECK(rel(t[i][k], t[0][k]) < kBreakpointRelTol);
    }
    CHECK(rel(mb[i], mb[0]) < 1e-12);
    CHECK(rel(t0[i], t0[0]) < 1e-12);
  }
}
