#pragma once
// Output stage for a time-domain run: one HDF5 file (written atomically, every dataset with `units`),
// and optionally the time histories as CSV with a header row.
#include <functional>
#include <string>

#include "eigen/EigenAnalysis.hpp"
#include "eigen/HeaveEigen.hpp"
#include "scenario/Scenario.hpp"
#include "statespace/TimeDomainModel.hpp"
#include "timedomain/GlobalError.hpp"
#include "timedomain/LinearIntegrator.hpp"

namespace monotower {

class Hdf5File;

struct SimulationRecord {
  std::vector<double> time, tip, tip_rotation, tip_acceleration, base, base_rotation, wall, heave;
  std::vector<double> kinetic, potential, radiated;
  Eigen::MatrixXd modal_structural, modal_sloshing;  // samples x retained modes, samples x Q_s
};

/// The record one sample at a time (the integrator's callback), so that a run need not keep its samples
/// (a 3-h, 20-Hz run's samples were a quarter of its memory); the modal rows are sized for
/// expected_samples and trimmed (or grown) to what was added.
class SampleRecorder {
 public:
  SampleRecorder(const TimeDomainModel& td, std::size_t expected_samples);
  void add(const Sample& s);
  SimulationRecord finish();

 private:
  const TimeDomainModel& td_;
  SimulationRecord r_;
  Eigen::VectorXd work_;  // one buffer for the products (no allocation per sample)
  double radiated_ = 0, prev_power_ = 0, prev_t_ = 0;
  Eigen::Index count_ = 0;
};

void write_simulation(const std::string& path, const Scenario& scenario, const EigenAnalysis& analysis,
                      const TimeDomainModel& td, const IntegrationResult& result, const SimulationRecord& rec,
                      const std::vector<Mode>& coupled, const HeavePeriod& heave,
                      const std::string& integrator_name, const IntegratorSettings& settings,
                      const GlobalError& global_error, const std::function<void(Hdf5File&)>& extra = {});

void write_simulation_csv(const std::string& path, const SimulationRecord& rec);

class Hdf5Reader;
/// InputError naming `path` unless the file is a simulate output (a /time axis and /tip/displacement): a
/// file of eigen, rao, hydro, sweep or campaign is named as such ("not a simulate file") for `command`.
void require_simulate_output(const Hdf5Reader& file, const std::string& path, const std::string& command);

}  // namespace monotower
