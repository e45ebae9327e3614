#pragma once
// Hydrodynamic-constraint stage: the hydrodynamic rows of the two test fields of a section z (issue 11
// item 2, wet sections). The shear and bending moment at z are the virtual work of every load on the part
// above z on the translation T_V = H(zeta - z) and the rotation T_M = (zeta - z) H(zeta - z) of that part
// (loads/SectionLoads.hpp); their hydrodynamic share needs, for each test field T,
//   - the external radiation impedance row A[T, xi_k] + (i/omega) B[T, xi_k]   (56b),
//   - the Haskind excitation X[T] = 4 rho g N0 a_T (TrefftzExcitation.hpp),
//   - the contained-liquid row A_int[T, xi_k] (56b) and the sloshing coupling D[., T] (54).
// They come from the very solves of the basis: T_V, T_M are appended as extra data columns
// (ExtraFields.hpp: wall data T(z), roof and shaft-bottom slope T'(l2), T'(h1)) to the matched (or
// single-domain) radiation solve and to the internal Stokes-Joukowski solve, with the section heights as
// quadrature breakpoints (T_V jumps at z), and the rows are taken from the same symmetrised forms as the
// basis matrices. At z = 0, T_V = xi_1 and T_M = L xi_2 exactly, so the rows equal the basis rows there.
// Decisions (README "Section loads by equilibrium, wet sections"): the part above z holds what lies at
// zeta > z strictly, so a horizontal face exactly at z (the caisson roof at l2, the shaft bottom at h1)
// belongs to the part below; the moment is about the section point. A separate product from the hydro
// database (it depends on user heights); it does not change the database's basis matrices.
#include <Eigen/Dense>
#include <complex>
#include <vector>

#include "basis/BeamBasis.hpp"
#include "geometry/TowerGeometry.hpp"
#include "hydro/ExternalTrefftz.hpp"
#include "hydro/ExtraFields.hpp"
#include "sloshing/SloshingModes.hpp"

namespace monotower {

/// The rows at one frequency, for the heights of the SectionHydro that made them (index h).
struct SectionHydroRows {
  double omega = 0;                                      // rad/s
  Eigen::MatrixXcd shear_impedance, moment_impedance;    // H x Q: A + (i/omega) B of T_V, T_M; kg, kg m
  Eigen::VectorXcd shear_excitation, moment_excitation;  // H: X[T_V] (N/m), X[T_M] (N m/m)
};

class SectionHydro {
 public:
  /// `internal_level`: the contained-liquid level of the response (trefftz or strip, as the basis matrices
  /// it is used with; none throws InputError when the liquid lies above a height). Heights in [0, L]; the
  /// external rows
  /// need a sea (zero without one) and options of the Trefftz level (the same as the basis solve).
  SectionHydro(const TowerGeometry& geometry, const BeamBasis& basis, const TrefftzOptions& options,
               const SloshingModes& modes, HydroLevel internal_level, std::vector<double> heights);

  /// External rows at 0 < omega < inf from one radiation solve with the test fields appended.
  SectionHydroRows rows(double omega) const;
  /// Frequency independent: A_int[T, xi_k] (H x Q, kg for T_V, kg m for T_M) and D[., T] (H x Q_s, kg/m
  /// for T_V, kg for T_M).
  const Eigen::MatrixXd& shear_internal() const { return shear_internal_; }
  const Eigen::MatrixXd& moment_internal() const { return moment_internal_; }
  const Eigen::MatrixXd& shear_coupling() const { return shear_coupling_; }
  const Eigen::MatrixXd& moment_coupling() const { return moment_coupling_; }
  const std::vector<double>& heights() const { return heights_; }
  /// The test fields (2h: T_V of height h, 2h + 1: T_M), as appended to the solves.
  const ExtraFields& fields() const { return fields_; }

 private:
  std::vector<double> heights_;
  ExtraFields fields_;
  int Q_ = 0;
  double rho_ = 0, g_ = 0, d_ = 0;
  std::unique_ptr<TrefftzExternal> external_;
  Eigen::MatrixXd shear_internal_, moment_internal_, shear_coupling_, moment_coupling_;
};

/// T_V = H(zeta - z_h) and T_M = (zeta - z_h) H(zeta - z_h) of every height (fields 2h, 2h + 1).
ExtraFields section_test_fields(const std::vector<double>& heights);

}  // namespace monotower
