#pragma once
// Hydrodynamic-constraint stage, external sea water, level "trefftz" (horizontal motion in Oyz),
// Faltinsen & Timokha (2016) section 4.4, eqs. (46)-(47), (66)-(67), with the corrections of
// paper-errata.md items 6 (Sommerfeld at r -> infinity; coefficients indexed j) and 7 (one complex
// outgoing-wave solution instead of the shared c0 of (66a)/(66b)).
//
// Takes the wetted surface of the tower (the wall r = R_e(z), 0 < z < d, with R_e varying, and the
// caisson roof annulus r1 < r < r2 at z = l2) and the basis {xi_i}; gives, for every basis function,
// the complex potential phi_i = psi_i - i psibar_i (psi: added-mass component, psibar: damping
// component of (42c); time factor e^{-i omega t}, phi per unit velocity amplitude) as a Trefftz sum
//   phi_i = sum_{j=0}^{q2} C_ji phi_j(r, z)                                                  (66a)
//   phi_0 = Z_0(z) H1(K r) / H1(K r3),  phi_j = Z_j(z) K_1(K_j r) / K_1(K_j r3)  (j >= 1),    (36a), (36b)
// fitted by the Galerkin (projective) system (67) on the wetted surface, and the Q x Q matrices
//   A_ik + (i/omega) B_ik = -pi rho_w \int_Gamma phi_k (d phi_i/dn) r dl                       (56b)
//     = pi rho_w [ -\int_0^d R_e phi_k xi_i dz + xi_i'(l2) \int_{r1}^{r2} r^2 phi_k(r, l2) dr ],
// so that A (in phase with acceleration) and B (in phase with velocity) are a causal pair.
// B also comes from the far field (energy flux of the propagating mode) for comparison.
// The limits A(0) (rigid lid) and A(infinity) (psi = 0 on z = d) have their own Trefftz bases.
// variant "paper" reproduces (66a)/(66b) with (67) and (39) literally (a real c0 shared by psi and
// psibar) for comparison. ExternalTrefftz.cpp opens with the derivation and the conventions.
#include <Eigen/Dense>
#include <complex>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "basis/BeamBasis.hpp"
#include "geometry/TowerGeometry.hpp"
#include "hydro/ExternalWater.hpp"
#include "hydro/ExtraFields.hpp"
#include "hydro/MatchedSolver.hpp"
#include "hydro/TrefftzGalerkin.hpp"
#include "hydro/WaveDispersion.hpp"
#include "model/Model.hpp"

namespace monotower {

struct TrefftzOptions {
  int q2 = 40;                 // evanescent terms (q2 + 1 Trefftz functions with the propagating one)
  int quadrature_points = 16;  // Gauss points per piece of the wetted surface
  double max_piece = 10.0;     // m; pieces are also kept below ~n/(2 K_q2) for the oscillating terms
  /// "matched" (default: two subdomains matched at r = r2 above the caisson roof, trefftz::MatchedSolver;
  /// falls back to "outgoing" on a geometry without a roof) | "outgoing" (complex single-domain (66a)/(67))
  /// | "paper" ((66a)/(66b), shared c0). README, "Decisions": the matched solution is the default because
  /// it converges at the caisson roof, where the single-domain sum does not; both are one complex
  /// outgoing-wave solution, so A and B stay a causal pair.
  std::string variant = "matched";
  /// Tikhonov filter lambda = regularisation * s_max in the SVD solve of the scaled Galerkin system
  /// (ExternalTrefftz.cpp, scaled_solve): no effect on directions with s >> lambda, keeps A(omega) smooth.
  double regularisation = 1e-11;
  /// q2 = discretisation.external_trefftz, quadrature_points, quadrature_max_piece of the model.
  static TrefftzOptions from_model(const Model& model);
};

/// The result of one radiation solve over the basis.
struct RadiationResult {
  double omega = 0;                   // rad/s (0: rigid-lid limit; +inf: psi = 0 on z = d)
  double wave_number = 0;             // K of (36a), 1/m (0 in the limits)
  Eigen::MatrixXd added_mass;         // A, Q x Q, kg (basis weights in m)
  Eigen::MatrixXd damping;            // B from the near-field pressure integral, kg/s
  Eigen::MatrixXd damping_far_field;  // B = 2 rho omega N0 Re(a_i conj a_k), energy flux, kg/s
  /// a_i: phi_i -> a_i Z_0(z) H1(K r) as r -> infinity, Z_0 = cosh(Kz)/cosh(Kd) (m^2/s per m/s).
  Eigen::VectorXcd far_field_amplitude;
  double residual = 0;             // ||M C - P|| / ||P|| of the solved Galerkin system
  double backward_error = 0;       // ||M C - P|| / (||M|| ||C|| + ||P||)
  double condition = 0;            // s_max / s_min of the scaled Galerkin matrix
  int filtered = 0;                // singular directions with s < 10 lambda (damped by the filter)
  Eigen::VectorXd boundary_error;  // per basis function: rms(d phi/dn - data) / rms(data) on Gamma
  int functions = 0;               // Trefftz functions used (q2 + 1)
  int nodes = 0;                   // quadrature nodes on the wetted surface
};

/// The sectional curves of figures 4-5 (eq. 70) for one basis function and omega.
struct HydroProfile {
  std::vector<double> z;                  // m, 0 < z < d; l2 appears twice (below, then above)
  std::vector<double> radius;             // R_e at that point (one-sided at l2), m
  std::vector<double> trefftz;            // -psi_xi(R_e(z), z), m^2 (added-mass component, eq. 69)
  std::vector<double> damping_component;  // -psibar_xi(R_e(z), z), m^2
  std::vector<double> strip;              // R_e(z) xi(z), m^2 (strip theory, eq. 70 right side)
};

class TrefftzExternal final : public ExternalWater {
 public:
  /// Copies the model, geometry and basis (no references kept). Throws InputError for an unknown variant
  /// or q2 < 1.
  TrefftzExternal(const TowerGeometry& geometry, const BeamBasis& basis, const TrefftzOptions& options);
  TrefftzExternal(const TrefftzExternal&) = delete;  // geometry_ refers to model_
  TrefftzExternal& operator=(const TrefftzExternal&) = delete;

  HydroLevel level() const override { return HydroLevel::Trefftz; }
  Eigen::MatrixXd added_mass(double omega) const override;  // A(omega), kg
  Eigen::MatrixXd damping(double omega) const override;     // B(omega) near field, kg/s
  Eigen::MatrixXd added_mass_zero() const override;         // A(0), rigid lid (cached)
  Eigen::MatrixXd added_mass_infinity() const override;     // A(inf), psi = 0 on z = d (cached)

  /// A and B from one solve at omega > 0 (with every diagnostic); omega = 0 and +inf give the limits.
  RadiationResult radiation(double omega) const;
  /// The same solve with `extra` fields appended as further data columns (ExtraFields.hpp): a result of size
  /// Q + extra.count (the basis first), whose A, B (rows and columns of the fields) and far-field amplitudes
  /// come from the one solve. The fields' breakpoints enter the wetted-surface quadrature, so the basis block
  /// equals radiation(omega) exactly when none lies inside the wetted surface, else to quadrature accuracy.
  RadiationResult radiation(double omega, const ExtraFields& extra) const;
  /// The curves of figures 4-5 on `points` uniform z in (0, d) (plus l2 from both sides) for basis
  /// function `function` (0-based) at omega (0 and +inf allowed).
  HydroProfile hydro_profile(int function, double omega, int points = 200) const;

  const TrefftzOptions& options() const { return options_; }
  int size() const { return basis_.size(); }

 private:
  struct Solved;
  Solved solve(double omega, const ExtraFields* extra = nullptr) const;
  RadiationResult radiation_of(double omega, const ExtraFields* extra) const;
  bool matched() const;  // variant "matched" on a geometry with a caisson roof
  std::pair<std::unique_ptr<trefftz::MatchedSolver>, trefftz::MatchedSolver::Result> solve_matched(
      double omega, Eigen::VectorXd& roof, const ExtraFields* extra = nullptr) const;
  Eigen::MatrixXd mode_data(const std::vector<trefftz::Node>& nodes, const ExtraFields* extra) const;

  Model model_;
  TowerGeometry geometry_;
  BeamBasis basis_;
  TrefftzOptions options_;
  double rho_, g_, d_, r3_;
  Eigen::MatrixXd a_zero_, a_inf_;
};

/// The Trefftz level of ExternalWater (zero matrices when the model has no sea).
std::unique_ptr<ExternalWater> make_trefftz_external(const TowerGeometry& geometry, const BeamBasis& basis,
                                                     const TrefftzOptions& options);

}  // namespace monotower
