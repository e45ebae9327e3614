#pragma once
// Exchange stage (issue 22): a peer's coefficients (WAMIT .1/.3, BEMIO .h5 or Capytaine NetCDF, read by
// output/ExchangeFiles.hpp into ForeignHydro, SI and e^{-i omega t}) against monotower's ExchangeTable at
// the same frequencies: per DOF pair and frequency band the largest difference, its scale and their ratio.
//   A_ij, B_ij:  max_band |peer - monotower|, scale max_band sqrt(|m_ii m_jj|) (monotower's diagonal, so
//                that a coupling term is judged against the terms it couples); for B at least
//                1e-3 omega sqrt(|A_ii A_jj|) (the database's damping floor: below it B is rounding noise)
//   X_i:         max_band |peer - monotower| (complex), scale max_band |X_i| (monotower)
//   A(0), A(inf) (when the file has them): the same, one "band" each.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "exchange/ExchangeTable.hpp"

namespace monotower {

struct ForeignHydro {
  std::string source;                                // the file(s) read
  std::string format;                                // "wamit", "bemio", "capytaine"
  std::vector<std::string> dof_names;                // as ExchangeDof::name (Surge ... Yaw, mode_7 ...)
  std::vector<double> omega;                         // rad/s, finite, > 0, ascending
  std::vector<Eigen::MatrixXd> added_mass, damping;  // N x N per omega, SI; NaN where the file has none
  std::vector<Eigen::VectorXcd> excitation;  // N per omega, heading 0, e^{-i omega t}; empty: none in file
  Eigen::MatrixXd added_mass_zero, added_mass_infinity;  // N x N (NaN where absent); empty: not in file
  int flexible_modes() const;                            // names mode_7 ...
};

struct ComparisonRow {
  std::string quantity;               // "A", "B", "X", "A(0)", "A(inf)"
  std::string dof_i, dof_j;           // dof_j empty for X
  double omega_lo = 0, omega_hi = 0;  // rad/s (0, 0 for A(0); inf, inf for A(inf))
  int frequencies = 0;
  double difference = 0;  // max |peer - monotower|, SI
  double scale = 0;       // SI
  double relative = 0;    // difference / scale (NaN when the scale is 0)
  std::string units;
};

/// The frequencies split into `bands` contiguous groups of (nearly) equal count.
std::vector<ComparisonRow> compare_hydro(const ForeignHydro& peer, const ExchangeTable& mono, int bands);

/// SI units of an entry (kg, kg m, kg m^2; kg/s ...; N/m, N m/m).
std::string exchange_units(const std::string& quantity, const ExchangeDof& i, const ExchangeDof* j);

/// The index of `name` in table.dofs, -1 when absent.
int dof_index(const ExchangeTable& table, const std::string& name);

}  // namespace monotower
