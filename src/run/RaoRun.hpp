#pragma once
// Run stage: the rao pipeline (cli/RaoCommand.cpp writes its files): the transfer functions per metre of
// wave amplitude (response/FrequencyResponse.hpp), the global-equilibrium check of the base loads and, in a
// sea state, every channel's response spectrum and short-term statistics (response/ResponseStatistics.hpp).
#include <memory>
#include <string>
#include <vector>

#include "eigen/EigenAnalysis.hpp"
#include "response/FrequencyResponse.hpp"
#include "response/ResponseStatistics.hpp"
#include "scenario/WaveSettings.hpp"

namespace monotower {

/// One response channel: its transfer function and, in a sea state, its statistics. The name is the channel's
/// one name in the CSV columns, the sea-state table and HDF5 (/rao/<name>, /loads/<name>, /sea_state/<name>).
struct SeaStateChannel {
  std::string name, units;  // units of the response (its spectrum: units^2 s/rad)
  Eigen::VectorXcd H;
  ResponseStatistics stats;
};

/// The channels of the CSV table (base loads always, NaN-free zeros on rigid soil, as the columns were) or,
/// `with_base = r.base_loads`, of the sea-state statistics.
std::vector<SeaStateChannel> response_channels(const FrequencyResponse& r, const std::vector<double>& heights,
                                               bool with_base);

struct RaoRequest {
  ResponseOptions response;  // --soil-dashpots, --height
  bool sea = false;          // a sea state given (sea_state)
  WaveSettings sea_state;    // scenario/SeaStateSpec.hpp
  double duration = 10800;   // s, for the most probable maximum (default 3 h)
};

/// What one rao run computed, in memory.
struct RaoRun {
  std::unique_ptr<EigenAnalysis> analysis;
  FrequencyResponse response;
  double equilibrium = 0;  // max relative difference of the soil-reaction base loads from global equilibrium
  // With a sea state: S(omega) on the grid, its share of the wave variance m0 there, the channels' statistics.
  Eigen::VectorXd S;
  double captured = 0, wave_m0 = 0;
  std::string sea_text;  // "JONSWAP Hs = ..."
  std::vector<SeaStateChannel> channels;
};

/// InputError (naming model.source_file) for a model without sea water, an `external` other than trefftz,
/// dashpots on rigid soil, a sea state on fewer than 2 frequencies or a duration <= 0: before the
/// database is opened.
void check_rao_request(const Model& model, const AnalysisOptions& analysis, Eigen::Index frequencies,
                       const RaoRequest& request);

/// The rao pipeline on a loaded model (check_rao_request first). hydro: the model's database (nullptr:
/// computed for this run).
std::unique_ptr<RaoRun> rao_run(const Model& model, const AnalysisOptions& analysis,
                                std::shared_ptr<const HydroDatabase> hydro, const Eigen::VectorXd& omega,
                                const RaoRequest& request);

}  // namespace monotower
