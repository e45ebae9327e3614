#pragma once
// Run stage: the simulate pipeline (waves, eigen-analysis, time-domain model, integration, records, base
// and section loads, the output file). The command line (cli/SimulateCommand.cpp) and the campaign
// samples call it; the Python module too.
#include <memory>

#include "eigen/EigenAnalysis.hpp"
#include "scenario/Scenario.hpp"

namespace monotower {

/// The simulate pipeline on a loaded scenario (run/SimulateScenario.cpp; campaigns of scenarios use it): eigen,
/// time-domain model, integration, the output file sc.output_file (and its CSV). `report`: progress line
/// and summary. Throws NumericalError when the integration stops early (the file holds what was computed).
/// analysis: the hydro levels (and whether the sigma^2 iterations read the database's panels);
/// hydro: the model's frequency-domain database (nullptr: computed for this run, not persisted);
/// richer_hydro: the database of richer_discretisation(model): the file then holds the estimated errors of
/// its coupled periods, /eigen/coupled_period_errors (nullptr: not estimated).
void simulate_scenario(const Scenario& scenario, const AnalysisOptions& analysis,
                       std::shared_ptr<const HydroDatabase> hydro, bool csv_too, bool report,
                       std::shared_ptr<const HydroDatabase> richer_hydro = nullptr);

}  // namespace monotower
