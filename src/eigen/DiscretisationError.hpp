#pragma once
// Eigen stage: the estimated discretisation error of every reported period (structural (57), coupled (58),
// natural sloshing (63), heave T_c0 of (40)).
//
// Estimator: the same problem discretised more richly in every count that limits a period's accuracy
// (richer_discretisation: the beam basis, the three Trefftz sets, the sloshing modes, the quadrature), and
// e_k = |T_k - T_k^rich| / T_k^rich. The richer spaces contain the base ones (the Legendre sets and the
// hierarchical element bubbles are nested, a Trefftz or sloshing set only gains members), so by the
// Rayleigh-Ritz minimum property the richer period is the closer one, and where the discretisation
// converges faster than linearly (spectrally for smooth towers, p-refinement of elements between
// steps) |T - T^rich| is the leading part of the error of T: e_k then estimates it to within a factor
// 1 / (1 - r), r the error reduction of one enrichment (measured and tested on under-resolved models:
// tests/test_error_estimate.cpp, README "Error estimates").
// Cost: each richer mode is evaluated once, at the base mode's own sigma (its sigma^2 iteration is not
// repeated: the fixed point moves by e_k / (1 - g'), g' the small slope of the added mass in omega), so the
// estimate costs one richer solve per mode where the analysis took three to four.
#include <limits>
#include <string>
#include <vector>

#include "eigen/EigenAnalysis.hpp"
#include "model/Model.hpp"

namespace monotower {

struct PeriodErrors {
  bool present = false;            // false: not estimated
  std::vector<double> structural;  // relative, in the order of the structural periods
  std::vector<double> coupled;     // relative, in the order of the coupled periods
  std::vector<double> sloshing;    // relative, natural sloshing periods
  double heave = std::numeric_limits<double>::quiet_NaN();  // T_c0 (NaN: no heave period)
  std::string richer;                                       // the richer discretisation, one line
};

/// The model with a richer discretisation: basis "paper" n_i + max(2, ceil(n_i / 2)) functions per set,
/// "elements" degree p + 2 on the same element ends; q1, q2, q3 times 1.25; Q_s + max(2, ceil(Q_s / 2))
/// sloshing modes; 8 more Gauss points per piece (each within the model file's limits).
Model richer_discretisation(const Model& model);
/// One line describing what richer_discretisation changed.
std::string richer_description(const Model& base, const Model& richer);

/// The relative errors of the base analysis' modes (structural, coupled as reported), its first
/// `sloshing` natural sloshing periods and its heave period against `richer` (an analysis of
/// richer_discretisation(base.model())).
PeriodErrors estimate_period_errors(const EigenAnalysis& base, const std::vector<Mode>& structural,
                                    const std::vector<Mode>& coupled, double heave_period,
                                    const EigenAnalysis& richer);

}  // namespace monotower
