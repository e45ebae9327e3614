#pragma once
// Eigen stage, heave: the heave eigenproblem (40) of Faltinsen & Timokha (2016),
//   sigma0^2 = k_v / M,  sigma_c0^2 = k_v / (M + A33(sigma_c0)),  M = M_p + M_b + M_l,
// with k_v = k3 -+ pi rho_w g (r2^2 - r3^2) (errata 12), and the dispatch of the heave coefficients on the
// analysis' external level: "trefftz" uses HeaveRadiation (33)-(41); "strip" has no heave added mass or
// damping (the strip model of the paper's reference [1] has none), so T_c0 = T0 there.
#include <cmath>
#include <functional>
#include <string>
#include <utility>

#include "hydro/HeaveRadiation.hpp"

namespace monotower {

class EigenAnalysis;

/// The heave eigen-analysis of (40).
struct HeavePeriod {
  bool available = false;            // false on rigid soil (no heave period) or a non-positive stiffness
  std::string note;                  // why not, or what was decided (the hydrostatic sign)
  double soil_stiffness = 0;         // k3, N/m
  double hydrostatic_stiffness = 0;  // -+ pi rho_w g (r2^2 - r3^2), N/m (added to k3)
  double mass = 0;                   // M_p + M_b + M_l, kg
  double dry_period = NAN;           // T0 = 2 pi / sigma0, s
  double period = NAN;               // T_c0, s (root of (40))
  double added_mass = NAN;           // A33 at T_c0, kg
  double added_mass_ratio = NAN;     // A33 / (M_p + M_b + M_l)
  double damping = NAN;              // B33 at T_c0, kg/s
  int iterations = 0;
};

/// T0 and T_c0: iterates sigma^2 <- k_v / (M + A33(sigma)) from sigma0 until the period changes by less
/// than 1e-10 relative (NumericalError after 200 iterations). No sea: A33 = 0 and T_c0 = T0.
HeavePeriod heave_period(const TowerGeometry& geometry, const HeaveOptions& options);
/// The same root of (40) with A33(omega), B33(omega) from `coefficients` (e.g. the HydroDatabase).
HeavePeriod heave_period(const TowerGeometry& geometry,
                         const std::function<std::pair<double, double>(double)>& coefficients);

struct HeaveCoefficients {
  double added_mass = 0;  // A33, kg
  double damping = 0;     // B33, kg/s
};

/// A33(omega), B33(omega) at the analysis' external level as the retardation kernel reads them
/// (EigenAnalysis::kernel_at: the database's panels unless AnalysisOptions::exact_kernel);
/// omega = +inf gives A33(inf).
HeaveCoefficients heave_coefficients(const EigenAnalysis& analysis, double omega);

/// T0 and T_c0 of (40) at the analysis' external level (A33 from its hydrodynamic database).
HeavePeriod heave_eigen(const EigenAnalysis& analysis);

}  // namespace monotower
