#pragma once
// Heave (vertical) hydrodynamics for the eigen and time-domain stages: A33(omega), B33(omega) of (35)-(41),
// and the heave period T_c0 as the root of (40). Dispatches on the external level (strip: no heave
// added mass, as the paper's strip model of [1]).
#include <cmath>

namespace monotower {

class EigenAnalysis;

struct HeaveCoefficients {
  double added_mass = 0;  // A33, kg
  double damping = 0;     // B33, kg/s
};

HeaveCoefficients heave_coefficients(const EigenAnalysis& analysis, double omega);

struct HeavePeriod {
  double period = std::nan("");            // T_c0, s
  double added_mass_ratio = std::nan("");  // A33 / (M_p + M_b + M_l) at T_c0
};
HeavePeriod heave_period(const EigenAnalysis& analysis);

}  // namespace monotower
