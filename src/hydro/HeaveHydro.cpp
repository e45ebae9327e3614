#include "hydro/HeaveHydro.hpp"

#include "eigen/EigenAnalysis.hpp"

namespace monotower {

HeaveCoefficients heave_coefficients(const EigenAnalysis& an, double omega) {
  HeaveCoefficients c;
  if (const HeaveRadiation* h = an.heave()) {
    const HeaveRadiationResult r = h->radiation(omega);
    c.added_mass = r.added_mass;
    c.damping = std::isfinite(omega) ? r.damping : 0.0;
  }
  return c;
}

HeavePeriod heave_eigen(const EigenAnalysis& an) {
  if (an.heave()) return heave_period(an.geometry(), HeaveOptions::from_model(an.model()));
  HeavePeriod p;
  if (an.structure().soil.rigid) {
    p.note = "rigid soil: no heave period";
    return p;
  }
  p.available = true;
  p.note = "no heave added mass at the strip level (T_c0 = T0)";
  p.dry_period = p.period = an.heave_dry_period();
  p.added_mass = p.added_mass_ratio = 0;
  return p;
}

}  // namespace monotower
