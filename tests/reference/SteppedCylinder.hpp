#pragma once
// @file SteppedCylinder.hpp
// @brief Independent reference (tests only, nothing from src/): eigenfunction-matching solution of the linear
//        radiation problem of a stepped bottom-mounted cylinder (a caisson of radius b on 0 < z < c with a
//        column of radius a < b from z = c through the free surface z = d) moving horizontally with a mode
//        shape W(z); the walls move with W, the ring-shaped roof z = c, a < r < b, moves vertically with
//        -r W'(c) sin(theta).
//
// Conventions (time factor e^{-i omega t}, generalised force, A_mn + (i/omega) B_mn = -rho pi I_mn, the
// sin(theta) harmonic, vertical eigenfunctions, far field) are those of UniformCylinder.hpp. Paper notation:
// b = r2, c = l2, a = r1; the roof condition is (46c): d psi / dz = -r W'(l2) on S2.
//
// ============================================================================================================
// REGIONS AND EXPANSIONS (phi = phi(r, z), the factor sin(theta) dropped)
//   Region I  (r > b, 0 < z < d):  phi_I = sum_{j < N_I} alpha_j Z_j(z) R_j(r),   R_j(b) = 1,
//       R_0 = H_1(k r) / H_1(k b) (outgoing),  R_j = K_1(k_j r) / K_1(k_j b),  rigid lid: R_0 = b / r;
//       Z_j: the vertical eigenfunctions of the full depth d (UniformCylinder.hpp).
//   Region II (a < r < b, c < z < d, layer depth h = d - c): phi_II = phi_p + sum_{l < N_II} Y_l(z) (beta_l
//   F_l(r)
//       + gamma_l G_l(r)), Y_l: vertical eigenfunctions of the layer (its own roots kappa tanh(kappa h) = K,
//       kappa_l tan(kappa_l h) = -K, Y_l'(c) = 0), both radial kinds:
//       propagating F_0 = J_1(kappa r), G_0 = Y_1(kappa r); evanescent F_l = I_1(kappa_l r)/I_1(kappa_l b),
//       G_l = K_1(kappa_l r)/K_1(kappa_l a); rigid lid F_0 = r / b, G_0 = a / r.
//   Particular solution for the inhomogeneous roof condition d phi/dz = -r W'(c) (Laplace for the sin(theta)
//   harmonic admits r f(z) with f'' = 0, and r^3 - 4 r (z - z0)^2), with s = W'(c):
//       waves:          phi_p = -s r (z - d + 1/K)                (phi_z = K phi at z = d),
//       rigid lid:      phi_p = -s (r^3 - 4 r (z - d)^2) / (8 h)  (phi_z = 0 at z = d),
//       zero potential: phi_p = -s r (z - d)                      (phi = 0 at z = d).
//   For a pure translation (W = 1) phi_p = 0. (The 1/K term grows as omega -> 0; at the lowest frequency
//   of interest, 0.2 rad/s, 1/K = 245 m is comparable with h, so no significant cancellation.)
//
// MATCHING (Galerkin projections; (.,.)_H = (1/H) \int over the layer)
//   (i)   column wall r = a, c < z < d: d phi_II/dr = W, projected on Y_l:
//           beta_l F_l'(a) + gamma_l G_l'(a) = (W - d phi_p/dr(a, .), Y_l)_h;
//   (ii)  potential continuity at r = b, c < z < d, projected on Y_l:
//           sum_j alpha_j L_jl - beta_l F_l(b) - gamma_l G_l(b) = (phi_p(b, .), Y_l)_h,  L_jl = (Z_j, Y_l)_h;
//   (iii) radial velocity at r = b, 0 < z < d: d phi_I/dr = W on the caisson wall (0, c) and = d phi_II/dr on
//         (c, d), projected on Z_i:
//           alpha_i R_i'(b) - (h/d) sum_l L_il (beta_l F_l'(b) + gamma_l G_l'(b))
//             = (1/d) [ \int_0^c W Z_i dz + \int_c^d d phi_p/dr(b, z) Z_i dz ].
//   N_I + 2 N_II complex unknowns, one LU solve for all modes. The default N_II ~ N_I h/d keeps the ratio of
//   the vertical wavelengths matched at the roof edge (b, c) (the 270-degree corner, phi_r ~ rho^{-1/3}).
//   Measured convergence (rigid modes, 0.2..3 rad/s, Draugen-like and monopile cases): the default N_I = 150
//   differs from N_I = 400 by <= 3e-5 in A and B (about 0.15 s per frequency); the zero-potential limit
//   A(inf) converges only like N^-2 (the wall meets phi = 0 at the waterline): ~1e-4 at N_I = 150,
//   use N_I >= 600 for ~1e-5.
//
// GENERALISED FORCE INTEGRAL (UniformCylinder.hpp): I_mn = b \int_0^c phi_I^n(b,z) W_m dz
//   + a \int_c^d phi_II^n(a,z) W_m dz - W_m'(c) \int_a^b r^2 phi_II^n(r, c) dr, with the analytic radial
//   integrals \int r^2 Z_1(x r) dr = r^2 Z_2(x r)/x (J, Y, I) and -r^2 K_2(x r)/x.
//   A_mn = -rho pi Re I_mn, B_mn = -rho pi omega Im I_mn; far field alpha_n = alpha_0^(n) / H_1(k b).
//   Truncated, A and B are symmetric only up to the truncation error (tested), and B^far equals B up to it.
// ============================================================================================================
#include "reference/UniformCylinder.hpp"

namespace monotower::reference {

class SteppedCylinder {
 public:
  struct Options {
    int region1_modes = 150;  ///< N_I (including the propagating / rigid-lid mode); A, B to ~3e-5.
    int region2_modes = 0;    ///< N_II; 0: round(N_I (d - c) / d), at least 8.
  };
  /// column radius a (r1), caisson radius b (r2) >= a, roof level 0 <= c (l2) < d, depth d, SI units.
  SteppedCylinder(double column_radius, double caisson_radius, double roof_level, double depth,
                  double rho = 1025.0, double g = 9.81);
  SteppedCylinder(double column_radius, double caisson_radius, double roof_level, double depth, double rho,
                  double g, Options options);

  /// A_mn(omega), B_mn(omega), omega > 0 (rad/s), for any mode shapes (W and W'(c) are used).
  RadiationCoefficients coefficients(double omega, const std::vector<ModeShape>& modes) const;
  /// omega -> 0 (rigid lid): A_mn(0).
  RadiationCoefficients low_frequency_limit(const std::vector<ModeShape>& modes) const;
  /// omega -> infinity (phi = 0 on z = d): A_mn(inf).
  RadiationCoefficients high_frequency_limit(const std::vector<ModeShape>& modes) const;
  /// Convenience: the rigid modes {W = 1, W = z / length}.
  static std::vector<ModeShape> rigid_modes(double length = 1.0);

  int region1_modes() const { return n1_; }
  int region2_modes() const { return n2_; }

 private:
  RadiationCoefficients solve(SurfaceCondition condition, double omega,
                              const std::vector<ModeShape>& modes) const;
  double a_, b_, c_, d_, rho_, g_;
  int n1_, n2_;
};

}  // namespace monotower::reference
