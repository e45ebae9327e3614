#include "run/RaoRun.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "core/Errors.hpp"
#include "waves/WaveSpectrum.hpp"

namespace monotower {

std::vector<SeaStateChannel> response_channels(const FrequencyResponse& r, const std::vector<double>& heights,
                                               bool with_base) {
  std::vector<SeaStateChannel> c = {{"tip", "m", r.tip, {}},
                                    {"tip_acceleration", "m/s^2", r.tip_acceleration, {}},
                                    {"wall_elevation", "m", r.wall_elevation, {}},
                                    {"heave", "m", r.heave, {}}};
  if (with_base) {
    c.push_back({"base_shear", "N", r.base_shear, {}});
    c.push_back({"overturning_moment", "N m", r.overturning_moment, {}});
  }
  for (std::size_t h = 0; h < heights.size(); ++h)
    c.push_back({fmt::format("bending_moment_z{:g}", heights[h]),
                 "N m",
                 r.bending_moment.col(static_cast<int>(h)),
                 {}});
  for (std::size_t h = 0; h < heights.size(); ++h) {  // dry and wet heights alike
    c.push_back(
        {fmt::format("section_shear_z{:g}", heights[h]), "N", r.section_shear.col(static_cast<int>(h)), {}});
    c.push_back({fmt::format("section_moment_z{:g}", heights[h]),
                 "N m",
                 r.section_moment.col(static_cast<int>(h)),
                 {}});
  }
  return c;
}

void check_rao_request(const Model& model, const AnalysisOptions& opt, Eigen::Index frequencies,
                       const RaoRequest& q) {
  const std::string& file = model.source_file;
  if (q.sea && frequencies < 2)
    throw InputError(file, "--count", std::to_string(frequencies),
                     "--sea-state needs at least 2 frequencies");
  if (!(q.duration > 0) || !std::isfinite(q.duration))
    throw InputError(file, "--duration", fmt::format("{}", q.duration), "must be > 0 (s)");
  if (opt.external != HydroLevel::Trefftz)
    throw InputError(file, "--external", name_of(opt.external, kHydroLevelNames),
                     "rao needs \"trefftz\" (radiation damping and wave excitation)");
  if (!model.has_sea()) throw InputError(file, "environment.sea_depth", "0", "rao needs sea water");
  if (q.response.soil_dashpots && model.soil.rigid)
    throw InputError(file, "--soil-dashpots with soil.rigid", "true", "dashpots need an elastic soil");
}

std::unique_ptr<RaoRun> rao_run(const Model& model, const AnalysisOptions& opt,
                                std::shared_ptr<const HydroDatabase> hydro, const Eigen::VectorXd& omega,
                                const RaoRequest& q) {
  check_rao_request(model, opt, omega.size(), q);
  auto run = std::make_unique<RaoRun>();
  run->analysis = std::make_unique<EigenAnalysis>(model, opt, std::move(hydro));
  run->response = frequency_response(*run->analysis, omega, q.response);
  const FrequencyResponse& r = run->response;
  for (Eigen::Index k = 0; r.base_loads && k < omega.size(); ++k) {  // the global-equilibrium check
    run->equilibrium = std::max(run->equilibrium, std::abs(r.base_shear(k) - r.base_shear_equilibrium(k)) /
                                                      std::max(std::abs(r.base_shear(k)), 1e-300));
    run->equilibrium =
        std::max(run->equilibrium, std::abs(r.overturning_moment(k) - r.overturning_moment_equilibrium(k)) /
                                       std::max(std::abs(r.overturning_moment(k)), 1e-300));
  }
  if (!q.sea) return run;
  // Sea state: S(omega) on the rao grid, every channel's response spectrum and statistics.
  const WaveSettings& sea = q.sea_state;
  const waves::WaveSpectrum spectrum(sea);
  run->S.resize(omega.size());
  for (Eigen::Index k = 0; k < omega.size(); ++k) run->S(k) = spectrum.density(omega(k));
  run->wave_m0 = spectrum.moment(0);
  run->captured = spectral_moment(omega, run->S, 0) / run->wave_m0;
  run->channels = response_channels(r, q.response.heights, r.base_loads);
  for (auto& c : run->channels) c.stats = response_statistics(omega, c.H, run->S, q.duration);
  run->sea_text =
      sea.spectrum == WaveSpectrumKind::Jonswap
          ? fmt::format("JONSWAP Hs = {:g} m, Tp = {:g} s, gamma = {:.4g}", sea.hs, sea.tp, spectrum.gamma())
          : fmt::format("Pierson-Moskowitz Hs = {:g} m, Tp = {:g} s", sea.hs, sea.tp);
  return run;
}

}  // namespace monotower
