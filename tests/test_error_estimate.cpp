// Issue 18, item 2: the estimated discretisation error of every period (eigen/DiscretisationError) against
// the true error, measured against closed forms (tests/reference/SteppedBeam), the independent Hermite FE
// (tests/reference/HermiteBeam) or a converged run of the same model: on under-resolved models within a
// factor 10 of the true error, on converged ones below 1e-6. Four under-resolved models: a stepped rod with
// the paper's sets (1/n), a cantilever on one element, the IEA-15 tower on cubic elements, Draugen with a
// coarse paper basis.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "eigen/EigenReport.hpp"
#include "model/ModelFile.hpp"
#include "output/Hdf5File.hpp"
#include "support/CliRun.hpp"
#include "support/ClosedFormBeams.hpp"
#include "support/Iea15Tower.hpp"

using namespace monotower;
namespace beams = test_support::beams;
namespace iea15 = test_support::iea15;

namespace {

EigenReport estimate(const Model& m, int modes) {
  AnalysisOptions o;
  o.external = HydroLevel::Trefftz;
  o.internal = HydroLevel::Trefftz;
  o.modes = modes;
  EigenAnalysis an(m, o);
  EigenAnalysis rich(richer_discretisation(m), o);
  return make_eigen_report(an, modes, &rich);
}

// The estimate against the true error |T - T_true| / T_true: within a factor 10 where the true error is
// above `floor` (the accuracy of the reference), below 1e-6 where it is below.
void check_estimate(const std::string& what, double t, double estimate, double t_true, double floor) {
  const double truth = std::abs(t - t_true) / t_true;
  INFO(what << ": T " << t << " s, true " << t_true << " s, true error " << truth << ", estimate "
            << estimate);
  REQUIRE(std::isfinite(estimate));
  if (truth > floor) {
    CHECK(estimate > truth / 10);
    CHECK(estimate < truth * 10);
  } else {
    CHECK(estimate < 1e-6);
  }
}

void check_structural(const std::string& what, const EigenReport& r, const std::vector<double>& truth,
                      double floor) {
  for (std::size_t k = 0; k < truth.size(); ++k)
    check_estimate(what + " T" + std::to_string(k + 1), r.structural[k].period, r.errors.structural[k],
                   truth[k], floor);
}
}  // namespace

TEST_CASE("error estimate: a stepped rod with the paper's sets and with the default elements", "[error]") {
  // Measured: the paper's sets converge like 1/n on the step, so one enrichment by 1.5 shows a third of the
  // error (estimates 0.31-0.35 of the true error); the elements are exact to 1e-12.
  const auto exact = beams::rod_exact(4);
  check_structural(
      "paper",
      estimate(load_model_text(beams::rod_toml("[discretisation]\nbasis = \"paper\"\n"), "rod.toml"), 4),
      exact, 1e-9);
  check_structural("elements", estimate(load_model_text(beams::rod_toml(""), "rod.toml"), 4), exact, 1e-9);
}

TEST_CASE("error estimate: a cantilever with a tip mass on one element of degree 7", "[error]") {
  // Modes 4 and 5 are 1.2 % and 3.2 % off on one element; p + 2 estimates them to 2 %.
  const std::string one = beams::cantilever_toml(
      "[discretisation]\nbasis = \"elements\"\nelement_max_length = 100.0\nelement_degree = 7\n");
  check_structural("one element", estimate(load_model_text(one, "cantilever.toml"), 5),
                   beams::cantilever_exact(5), 1e-9);
}

TEST_CASE("error estimate: the IEA-15 tower on cubic elements between its stations", "[error]") {
  // Reference: the Hermite FE of the stepped tower (800 elements, long double; ~1e-9).
  const auto table = iea15::with_gap(iea15::iea15_table(iea15::kLength), 0.0);
  const auto fe = iea15::hermite_periods(table, iea15::kLength, 9.81, 4);
  const std::string coarse = iea15::tower_toml(
      table, iea15::kLength, 9.81, "[discretisation]\nelement_degree = 3\nelement_max_length = 200.0\n");
  check_structural("cubic", estimate(load_model_text(coarse, "iea15.toml"), 4), fe, 1e-8);
  const std::string fine = iea15::tower_toml(table, iea15::kLength, 9.81);
  check_structural("default", estimate(load_model_text(fine, "iea15.toml"), 4), fe, 1e-8);
}

TEST_CASE("error estimate: Draugen with a coarse paper basis against a converged one", "[error][draugen]") {
  // True error: against the same model with beam_functions [40, 10, 8] and the richer Trefftz sets
  // (README, "Choosing the basis": [40, 10, 8] is 1.4e-5 from the degree-14 elements on T1..T4, so the
  // floor is 3e-5).
  const std::string path = std::string(MONOTOWER_SOURCE_DIR) + "/models/draugen.toml";
  const std::vector<Override> trefftz = {{"discretisation.internal_trefftz", "120"},
                                         {"discretisation.external_trefftz", "60"},
                                         {"discretisation.heave_trefftz", "45"}};
  auto with = [&](const std::string& beam) {
    auto o = trefftz;
    o.push_back({"discretisation.beam_functions", beam});
    return load_model(path, o);
  };
  const EigenReport coarse = estimate(with("[8, 2, 2]"), 3);
  AnalysisOptions o;
  o.external = o.internal = HydroLevel::Trefftz;
  const EigenAnalysis converged(with("[40, 10, 8]"), o);
  std::vector<double> truth;
  for (const auto& m : converged.structural_modes(3)) truth.push_back(m.period);
  check_structural("[8, 2, 2]", coarse, truth, 3e-5);
  const auto coupled = converged.coupled_modes(2);
  for (int k = 0; k < 2; ++k)
    check_estimate("[8, 2, 2] Tc" + std::to_string(k + 1), coarse.coupled[std::size_t(k)].period,
                   coarse.errors.coupled[std::size_t(k)], coupled[std::size_t(k)].period, 3e-5);
}

TEST_CASE("error estimate: a campaign output structural_period_errors[k] holds the estimate",
          "[error][campaign]") {
  // The stepped rod with the paper's sets as a one-value grid campaign: the error column against the true
  // error of the period column (closed form), the same factor-10 rule as above.
  const auto dir = cli_run::work_dir("test_error_estimate");
  std::ofstream(dir / "rod.toml") << beams::rod_toml("[discretisation]\nbasis = \"paper\"\n");
  std::ofstream(dir / "rod-campaign.toml")
      << "name = \"rod-errors\"\nmodel = \"rod.toml\"\n[sampling]\nmethod = \"grid\"\n"
         "[[parameter]]\nkey = \"tower.segment[1].density\"\nfrom = 3000.0\nto = 3000.0\ncount = 1\n"
         "[outputs]\nkeep = [\"structural_periods[0:2]\", \"structural_period_errors[0:2]\"]\n";
  const auto out = dir / "rod-campaign.h5";
  const auto r = cli_run::run("campaign", dir / "rod-campaign.toml", {"-o", out.string(), "-q"});
  INFO(r.out << r.err);
  REQUIRE(r.code == 0);
  const Eigen::MatrixXd v = Hdf5Reader(out.string()).read_matrix("/outputs/values");
  REQUIRE(v.cols() == 4);
  const auto exact = beams::rod_exact(2);
  for (int k = 0; k < 2; ++k)
    check_estimate("campaign T" + std::to_string(k + 1), v(0, k), v(0, 2 + k), exact[std::size_t(k)], 1e-9);
}
