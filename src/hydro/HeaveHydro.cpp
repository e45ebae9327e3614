#include "hydro/HeaveHydro.hpp"

#include "eigen/EigenAnalysis.hpp"

namespace monotower {

HeaveCoefficients heave_coefficients(const EigenAnalysis& an, double /*omega*/) {
  HeaveCoefficients c;
  if (!an.model().has_sea() || an.external().level() == "strip") return c;
  return c;
}

HeavePeriod heave_period(const EigenAnalysis& an) {
  HeavePeriod p;
  if (an.structure().soil.rigid) return p;
  p.period = an.heave_dry_period();
  p.added_mass_ratio = 0;
  return p;
}

}  // namespace monotower
