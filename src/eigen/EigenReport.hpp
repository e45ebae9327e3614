#pragma once
// Eigen stage: everything `eigen` reports for one model, computed once here (structural modes (57),
// sloshing periods (63), coupled modes (58), the heave periods of (40), masses, soil springs) so that the
// output stage only formats and writes it (issue 9, item 4).
#include <string>
#include <vector>

#include "eigen/EigenAnalysis.hpp"

namespace monotower {

struct EigenReport {
  std::string name, hydro_external, hydro_internal;
  std::vector<Mode> structural, coupled;
  std::vector<double> sloshing_periods;
  /// Wall elevation zeta(r0) = sum_n kappa_n beta_n of each coupled mode as scaled (max |W| = 1 m), m: how a
  /// sloshing mode is described (by its free surface, not by a structure scaled to 1 m).
  std::vector<double> coupled_wall_elevation;
  double heave_dry_period = 0, heave_period = 0, heave_added_mass_ratio = 0;
  double beam_mass = 0, liquid_mass = 0, top_mass = 0, top_inertia = 0;
  SoilSprings soil;
  int basis_size = 0;
};

/// The report of the analysis' first `modes` structural and coupled modes.
EigenReport make_eigen_report(const EigenAnalysis& analysis, int modes);

}  // namespace monotower
