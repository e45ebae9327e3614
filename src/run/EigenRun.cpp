#include "run/EigenRun.hpp"

#include "eigen/DiscretisationError.hpp"

namespace monotower {

std::unique_ptr<EigenRun> eigen_run(const Model& model, const AnalysisOptions& analysis, int modes,
                                    std::shared_ptr<const HydroDatabase> hydro,
                                    std::shared_ptr<const HydroDatabase> richer_hydro, bool estimate_errors) {
  auto run = std::make_unique<EigenRun>();
  AnalysisOptions opt = analysis;
  opt.modes = modes;
  run->analysis = std::make_unique<EigenAnalysis>(model, opt, std::move(hydro));
  if (estimate_errors)
    run->richer = std::make_unique<EigenAnalysis>(richer_discretisation(model), opt, std::move(richer_hydro));
  run->report = make_eigen_report(*run->analysis, modes, run->richer.get());
  return run;
}

}  // namespace monotower
