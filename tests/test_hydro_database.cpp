// HydroDatabase (hydro/HydroDatabase, issue 10) against fresh solves of its producer (HydroProblem):
// - interpolated(omega): A, B, A33, B33 at frequencies between the panel nodes, on the monopile and on
//   Draugen, within the stated tolerances (HydroDatabase.hpp: 1e-9 of max|A|_F on A; 1e-7 of the damping
//   scale on B), with a factor 10 of margin since the Chebyshev tail only estimates the error;
// - sample(omega): the exact coefficients, equal to a fresh solve bit for bit, and read back unchanged;
// - the heave period T_c0 of (40) through the database equals the direct iteration on fresh
//   HeaveRadiation solves (heave_period(geometry, options)) to 1e-12 relative (exact samples);
// - the content key changes with a hydro input (sea depth) and not with the soil's G_s or the top body.
#include <catch2/catch.hpp>
#include <cmath>

#include "eigen/EigenAnalysis.hpp"
#include "eigen/HeaveEigen.hpp"
#include "hydro/HydroInputs.hpp"
#include "hydro/HydroProblem.hpp"
#include "model/ModelFile.hpp"

using namespace monotower;

namespace {
const HydroLevel kT = HydroLevel::Trefftz;

Model model(const std::string& name, const std::vector<Override>& o = {}) {
  return load_model(std::string(MONOTOWER_SOURCE_DIR) + "/models/" + name + ".toml", o);
}
}  // namespace

TEST_CASE("hydro database: interpolation reproduces fresh solves", "[hydro-database]") {
  for (const char* name : {"monopile", "draugen"}) {
    const Model m = model(name);
    const HydroProblem p(m, kT, kT);
    auto db = make_hydro_database(m, kT, kT);
    double worst_a = 0, worst_b = 0, worst_a33 = 0, worst_b33 = 0;
    // Between the nodes, over the octaves an eigen-analysis and a kernel use (0.1 .. 60 rad/s).
    for (double w : {0.1234, 0.37, 1.234, 2.9, 5.55, 7.77, 13.1, 33.3, 59.0}) {
      const HydroSample s = db->interpolated(w), f = p.solve(w);
      worst_a = std::max(worst_a, (s.A - f.A).norm() / f.A.norm());
      // B relative to the damping scale of HydroDatabase.hpp (|B|, floored at 1e-3 omega |A|).
      worst_b = std::max(worst_b, (s.B - f.B).norm() / std::max(f.B.norm(), 1e-3 * w * f.A.norm()));
      if (p.limits().heave) {
        worst_a33 = std::max(worst_a33, std::abs(s.a33 - f.a33) / std::abs(f.a33));
        worst_b33 = std::max(worst_b33,
                             std::abs(s.b33 - f.b33) / std::max(std::abs(f.b33), 1e-3 * w * std::abs(f.a33)));
      }
    }
    INFO(name << ": worst relative error on A " << worst_a << ", B " << worst_b << ", A33 " << worst_a33
              << ", B33 " << worst_b33 << "; " << db->fresh_solves() << " fresh solves, "
              << db->panels().size() << " panels");
    CHECK(worst_a < 1e-8);
    CHECK(worst_b < 1e-6);
    CHECK(worst_a33 < 1e-8);
    CHECK(worst_b33 < 1e-6);
  }
}

TEST_CASE("hydro database: exact samples are the fresh solves, bit for bit", "[hydro-database]") {
  const Model m = model("monopile");
  const HydroProblem p(m, kT, kT);
  auto db = make_hydro_database(m, kT, kT);
  const double w = 1.7;
  const HydroSample f = p.solve(w);
  const HydroSample h = db->horizontal(w);
  CHECK(h.A == f.A);
  CHECK(h.B == f.B);
  const long n = db->fresh_solves();
  const HydroSample again = db->sample(w);  // horizontal kept, heave solved now
  CHECK(again.A == f.A);
  CHECK(again.a33 == f.a33);
  CHECK(again.b33 == f.b33);
  CHECK(db->fresh_solves() == n + 1);
  db->sample(w);
  CHECK(db->fresh_solves() == n + 1);  // read back, no solve
}

TEST_CASE("hydro database: heave period equals the direct iteration", "[hydro-database]") {
  const Model m = model("monopile");
  AnalysisOptions o;
  o.external = o.internal = kT;
  const EigenAnalysis an(m, o);
  const HeavePeriod via_db = heave_eigen(an);
  const HeavePeriod direct = heave_period(an.geometry(), HeaveOptions::from_model(m));
  REQUIRE(direct.available);
  REQUIRE(via_db.available);
  CHECK(std::abs(via_db.period - direct.period) <= 1e-12 * direct.period);
  // Interpolated (as a sweep reads it): within the 1e-8 of issue 10.
  o.interpolated_hydro = true;
  const EigenAnalysis ai(m, o);
  CHECK(std::abs(heave_eigen(ai).period - direct.period) <= 1e-8 * direct.period);
}

TEST_CASE("hydro database: content key follows the hydro inputs only", "[hydro-database]") {
  auto key = [](const Model& m) { return hydro_content_key(hydro_inputs_of(m, kT, kT)); };
  const Model a = model("monopile");
  CHECK(key(a) == key(model("monopile", {{"soil.shear_modulus", "1.5e8"}})));
  CHECK(key(a) == key(model("monopile", {{"top_body.mass", "1.0e5"}})));
  const Model depth = model("monopile", {{"environment.sea_depth", "31"}});
  CHECK(key(a) != key(depth));
  CHECK(first_hydro_difference(hydro_inputs_of(depth, kT, kT), hydro_inputs_of(a, kT, kT))
            .rfind("environment.sea_depth", 0) == 0);
  CHECK(key(a) != hydro_content_key(hydro_inputs_of(a, HydroLevel::Strip, kT)));
}

// Issue 10: results with the database's panels (as sweeps and campaigns read them) equal those with
// exact solves to 1e-8 relative on every period (structural (57) and coupled (58), Draugen).
TEST_CASE("hydro database: interpolated and exact sigma^2 iterations give the same periods",
          "[hydro-database]") {
  const Model m = model("draugen");
  AnalysisOptions o;
  o.external = o.internal = kT;
  const EigenAnalysis exact(m, o);
  o.interpolated_hydro = true;
  const EigenAnalysis interp(m, o);
  double worst = 0;
  for (int k = 0; k < 2; ++k) {
    const auto a = k == 0 ? exact.structural_modes(8) : exact.coupled_modes(8);
    const auto b = k == 0 ? interp.structural_modes(8) : interp.coupled_modes(8);
    REQUIRE(a.size() == b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
      worst = std::max(worst, std::abs(a[i].period / b[i].period - 1));
  }
  INFO("worst relative period difference " << worst);
  CHECK(worst < 1e-8);
}
