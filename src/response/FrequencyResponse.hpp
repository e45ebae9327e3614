#pragma once
// Response stage (after eigen/): the linear frequency-domain response of the tower to a regular incident
// wave of unit amplitude (WaveExcitation.hpp conventions: time factor e^{-i omega t}, elevation
// Re{e^{-i omega t}} at the axis). For every omega, with the matrices of (58) and the Trefftz A(omega),
// B(omega) and X(omega) of ONE radiation solve (X by the Haskind relation, TrefftzExcitation.hpp), read
// as exact samples from the analysis' HydroDatabase (the one owner of the hydrodynamics; a warm cache
// gives the same bits without a solve):
//   [ K - omega^2 M_B(omega) - i omega (B(omega) + C_soil)   -omega^2 D^T        ] [ b    ]   [ X ]
//   [ -omega^2 D                                             E_A - omega^2 E_B   ] [ beta ] = [ 0 ],
// K = M_A (56a) with the soil springs, M_B = structural + internal + A(omega), D the sloshing coupling (54),
// C_soil the foundation dashpots when enabled; heave on its own:
//   x3 = X_3 / (k_v - omega^2 (M + A33) - i omega (B33 + c_z))   (elastic soil; rigid: x3 = 0, X_3 NaN).
// Outputs are transfer functions per metre of wave amplitude.
#include <Eigen/Dense>
#include <complex>
#include <vector>

#include "eigen/EigenAnalysis.hpp"
#include "hydro/WaveExcitation.hpp"

namespace monotower {

struct ResponseOptions {
  bool soil_dashpots = false;   // the foundation dashpots of SoilSprings.hpp
  std::vector<double> heights;  // z of the bending moments E I W''(z), m
  /// Issue 20: the input is a unit horizontal ground acceleration a_g = Re{e^{-i omega t}} (m/s^2) instead
  /// of the wave. Coordinates relative to the ground (b_abs = b + r u_g, u_g = -a_g / omega^2, r the rigid
  /// translation, basis/RigidTranslation): the right side is -(M_B(omega) + (i/omega) B(omega)) r on b and
  /// -D r on beta (inertia, added mass, radiation damping and sloshing on the absolute motion; soil and
  /// structure on the relative one); X is that load, heave 0; dry section loads on b_abs; no sea water
  /// needed (A = B = 0 then); wet section heights and rigid soil are refused. Transfer functions per m/s^2.
  bool ground = false;
};

struct FrequencyResponse {
  Eigen::VectorXd omega;                // rad/s
  ExcitationCoefficients excitation;    // X(omega) used, N/m
  Eigen::MatrixXcd weights;             // count x Q, b per unit wave amplitude, m/m
  Eigen::MatrixXcd sloshing;            // count x Q_s, beta of (58)
  Eigen::VectorXcd tip;                 // W(L), m/m
  Eigen::VectorXcd tip_acceleration;    // -omega^2 W(L), m/s^2 per m
  Eigen::VectorXcd wall_elevation;      // sum_k kappa_k beta_k: inner free surface at the shaft wall, m/m
  Eigen::VectorXcd heave;               // x3, m/m (0 on rigid soil)
  Eigen::VectorXcd base_shear;          // from the soil reactions, N/m (elastic soil)
  Eigen::VectorXcd overturning_moment;  // from the soil reactions, N m/m (elastic soil)
  /// The same two from the balance of every other load on the tower (excitation, inertia with added mass
  /// and sloshing, radiation damping, gravity through the P-Delta terms of M_A): rows xi_1 = 1, xi_2 = z/L.
  Eigen::VectorXcd base_shear_equilibrium, overturning_moment_equilibrium;
  Eigen::MatrixXcd bending_moment;  // count x heights, E I W''(z), N m/m (SectionLoads.hpp)
  /// count x heights, by equilibrium of the part above z (SectionLoads.hpp): N/m and N m/m; at wet heights
  /// z < lowest_dry_section with the hydrodynamic rows of the section's test fields (hydro/SectionHydro.hpp,
  /// one extra radiation solve per frequency when wet heights are asked).
  Eigen::MatrixXcd section_shear, section_moment;
  double lowest_dry_section = 0;  // m
  bool base_loads = false;        // false on rigid soil (no xi_1, xi_2 rows; no soil reactions)
};

/// Throws InputError unless the external level is "trefftz" with sea water (the database has X), or the
/// grid is not > 0.
FrequencyResponse frequency_response(const EigenAnalysis& analysis, const Eigen::VectorXd& omega,
                                     const ResponseOptions& options = {});

}  // namespace monotower
