#pragma once
// Hydrodynamic-constraint stage: the single-domain Trefftz sum (66a) (and (35a) for heave) over the
// wetted surface of the tower, with its Galerkin (projective) system (67)/(38). FunctionSet holds the
// outgoing-wave functions phi_0 = Z_0(z) H_m(K r)/H_m(K r_ref), phi_j = Z_j(z) K_m(K_j r)/K_m(K_j r_ref)
// (36a), (36b) (or the rigid-lid / zero-potential limits); assemble() tabulates them and their normal
// derivatives on the surface nodes; solve_galerkin() fits the coefficients to the normal-velocity data.
// ExternalTrefftz.cpp opens with the derivation and the conventions (time factor e^{-i omega t},
// phi = psi - i psibar per unit velocity amplitude).
#include <Eigen/Dense>
#include <complex>
#include <string>
#include <vector>

#include "geometry/TowerGeometry.hpp"
#include "hydro/ExtraFields.hpp"

namespace monotower {

namespace trefftz {
/// Which condition holds on the mean free surface z = d.
enum class Surface { Waves, RigidLid, ZeroPotential };

/// One Gauss node of the meridional wetted curve Gamma (wall r = R_e(z), 0 < z < d, and the horizontal
/// face at l2 between r1 and r2). weight = R_e dz on the wall, r dr on the face, so that
///   \int_Gamma f (d g/dn) r dl = sum weight f (n_r g_r + n_z g_z),   \int_Gamma f h r dl = sum weight
///   stretch f h,
/// with n = (1, -R_e') and stretch = sqrt(1 + R_e'^2) on the wall, n = (0, face_sign) and stretch = 1 on the
/// face (face_sign = +1 for the caisson roof r1 < r2, facing up into the water).
struct Node {
  double r = 0, z = 0, weight = 0, n_r = 0, n_z = 0, stretch = 1;
  bool face = false;
};

/// Gauss nodes of Gamma; pieces split at the geometry breakpoints, at most max_piece long and at most
/// points / (2 k_osc) (k_osc: the fastest rate of the evanescent Trefftz functions); with K_surface > 0 the
/// wall is also graded towards z = d (breakpoints d - 2^m / K) for Z_0 = cosh(Kz)/cosh(Kd), and the face
/// pieces are kept below points / (2 K) while Z_0(l2) is not negligible. `extra` adds the breakpoints of
/// appended fields (ExtraFields.hpp; nullptr: none, the nodes of the basis alone).
std::vector<Node> wetted_surface(const TowerGeometry& geometry, int points, double max_piece, double k_osc,
                                 double K_surface, const ExtraFields* extra = nullptr);

/// The exterior Trefftz functions of azimuthal order m (m = 1: the sin(theta) harmonic of (66);
/// m = 0: the axisymmetric heave problem (35)), normalised by their value at r_ref (the paper's r3):
///   Waves:         Z_0 H_m(K r)/H_m(K r_ref), cos(K_j z) K_m(K_j r)/K_m(K_j r_ref), j = 1..q    (35), (66)
///   RigidLid:      (m = 1 only) r_ref / r, cos(j pi z/d) K_1(j pi r/d)/K_1(j pi r_ref/d), j = 1..q;
///   ZeroPotential: cos((j - 1/2) pi z/d) K_m((j - 1/2) pi r/d)/K_m(...), j = 1..q + 1.
/// (The brief writes sin((j + 1/2) pi z/d) for the last, with z measured down from the surface; with z up
/// from the seabed, cos((j - 1/2) pi z/d) is the family with psi_z = 0 at z = 0 and psi = 0 at z = d.)
class FunctionSet {
 public:
  FunctionSet(int order, Surface surface, double omega, double g, double d, int q, double r_ref);
  int size() const { return q_ + 1; }
  int order() const { return m_; }
  Surface surface() const { return surface_; }
  double omega() const { return omega_; }
  double wave_number() const { return K_; }  // 0 unless Waves
  /// The largest evanescent wave number (the fastest z-oscillation / r-decay), 1/m.
  double max_rate() const { return k_.empty() ? 0.0 : k_.back(); }
  /// The evanescent (or limit) wave numbers in the order of the functions after the j = 0 term of
  /// Waves/RigidLid (all q + 1 of them for ZeroPotential).
  const std::vector<double>& wave_numbers() const { return k_; }
  /// phi_j, d phi_j/dr, d phi_j/dz at (r, z) for j = 0..q (complex only for j = 0 with Waves).
  void evaluate(double r, double z, std::complex<double>* phi, std::complex<double>* phi_r,
                std::complex<double>* phi_z) const;
  /// The separated factors phi_j = Z_j(z) R_j(r): R_j, R_j' and Z_j, Z_j' for j = 0..q.
  void radial(double r, std::complex<double>* R, std::complex<double>* dR) const;
  void vertical(double z, double* Z, double* dZ) const;
  /// H_m(K r_ref) and H_m'(K r_ref) (Waves): far away phi_0 -> Z_0 H_m(K r) / H_m(K r_ref).
  std::complex<double> hankel_ref() const { return h_ref_; }
  std::complex<double> hankel_derivative_ref() const { return hd_ref_; }

 private:
  int m_, q_;
  Surface surface_;
  double omega_, K_ = 0, d_, r_ref_;
  std::vector<double> k_;       // the evanescent (or limit) wave numbers, in the order of the functions
  std::vector<double> ke_ref_;  // e^x K_m(x) at x = k r_ref
  std::complex<double> h_ref_{1, 0}, hd_ref_{1, 0};
};

/// The Trefftz functions and their normal derivatives at the nodes (rows: nodes, columns: functions).
/// Only the propagating function j = 0 is complex; its imaginary parts are kept apart so that every
/// product runs in real arithmetic.
struct Assembly {
  Eigen::MatrixXd phi, dphi_dn;       // real parts; dphi_dn holds n_r phi_r + n_z phi_z (stretch included)
  Eigen::VectorXd phi0_im, dphi0_im;  // imaginary parts of column 0 (zero unless Waves)
  Eigen::VectorXd weight, stretch;
  bool complex0 = false;
};
Assembly assemble(const FunctionSet& functions, const std::vector<Node>& nodes);
/// P_ni = \int_Gamma phi_n g_i r dl with g_i * stretch = g(node, i)   (67b).
Eigen::MatrixXcd project(const Assembly& assembly, const Eigen::MatrixXd& g);

/// The coefficients C ((q+1) x modes, phi_i = sum_j C_ji phi_j = psi_i - i psibar_i) and the solve's checks.
/// data(node, i) = (d phi_i/dn) * stretch at the node: W_i(z) on the wall, -face_sign r W_i'(l2) on the face
/// (horizontal); -R_e'(z) on the wall, face_sign on the face (heave).
struct GalerkinSolution {
  Eigen::MatrixXcd coefficients;
  Eigen::MatrixXcd rhs;       // P of (67b)
  double residual = 0;        // ||M C - P|| / ||P||
  double backward_error = 0;  // ||M C - P|| / (||M|| ||C|| + ||P||)
  double condition = 0;       // s_max / s_min of the diagonally scaled M
  int filtered = 0;           // singular directions with s < 10 lambda
};
/// (67) with complex outgoing functions: M C = P, M_nk = \int phi_n (d phi_k/dn) r dl (67a),
/// P_ni = \int phi_n g_i r dl (67b) (no conjugation: M is complex symmetric, by Green's second identity).
/// Symmetric diagonal scaling to unit diagonal, then the SVD with a Tikhonov filter lambda = tau s_max
/// (for the real limit problems -M is a Gram matrix of the Dirichlet form, positive definite). Throws
/// NumericalError if the result is not finite or leaves a residual above 1e-3 of the data.
GalerkinSolution solve_galerkin(const Assembly& assembly, const Eigen::MatrixXd& data, double tau = 1e-11);
/// The paper's variant (Waves only): real (67) on {Re(beta phi_0), phi_j} (beta = H_m(K r3)/H_m'(K r3), i.e.
/// the printed (J'J + Y'Y)/(J'^2 + Y'^2) function of (66a)) for psi, then (39) for the evanescent
/// coefficients of psibar with the same real c0; returned in the complex form above.
GalerkinSolution solve_galerkin_paper(const Assembly& assembly, const FunctionSet& functions,
                                      const Eigen::MatrixXd& data, double tau = 1e-11);
/// F_ik = \int_Gamma phi_k g_i r dl = (P^T C)_ik, modes x modes.
Eigen::MatrixXcd boundary_form(const GalerkinSolution& solution);
/// Per mode: rms over Gamma (weight r dl) of d phi/dn - g, relative to rms(g).
Eigen::VectorXd boundary_error(const Assembly& assembly, const Eigen::MatrixXd& data,
                               const Eigen::MatrixXcd& C);
}  // namespace trefftz

}  // namespace monotower
