#pragma once
// Exchange stage (issue 22): the hydrodynamic database in the degrees of freedom of the panel codes' files
// (WAMIT, BEMIO, Capytaine), computed once here and only written by output/ExchangeFiles.hpp.
//
// Frames. monotower: z up from the seabed, the motion (and the incident wave) along +y, time factor
// e^{-i omega t}. Exchange frame: WAMIT's and Capytaine's, x along the monotower motion (a rotation of
// -90 degrees about the axis; the tower is axisymmetric), z = 0 at the still-water level, up; the wave of
// heading 0 travels along +x; the reference point (0, 0, z_ref) on the axis.
//
// Degrees of freedom (y) and the basis weights b (W(z) = sum b_k xi_k(z), BeamBasis.hpp): b = T y with
//   surge u:   W = 1                       (coefficients c_1 of the constant, least squares on [0, L])
//   pitch th:  W = z - z_ref,m            (c_z - z_ref,m c_1; z_ref,m = d + z_ref, the seabed frame)
//   mode 7+:   W = xi_k for every basis function with xi_k(0) = xi_k'(0) = 0 (the flexible ones)
// so A_y = T^T A T, B_y = T^T B T, X_y = T^T X (generalised forces are the virtual work on the shape;
// the horizontal faces move with -x W'(z), so the rotation is WAMIT's pitch n_5 = (z - z_ref) n_1 - x n_3).
// Sway and roll are surge and pitch turned by 90 degrees: A22 = A11, A44 = A55, A24 = A42 = -A15 (roll is
// the right-hand rotation about x: dy = -phi (z - z_ref)); the heading-0 wave does not excite them. Heave
// is the heave problem (A33, B33, X_3; elastic soil); yaw is zero (potential flow on an axisymmetric body).
// The y-plane flexible modes equal the x-plane ones by symmetry and are not written (heading 0 does not
// excite them).
//
// Limits: A(inf) from the database; A(0) the rigid-lid limit from the database, except A33(0), which the
// database does not hold (the heave problem is not solved at omega = 0, and with a caisson roof, r2 > r3,
// the net volume flux of the heave motion makes A33 grow like log(1/(K d)) as omega -> 0): NaN, and the
// writers leave it out. Hydrostatic restoring: heave only, the quasi-static force (16) of the bottom-standing
// tower with the sign of physics.heave_hydrostatic (eigen/HeaveEigen.hpp owns it); the buoyancy's effect on
// bending is in the beam's axial force N(z) (structure), so C44 = C55 = 0 here (decision, README).
// Radiation kernel: K(t) = (2/pi) int_0^{omega_k} B(omega) cos(omega t) dω of the exchange DOFs from the
// database's panels on a uniform grid (timedomain/RetardationKernel.hpp, Filon), t = 0 .. t_k.
#include <Eigen/Dense>
#include <complex>
#include <string>
#include <vector>

#include "hydro/HydroDatabase.hpp"
#include "model/Model.hpp"

namespace monotower {

enum class ExchangeModeSet { Rigid, All };

struct ExchangeRequest {
  std::vector<double> omega;  // rad/s, ascending, > 0
  double reference_z = 0.0;   // m, exchange frame (0 at the still-water level, up)
  ExchangeModeSet modes = ExchangeModeSet::Rigid;
  bool kernel = true;              // compute K(t) (BEMIO)
  double kernel_duration = 100.0;  // s (WEC-Sim's default IRF length)
  double kernel_dt = 0.1;          // s (1001 samples, WEC-Sim's default)
  double kernel_omega_max = 12.0;  // rad/s (at least the last omega)
  int kernel_frequencies = 1200;   // uniform grid of B(omega) for K(t)
};

struct ExchangeDof {
  std::string name;       // Capytaine-style: Surge, Sway, Heave, Roll, Pitch, Yaw, mode_7 ...
  int wamit = 0;          // WAMIT mode index, 1..6, 7..
  bool rotation = false;  // 4..6: an angle (length exponents of the nondimensionalisation)
  std::string shape;      // what the DOF moves ("rigid translation along x", "basis function xi59_2")
};

struct ExchangeTable {
  std::vector<ExchangeDof> dofs;                     // N
  std::vector<double> omega;                         // rad/s
  std::vector<double> wavenumber;                    // K(omega) of (36a), 1/m
  std::vector<Eigen::MatrixXd> added_mass, damping;  // N x N per omega, SI (kg, kg m, kg m^2; per s for B)
  std::vector<Eigen::VectorXcd> excitation;  // N per omega, heading 0, e^{-i omega t}, per m of amplitude
  Eigen::MatrixXd added_mass_zero;           // N x N; NaN where not defined (A33(0))
  Eigen::MatrixXd added_mass_infinity;       // N x N
  Eigen::MatrixXd hydrostatic;               // N x N, N/m, N, N m
  std::vector<double> kernel_time;           // s
  std::vector<Eigen::MatrixXd> kernel;       // K(t), N x N, SI (kg/s^2 for translations)
  std::vector<double> kernel_omega;          // the grid of B(omega) behind K(t), rad/s
  std::vector<std::string> kernel_warnings;  // truncation (RetardationKernel's checks)
  double rho = 0, g = 0, depth = 0;          // kg/m^3, m/s^2, m
  double reference_z = 0;                    // m, exchange frame
  double displaced_volume = 0;               // m^3 (wetted part of the tower, pi R_e^2 below d)
  double buoyancy_centre_z = 0;              // m, exchange frame
  Eigen::MatrixXd transformation;            // Q x (2 + F): b = T (u, th, flexible modes)
  std::string heave_note;                    // why heave is what it is
};

/// The table on request.omega. InputError (naming the model file) on rigid soil (no rigid translation in
/// the basis), without the Haskind excitation (strip level or no sea) or for a bad grid.
ExchangeTable exchange_table(const Model& model, const HydroDatabase& db, const ExchangeRequest& request);

/// The least-squares coefficients c of sum c_k xi_k(z) = f(z) for f = 1 and f = z (columns 0, 1), and the
/// worst residual on [0, L] relative to max|f|.
Eigen::MatrixXd rigid_coefficients(const Model& model, double& residual);

/// The WAMIT conventions (WAMIT manual ch. 4; OpenFAST HydroDyn WAMIT.f90): A = Abar rho L^k,
/// B = Bbar rho omega L^k, C = Cbar rho g L^k, X = Xbar rho g L^m, with k = 3 + rot_i + rot_j (A, B),
/// 2 + rot_i + rot_j (C), m = 2 + rot_i (X); generalised modes count as translations (HydroDyn v5 scales
/// them by rho or rho g only, with WAMITULEN = 1). Time factor e^{+i omega t}: X_WAMIT = conj(X).
struct WamitScale {
  double rho, g, ulen;
  double added_mass(const ExchangeDof& i, const ExchangeDof& j) const;             // rho L^k
  double damping(const ExchangeDof& i, const ExchangeDof& j, double omega) const;  // rho omega L^k
  double stiffness(const ExchangeDof& i, const ExchangeDof& j) const;              // rho g L^k
  double force(const ExchangeDof& i) const;                                        // rho g L^m
};

/// The six rigid DOFs' names, WAMIT order (Capytaine's names).
const std::vector<std::string>& rigid_dof_names();

}  // namespace monotower
