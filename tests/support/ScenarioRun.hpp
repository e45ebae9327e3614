#pragma once
// A scenario analysed as `simulate` does (Trefftz levels) and built into its time-domain model, and the
// decay rate of a free decay's tip peaks: shared by the time-domain tests.
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "eigen/EigenAnalysis.hpp"
#include "scenario/Scenario.hpp"
#include "statespace/TimeDomainModel.hpp"
#include "timedomain/LinearIntegrator.hpp"

namespace scenario_run {

struct Run {
  monotower::Scenario sc;
  std::unique_ptr<monotower::EigenAnalysis> an;
  monotower::TimeDomainModel td;
};

/// The scenario with --set style overrides, analysed at the Trefftz level (exact_kernel: the kernel from
/// exact solves instead of the hydro database's panels).
inline std::unique_ptr<Run> prepare(const std::string& scenario, const std::vector<std::string>& sets,
                                    bool exact_kernel = false) {
  std::vector<monotower::Override> o;
  for (const auto& s : sets) o.push_back(monotower::parse_override(s));
  auto r = std::make_unique<Run>();
  r->sc = monotower::load_scenario(scenario, o);
  monotower::AnalysisOptions opt;
  opt.external = monotower::HydroLevel::Trefftz;
  opt.internal = monotower::HydroLevel::Trefftz;
  opt.exact_kernel = exact_kernel;
  r->an = std::make_unique<monotower::EigenAnalysis>(r->sc.model, opt);
  r->td = monotower::build_time_domain(*r->an, r->sc);
  return r;
}

inline std::vector<double> tip_of(const monotower::TimeDomainModel& td,
                                  const monotower::IntegrationResult& res) {
  std::vector<double> t;
  for (const auto& s : res.samples) t.push_back(td.tip_displacement.dot(s.q));
  return t;
}

/// ln(first / last positive tip peak) / (their time apart); peaks refined by a parabola through the three
/// samples around each (so the rate is resolved below the sample interval).
inline double tip_decay_rate(const Run& r, const monotower::IntegrationResult& res) {
  const std::vector<double> tip = tip_of(r.td, res);
  std::vector<double> pt, pv;
  for (std::size_t i = 1; i + 1 < tip.size(); ++i)
    if (tip[i] > tip[i - 1] && tip[i] >= tip[i + 1] && tip[i] > 0) {
      const double y0 = tip[i - 1], y1 = tip[i], y2 = tip[i + 1], den = y0 - 2 * y1 + y2;
      const double x = den != 0 ? 0.5 * (y0 - y2) / den : 0.0;
      pt.push_back(res.samples[i].t + x * r.sc.simulation.sample_interval);
      pv.push_back(y1 - 0.25 * (y0 - y2) * x);
    }
  REQUIRE(pt.size() >= 5);
  return std::log(pv.front() / pv.back()) / (pt.back() - pt.front());
}

}  // namespace scenario_run
