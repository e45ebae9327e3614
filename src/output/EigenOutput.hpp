#pragma once
// Output stage for the eigen-analysis: the report (table, JSON) and the HDF5 mode shapes.
#include <ostream>
#include <string>
#include <vector>

#include "eigen/EigenAnalysis.hpp"

namespace monotower {

struct EigenReport {
  std::string name, hydro_external, hydro_internal;
  std::vector<Mode> structural, coupled;
  std::vector<double> sloshing_periods;
  double heave_dry_period = 0, heave_period = 0, heave_added_mass_ratio = 0;
  double beam_mass = 0, liquid_mass = 0, top_mass = 0, top_inertia = 0;
  SoilSprings soil;
  int basis_size = 0;
};

EigenReport make_eigen_report(const EigenAnalysis& analysis, int modes);
void print_eigen_table(std::ostream& os, const EigenReport& r);
std::string eigen_report_json(const EigenReport& r);
/// Mode shapes W(z) on a 1-m grid, normalised to int W^2 dz = 1 (figure 6), written atomically.
void write_eigen_hdf5(const std::string& path, const EigenAnalysis& analysis, const EigenReport& r);

}  // namespace monotower
