#pragma once
// Output stage for the eigen-analysis: the report (eigen/EigenReport) as a table and JSON, and the HDF5
// mode shapes; it writes what the eigen stage computed.
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "eigen/EigenAnalysis.hpp"
#include "eigen/EigenReport.hpp"
#include "output/Hdf5File.hpp"

namespace monotower {

void print_eigen_table(std::ostream& os, const EigenReport& r);
std::string eigen_report_json(const EigenReport& r);
/// The periods of the report under /eigen (structural, sloshing, coupled with their kinds, T0, T_c0): the
/// eigen file writes them beside the mode shapes, the rao file for the marks of tools/plot_rao.py.
void write_eigen_periods(Hdf5File& f, const EigenReport& r);
/// The grid of the mode shapes, m: z = 0, 1, 2, ... m below L, and L.
std::vector<double> mode_shape_grid(const EigenAnalysis& analysis);
/// W(z) of each mode (rows) on z (columns), normalised to int W^2 dz = 1 by the trapezoid rule, m^-1/2.
Eigen::MatrixXd normalised_mode_shapes(const EigenAnalysis& analysis, const std::vector<Mode>& modes,
                                       const std::vector<double>& z);
/// Mode shapes W(z) on a 1-m grid, normalised to int W^2 dz = 1 (figure 6), written atomically.
/// `more`, when given, writes further datasets (the per-mode loads of `eigen --height`) before the commit.
void write_eigen_hdf5(const std::string& path, const EigenAnalysis& analysis, const EigenReport& r,
                      const std::function<void(Hdf5File&)>& more = {});

}  // namespace monotower
