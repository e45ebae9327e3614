// Issue 19, item 3: [soil] base_stiffness, the foundation as a coupled lateral-rocking matrix with the
// support's mass, inertia and added mass, (a) against the closed-form frequency equation of a uniform
// cantilever on coupled springs (tests/reference/CoupledSpringBeam.hpp), (b) with the sea: a diagonal matrix
// equal to the half-space springs (3) reproduces the half-space model's periods (Draugen).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/Errors.hpp"
#include "eigen/EigenAnalysis.hpp"
#include "eigen/HeaveEigen.hpp"
#include "model/ModelFile.hpp"
#include "reference/CoupledSpringBeam.hpp"
#include "structure/SoilSprings.hpp"
#include "support/SpringTowerModel.hpp"

using namespace monotower;

namespace {
// A uniform 60 m beam, m = 5000 kg/m, EI = 4e11 N m^2, tip mass 2e5 kg, no gravity, on the CS_Monopile
// mudline matrix of BModes' example (docs/examples/CS_Monopile.bmi, mooring_K rows 1 and 5) with a base
// body of 1e5 kg at z_c = -5 m, 2e6 kg m^2 about its centre, and an added-mass matrix.
std::string coupled_model(const std::string& extra = "") {
  return test_models::spring_tower_toml(
      "coupled springs", "4.0e11",
      "base_stiffness = [[2574800000.0, -22532500000.0], [-22532500000.0, 262912300000.0]]\n"
      "base_mass = 1.0e5\nbase_centre_of_mass = -5.0\nbase_inertia = 2.0e6\n"
      "base_added_mass = [[3.0e5, -1.0e6], [-1.0e6, 2.0e7]]\n" +
          extra,
      9, "6.0");
}
}  // namespace

TEST_CASE("base matrix: a cantilever on coupled springs against its closed-form frequency equation (1e-8)",
          "[soil][base_matrix]") {
  const Model m = load_model_text(coupled_model(), "coupled.toml");
  REQUIRE(m.soil.base.present);
  CHECK(!m.soil.heaves());  // no vertical_stiffness: the base cannot heave
  reference::CoupledSpringBeam p;
  p.length = 60, p.mass_per_length = 5000, p.bending_stiffness = 4e11, p.tip_mass = 2e5;
  p.k11 = 2574800000.0, p.k15 = -22532500000.0, p.k55 = 262912300000.0;
  // the base's mass matrix: the body at z_c moves by W(0) + z_c W'(0), plus the added mass
  const double Ms = 1e5, zc = -5, Ic = 2e6;
  p.s11 = Ms + 3e5, p.s15 = Ms * zc - 1e6, p.s55 = Ic + Ms * zc * zc + 2e7;
  const auto exact = reference::coupled_spring_frequencies(p, 4);
  REQUIRE(exact.size() == 4);
  EigenAnalysis an(m, AnalysisOptions{});
  const auto modes = an.structural_modes(4);
  for (int k = 0; k < 4; ++k) {
    INFO("mode " << k + 1 << ": monotower " << modes[k].omega << " rad/s, closed form " << exact[k]);
    CHECK(std::abs(modes[k].omega / exact[k] - 1) < 1e-8);
  }
  // Dropping K15 moves the modes: the coupling matters (and is not silently dropped).
  const Model d = load_model_text(coupled_model(), "coupled.toml",
                                  {{"soil.base_stiffness", "[[2574800000.0, 0.0], [0.0, 262912300000.0]]"}});
  CHECK(EigenAnalysis(d, AnalysisOptions{}).structural_modes(1)[0].omega > 1.01 * modes[0].omega);
}

TEST_CASE("base matrix with the sea: the half-space springs as a diagonal matrix give the half-space periods",
          "[soil][base_matrix]") {
  const std::string path = std::string(MONOTOWER_SOURCE_DIR) + "/models/draugen.toml";
  const Model half = load_model(path);
  const SoilSprings k = soil_springs(half.soil);
  const auto n = [](double x) {
    char b[64];
    std::snprintf(b, sizeof b, "%.17g", x);
    return std::string(b);
  };
  // The same model text with the half-space keys replaced by the matrix of eq. (3)'s k2, k4 and k3.
  std::string text = half.source_text;
  for (const char* key : {"shear_modulus", "poisson_ratio", "foundation_radius"}) {
    const auto at = text.find(key);
    REQUIRE(at != std::string::npos);
    text.erase(at, text.find('\n', at) - at + 1);
  }
  const auto soil = text.find("[soil]");
  REQUIRE(soil != std::string::npos);
  text.insert(soil + 7, "base_stiffness = [[" + n(k.horizontal) + ", 0.0], [0.0, " + n(k.rocking) +
                            "]]\nvertical_stiffness = " + n(k.vertical) + "\n");
  const Model m = load_model_text(text, "draugen-matrix.toml");
  REQUIRE(m.soil.base.present);
  REQUIRE(m.soil.heaves());
  EigenAnalysis a(half, AnalysisOptions{}), b(m, AnalysisOptions{});
  const auto ta = a.coupled_modes(3), tb = b.coupled_modes(3);
  for (int i = 0; i < 3; ++i) {
    INFO("T_c" << i + 1 << " half-space " << ta[i].period << " s, matrix " << tb[i].period << " s");
    CHECK(std::abs(tb[i].period / ta[i].period - 1) < 1e-12);
  }
  CHECK(std::abs(heave_eigen(b).period / heave_eigen(a).period - 1) < 1e-12);
}

TEST_CASE("base matrix: bad matrices are input errors naming the key", "[soil][base_matrix]") {
  const auto bad = [](const std::string& key, const std::string& value, const std::string& fragment) {
    try {
      load_model_text(coupled_model(), "coupled.toml", {{key, value}});
      FAIL("accepted " << key << " = " << value);
    } catch (const InputError& e) {
      INFO(e.what());
      CHECK(std::string(e.what()).find(key) != std::string::npos);
      CHECK(std::string(e.what()).find(fragment) != std::string::npos);
    }
  };
  bad("soil.base_stiffness", "[[1.0, 2.0], [2.0, 1.0]]", "positive definite");
  bad("soil.base_stiffness", "[[1.0, 0.5], [0.4, 1.0]]", "symmetric");
  bad("soil.base_added_mass", "[[-1.0, 0.0], [0.0, 1.0]]", "semi-definite");
  bad("soil.base_mass", "-1.0", ">= 0");
  bad("soil.shear_modulus", "1.0e8", "not both");
}
