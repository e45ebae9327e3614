#pragma once
// Campaign stage, one sample: the drawn inputs -> `--set` overrides -> the model (or scenario) -> the
// eigen-analysis (and, for scenario campaigns, simulate and verify) -> the kept output columns.
// Any error of a sample (an override that makes the model invalid, a solver that fails) is caught and
// becomes the sample's one-line reason: a failed sample never stops the campaign.
#include <cstdint>
#include <string>
#include <vector>

#include "campaign/CampaignFile.hpp"
#include "model/ModelFile.hpp"
#include "output/HydroCache.hpp"

namespace monotower::campaign {

struct SampleResult {
  bool ok = false;
  std::vector<double> outputs;  // one per output column (NaN when failed)
  std::string reason;           // failed: the one-line error
};

/// The `--set` overrides of one input vector: every key of parameter k gets x_k ("%.17g": exact).
std::vector<Override> sample_overrides(const Campaign& campaign, const std::vector<double>& inputs);

/// Runs sample `index`; never throws for an error of the sample itself. Scenario campaigns write the
/// sample's simulate output (run/SimulateScenario.hpp) to a temporary file under `work_dir` (removed
/// afterwards). hydro: the shared databases (nullptr: the sample computes its own).
SampleResult run_sample(const Campaign& campaign, std::int64_t index, const std::vector<double>& inputs,
                        const std::string& work_dir, HydroDatabases* hydro = nullptr);

/// Loads the target with the central inputs (Sampler::central) so that an unknown key or a value the
/// model refuses is bad input (InputError naming the campaign file) before any heavy work.
void check_central_sample(const Campaign& campaign, const std::vector<double>& central);

}  // namespace monotower::campaign
