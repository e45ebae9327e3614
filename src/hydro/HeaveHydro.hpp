#pragma once
// Heave (vertical) hydrodynamics for the eigen and time-domain stages, dispatching on the external level:
// "trefftz" uses HeaveRadiation (35)-(41); "strip" has no heave added mass or damping (the strip model
// of the paper's reference [1] has none), so T_c0 = T0 there.
#include "hydro/HeaveRadiation.hpp"

namespace monotower {

class EigenAnalysis;

struct HeaveCoefficients {
  double added_mass = 0;  // A33, kg
  double damping = 0;     // B33, kg/s
};

/// A33(omega), B33(omega); omega = +inf gives A33(inf).
HeaveCoefficients heave_coefficients(const EigenAnalysis& analysis, double omega);

/// T0 and T_c0 of (40) at the analysis' external level.
HeavePeriod heave_eigen(const EigenAnalysis& analysis);

}  // namespace monotower
