#pragma once
// @file AxisymmetricFem.hpp
// @brief Independent reference (tests only, nothing from src/, no series shared with the Trefftz or the
//        eigenfunction-matching solvers): a high-order (spectral-element) finite-element solution of the
//        linear radiation problem of an axisymmetric bottom-mounted body in water of finite depth, for one
//        Fourier mode m of the potential, m = 1 (horizontal modes W(z)) or m = 0 (heave), on a truncated
//        domain closed by a Dirichlet-to-Neumann map on the cylinder r = R.
//
// Conventions (time factor e^{-i omega t}, mode shapes, A_mn + (i/omega) B_mn = -rho c_m I_mn with
// c_1 = pi, c_0 = 2 pi, the far-field damping) are those of UniformCylinder.hpp, whose ModeShape and
// RadiationCoefficients types are reused (types only).
//
// ============================================================================================================
// GEOMETRY. Seabed z = 0, mean free surface z = d. The body is a caisson r < b on 0 < z < c (c = 0: none)
// carrying a column r < R_e(z) < b on c < z < d (R_e continuous, smooth between the given breakpoints). With
// c = 0, b is only the radius where the mesh blocks meet (any b > max R_e). Fluid: R_e(z) < r < R above the
// roof, b < r < R below it; R = b + outer_gap.
//
// WEAK FORM for phi(r, z) (the factor sin(theta) for m = 1, 1 for m = 0), test function v:
//   \int\int (phi_r v_r + phi_z v_z + m^2 phi v / r^2) r dr dz - K \int_{z=d} phi v r dr
//     - R \int_0^d (T phi)(z) v(R, z) dz = - \int_body g v r ds,
// with K = omega^2 / g, g = d phi / dn the body data (n out of the body into the water):
//   m = 1, mode W: g r ds = R_e W dz on a wall (sloped walls: the horizontal velocity W times n_r, the
//          paper's (7b)/(46c); r ds n_r = R_e dz), g r ds = -r^2 W'(c) dr on the roof z = c;
//   m = 0, heave:  g r ds = -R_e R_e' dz on a wall (n_z of the wall), r dr on the roof, 0 on the caisson wall.
// T is the exact DtN operator of the outer region r > R (uniform depth), truncated to N depth modes:
//   phi(R, z) = sum_j a_j Z_j(z),  a_j = (1/d) \int_0^d phi(R, z) Z_j dz,  (T phi) = sum_j kappa_j a_j Z_j,
//   kappa_0 = k H_m^(1)'(kR) / H_m^(1)(kR) (outgoing),  kappa_j = k_j K_m'(k_j R) / K_m(k_j R),
// with k tanh kd = K, k_j tan k_j d = -K and Z_j normalised to (1/d) \int Z_j^2 = 1. The form is complex
// symmetric; the discrete system S u_n = -F_n gives I_mn = F_m^T u_n = \int_body phi_n g_m r ds, so
// A_mn = -rho c_m Re I_mn, B_mn = -rho c_m omega Im I_mn, and the far field alpha_n = a_0^(n) / H_m(kR):
//   B^far = 2 rho omega d Re(alpha_m conj alpha_n) (m = 1), 4 rho omega d Re(...) (m = 0).
// Limits: omega -> 0 (m = 1 only; rigid lid phi_z = 0 on z = d: Z_0 = 1, kappa_0 = -1/R, k_j d = j pi) and
// omega -> infinity (phi = 0 on z = d, Dirichlet; k_j d = (j - 1/2) pi).
//
// DISCRETISATION. Tensor-product Lagrange elements of degree p on Gauss-Lobatto-Legendre nodes (spectral
// elements), Gauss-Legendre quadrature with p + 4 points per direction, exact geometry (no isoparametric
// approximation): three mapped blocks on an L-shaped logical grid (x, z):
//   block C (above the roof, x in [-1, 0]):  r = R_e(z) + (1 + x) (b - R_e(z)),
//   blocks A, B (x in [0, R - b]):           r = b + x,  A below z = c, B above,
// meeting conformingly along r = b and z = c. Element edges sit at the geometry's breakpoints; geometric
// layers (ratio `grading_ratio`, `grading_layers` of them) refine toward the 270-degree roof edge (b, c),
// the column foot (R_e(c), c), the waterline (R_e(d), d) and the breakpoints, so the corner singularities
// (phi_r ~ rho^{-1/3} at the roof edge) do not spoil the high-order convergence (hp-FEM). Element sizes are
// held below `max_element`, across the fluid (x) and in a surface zone (of depth min(wavelength, 3 R_min))
// below `wavelength_fraction` of the wavelength 2 pi / k of the highest frequency the mesh is built for and
// below 3/4 of the smallest column radius R_min (the scale of the column's near field); deeper, z-sizes
// grow linearly with the depth. One real sparse volume matrix is assembled per
// mesh; each frequency adds the free-surface and DtN terms and factorises (Eigen::SparseLU).
// Its own convergence (p-refinement, more layers, the outer radius, the DtN truncation) is shown in
// tests/test_fem_radiation.cpp and tools/fem_convergence.sh.
// ============================================================================================================
#include <Eigen/Sparse>
#include <functional>
#include <memory>
#include <vector>

#include "reference/UniformCylinder.hpp"

namespace monotower::reference {

/// The wetted body: caisson radius b up to the roof c, column R_e(z) above it (see the banner).
struct AxisymmetricBody {
  double caisson_radius = 0.0;           ///< b (m); with roof_level = 0 any radius above every R_e(z)
  double roof_level = 0.0;               ///< c (m), 0 <= c < d
  double depth = 0.0;                    ///< d (m)
  std::function<double(double)> radius;  ///< R_e(z), c < z <= d
  std::function<double(double)> slope;   ///< R_e'(z)
  std::vector<double> breakpoints;       ///< z in (c, d) where R_e is not smooth
  /// A column of constant radius a on the caisson (the stepped cylinder of SteppedCylinder.hpp).
  static AxisymmetricBody stepped(double column_radius, double caisson_radius, double roof_level,
                                  double depth);
};

class AxisymmetricFem {
 public:
  struct Options {
    int degree = 8;                    ///< p, polynomial degree per direction
    int grading_layers = 8;            ///< geometric layers toward each singular corner
    double grading_ratio = 0.15;       ///< size ratio of consecutive layers
    double corner_size = 0.0;          ///< size of the element at a corner before grading (0: auto, ~ d / 12)
    double max_element = 0.0;          ///< largest element (m; 0: auto, d / 10)
    double max_omega = 3.0;            ///< the highest frequency the mesh resolves (rad/s)
    double wavelength_fraction = 0.4;  ///< element size near the surface / wavelength at max_omega
    double outer_gap = 0.0;            ///< R - b (m; 0: auto, max(20 m, b / 2) capped at d)
    int dtn_modes = 0;                 ///< depth modes of the DtN map (0: auto, k_N (R - b) >= 36)
  };
  AxisymmetricFem(AxisymmetricBody body, double rho, double g, Options options);

  /// Horizontal modes (m = 1): A_mn(omega), B_mn(omega), far-field B, omega > 0.
  RadiationCoefficients coefficients(double omega, const std::vector<ModeShape>& modes) const;
  /// omega -> 0 (rigid lid), m = 1.
  RadiationCoefficients low_frequency_limit(const std::vector<ModeShape>& modes) const;
  /// omega -> infinity (phi = 0 on z = d), m = 1.
  RadiationCoefficients high_frequency_limit(const std::vector<ModeShape>& modes) const;
  /// Heave (m = 0): a 1 x 1 result, A33, B33 (omega > 0) or omega = +inf for A33(inf).
  RadiationCoefficients heave(double omega) const;

  int unknowns() const { return unknowns_; }
  int elements() const { return static_cast<int>(xb_.size() - 1) * static_cast<int>(zb_.size() - 1); }
  double outer_radius() const { return R_; }
  int dtn_modes() const { return ndtn_; }

 private:
  enum class Surface { kWaves, kRigidLid, kZeroPotential };
  struct Mapping {
    double r, rx, rz;  // r(x, z) and its partial derivatives
  };
  Mapping map(double x, double z) const;
  bool exists(int ex, int ez) const { return ez >= jc_ || ex >= ic_; }
  int node(int I, int J) const { return id_[static_cast<std::size_t>(J) * nxn_ + I]; }
  void build_mesh();
  void number_nodes();
  Eigen::SparseMatrix<double> volume_matrix(int m) const;
  /// data vectors F (unknowns x modes): m = 1 with the modes, m = 0 heave (one column)
  Eigen::MatrixXd body_data(int m, const std::vector<ModeShape>* modes) const;
  RadiationCoefficients solve(int m, Surface surface, double omega, const Eigen::MatrixXd& F) const;

  AxisymmetricBody body_;
  double rho_, g_;
  Options opt_;
  double b_, c_, d_, R_;
  int ndtn_ = 0;
  std::vector<double> xb_, zb_;  // element edges (logical x, z)
  int ic_ = 0, jc_ = 0;          // first x element of block B; first z element above the roof
  int nxn_ = 0, nzn_ = 0;        // node-grid sizes
  std::vector<int> id_;          // (I, J) -> unknown, -1 outside the L-shape
  int unknowns_ = 0;
  std::vector<double> gll_, gauss_x_, gauss_w_;
  mutable std::shared_ptr<Eigen::SparseMatrix<double>> volume_[2];
};

}  // namespace monotower::reference
