#pragma once
// Hydrodynamic-constraint stage, contained liquid, level "trefftz" (horizontal motion in Oyz).
// Takes the shaft R_i(z) on h1 < z < h1 + h, the basis {xi_j} and the sloshing modes (63); gives
//   - the generalised Stokes-Joukowski potential Omega_xi of (44) for every xi_j by the Trefftz solution
//     (64) with the projective (Galerkin) system (65) on the wall L1;
//   - the internal added mass of (56b), including the shaft-bottom moment term,
//       A_ij = pi rho_l [ int R_i Omega_j(R_i, z) xi_i dz + xi_i'(h1) int_0^R0 r^2 Omega_j(r, h1) dr ],
//     symmetrised (Green's second identity makes the exact form symmetric);
//   - the sloshing coupling (54), D_kj = rho_l pi kappa_k int_0^r0 r f_k(r) Omega_j(r, h1 + h) dr,
//     evaluated through Green's second identity with the modes Phi_k (see lid_projections_green).
// Normalisation (errata 4): phi_0 = r and phi_k = I1(s_k r) / I1(s_k rho) cos(s_k (z - h1)), k >= 1, with
// rho = max R_i over the shaft, so |phi_k| <= 1 in the liquid; the Bessel ratios use exponentially scaled
// functions (no overflow for any s_k r). InternalTrefftz.cpp opens with the derivation.
#include <Eigen/Dense>
#include <vector>

#include "hydro/ExtraFields.hpp"
#include "hydro/InternalLiquid.hpp"

namespace monotower {

class TowerGeometry;
class BeamBasis;
class SloshingModes;

/// What the Trefftz solve saw; for output files and the convergence study.
struct TrefftzDiagnostics {
  int q1 = 0;                          // highest Trefftz index (q1 + 1 functions phi_0..phi_q1)
  int wall_nodes = 0;                  // Gauss nodes on L1
  double normalisation_radius = 0;     // rho = max R_i on the shaft, m
  double gram_asymmetry = 0;           // ||M - M^T||_F / ||M||_F of (65a) (symmetric by Green's identity)
  double condition = 0;                // of the Jacobi-scaled (65a)
  int rank = 0;                        // eigen-directions of the scaled (65a) kept (of q1 + 1)
  double wall_residual = 0;            // max_j rms(dOmega_j/dn - xi_j/sqrt(1+R_i'^2)) / rms(xi_j) on L1
  double added_mass_asymmetry = 0;     // ||A - A^T||_F / ||A||_F of (56b) before symmetrising
  double coupling_lid_difference = 0;  // ||D_green - D_lid||_F / ||D_green||_F, the two evaluations of (54)
};

/// The Trefftz solution (64)-(65) of the Neumann problem (44) for every basis function xi_j:
///   Omega_j = xi_j'(h1) (2h)^-1 [(z - h1 - h)^2 r - r^3/4] + b_0j r
///             + sum_{k=1..q1} b_kj I1(s_k r) / I1(s_k rho) cos(s_k (z - h1)),   s_k = pi k / h. Exact
///             Neumann data on the bottom L2 and on the frozen lid L0; Galerkin on the wall L1.
class StokesJoukowskiTrefftz {
 public:
  /// q1 >= 0; quadrature_points Gauss points per piece of L1 (pieces at most h / q1 and
  /// discretisation.quadrature_max_piece long, split at the geometry breakpoints). An empty shaft gives
  /// an empty solution (every potential 0). `extra` appends fields after the basis functions (their wall
  /// data T, bottom slope T'(h1); their breakpoints split L1): size() is then Q + extra->count.
  StokesJoukowskiTrefftz(const TowerGeometry& geometry, const BeamBasis& basis, int q1, int quadrature_points,
                         const ExtraFields* extra = nullptr);

  bool empty() const { return empty_; }
  int size() const { return static_cast<int>(slope_h1_.size()); }  // Q
  int q1() const { return q1_; }
  double normalisation_radius() const { return rho_; }  // m
  /// b_kj, (q1 + 1) x Q, with the normalisation above (k = 0: the coefficient of r, dimensionless).
  const Eigen::MatrixXd& coefficients() const { return b_; }
  const TrefftzDiagnostics& diagnostics() const { return diag_; }

  /// Omega_{xi_j}(r, z) in m (per unit basis weight), and its r, z derivatives.
  double potential(int j, double r, double z) const;
  void gradient(int j, double r, double z, double& d_r, double& d_z) const;

  /// int_0^R0 r^2 Omega_j(r, h1) dr for every j (m^4), closed form.
  Eigen::VectorXd bottom_moments() const;
  /// int_0^r0 r f(r) Omega_j(r, h1 + h) dr for every j, f = J1(K r)/J1(K r0) with J1'(K r0) = 0 (the
  /// modes (63)); closed form on the lid, m^3.
  Eigen::VectorXd lid_projections(double K) const;
  /// kappa times the same through Green's second identity with the mode Phi = f(r) cosh(K (z - h1)) /
  /// cosh(K h) of (63), kappa = K tanh(K h):
  ///   kappa int_L0 r f Omega_j dr = int_{L1+L2} r Phi dOmega_j/dn ds - int_L1 r Omega_j dPhi/dn ds   (m^2).
  /// The first term uses the exact Neumann data, the second vanishes on upright-cylinder parts of the
  /// wall: it converges much faster in q1 than the lid integral (which meets the lid corner singularity)
  /// and is exact for any q1 in an upright cylindrical shaft.
  Eigen::VectorXd lid_projections_green(double K) const;
  /// F_ij = int R_i Omega_j(R_i, z) xi_i dz + xi_i'(h1) int_0^R0 r^2 Omega_j(r, h1) dr (m^3), i.e. the
  /// boundary integral of r Omega_j dOmega_i/dn with the exact data of xi_i; A = pi rho_l F (56b),
  /// unsymmetrised.
  const Eigen::MatrixXd& boundary_form() const { return form_; }

 private:
  bool empty_ = true;
  int q1_ = 0;
  double h1_ = 0, h_ = 0, zf_ = 0, rho_ = 0, R0_ = 0, r0_ = 0;
  Eigen::VectorXd slope_h1_;  // xi_j'(h1)
  Eigen::MatrixXd b_, form_;
  std::vector<double> nodes_z_, nodes_w_, nodes_r_, nodes_slope_;  // Gauss nodes on L1, R_i, R_i'
  Eigen::MatrixXd wall_omega_, wall_xi_;                           // Omega_j and xi_j there (Q x nodes)
  TrefftzDiagnostics diag_;
};

/// The trefftz level of InternalLiquid: added mass (Q x Q, kg) and D (Q_s x Q, kg/m). An empty shaft
/// gives zero matrices. `diagnostics`, when given, receives the solve's diagnostics. `extra` appends fields
/// (ExtraFields.hpp): the matrices are then (Q + E) x (Q + E) and Q_s x (Q + E), the basis first.
InternalLiquid internal_trefftz(const TowerGeometry& geometry, const BeamBasis& basis,
                                const SloshingModes& modes, int q1, int quadrature_points,
                                TrefftzDiagnostics* diagnostics = nullptr,
                                const ExtraFields* extra = nullptr);

/// e^{-x} I_nu(x) for nu = 0, 1, 2 and x >= 0: orders 0 and 1 from waves::bessel_i01_scaled, order 2 by
/// the recurrence (std::cyl_bessel_i below x = 2); relative accuracy about 1e-15 (2e-15 for nu = 2).
double bessel_i_scaled(int nu, double x);

}  // namespace monotower
