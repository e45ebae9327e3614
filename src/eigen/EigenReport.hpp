#pragma once
// Eigen stage: everything `eigen` reports for one model, computed once here (structural modes (57),
// sloshing periods (63), coupled modes (58), the heave periods of (40), masses, soil springs) so that the
// output stage only formats and writes it (issue 9, item 4).
#include <string>
#include <vector>

#include "eigen/DiscretisationError.hpp"
#include "eigen/EigenAnalysis.hpp"

namespace monotower {

struct EigenReport {
  std::string name, hydro_external, hydro_internal;
  std::string direction;  // tower.direction of an imported tower ("fore-aft" | "side-side" | "")
  std::vector<Mode> structural, coupled;
  std::vector<double> sloshing_periods;
  /// Wall elevation zeta(r0) = sum_n kappa_n beta_n of each coupled mode as scaled (max |W| = 1 m), m: how a
  /// sloshing mode is described (by its free surface, not by a structure scaled to 1 m).
  std::vector<double> coupled_wall_elevation;
  double heave_dry_period = 0, heave_period = 0, heave_added_mass_ratio = 0;
  double beam_mass = 0, liquid_mass = 0, top_mass = 0, top_inertia = 0;
  SoilSprings soil;
  int basis_size = 0;
  std::string basis_note;  // which basis "auto" chose and why, and the breakpoints merged into steps
  bool dry = false;        // neither sea water nor contained liquid: the periods are a beam's alone
  PeriodErrors errors;     // estimated relative discretisation errors (DiscretisationError.hpp)
};

/// The report of the analysis' first `modes` structural and coupled modes; with `richer` (an analysis of
/// richer_discretisation(analysis.model())) every period carries its estimated discretisation error.
EigenReport make_eigen_report(const EigenAnalysis& analysis, int modes,
                              const EigenAnalysis* richer = nullptr);

/// One line per period whose estimated error exceeds max_error: the model, the mode, the estimate and what
/// to change in the model file (empty when none does or nothing was estimated).
std::vector<std::string> discretisation_warnings(const EigenReport& report, const Model& model,
                                                 double max_error);

}  // namespace monotower
