#pragma once
// Run stage: the eigen pipeline (cli/EigenCommand.cpp prints and writes it): the analysis of one model and
// its report (eigen/EigenReport.hpp), with the estimated discretisation errors from a richer
// discretisation (eigen/DiscretisationError.hpp) when its database is given.
#include <memory>

#include "eigen/EigenAnalysis.hpp"
#include "eigen/EigenReport.hpp"

namespace monotower {

struct EigenRun {
  std::unique_ptr<EigenAnalysis> analysis;
  std::unique_ptr<EigenAnalysis> richer;  // of richer_discretisation(model); nullptr: no estimates
  EigenReport report;
};

/// The first `modes` structural and coupled modes of `model` and everything `eigen` reports.
/// hydro: the model's database (nullptr: computed for this run); richer_hydro: the database of
/// richer_discretisation(model) (nullptr: computed); estimate_errors false skips the richer analysis
/// (about half the cost).
std::unique_ptr<EigenRun> eigen_run(const Model& model, const AnalysisOptions& analysis, int modes,
                                    std::shared_ptr<const HydroDatabase> hydro,
                                    std::shared_ptr<const HydroDatabase> richer_hydro, bool estimate_errors);

}  // namespace monotower
