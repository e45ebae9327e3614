#pragma once
// Wave-kinematics stage: the table X(omega) a time-domain wave run uses, from the producer chosen by
// waves.excitation (WaveExcitationKind), on the table grid of the plan's components
// (excitation_table_grid). The one place that calls a producer, so that a hydrodynamic-database lookup
// (issue 10) can replace the call without touching the run.
//   strip:   hydro/StripExcitation (MacCamy-Fuchs per strip, Froude-Krylov heave)
//   trefftz: hydro/TrefftzExcitation, Haskind relation from the matched radiation solve (the X of `rao`)
#include "hydro/WaveExcitation.hpp"
#include "waves/WaveHistory.hpp"

namespace monotower {

class TowerGeometry;
class BeamBasis;

namespace waves {

ExcitationCoefficients wave_excitation_table(const WavePlan& plan, const TowerGeometry& geometry,
                                             const BeamBasis& basis);

}  // namespace waves
}  // namespace monotower
