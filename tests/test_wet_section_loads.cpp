// Section loads at wet heights (issue 11 item 2): the hydrodynamic rows of the section test fields
// T_V = H(zeta - z), T_M = (zeta - z) H(zeta - z) (hydro/SectionHydro) and the equilibrium of the part above z
// (loads/SectionLoads, wet_section_load_above), checked against
//  - (consistency, not independent evidence) the soil reactions at z = 0 on wet, elastic-soil Draugen and
//    the monopile: there T_V = xi_1 and T_M = L xi_2 exactly, so the section route through SectionHydro
//    must reproduce the basis rows it shares its quadrature with; this catches an index, sign or missing
//    term of wet_section_load_above, not an error common to both routes. The independent check of the
//    section loads along a wet tower is tests/test_rigid_cylinder.cpp (a closed form from MacCamy-Fuchs,
//    the eigenfunction potential and rigid-body kinematics);
//  - MacCamy-Fuchs on a bottom-mounted uniform cylinder: the wave-exciting shear and moment above z are the
//    integrals of the force per height over zeta > z (closed forms);
//  - an independent eigenfunction expansion (tests/reference/UniformCylinder) for the radiation part of a
//    rigid surge motion;
//  - continuity: the wet formula joins the dry one at the sea surface and itself at an inner liquid level.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <memory>

#include "eigen/EigenAnalysis.hpp"
#include "hydro/SectionHydro.hpp"
#include "loads/SectionLoads.hpp"
#include "model/ModelFile.hpp"
#include "output/Hdf5File.hpp"
#include "reference/SteppedCylinder.hpp"
#include "reference/UniformCylinder.hpp"
#include "response/FrequencyResponse.hpp"
#include "response/ModeLoads.hpp"
#include "support/CliRun.hpp"
#include "support/CylinderModel.hpp"

using namespace monotower;
using cd = std::complex<double>;

namespace {
std::unique_ptr<EigenAnalysis> analysis(const std::string& file, const std::vector<Override>& set = {},
                                        HydroLevel internal = HydroLevel::Trefftz) {
  const Model model = load_model(MONOTOWER_SOURCE_DIR "/models/" + file, set);
  AnalysisOptions ao;
  ao.external = HydroLevel::Trefftz;
  ao.internal = internal;
  return std::make_unique<EigenAnalysis>(model, ao);
}
constexpr double kPi = 3.14159265358979323846;
double rel(cd a, cd b) { return std::abs(a - b) / std::abs(b); }
}  // namespace

TEST_CASE("Wet section loads: at the base they equal the soil reactions", "[loads][waves]") {
  // Consistency of two routes (see the file comment; the 1e-6 asked): V(0), M(0) by equilibrium of the whole tower, hydrodynamic rows
  // included, against k2 W(0), k4 W'(0). With z = 0 the only height, the test fields are xi_1 and L xi_2 on
  // the very quadrature of the basis solve: measured <= 2.4e-12 (Draugen, the moment; 7.5e-14 the shear),
  // 2e-15 (monopile), the rounding of the complex LU solve. With further wet heights in the same solve
  // (breakpoints at 38.01 and 40 m inside the wetted surface) the base rows come from a slightly different
  // quadrature: measured the same.
  for (const char* file : {"draugen.toml", "monopile.toml"}) {
    const auto an = analysis(std::string(file));
    Eigen::VectorXd omega(3);
    omega << 0.4, 1.05, 2.2;
    for (const std::vector<double>& heights :
         {std::vector<double>{0.0}, std::vector<double>{0.0, 38.01, 40.0}}) {
      ResponseOptions ro;
      ro.heights = heights;
      const FrequencyResponse r = frequency_response(*an, omega, ro);
      REQUIRE(r.base_loads);
      for (int k = 0; k < omega.size(); ++k) {
        INFO(file << ", omega = " << omega(k) << ", heights " << heights.size() << ": V "
                  << r.section_shear(k, 0) << " soil " << r.base_shear(k) << ", M " << r.section_moment(k, 0)
                  << " soil " << r.overturning_moment(k));
        // README (section loads table): 1e-11, with and without the further heights in the solve
        CHECK(rel(r.section_shear(k, 0), r.base_shear(k)) < 1e-11);
        CHECK(rel(r.section_moment(k, 0), r.overturning_moment(k)) < 1e-11);
      }
    }
  }
}

TEST_CASE("Wet section loads: at the base, with the strip contained liquid", "[loads][waves]") {
  // The same global equilibrium with --internal strip (71): the strip rows of the test fields (A_int of
  // rho pi R_i^2 T xi_j, D from T(h1 + h)) come from the same quadrature as the strip basis matrices.
  // Measured <= 1.6e-12 (omega = 0.3..2.8); tolerance 1e-11 (the 1e-6).
  const auto an = analysis("draugen.toml", {}, HydroLevel::Strip);
  REQUIRE(an->internal().level == HydroLevel::Strip);
  Eigen::VectorXd omega(2);
  omega << 0.4, 1.05;
  ResponseOptions ro;
  ro.heights = {0.0, 100.0};
  const FrequencyResponse r = frequency_response(*an, omega, ro);
  for (int k = 0; k < omega.size(); ++k) {
    INFO("omega = " << omega(k));
    CHECK(rel(r.section_shear(k, 0), r.base_shear(k)) < 1e-11);
    CHECK(rel(r.section_moment(k, 0), r.overturning_moment(k)) < 1e-11);
  }
}

TEST_CASE("Wet section loads: uniform cylinder against MacCamy-Fuchs and the eigenfunction reference",
          "[loads][waves]") {
  // Bottom-mounted uniform cylinder (single-domain Trefftz solver, whose functions are the exact
  // eigenfunctions on a uniform wall). Excitation: f(z) = 4 rho g cosh(kz) / (k cosh(kd) H_1'(ka))
  // (MacCamy-Fuchs) integrated over zeta > z in closed form,
  //   X[T_V] = 4 rho g (tanh kd - sinh kz / cosh kd) / (k^2 H_1'(ka)),
  //   X[T_M] = 4 rho g ((d - z) tanh kd / k - (1 - cosh kz / cosh kd) / k^2) / (k H_1'(ka));
  // tolerance 1e-6 (the issue's), measured <= 4e-13. Radiation of a rigid surge (xi_1 = 1):
  //   A[T, xi_1] + (i/omega) B[T, xi_1] = -rho pi a \int_z^d T phi_surge(a, zeta) d zeta
  // with phi_surge from tests/reference/UniformCylinder's 400-term series. The Trefftz sum has q2 + 1 = 121
  // terms here; the worst case is the section 5 m below the surface at omega = 1.5 (k d = 57), where the
  // rows converge with q2 like 7.9e-3 (q2 = 40), 3.9e-5 (120), 1.4e-5 (240, near the reference's own
  // truncation); elsewhere measured <= 2.6e-6 at q2 = 120. Tolerance 1e-4.
  const double a = 8.2, d = 250.0, L = 300.0, rho = 1025.0, g = 9.81;
  const Model model = load_model_text(test_models::cylinder_toml(a, a, 0.4 * d, d, L), "cylinder");
  Model m = model;
  m.discretisation.external_trefftz = 120;
  const TowerGeometry geometry(m);
  const BeamBasis basis(m);
  const SloshingModes modes(geometry, 0);
  const std::vector<double> heights{0.0, 60.0, 180.0, 245.0};
  const SectionHydro sh(geometry, basis, TrefftzOptions::from_model(m), modes, HydroLevel::Trefftz, heights);
  const reference::UniformCylinder ref(a, d, rho, g);
  REQUIRE(basis.function(0).kind == BeamBasis::Kind::Constant);
  REQUIRE(basis.function(1).kind == BeamBasis::Kind::Linear);
  for (double w : {0.3, 0.8, 1.5}) {
    const SectionHydroRows rows = sh.rows(w);
    const double k = reference::detail::propagating_root(w * w / g, d);
    const cd c = 4.0 * rho * g / (k * reference::detail::hankel1_derivative(1.0, k * a));
    for (std::size_t h = 0; h < heights.size(); ++h) {
      const double z = heights[h], ch = std::cosh(k * z) / std::cosh(k * d);
      const cd XV = c * (std::tanh(k * d) - std::sinh(k * z) / std::cosh(k * d)) / k;
      const cd XM = c * ((d - z) * std::tanh(k * d) / k - (1.0 - ch) / (k * k));
      const auto q = reference::detail::composite_gauss(z, d, 5.0, k);
      const auto phi = ref.wall_potential(w, reference::ModeShape::surge(), q.z);
      const auto phip = ref.wall_potential(w, reference::ModeShape::pitch(L), q.z);
      cd ZV = 0.0, ZM = 0.0, ZVp = 0.0, ZMp = 0.0;
      for (std::size_t i = 0; i < q.z.size(); ++i) {
        ZV += -rho * kPi * a * q.w[i] * phi[i];
        ZM += -rho * kPi * a * q.w[i] * (q.z[i] - z) * phi[i];
        ZVp += -rho * kPi * a * q.w[i] * phip[i];
        ZMp += -rho * kPi * a * q.w[i] * (q.z[i] - z) * phip[i];
      }
      const int hi = static_cast<int>(h);
      INFO("omega " << w << ", z " << z << ": X_V " << rows.shear_excitation(hi) << " vs " << XV << ", X_M "
                    << rows.moment_excitation(hi) << " vs " << XM << ", Z_V " << rows.shear_impedance(hi, 0)
                    << " vs " << ZV << ", Z_M " << rows.moment_impedance(hi, 0) << " vs " << ZM);
      CHECK(rel(rows.shear_excitation(hi), XV) < 1e-6);
      CHECK(rel(rows.moment_excitation(hi), XM) < 1e-6);
      CHECK(rel(rows.shear_impedance(hi, 0), ZV) < 1e-4);
      CHECK(rel(rows.moment_impedance(hi, 0), ZM) < 1e-4);
      CHECK(rel(rows.shear_impedance(hi, 1), ZVp) < 1e-4);  // the rigid pitch xi_2 = z / L
      CHECK(rel(rows.moment_impedance(hi, 1), ZMp) < 1e-4);
    }
  }
}

TEST_CASE("Wet section loads: the wet formula joins the dry one at the surface and at the liquid level",
          "[loads][waves]") {
  // Continuity of the equilibrium loads in z: every hydrodynamic row is an integral over zeta > z of a
  // bounded pressure, so V(z - delta) - V(z) = O(delta) across the sea surface (wet -> dry, Draugen d = 250 m)
  // and across an inner liquid level set to 200 m (wet on both sides). Checked: the gap at delta = 1e-3 m
  // is below 1e-3 of |V| and halves with delta (ratio 0.5 within 0.1), likewise for M.
  const auto an = analysis("draugen.toml", {{"tower.inner_liquid_level", "200.0"}});
  Eigen::VectorXd omega(1);
  omega << 1.05;
  for (double z0 : {250.0, 200.0}) {
    ResponseOptions ro;
    ro.heights = {z0, z0 - 1e-3, z0 - 0.5e-3};
    const FrequencyResponse r = frequency_response(*an, omega, ro);
    const cd V = r.section_shear(0, 0), M = r.section_moment(0, 0);
    const double gv1 = std::abs(r.section_shear(0, 1) - V), gv2 = std::abs(r.section_shear(0, 2) - V);
    const double gm1 = std::abs(r.section_moment(0, 1) - M), gm2 = std::abs(r.section_moment(0, 2) - M);
    INFO("z0 " << z0 << ": V " << V << " gaps " << gv1 << " " << gv2 << "; M " << M << " gaps " << gm1 << " "
               << gm2);
    CHECK(gv1 < 1e-3 * std::abs(V));
    CHECK(gm1 < 1e-3 * std::abs(M));
    CHECK(gv2 / gv1 == Approx(0.5).margin(0.1));
    CHECK(gm2 / gm1 == Approx(0.5).margin(0.1));
  }
}

TEST_CASE("Per-mode loads (eigen --height): equilibrium at the base equals the soil reactions",
          "[loads][eigen]") {
  // A structural mode of (57) satisfies (K - sigma^2 M_B(sigma)) b = 0, so its inertia loads by equilibrium
  // of the whole tower (A(sigma), A_int of the test fields; no B, no sloshing, as (57)) equal the soil
  // reactions k2 W(0), k4 W'(0) at z = 0 up to the convergence of the sigma iteration (and the database's
  // A(sigma) the iteration read). Tolerance 1e-6 (the issue's); measured <= 4e-13 (Draugen, 8 modes).
  const auto an = analysis("draugen.toml");
  const std::vector<Mode> modes = an->structural_modes(4);
  const ModeLoads m = mode_loads(*an, modes, {0.0, 100.0, 260.0});
  REQUIRE(m.base_loads);
  for (int k = 0; k < 4; ++k) {
    INFO("mode " << k + 1 << ": V(0) " << m.section_shear(k, 0) << " soil " << m.base_shear(k) << ", M(0) "
                 << m.section_moment(k, 0) << " soil " << m.overturning_moment(k));
    CHECK(std::abs(m.section_shear(k, 0) - m.base_shear(k)) < 1e-6 * std::abs(m.base_shear(k)));
    CHECK(std::abs(m.section_moment(k, 0) - m.overturning_moment(k)) <
          1e-6 * std::abs(m.overturning_moment(k)));
  }
  // Coupled modes of (58): K b = sigma^2 (M_B b + D^T beta), so the rows carry sigma^2 D[., T] . beta too
  // (Draugen's first six coupled modes: mixed, sloshing and structural ones). Measured <= 4.2e-13.
  const std::vector<Mode> coupled = an->coupled_modes(6);
  REQUIRE(coupled[0].sloshing.size() > 0);
  const ModeLoads mc = mode_loads(*an, coupled, {0.0, 100.0});
  for (int k = 0; k < 6; ++k) {
    INFO("coupled mode " << k + 1 << " (" << coupled[static_cast<std::size_t>(k)].kind << ")");
    CHECK(std::abs(mc.section_shear(k, 0) - mc.base_shear(k)) < 1e-6 * std::abs(mc.base_shear(k)));
    CHECK(std::abs(mc.section_moment(k, 0) - mc.overturning_moment(k)) <
          1e-6 * std::abs(mc.overturning_moment(k)));
  }
  // the eigen command writes them with units; bad heights are refused before any work (exit 2, one line)
  const auto dir = cli_run::work_dir("eigen_mode_loads");
  const auto model = dir / "draugen.toml";
  cli_run::fs::copy_file(cli_run::fs::path(MONOTOWER_SOURCE_DIR) / "models/draugen.toml", model,
                         cli_run::fs::copy_options::overwrite_existing);
  const auto out = dir / "e.h5";
  const cli_run::Run r =
      cli_run::run("eigen", model, {"--modes", "2", "--height", "100", "-o", out.string()});
  REQUIRE(r.code == 0);
  {
    // the file's loads are mode_loads' numbers (the first two modes, z = 100 m), with units
    const Hdf5Reader f(out.string());
    CHECK(f.units("/loads/modes/base_shear") == "N/m");
    CHECK(f.units("/loads/modes/section_moment") == "N m/m");
    CHECK(f.units("/loads/modes/coupled/section_shear") == "N/m");
    const Eigen::MatrixXd sm = f.read_matrix("/loads/modes/section_moment");
    REQUIRE(sm.rows() == 2);
    REQUIRE(sm.cols() == 1);
    for (int k = 0; k < 2; ++k) CHECK(sm(k, 0) == Approx(m.section_moment(k, 1)).epsilon(1e-9));
  }
  cli_run::check_bad_input("eigen", model, {"--height", "400", "0 <= z <= L"},
                           {"--height", "400", "-o", out.string()});
  cli_run::check_bad_input("eigen", model, {"--height", "give -o"}, {"--height", "100"});
}

TEST_CASE("Wet section loads: the equilibrium moment converges with the basis", "[loads][waves]") {
  // README table "Convergence with the basis, wet Draugen": at omega = 1.05 rad/s the equilibrium moment at
  // z = 38.01 m (just above the caisson roof) and 100 m converges like the soil moment, measured 1.1e-4 and
  // 1.2e-4 between [16, 4, 3] and [32, 8, 6] (E I W'' there: 7.7e-3 and 8e-4). Checks: the gap to
  // [32, 8, 6] shrinks from [8, 2, 2] to [16, 4, 3] and is below 5e-4 at the shipped basis.
  Eigen::VectorXd omega(1);
  omega << 1.05;
  std::vector<Eigen::VectorXcd> eq;
  for (const char* f : {"[8, 2, 2]", "[16, 4, 3]", "[32, 8, 6]"}) {
    const auto an = analysis("draugen.toml", {{"discretisation.beam_functions", f}});
    ResponseOptions ro;
    ro.heights = {38.01, 100.0};
    eq.push_back(frequency_response(*an, omega, ro).section_moment.row(0).transpose());
  }
  for (int h = 0; h < 2; ++h) {
    const double g8 = rel(eq[0](h), eq[2](h)), g16 = rel(eq[1](h), eq[2](h));
    INFO("height " << h << ": gaps to [32, 8, 6] " << g8 << " (8), " << g16 << " (16)");
    CHECK(g16 < g8);
    CHECK(g16 < 5e-4);
  }
}

TEST_CASE("Wet section loads: stepped caisson, matched solver, against eigenfunction matching",
          "[loads][waves]") {
  // The matched two-subdomain solver (Draugen-like caisson r1 = 22.5, r2 = 52.1, l2 = 38, d = 250 m) with the
  // test fields of the section at the roof level z = l2 (their data are smooth on each wall there, so the
  // independent reference tests/reference/SteppedCylinder, 150 + 127 modes, integrates them exactly; the
  // roof belongs to the part below: T'(l2) = 0): A + (i/omega) B of T_V, T_M against the rigid surge xi_1
  // and pitch xi_2 = z/L, reference A(m, n) with m the test field. Relative to |A + (i/omega) B| of each row:
  // measured <= 8.4e-5 (q2 = 40); tolerance 5e-4 (the matched solver's basis A_11 moves by up to 5e-4 from
  // q2 = 40 to 80, tests/test_external_trefftz.cpp; the reference's own truncation is ~3e-5).
  const double a = 22.5, b = 52.1, c = 38.0, d = 250.0, L = 280.1, rho = 1025.0, g = 9.81;
  const Model m = load_model_text(test_models::cylinder_toml(a, b, c, d, L), "stepped");
  const TowerGeometry geometry(m);
  const BeamBasis basis(m);
  const SloshingModes modes(geometry, 0);
  REQUIRE(basis.function(1).kind == BeamBasis::Kind::Linear);
  const SectionHydro sh(geometry, basis, TrefftzOptions::from_model(m), modes, HydroLevel::Trefftz, {c});
  const reference::SteppedCylinder ref(a, b, c, d, rho, g);
  std::vector<reference::ModeShape> shapes = reference::SteppedCylinder::rigid_modes(L);
  reference::ModeShape tv, tm;
  tv.w = [c](double z) { return z > c ? 1.0 : 0.0; };
  tv.dw = [](double) { return 0.0; };
  tm.w = [c](double z) { return z > c ? z - c : 0.0; };
  tm.dw = [](double) { return 0.0; };
  shapes.push_back(tv);
  shapes.push_back(tm);
  double worst = 0.0;
  for (double w : {0.3, 0.8, 1.5}) {
    const SectionHydroRows rows = sh.rows(w);
    const reference::RadiationCoefficients rr = ref.coefficients(w, shapes);
    for (int t = 0; t < 2; ++t)
      for (int n = 0; n < 2; ++n) {
        const cd code = (t == 0 ? rows.shear_impedance : rows.moment_impedance)(0, n);
        const cd refz(rr.added_mass(2 + t, n), rr.damping(2 + t, n) / w);
        const double e = std::abs(code - refz) / std::abs(refz);
        worst = std::max(worst, e);
        INFO("omega " << w << ", field " << t << ", motion " << n << ": " << code << " vs " << refz);
        CHECK(e < 5e-4);
      }
  }
  INFO("worst " << worst);
  CHECK(worst > 0.0);  // the two solutions are independent: not equal to rounding by construction
}
