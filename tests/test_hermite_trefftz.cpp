// The Hermite-FE cross-check of the structural periods (57) with the full (Trefftz) hydrodynamic mass
// (issue 3, "Independent evidence"): Draugen T1, T2 from the Legendre-basis Ritz solution against the
// independent Hermite-cubic FE of tests/reference/HermiteBeam (long double, nothing from src/).
//
// What is handed to the FE, and what is therefore checked. The Trefftz added masses (internal (64)-(65)
// with the shaft-bottom moment, external (66)-(67) with the caisson-roof term, at the mode's own sigma) are
// not local in z, so no density per unit length reproduces them. The FE gets them as they are defined, a
// quadratic form A(sigma) over the basis functions xi_i of (59)-(61) (mass_form_functions, evaluated here),
// acting on the L2 projection of the FE deflection onto span{xi_i} (HermiteBeam.hpp). Everything else is the
// FE's own: the structural mass and stiffness (EI, rho_b S_b, N(z) weight-above with -N, soil springs, top
// body) on a 200-element mesh, the eigen-solution, and the sigma^2 iteration of each mode (to 1e-11).
// So this checks the structural discretisation, the assembly M_B = M_b + A_int + A_ext(sigma) and the
// nonlinear iteration of (57); the Trefftz A itself is checked against the eigenfunction references in
// test_external_trefftz.cpp and test_reference_hydro.cpp. The section data come from TowerGeometry (checked
// against an independent profile in test_structure.cpp).
// The projection is validated first at the strip level, where the added mass is also a local density:
// FE(strip density in m(z)) against FE(strip A over the basis as the form).
// Measured (beam_functions [40, 10, 8], 200 elements, matched external and heave solvers): strip level,
// FE local density against FE projected form 2.8e-8 (T1), 4.9e-8 (T2), Ritz against FE 4.3e-6, 1.1e-5;
// Trefftz level T1 = 4.0583643 s (FE) vs 4.0583441 s (Ritz), 5.0e-6; T2 = 1.5544271 vs 1.5543613, 4.2e-5.
// Tolerance 1e-4 relative (issue 2's FE tolerance for the first periods).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "eigen/EigenAnalysis.hpp"
#include "geometry/TowerGeometry.hpp"
#include "model/ModelFile.hpp"
#include "reference/HermiteBeam.hpp"

using namespace monotower;

namespace {
double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

// The FE problem of the structure alone (no hydrodynamic mass in m(z)).
reference::HermiteBeamProblem structure_problem(const EigenAnalysis& an, int elements) {
  const Model& m = an.model();
  const TowerGeometry& geo = an.geometry();
  const double d = m.environment.sea_depth, h1 = m.tower.shaft_bottom, hf = m.tower.inner_liquid_level;
  const double rw = m.environment.water_density, rl = m.tower.liquid_density, g = m.environment.gravity;
  reference::HermiteBeamProblem p;
  p.length = m.tower.length;
  p.breakpoints = geo.breakpoints();
  for (double z : {h1, m.tower.caisson_height, d, hf}) p.breakpoints.push_back(z);
  p.bending_stiffness = [&geo](double z) { return geo.youngs_modulus(z) * geo.second_moment(z); };
  p.mass_per_length = [&geo](double z) { return geo.density(z) * geo.beam_area(z); };
  p.axial_load_per_length = [=, &geo](double z) {  // weight minus buoyancy per length (errata 2)
    double q = geo.density(z) * geo.beam_area(z);
    if (z < d) q -= rw * geo.outer_area(z);
    if (z > h1 && z < hf) q += rl * geo.inner_area(z);
    return g * q;
  };
  p.top_axial_force = m.top_body.mass * g;
  p.clamped = m.soil.rigid;
  const auto& soil = an.structure().soil;
  p.horizontal_spring = soil.horizontal;
  p.rocking_spring = soil.rocking;
  p.top_mass = m.top_body.mass;
  p.top_cg = m.top_body.centre_of_gravity;
  p.top_inertia = m.top_body.inertia;
  p.gravity = g;
  p.elements = elements;
  for (int i = 0; i < an.basis().size(); ++i)
    p.mass_form_functions.push_back([&an, i](double z) {
      double v, d1, d2;
      an.basis().evaluate(i, z, v, d1, d2);
      return v;
    });
  return p;
}

AnalysisOptions level(HydroLevel name) {
  AnalysisOptions o;
  o.external = name;
  o.internal = name;
  return o;
}
}  // namespace

TEST_CASE("Hermite FE: the projected mass form reproduces a local added-mass density (strip level)",
          "[structure][fe]") {
  const Model m = load_model(std::string(MONOTOWER_SOURCE_DIR) + "/models/draugen.toml",
                             {{"discretisation.beam_functions", "[40, 10, 8]"}});
  const EigenAnalysis an(m, level(HydroLevel::Strip));
  const double d = m.environment.sea_depth, h1 = m.tower.shaft_bottom, hf = m.tower.inner_liquid_level;
  const double rw = m.environment.water_density, rl = m.tower.liquid_density;
  const TowerGeometry& geo = an.geometry();
  // (a) strip added mass as a density, (b) the same as the Ritz matrices over the basis
  auto local = structure_problem(an, 200);
  local.mass_form_functions.clear();
  local.mass_per_length = [=, &geo](double z) {
    double mass = geo.density(z) * geo.beam_area(z);
    if (z < d) mass += rw * geo.outer_area(z);             // (68)
    if (z > h1 && z < hf) mass += rl * geo.inner_area(z);  // (71)
    return mass;
  };
  auto form = structure_problem(an, 200);
  form.mass_form = [&an](double w) {
    return Eigen::MatrixXd(an.internal().added_mass + an.external().added_mass(w));
  };
  const auto a = reference::hermite_beam_modes(local, 2), b = reference::hermite_beam_modes(form, 2);
  const auto ritz = an.structural_modes(2);
  for (int k = 0; k < 2; ++k) {
    std::printf("strip level T%d: FE local density %.9f, FE projected form %.9f (%.1e), Ritz %.9f (%.1e)\n",
                k + 1, a.periods[k], b.periods[k], rel(b.periods[k], a.periods[k]), ritz[k].period,
                rel(ritz[k].period, b.periods[k]));
    CHECK(rel(b.periods[k], a.periods[k]) < 1e-7);  // README: the projection reproduces the density to 5e-8
    CHECK(rel(ritz[k].period, b.periods[k]) < 1e-4);
  }
}

TEST_CASE("Hermite FE with the Trefftz added mass: Draugen T1, T2", "[structure][fe][trefftz]") {
  const Model m = load_model(std::string(MONOTOWER_SOURCE_DIR) + "/models/draugen.toml",
                             {{"discretisation.beam_functions", "[40, 10, 8]"}});
  const EigenAnalysis an(m, level(HydroLevel::Trefftz));
  auto p = structure_problem(an, 200);
  p.mass_form = [&an](double w) {
    return Eigen::MatrixXd(an.internal().added_mass + an.external().added_mass(w));
  };
  const auto fe = reference::hermite_beam_modes(p, 2);
  const auto ritz = an.structural_modes(2);
  for (int k = 0; k < 2; ++k) {
    std::printf("Trefftz level T%d: FE %.9f (%d iterations), Ritz %.9f (%d iterations), difference %.1e\n",
                k + 1, fe.periods[k], fe.iterations[k], ritz[k].period, ritz[k].iterations,
                rel(ritz[k].period, fe.periods[k]));
    CHECK(rel(ritz[k].period, fe.periods[k]) < 1e-4);
  }
}
