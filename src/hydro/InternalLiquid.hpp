#pragma once
// Hydrodynamic-constraint stage, contained liquid (horizontal motion in Oyz).
// Gives the frequency-independent Stokes-Joukowski part of M_B in (56b):
//   A^int_ij = pi rho_l [ int_{h1}^{h1+h} R_i Omega_{xi_j}(R_i, z) xi_i dz + int_0^{R0} r^2 Omega_{xi_j}(r,
//   h1) dr xi_i'(h1) ]
// and the sloshing coupling D of (54) (Q_s x Q), from Omega_{xi_j} on the mean free surface.
// Levels: "strip" (71): Omega_xi = r xi(z) locally, so A^int = rho_l pi int R_i^2 xi_i xi_j dz, no bottom
// moment; "trefftz" (64)-(65).
#include <Eigen/Dense>
#include <string>

#include "hydro/ExternalWater.hpp"
#include "hydro/ExtraFields.hpp"

namespace monotower {

class TowerGeometry;
class BeamBasis;
class SloshingModes;

struct InternalLiquid {
  HydroLevel level = HydroLevel::None;
  Eigen::MatrixXd added_mass;  // Q x Q, kg
  Eigen::MatrixXd coupling;    // D, Q_s x Q, kg/m (eq. 54 with f_k(r0) = 1)
};

/// Strip level (71); D from Omega_xi = r xi(h1 + h) on the free surface. `extra` appends fields after the
/// basis (ExtraFields.hpp): the matrices are then (Q + E) x (Q + E) and Q_s x (Q + E).
InternalLiquid internal_strip(const TowerGeometry& geometry, const BeamBasis& basis,
                              const SloshingModes& modes, const ExtraFields* extra = nullptr);

}  // namespace monotower
