// Issue 18, item 1: a basis that is right on any tower. The default basis ("auto") on towers whose station
// pairs are 1 mm, 1 um or 0 apart (a step written as two stations, as the IEA-15-240-RWT tower deck does),
// on a step away from h1 and l2, and on a uniform cantilever with a tip mass, against closed forms
// (tests/reference/SteppedBeam: the frequency equation of a stepped clamped-free beam) and an independent
// Hermite FE in long double (tests/reference/HermiteBeam). The references include nothing from src/.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "model/ModelFile.hpp"
#include "reference/HermiteBeam.hpp"
#include "support/CliRun.hpp"
#include "support/ClosedFormBeams.hpp"
#include "support/Iea15Tower.hpp"
#include "support/StructuralPeriods.hpp"

using namespace monotower;
using test_support::structural_periods;
using test_support::worst_relative;
using namespace test_support::iea15;
namespace beams = test_support::beams;

TEST_CASE("IEA-15 tower: station pairs 1 mm, 1 um and 0 apart give the same periods (1e-6)", "[basis]") {
  // Reference 1: the same tower with exact steps (repeated z). Reference 2: the independent Hermite FE of
  // the stepped tower, 800 elements in long double (O(h^4): the first four periods to ~1e-9). Tolerance
  // 1e-6 (issue 18); the physical difference of a 1-mm ramp from a step is ~1e-7 (its mass and
  // stiffness over 1 mm against the tower's). Gravity 9.81 m/s^2 and 0 (BModes computes without it).
  const Table table = iea15_table(kLength);
  for (double g : {9.81, 0.0}) {
    const Table stepped = with_gap(table, 0.0);
    const auto exact = periods(tower_toml(stepped, kLength, g), 4);
    const auto fe = hermite_periods(stepped, kLength, g, 4);
    INFO("gravity " << g << ": T1 " << exact[0] << " s (f1 " << 1 / exact[0] << " Hz), FE " << fe[0]);
    CHECK(worst_relative(exact, fe) < 1e-6);
    for (double gap : {1e-3, 1e-6}) {
      const auto t = periods(tower_toml(with_gap(table, gap), kLength, g), 4);
      INFO("gap " << gap << " m: T1 " << t[0] << " s");
      for (double v : t) CHECK(std::isfinite(v));
      CHECK(worst_relative(t, exact) < 1e-6);
    }
  }
}

TEST_CASE("IEA-15 tower: 1-cm and 10-cm ramps, merged into steps at their middle, against the FE",
          "[basis]") {
  // A ramp narrower than the merge tolerance (1e-3 L = 13 cm) is one element end at its middle; the
  // properties along it are still integrated. Reference: the Hermite FE of the ramped tower (its ramps
  // are elements of their own, in long double). Tolerance 1e-5: the merge costs about
  // (w / L) (jump of E I / E I)^2 / 12 of energy per ramp (TowerGeometry.cpp), 5e-7 for w = 10 cm.
  for (double w : {0.01, 0.1}) {
    const Table ramps = with_gap(iea15_table(kLength), w);
    const auto t = periods(tower_toml(ramps, kLength, 9.81), 4);
    const auto fe = hermite_periods(ramps, kLength, 9.81, 4);
    INFO("ramps " << w << " m: T1 " << t[0] << " s, FE " << fe[0] << " s");
    CHECK(worst_relative(t, fe) < 1e-5);
  }
}

TEST_CASE("a rod with a density and modulus step at 60 m of 100 m: the default basis to 1e-6", "[basis]") {
  // Reference: the two-segment frequency equation (SteppedBeam.hpp). Before issue 18 a model file without
  // a basis got the paper's global sets: T1 -1.9e-3, silently.
  const auto exact = beams::rod_exact(5);
  const auto t = periods(beams::rod_toml(""), 5);
  INFO("T1 " << t[0] << " s, exact " << exact[0] << " s");
  CHECK(worst_relative(t, exact) < 1e-6);
  // The paper's sets, asked for, are still what they were (1/n on the step).
  const auto paper = periods(beams::rod_toml("[discretisation]\nbasis = \"paper\"\n"), 5);
  CHECK(worst_relative(paper, exact) > 1e-4);
}

TEST_CASE("uniform cantilever with a tip mass: elements without element_max_length to 1e-6", "[basis]") {
  // Reference: the frequency equation of a uniform clamped-free beam with an end mass (SteppedBeam.hpp with
  // one segment). Before issue 18 one element of degree 7 gave modes 3-5 +1.7e-4, +2.6 %, +6.4 %.
  const auto exact = beams::cantilever_exact(5);
  const auto t = periods(beams::cantilever_toml("[discretisation]\nbasis = \"elements\"\n"), 5);
  for (int k = 0; k < 5; ++k) INFO("T" << k + 1 << " " << t[k] << " s, exact " << exact[k] << " s");
  CHECK(worst_relative(t, exact) < 1e-6);
}

TEST_CASE("eigen: a buckled tower is exit 3 naming the mode, never an inf period", "[basis][cli]") {
  // The 100-m stepped rod (E I = 1.7e12 and 5.7e11 N m^2) under a 1e8-kg top body: M g = 9.8e8 N against
  // the Euler load of a cantilever pi^2 E I / (4 L^2) = 4.2e8 N at the stiffer E I, so sigma^2 < 0 (before
  // issue 18: "inf", exit 0).
  const auto dir = cli_run::work_dir("test_basis_robustness");
  const auto file = dir / "buckled.toml";
  std::ofstream(file) << cli_run::replaced(
      cli_run::replaced(beams::rod_toml(""), "gravity = 0.0", "gravity = 9.81"), "[top_body]\nmass = 0.0",
      "[top_body]\nmass = 1e8");
  const auto r = cli_run::run("eigen", file);
  INFO(r.out << r.err);
  CHECK(r.code == 3);
  CHECK(r.err.find("sigma^2") != std::string::npos);
  CHECK(r.err.find("buckles") != std::string::npos);
  CHECK(r.out.find("inf") == std::string::npos);
}

TEST_CASE("eigen: gravity 0 on the IEA-15 table gives finite periods in Hz, --strict fails a coarse model",
          "[basis][cli]") {
  // The raw table (1-mm pairs) at gravity 0, as BModes runs it: finite periods, f in Hz, the merge named.
  const auto dir = cli_run::work_dir("test_basis_robustness");
  const auto raw = dir / "iea15-raw.toml";
  std::ofstream(raw) << tower_toml(iea15_table(kLength), kLength, 0.0);
  const auto r = cli_run::run("eigen", raw, {"--json"});
  INFO(r.out << r.err);
  REQUIRE(r.code == 0);
  // no non-finite period, error or frequency (the heave entries are null: a clamped base does not heave)
  for (const std::string key :
       {"\"structural_periods\"", "\"structural_period_errors\"", "\"structural_frequencies\""}) {
    const auto at = r.out.find(key);
    REQUIRE(at != std::string::npos);
    const std::string list = r.out.substr(at, r.out.find(']', at) - at);
    CHECK(list.find("null") == std::string::npos);
  }
  CHECK(r.out.find("merged into one element end") != std::string::npos);
  // One cubic element per station interval: the estimate exceeds 1e-3 on the higher modes; --strict is exit 1.
  const auto coarse = dir / "iea15-coarse.toml";
  std::ofstream(coarse) << tower_toml(iea15_table(kLength), kLength, 0.0,
                                      "[discretisation]\nelement_degree = 3\nelement_max_length = 200.0\n");
  const auto loose = cli_run::run("eigen", coarse);
  CHECK(loose.code == 0);
  CHECK(loose.err.find("estimated discretisation error") != std::string::npos);
  CHECK(loose.err.find("element_max_length") != std::string::npos);
  CHECK(cli_run::run("eigen", coarse, {"--strict"}).code == 1);
}
