// The external radiation of a stepped caisson, horizontal (m = 1) and heave (m = 0), against a reference
// that shares no method with the Trefftz and eigenfunction-matching solvers: the spectral-element solution
// of tests/reference/AxisymmetricFem (Lagrange elements of degree p in the (r, z) plane, geometric layers
// at the corners, the far field closed by the DtN map on r = R). src/hydro is exercised through
// TrefftzExternal (variant "matched", the default, trefftz::MatchedSolver) and HeaveRadiation.
// Conventions: A + (i/omega) B = -rho pi \int_Gamma phi_k g_i r dl (UniformCylinder.hpp); basis weights
// in m. The errors are relative to the diagonal scale, max_ij |x_ij - r_ij| / sqrt(r_ii r_jj). The
// numbers in comments are measured (this machine, 2026-12-23); tools/fem_convergence.sh repeats the
// reference's convergence study with finer meshes.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "basis/BeamBasis.hpp"
#include "geometry/TowerGeometry.hpp"
#include "hydro/ExternalTrefftz.hpp"
#include "hydro/HeaveRadiation.hpp"
#include "model/ModelFile.hpp"
#include "reference/AxisymmetricFem.hpp"
#include "reference/SteppedCylinder.hpp"
#include "reference/UniformCylinder.hpp"
#include "support/CylinderModel.hpp"
#include "support/ModelSetup.hpp"

using namespace monotower;
using reference::AxisymmetricBody;
using reference::AxisymmetricFem;
using test_models::cylinder_toml;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTwoPi = 6.283185307179586;
constexpr double kRho = 1025.0, kG = 9.81;
// long-wave end (T = 31 s), Draugen's T1 and T2 region, the short-wave end of the project's band
const std::vector<double> kFrequencies{0.2, 0.6, 1.5, 3.0};

// The test's discretisation: p = 5, 5 layers of ratio 0.25, the mesh sized for the frequency solved
// (measured against p = 8, 7 layers: <= 3e-6 on A, <= 8e-6 on B for the Draugen-like caisson).
AxisymmetricFem::Options fem_options(double omega, int degree = 5, int layers = 5) {
  AxisymmetricFem::Options o;
  o.degree = degree;
  o.grading_layers = layers;
  o.grading_ratio = 0.25;
  o.max_omega = std::isfinite(omega) && omega > 0.5 ? omega : 0.5;
  return o;
}

double scaled_error(const Eigen::MatrixXd& x, const Eigen::MatrixXd& r) {
  double e = 0.0;
  for (int i = 0; i < r.rows(); ++i)
    for (int j = 0; j < r.cols(); ++j)
      e = std::max(e, std::abs(x(i, j) - r(i, j)) / std::sqrt(std::abs(r(i, i) * r(j, j))));
  return e;
}

struct Setup : test_models::ModelSetup {
  using ModelSetup::ModelSetup;
  /// The wetted body as the reference sees it: R_e(z) above the roof with its breakpoints (the geometry is
  /// the input both solvers share; the reference takes it as a function).
  AxisymmetricBody body() const {
    AxisymmetricBody b;
    b.caisson_radius = geometry->r2();
    b.roof_level = model.tower.caisson_height;
    b.depth = model.environment.sea_depth;
    const TowerGeometry* g = geometry.get();
    b.radius = [g](double z) { return g->outer_radius(z, Side::Above); };
    b.slope = [g](double z) { return g->outer_slope(z, Side::Above); };
    for (double z : geometry->breakpoints())
      if (z > b.roof_level && z < b.depth) b.breakpoints.push_back(z);
    return b;
  }
  /// The first `count` basis functions as reference mode shapes.
  std::vector<reference::ModeShape> modes(int count) const {
    std::vector<reference::ModeShape> out;
    const BeamBasis* B = basis.get();
    for (int i = 0; i < count; ++i) {
      reference::ModeShape m;
      m.name = B->label(i);
      m.w = [B, i](double z) {
        double v, d1, d2;
        B->evaluate(i, z, v, d1, d2);
        return v;
      };
      m.dw = [B, i](double z) {
        double v, d1, d2;
        B->evaluate(i, z, v, d1, d2);
        return d1;
      };
      out.push_back(m);
    }
    return out;
  }
  TrefftzExternal external(int q2) const {
    TrefftzOptions o = TrefftzOptions::from_model(model);
    o.q2 = q2;
    o.variant = "matched";
    return TrefftzExternal(*geometry, *basis, o);
  }
};

Eigen::MatrixXd head(const Eigen::MatrixXd& m, int n) { return m.topLeftCorner(n, n); }
}  // namespace

// ---------------------------------------------------------------------------------------------------------
TEST_CASE("FEM reference: uniform cylinder against the exact eigenfunction solution", "[fem][hydro]") {
  // Reference: UniformCylinder, the exact series (400 modes). The FEM splits its mesh at b = 12 m (no roof).
  // Measured: A, B <= 2e-9 at omega = 0.2, 0.6, A 1.9e-8 at 1.5, A 3.2e-7 and B 1.6e-6 at 3 (p = 5 at 12
  // nodes per wavelength); A(0) 1.9e-9; near- and far-field B of the FEM 4e-13. A(inf): the series converges
  // like N^-2 (the wall meets phi = 0 at the waterline), so it is extrapolated from N = 800 and 1600
  // (Richardson, A_N = A + C / N^2); the FEM is within 1e-8 of it (the 400-mode series is 2e-5 off).
  // Tolerances: 3e-8 below omega = 3, 3e-6 at 3; near/far 1e-10; A(0) 1e-8; A(inf) 1e-7.
  const double a = 8.2, d = 250.0, L = 300.0;
  const reference::UniformCylinder exact(a, d, kRho, kG);
  const auto modes = reference::SteppedCylinder::rigid_modes(L);
  for (double w : kFrequencies) {
    INFO("omega = " << w);
    const AxisymmetricFem fem(AxisymmetricBody::stepped(a, 12.0, 0.0, d), kRho, kG, fem_options(w));
    const auto f = fem.coefficients(w, modes), x = exact.coefficients(w, modes);
    const double tol = w < 3.0 ? 3e-8 : 3e-6;
    CHECK(scaled_error(f.added_mass, x.added_mass) < tol);
    CHECK(scaled_error(f.damping, x.damping) < tol);
    CHECK(scaled_error(f.damping_far_field, f.damping) < 1e-10);
  }
  const AxisymmetricFem fem(AxisymmetricBody::stepped(a, 12.0, 0.0, d), kRho, kG, fem_options(1.0));
  CHECK(scaled_error(fem.low_frequency_limit(modes).added_mass, exact.low_frequency_limit(modes).added_mass) <
        1e-8);
  const auto s800 = reference::UniformCylinder(a, d, kRho, kG, {800}).high_frequency_limit(modes);
  const auto s1600 = reference::UniformCylinder(a, d, kRho, kG, {1600}).high_frequency_limit(modes);
  const Eigen::MatrixXd extrapolated = s1600.added_mass + (s1600.added_mass - s800.added_mass) / 3.0;
  CHECK(scaled_error(fem.high_frequency_limit(modes).added_mass, extrapolated) < 1e-7);
}

TEST_CASE("FEM reference: its own convergence on the Draugen-like stepped cylinder", "[fem][hydro]") {
  // r1 = 22.5, r2 = 52.1, l2 = 38, d = 250 (the roof edge is a 270-degree corner). The test's mesh (p = 5,
  // 5 layers) against p = 7 with 7 layers and against the DtN cylinder moved out from 26 m to 41 m beyond
  // r2 at omega = 3 (the finest mesh of the band), and against the eigenfunction-matching series
  // SteppedCylinder (400 + 339 modes; it converges algebraically at the corner, to ~1e-6) at 0.6 and 3.
  // Measured: p = 7: A 1.9e-6, B 8.5e-7; moved: A 3.9e-9, B 4.4e-7; series: A 6.7e-7, 1.4e-6, B 5.1e-9,
  // 8.6e-7; near/far B 1.2e-12. Tolerances 5e-6, ten times below the 1e-4 the comparisons with src/ aim at;
  // near/far 1e-10.
  const double a = 22.5, b = 52.1, c = 38.0, d = 250.0, L = 280.1;
  const auto modes = reference::SteppedCylinder::rigid_modes(L);
  const AxisymmetricBody body = AxisymmetricBody::stepped(a, b, c, d);
  const reference::SteppedCylinder series(a, b, c, d, kRho, kG, {400, 0});
  for (double w : {0.6, 3.0}) {
    INFO("omega = " << w);
    const AxisymmetricFem fem(body, kRho, kG, fem_options(w));
    const auto r = fem.coefficients(w, modes), rs = series.coefficients(w, modes);
    CHECK(scaled_error(r.added_mass, rs.added_mass) < 5e-6);
    CHECK(scaled_error(r.damping, rs.damping) < 5e-6);
    CHECK(scaled_error(r.damping_far_field, r.damping) < 1e-10);
    if (w < 3.0) continue;
    const auto rf = AxisymmetricFem(body, kRho, kG, fem_options(w, 7, 7)).coefficients(w, modes);
    AxisymmetricFem::Options far = fem_options(w);
    far.outer_gap = 41.0;
    const auto rm = AxisymmetricFem(body, kRho, kG, far).coefficients(w, modes);
    CHECK(scaled_error(r.added_mass, rf.added_mass) < 5e-6);
    CHECK(scaled_error(r.damping, rf.damping) < 5e-6);
    CHECK(scaled_error(r.added_mass, rm.added_mass) < 5e-6);
    CHECK(scaled_error(r.damping, rm.damping) < 5e-6);
  }
}

TEST_CASE("Matched Trefftz solution against the FEM: stepped cylinder, surge and pitch", "[fem][hydro]") {
  // src/hydro (TrefftzExternal, variant matched) at q2 = 40 (shipped) and 80, the rigid pair xi_1 = 1,
  // xi_2 = z / L. Measured (q2 = 40 | 80): A 1.8e-4, 1.9e-4, 2.0e-4, 4.5e-4 | 5.5e-5, 5.9e-5, 6.0e-5,
  // 6.5e-5 at omega = 0.2, 0.6, 1.5, 3; B 1.4e-4 | 4.2e-5 at 0.2 (where the caisson radiates), <= 8e-6
  // above (the FEM's own B error at 1.5); A(0) 1.8e-4 | 5.6e-5; A(inf) 8.1e-4 | 2.2e-4. Tolerances:
  // q2 = 40: A 6e-4, B 2e-4, A(0) 3e-4, A(inf) 1.2e-3; q2 = 80: A, B 1e-4 (the aim), A(0) 1e-4,
  // A(inf) 3e-4; q2 = 80 closer than 40 for A everywhere.
  const double a = 22.5, b = 52.1, c = 38.0, d = 250.0, L = 280.1;
  const Setup s(load_model_text(cylinder_toml(a, b, c, d, L), "stepped"));
  const auto modes = reference::SteppedCylinder::rigid_modes(L);
  const TrefftzExternal m40 = s.external(40), m80 = s.external(80);
  for (double w : kFrequencies) {
    INFO("omega = " << w);
    const auto f = AxisymmetricFem(s.body(), kRho, kG, fem_options(w)).coefficients(w, modes);
    const RadiationResult r40 = m40.radiation(w), r80 = m80.radiation(w);
    const double a40 = scaled_error(head(r40.added_mass, 2), f.added_mass);
    const double a80 = scaled_error(head(r80.added_mass, 2), f.added_mass);
    CHECK(a40 < 6e-4);
    CHECK(scaled_error(head(r40.damping, 2), f.damping) < 2e-4);
    CHECK(a80 < 1e-4);
    CHECK(scaled_error(head(r80.damping, 2), f.damping) < 1e-4);
    CHECK(a80 < a40);
  }
  const AxisymmetricFem fem(s.body(), kRho, kG, fem_options(1.0));
  const Eigen::MatrixXd f0 = fem.low_frequency_limit(modes).added_mass;
  const Eigen::MatrixXd fi = fem.high_frequency_limit(modes).added_mass;
  CHECK(scaled_error(head(m40.added_mass_zero(), 2), f0) < 3e-4);
  CHECK(scaled_error(head(m40.added_mass_infinity(), 2), fi) < 1.2e-3);
  CHECK(scaled_error(head(m80.added_mass_zero(), 2), f0) < 1e-4);
  CHECK(scaled_error(head(m80.added_mass_infinity(), 2), fi) < 3e-4);
}

TEST_CASE("Matched Trefftz solution against the FEM: Draugen, rigid and flexible functions", "[fem][hydro]") {
  // models/draugen.toml, all Q = 25 basis functions (rigid pair, 16 tower functions of set (59), the shaft
  // and base sets), the shipped q2 = 40 and q2 = 80. Measured over all entries (q2 = 40 | 80):
  //   omega = 0.2:            A 5.8e-4 | 7.9e-5,  B 2.0e-4 | 6.2e-5
  //   omega = 1.551 (T1):     A 1.5e-3 | 8.0e-5,  B 2.7e-4 | 1.9e-5
  //   omega = 3:              A 5.8e-3 | 6.7e-4,  B 8.8e-7 | 8.1e-7
  //   A(0): 5.9e-4 | 7.9e-5;  A(inf): 1.1e-2 | 2.6e-3
  // the rigid 2 x 2 block at q2 = 40 within 3.7e-4 at every frequency (A_11 2.6e-4 low at omega = 0.2).
  // The worst entries at omega = 3 and infinity are the highest tower functions (xi59_13, xi59_14) with
  // each other: the layer expansion converges algebraically at the waterline, where the wall meets the
  // free surface (q2 = 120: 4.9e-4 at omega = 3, 1.6e-3 at infinity). So the shipped hydrodynamics holds
  // the rigid block and the long-wave end to a few 1e-4, the upper tower functions at short waves to 0.6 %
  // (1.1 % at omega -> infinity). Tolerances: 1.5 x the measured worst, per frequency.
  const Setup s(load_model(MONOTOWER_SOURCE_DIR "/models/draugen.toml"));
  const int Q = s.basis->size();
  REQUIRE(Q == 25);
  const auto modes = s.modes(Q);
  const TrefftzExternal m40 = s.external(40), m80 = s.external(80);
  struct Bound {
    double omega, a40, b40, a80, b80;
  };
  for (const Bound& t :
       {Bound{0.2, 9e-4, 3e-4, 1.2e-4, 1e-4}, Bound{kTwoPi / 4.05, 2.2e-3, 4e-4, 1.2e-4, 3e-5},
        Bound{3.0, 9e-3, 2e-6, 1e-3, 2e-6}}) {
    INFO("omega = " << t.omega);
    const auto f = AxisymmetricFem(s.body(), kRho, kG, fem_options(t.omega)).coefficients(t.omega, modes);
    const RadiationResult r40 = m40.radiation(t.omega), r80 = m80.radiation(t.omega);
    CHECK(scaled_error(r40.added_mass, f.added_mass) < t.a40);
    CHECK(scaled_error(r40.damping, f.damping) < t.b40);
    CHECK(scaled_error(r80.added_mass, f.added_mass) < t.a80);
    CHECK(scaled_error(r80.damping, f.damping) < t.b80);
    CHECK(scaled_error(head(r40.added_mass, 2), head(f.added_mass, 2)) < 5e-4);
  }
  const AxisymmetricFem fem(s.body(), kRho, kG, fem_options(1.0));
  const Eigen::MatrixXd f0 = fem.low_frequency_limit(modes).added_mass;
  const Eigen::MatrixXd fi = fem.high_frequency_limit(modes).added_mass;
  CHECK(scaled_error(m40.added_mass_zero(), f0) < 9e-4);
  CHECK(scaled_error(m40.added_mass_infinity(), fi) < 1.7e-2);
  CHECK(scaled_error(m80.added_mass_zero(), f0) < 1.2e-4);
  CHECK(scaled_error(m80.added_mass_infinity(), fi) < 4e-3);
}

TEST_CASE("Matched heave solution against the FEM: stepped cylinder and Draugen", "[fem][hydro][heave]") {
  // m = 0, src/hydro HeaveRadiation (matched) at q3 = 30 (shipped) and 60. Measured A33 relative error
  // (q3 = 30 | 60): stepped cylinder +3.16e-3 | 2.8e-4 (omega = 0.2), +3.01e-3 | 2.8e-4 (0.6), +3.03e-3 |
  // 1.4e-4 (inf); Draugen +2.94e-3 | 2.6e-4, +2.81e-3 | 2.5e-4, +2.81e-3 | 1.2e-4. B33 at omega = 0.2 (the
  // caisson radiates; above, B33 < 1e-5 of omega A33): +1.8e-4 (stepped), +1.5e-4 (Draugen); the FEM's near-
  // and far-field B33 agree to 1e-10. The FEM's A33(inf) of the stepped cylinder, 2.06405e8 kg, also meets
  // the eigenfunction matching of test_external_trefftz.cpp (2.0641e8). Tolerances: q3 = 30 within 3.5e-3,
  // q3 = 60 within 4e-4, B33 at omega = 0.2 within 5e-4 (q3 = 30).
  for (const std::string& which : {std::string("stepped"), std::string("draugen")}) {
    INFO(which);
    const Setup s(which == "draugen"
                      ? load_model(MONOTOWER_SOURCE_DIR "/models/draugen.toml")
                      : load_model_text(cylinder_toml(22.5, 52.1, 38.0, 250.0, 280.1), "stepped"));
    HeaveOptions o = HeaveOptions::from_model(s.model);
    o.method = "matched";
    o.q3 = 30;
    const HeaveRadiation h30(*s.geometry, o);
    o.q3 = 60;
    const HeaveRadiation h60(*s.geometry, o);
    for (double w : {0.2, 0.6, kInf}) {
      INFO("omega = " << w);
      const auto f = AxisymmetricFem(s.body(), kRho, kG, fem_options(w)).heave(w);
      const HeaveRadiationResult r30 = h30.radiation(w), r60 = h60.radiation(w);
      const double A = f.added_mass(0, 0);
      CHECK(std::abs(r30.added_mass / A - 1.0) < 3.5e-3);
      CHECK(std::abs(r60.added_mass / A - 1.0) < 4e-4);
      if (w == 0.2) {
        CHECK(std::abs(r30.damping / f.damping(0, 0) - 1.0) < 5e-4);
        CHECK(std::abs(f.damping_far_field(0, 0) / f.damping(0, 0) - 1.0) < 1e-10);
      }
      if (which == "stepped" && std::isinf(w)) CHECK(std::abs(A / 2.0641e8 - 1.0) < 5e-5);
    }
  }
}

// ---------------------------------------------------------------------------------------------------------
// The heavier convergence study behind the tolerances above (hidden from CTest; tools/fem_convergence.sh runs
// it and README, "Independent reference for the external radiation", quotes its table): p-refinement of
// the reference (layers = p) against p = 9, and the matched solution's q2 (q3) convergence against it. Asserts only the FEM's convergence.
TEST_CASE("FEM reference: convergence study (tools/fem_convergence.sh)", "[.fem-study]") {
  const Setup stepped(load_model_text(cylinder_toml(22.5, 52.1, 38.0, 250.0, 280.1), "stepped"));
  const Setup draugen(load_model(MONOTOWER_SOURCE_DIR "/models/draugen.toml"));
  for (const Setup* s : {&stepped, &draugen}) {
    const bool is_draugen = s == &draugen;
    const auto modes = s->modes(is_draugen ? s->basis->size() : 2);
    for (double w : {0.2, 3.0, kInf}) {
      auto run = [&](int p) {
        const AxisymmetricFem fem(s->body(), kRho, kG, fem_options(w, p, p));
        const auto r = std::isinf(w) ? fem.high_frequency_limit(modes) : fem.coefficients(w, modes);
        return std::make_pair(r, fem.unknowns());
      };
      const auto best = run(9).first;
      std::printf("%s omega = %g: A11 = %.9e kg (p = 9)\n", is_draugen ? "Draugen" : "stepped", w,
                  best.added_mass(0, 0));
      double last = kInf;
      for (int p = 3; p <= 8; ++p) {
        const auto r = run(p);
        const double eA = scaled_error(r.first.added_mass, best.added_mass);
        const double eB = std::isinf(w) ? 0.0 : scaled_error(r.first.damping, best.damping);
        std::printf("  FEM p = %d (%6d unknowns): A %.2e  B %.2e\n", p, r.second, eA, eB);
        // converging until the floor (~1e-8 stepped, ~1e-5 for the Draugen tower entries, which are 1e-4
        // of A_11: round-off of the graded mesh)
        if (p >= 4) CHECK(std::max(eA, eB) < std::max(last, 2e-5));
        last = std::max(eA, eB);
      }
      CHECK(last < 2e-5);
      for (int q2 : {20, 40, 80, 160}) {
        const TrefftzExternal ext = s->external(q2);
        const RadiationResult r = ext.radiation(w);
        std::printf("  matched q2 = %3d: A %.2e  B %.2e (rigid block: A %.2e)\n", q2,
                    scaled_error(r.added_mass, best.added_mass),
                    std::isinf(w) ? 0.0 : scaled_error(r.damping, best.damping),
                    scaled_error(head(r.added_mass, 2), head(best.added_mass, 2)));
      }
    }
    for (double w : {0.2, kInf}) {
      const double A = AxisymmetricFem(s->body(), kRho, kG, fem_options(w, 9, 9)).heave(w).added_mass(0, 0);
      std::printf("%s heave omega = %g: A33 = %.9e kg (p = 9)\n", is_draugen ? "Draugen" : "stepped", w, A);
      for (int q3 : {30, 60, 120}) {
        HeaveOptions o = HeaveOptions::from_model(s->model);
        o.method = "matched";
        o.q3 = q3;
        std::printf("  matched q3 = %3d: A33 %+.2e\n", q3,
                    HeaveRadiation(*s->geometry, o).added_mass(w) / A - 1.0);
      }
    }
  }
}
