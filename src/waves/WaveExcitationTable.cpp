// The X(omega) table of a wave run from the chosen producer; see WaveExcitationTable.hpp.
#include "waves/WaveExcitationTable.hpp"

#include "geometry/TowerGeometry.hpp"
#include "hydro/HydroDatabase.hpp"
#include "hydro/StripExcitation.hpp"

namespace monotower::waves {

ExcitationCoefficients wave_excitation_table(const WavePlan& plan, const TowerGeometry& geometry,
                                             const BeamBasis& basis, const HydroDatabase& hydro,
                                             const std::string& source) {
  const Eigen::VectorXd grid = excitation_table_grid(plan);
  if (plan.settings.excitation == WaveExcitationKind::Trefftz)
    return hydro.excitation(grid, false, source, "waves.excitation");
  return strip_excitation(geometry, basis, grid);
}

}  // namespace monotower::waves
