#pragma once
// Hydrodynamic-constraint stage, external sea water, vertical (heave) motion: Faltinsen & Timokha (2016)
// section 3, eqs. (33)-(39) and (41); the heave period of (40) is eigen-stage work (eigen/HeaveEigen.hpp).
//
// Takes the wetted surface of the bottom-standing tower and the soil, masses and quasi-static force;
// gives the heave added mass A33(omega) and radiation damping B33(omega) from one complex outgoing-wave
// Trefftz solution (errata 6, 7)
//   phi_0 = sum_{j=0}^{q3} C_j phi_j,  phi_0 = Z_0(z) H0(K r)/H0(K r3),  phi_j = cos(K_j z) K_0(K_j
//   r)/K_0(K_j r3)
// (the complex form of (35a)/(35b)) with the Galerkin system (38) for the body data (37a):
//   d phi/dn = -R_e'/sqrt(1 + R_e'^2) on the wall S1 (l2 < z < d), 1 on the roof S2, 0 on the caisson wall
//   S3,
// and A33 + (i/omega) B33 = -2 pi rho_w \int_Gamma phi g r dl = -2 pi rho_w sum_j C_j p_j   (41),
// B33 also from the far field (energy flux). The dry period T0 and the heave period T_c0 of (40):
//   sigma0^2 = k_v / M,  sigma_c0^2 = k_v / (M + A33(sigma_c0)),  M = M_p + M_b + M_l,
//   k_v = k3 - pi rho_w g (r2^2 - r3^2)   (errata 12, physics.heave_hydrostatic = "destabilising", default)
//   k_v = k3 + pi rho_w g (r2^2 - r3^2)   (as printed in (16)/(32), heave_hydrostatic = "paper"),
// k3 = 4 G_s r4 / (1 - nu_s) (eq. 3). A33(omega) grows without bound as omega -> 0 in finite depth (the
// propagating term behaves like log(K r)): there is no heave A(0). Rigid soil: no heave period.
#include <cmath>
#include <complex>
#include <functional>
#include <string>
#include <utility>

#include "geometry/TowerGeometry.hpp"
#include "model/Model.hpp"

namespace monotower {

struct HeaveOptions {
  int q3 = 30;                    // evanescent terms
  int quadrature_points = 16;     // Gauss points per piece of the wetted surface
  double max_piece = 10.0;        // m
  double regularisation = 1e-11;  // Tikhonov filter lambda / s_max of the scaled Galerkin system
  /// "matched" (default): two subdomains matched at r = r2 above the caisson roof (trefftz::MatchedSolver),
  /// which converges where (35a) does not (falls back to "single" on a geometry without a roof);
  /// "single": the single-domain sum (35a) with the Galerkin system (38), as the paper (README, "Decisions").
  std::string method = "matched";
  /// q3 = discretisation.heave_trefftz, quadrature_points, quadrature_max_piece of the model.
  static HeaveOptions from_model(const Model& model);
};

struct HeaveRadiationResult {
  double omega = 0;                          // rad/s (+inf: psi = 0 on z = d)
  double wave_number = 0;                    // K of (36a), 1/m
  double added_mass = 0;                     // A33, kg (41)
  double damping = 0;                        // B33 near field (pressure integral), kg/s
  double damping_far_field = 0;              // B33 = 4 rho omega N0 |a|^2 (energy flux), kg/s
  std::complex<double> far_field_amplitude;  // a: phi -> a Z_0(z) H0(K r), m^2/s per m/s
  double residual = 0, backward_error = 0, condition = 0;
  int filtered = 0;  // of the Galerkin solve (ExternalTrefftz.hpp): singular directions damped by the filter
  double boundary_error = 0;  // rms(d phi/dn - data) / rms(data) on the wetted surface
};

class HeaveRadiation {
 public:
  /// Copies the model (no references kept). Throws InputError when the model has no sea.
  explicit HeaveRadiation(const TowerGeometry& geometry, const HeaveOptions& options = {});
  HeaveRadiation(const HeaveRadiation&) = delete;  // geometry_ refers to model_
  HeaveRadiation& operator=(const HeaveRadiation&) = delete;

  /// omega > 0 (rad/s) or +inf (A33(inf), psi = 0 on z = d).
  HeaveRadiationResult radiation(double omega) const;
  double added_mass(double omega) const { return radiation(omega).added_mass; }  // A33, kg
  double damping(double omega) const { return radiation(omega).damping; }        // B33, kg/s

 private:
  Model model_;
  TowerGeometry geometry_;
  HeaveOptions options_;
};

}  // namespace monotower
