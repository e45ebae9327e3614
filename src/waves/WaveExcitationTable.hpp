#pragma once
// Wave-kinematics stage: the table X(omega) a time-domain wave run uses, from the producer chosen by
// waves.excitation (WaveExcitationKind), on the table grid of the plan's components
// (excitation_table_grid). The one place that picks a producer:
//   strip:   hydro/StripExcitation (MacCamy-Fuchs per strip, Froude-Krylov heave)
//   trefftz: the model's HydroDatabase, which holds the Haskind X of the matched radiation solves (the X of
//            `rao`), read from its interpolation panels (HydroDatabase.hpp: the same panels as the
//            retardation kernel's B(omega), shared through the cache; a table of up to 512 frequencies
//            costs the panels' node solves, not one solve per frequency). InputError when the database
//            has no X (external level "strip").
#include <string>

#include "hydro/WaveExcitation.hpp"
#include "waves/WaveHistory.hpp"

namespace monotower {

class TowerGeometry;
class BeamBasis;
class HydroDatabase;

namespace waves {

/// `source`: the scenario file (named by an InputError).
ExcitationCoefficients wave_excitation_table(const WavePlan& plan, const TowerGeometry& geometry,
                                             const BeamBasis& basis, const HydroDatabase& hydro,
                                             const std::string& source);

}  // namespace waves
}  // namespace monotower
