#pragma once
// Sloshing stage: the natural antisymmetric sloshing modes of the shaft, eq. (63), for an upright
// circular cylinder of radius r0 = R_i(h1 + h) and liquid depth h:
//   Phi_n(r, z) = J1(K_n r)/J1(alpha_n) * cosh(K_n (z - h1)) / cosh(K_n h),   J1'(alpha_n) = 0, K_n = alpha_n
//   / r0, kappa_n = K_n tanh(K_n h)  (the paper's (63) is the deep-water limit kappa_n = K_n; the shafts here
//   are deep), sigma_n^2 = g kappa_n,   ||f_n||^2 = int_0^r0 r f_n^2 dr = r0^2 (alpha_n^2 - 1) / (2
//   alpha_n^2),  f_n(r0) = 1.
// Errata 5: (53) follows from the Robin condition with ||f_k||^2, so
//   E_A = rho_l pi g diag(kappa_k^2 ||f_k||^2),  E_B = rho_l pi diag(kappa_k ||f_k||^2).
#include <Eigen/Dense>
#include <vector>

namespace monotower {

class TowerGeometry;

/// The first n roots of J1'(x) = 0 (1.8411838, 5.3314428, ...), to 1e-14.
std::vector<double> bessel_j1_derivative_roots(int n);

class SloshingModes {
 public:
  SloshingModes(const TowerGeometry& geometry, int count);
  int count() const { return static_cast<int>(alpha_.size()); }
  double radius() const { return r0_; }   // r0, m
  double depth() const { return h_; }     // h, m
  double surface() const { return zf_; }  // h1 + h, m
  double alpha(int n) const { return alpha_[n]; }
  double wavenumber(int n) const { return alpha_[n] / r0_; }  // K_n, 1/m
  double kappa(int n) const { return kappa_[n]; }             // 1/m
  double norm2(int n) const { return norm2_[n]; }             // ||f_n||^2, m^2
  double omega(int n) const { return omega_[n]; }             // sigma_sn, rad/s
  double period(int n) const;                                 // T_sn, s
  /// f_n(r) = Phi_n(r, h1 + h) and Phi_n(r, z).
  double surface_shape(int n, double r) const;
  double potential(int n, double r, double z) const;
  Eigen::VectorXd stiffness_diagonal() const;  // E_A, kg/s^2 units of rho pi g kappa^2 ||f||^2
  Eigen::VectorXd mass_diagonal() const;       // E_B

 private:
  double r0_ = 0, h_ = 0, zf_ = 0, g_ = 0, rho_ = 0;
  std::vector<double> alpha_, kappa_, norm2_, omega_;
};

}  // namespace monotower
