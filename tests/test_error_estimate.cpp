// Issue 18, item 2: the estimated discretisation error of every period (eigen/DiscretisationError) against
// the true error, measured against closed forms (tests/reference/SteppedBeam) or a converged run of the
// same model, on under-resolved models (within a factor 10 of the true error) and on converged ones
// (below 1e-6).
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "eigen/EigenReport.hpp"
#include "model/ModelFile.hpp"
#include "reference/SteppedBeam.hpp"

using namespace monotower;

namespace {
constexpr double kPi = 3.14159265358979323846;

struct Estimated {
  std::vector<double> periods, errors;          // structural (57)
  std::vector<double> coupled, coupled_errors;  // (58)
  double heave = NAN, heave_error = NAN;
};

Estimated estimate(const Model& m, int modes) {
  AnalysisOptions o;
  o.external = HydroLevel::Trefftz;
  o.internal = HydroLevel::Trefftz;
  o.modes = modes;
  EigenAnalysis an(m, o);
  EigenAnalysis rich(richer_discretisation(m), o);
  const EigenReport r = make_eigen_report(an, modes, &rich);
  Estimated e;
  for (const auto& md : r.structural) e.periods.push_back(md.period);
  for (const auto& md : r.coupled) e.coupled.push_back(md.period);
  e.errors = r.errors.structural;
  e.coupled_errors = r.errors.coupled;
  e.heave = r.heave_period;
  e.heave_error = r.errors.heave;
  return e;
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

std::string rod(const std::string& discretisation) {
  return "name = \"rod\"\n[environment]\ngravity = 0.0\nsea_depth = 0.0\n[tower]\nlength = 100.0\n"
         "caisson_height = 10.0\nshaft_bottom = 5.0\ninner_liquid_level = 5.0\n"
         "profile = [[0.0, 3.0, 2.9], [100.0, 3.0, 2.9]]\n"
         "[[tower.segment]]\nz_from = 0.0\nz_to = 60.0\ndensity = 7850.0\nyoungs_modulus = 2.1e11\n"
         "[[tower.segment]]\nz_from = 60.0\nz_to = 100.0\ndensity = 3000.0\nyoungs_modulus = 0.7e11\n"
         "[soil]\nrigid = true\n[top_body]\nmass = 0.0\n" +
         discretisation;
}

std::vector<double> rod_exact(int count) {
  const double re = 3.0, ri = 2.9;
  const double area = kPi * (re * re - ri * ri), I = kPi / 4 * (re * re * re * re - ri * ri * ri * ri);
  std::vector<reference::BeamSegment> segs = {{60.0, 2.1e11 * I, 7850.0 * area, 0, 0},
                                              {40.0, 0.7e11 * I, 3000.0 * area, 0, 0}};
  std::vector<double> t;
  for (double w : reference::stepped_beam_frequencies(segs, count, 400.0)) t.push_back(2 * kPi / w);
  return t;
}

std::string cantilever(const std::string& discretisation, double& tip) {
  const double re = 3.0, ri = 2.9, area = kPi * (re * re - ri * ri);
  tip = 0.5 * 7850.0 * area * 100.0;
  std::ostringstream s;
  s.precision(17);
  s << "name = \"cantilever\"\n[environment]\ngravity = 0.0\nsea_depth = 0.0\n[tower]\nlength = 100.0\n"
       "caisson_height = 10.0\nshaft_bottom = 5.0\ninner_liquid_level = 5.0\n"
       "profile = [[0.0, 3.0, 2.9], [100.0, 3.0, 2.9]]\n"
       "[[tower.segment]]\nz_from = 0.0\nz_to = 100.0\ndensity = 7850.0\nyoungs_modulus = 2.1e11\n"
       "[soil]\nrigid = true\n[top_body]\nmass = "
    << tip << "\n"
    << discretisation;
  return s.str();
}
}  // namespace

TEST_CASE("error estimate: a stepped rod with the paper's sets (1/n) and with the default elements",
          "[error]") {
  const auto exact = rod_exact(4);
  const Estimated paper =
      estimate(load_model_text(rod("[discretisation]\nbasis = \"paper\"\n"), "rod.toml"), 4);
  for (int k = 0; k < 4; ++k)
    check_estimate("paper T" + std::to_string(k + 1), paper.periods[k], paper.errors[k], exact[k], 1e-9);
  const Estimated elements = estimate(load_model_text(rod(""), "rod.toml"), 4);
  for (int k = 0; k < 4; ++k)
    check_estimate("elements T" + std::to_string(k + 1), elements.periods[k], elements.errors[k], exact[k],
                   1e-9);
}

TEST_CASE("error estimate: a cantilever with a tip mass on one element of degree 7", "[error]") {
  double tip = 0;
  const std::string one = cantilever(
      "[discretisation]\nbasis = \"elements\"\nelement_max_length = 100.0\nelement_degree = 7\n", tip);
  const Estimated e = estimate(load_model_text(one, "cantilever.toml"), 5);
  const double re = 3.0, ri = 2.9;
  const double area = kPi * (re * re - ri * ri), I = kPi / 4 * (re * re * re * re - ri * ri * ri * ri);
  std::vector<reference::BeamSegment> segs = {{100.0, 2.1e11 * I, 7850.0 * area, tip, 0}};
  std::vector<double> exact;
  for (double w : reference::stepped_beam_frequencies(segs, 5, 400.0)) exact.push_back(2 * kPi / w);
  for (int k = 0; k < 5; ++k)
    check_estimate("T" + std::to_string(k + 1), e.periods[k], e.errors[k], exact[k], 1e-9);
}
