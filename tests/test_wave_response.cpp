// The frequency-domain wave response (src/response/FrequencyResponse) and its base loads
// (src/loads/BaseReactions): the soil reactions against the global equilibrium of every other load, and
// the `rao` command's bad-input contract.
#include <catch2/catch.hpp>
#include <cmath>

#include "eigen/EigenAnalysis.hpp"
#include "model/ModelFile.hpp"
#include "response/FrequencyResponse.hpp"
#include "support/CliRun.hpp"

using namespace monotower;

TEST_CASE("Wave response: base loads from the soil equal global equilibrium", "[waves][response][loads]") {
  // Conservation check: the soil reactions k2 W(0), k4 W'(0) (+ dashpots) against the balance of the wave
  // excitation, inertia (structure, contained liquid, A(omega), sloshing D^T beta), radiation damping and
  // gravity (the P-Delta terms of M_A) on the rigid translation xi_1 = 1 and the rigid rotation xi_2 = z/L.
  // Tolerance 1e-6 (the issue's); measured 1.6e-11 (the LU solve of the complex system). (The tip
  // acceleration is checked against the integrated q'' of a time-domain run in tests/test_waves.cpp, not
  // against -omega^2 tip, which is how FrequencyResponse computes it.)
  Model model = load_model(MONOTOWER_SOURCE_DIR "/models/draugen.toml");
  AnalysisOptions ao;
  ao.external = HydroLevel::Trefftz;
  ao.internal = HydroLevel::Trefftz;
  const EigenAnalysis an(model, ao);
  Eigen::VectorXd omega(6);
  omega << 0.3, 0.8, 1.4, 1.6, 2.0, 2.8;
  for (bool dashpots : {false, true}) {
    ResponseOptions ro;
    ro.soil_dashpots = dashpots;
    const FrequencyResponse r = frequency_response(an, omega, ro);
    REQUIRE(r.base_loads);
    for (int k = 0; k < omega.size(); ++k) {
      INFO("omega = " << omega(k) << ", dashpots " << dashpots);
      CHECK(std::abs(r.base_shear(k) - r.base_shear_equilibrium(k)) < 1e-6 * std::abs(r.base_shear(k)));
      CHECK(std::abs(r.overturning_moment(k) - r.overturning_moment_equilibrium(k)) <
            1e-6 * std::abs(r.overturning_moment(k)));
    }
  }
}

TEST_CASE("rao: bad input", "[waves][response][cli]") {
  // a copy of the model in the build tree (check_bad_input writes FILE.out/.err beside it)
  const auto dir = cli_run::work_dir("rao_bad_input");
  const auto model = dir / "draugen.toml";
  cli_run::fs::copy_file(cli_run::fs::path(MONOTOWER_SOURCE_DIR) / "models/draugen.toml", model,
                         cli_run::fs::copy_options::overwrite_existing);
  cli_run::check_bad_input("rao", model, {"--external", "strip", "trefftz"},
                           {"--external", "strip", "-o", (dir / "x.h5").string()});
  cli_run::check_bad_input("rao", model, {"--omega-from", "0 < omega-from < omega-to"},
                           {"--omega-from", "2", "--omega-to", "1", "-o", (dir / "x.h5").string()});
  cli_run::check_bad_input("rao", model, {"-o", ".h5 or .csv"}, {"-o", (dir / "x.txt").string()});
}
