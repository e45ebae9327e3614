// The X(omega) table of a wave run from the chosen producer; see WaveExcitationTable.hpp.
#include "waves/WaveExcitationTable.hpp"

#include "geometry/TowerGeometry.hpp"
#include "hydro/StripExcitation.hpp"
#include "hydro/TrefftzExcitation.hpp"

namespace monotower::waves {

ExcitationCoefficients wave_excitation_table(const WavePlan& plan, const TowerGeometry& geometry,
                                             const BeamBasis& basis) {
  const Eigen::VectorXd grid = excitation_table_grid(plan);
  if (plan.settings.excitation == WaveExcitationKind::Trefftz) {
    const Model& m = geometry.model();
    return trefftz_excitation(geometry, basis, TrefftzOptions::from_model(m), HeaveOptions::from_model(m),
                              grid, ExcitationMethod::Haskind);
  }
  return strip_excitation(geometry, basis, grid);
}

}  // namespace monotower::waves
