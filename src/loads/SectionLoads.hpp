#pragma once
// Section-loads stage: the loads engineers design with, from the basis weights of a response.
//  * Foundation: the base shear and overturning moment that the tower transmits to the soil, from the soil
//    reactions of eq. (3) and (when enabled) the foundation dashpots (SoilSprings.hpp):
//      V_0 = k2 W(0) + c_x dW(0)/dt,   M_0 = k4 W'(0) + c_r dW'(0)/dt,
//    in complex amplitudes with the time factor e^{-i omega t}: V_0 = (k2 - i omega c_x) W(0), etc. The check
//    against global equilibrium lives with the response solver (FrequencyResponse.hpp): on elastic soil the
//    basis holds xi_1 = 1 and xi_2 = z / L, and their rows of the equations of motion are the horizontal
//    force balance and the moment balance about the seabed point O of every other load.
//  * Along the shaft: the structural bending moment E I W''(z) of the Ritz solution. W'' of a Ritz basis
//    converges more slowly than W (it meets the natural boundary conditions only weakly); README "Section
//    loads" shows its convergence against the soil moment at z = 0.
#include <Eigen/Dense>
#include <complex>

#include "basis/BeamBasis.hpp"
#include "geometry/TowerGeometry.hpp"
#include "structure/SoilSprings.hpp"

namespace monotower {

struct BaseReaction {
  std::complex<double> shear;   // N (per unit wave amplitude in the frequency domain: N/m)
  std::complex<double> moment;  // N m (N m/m)
};

/// From the complex basis weights b at omega (omega = 0: static); dashpots (c_x, c_r, c_z) may be zero.
BaseReaction base_reaction(const BeamBasis& basis, const SoilSprings& soil, const Eigen::Vector3d& dashpots,
                           const Eigen::VectorXcd& weights, double omega);

/// Shear force and bending moment at a section z by equilibrium of the part above it (issue 11 item 2;
/// this one for dry sections, wet_section_load_above below adds the hydrodynamic rows): with the time factor e^{-i omega t}, the loads on zeta > z are
/// the structural inertia omega^2 m w (and, with physics.rotary_inertia, omega^2 rho I w'), the point masses
/// above z, the top body (M_p, z_Cp, I_p11 as in (56b)), gravity through the N and z_Cp M_p g terms of (56a)
/// and a horizontal tip force P. They are the virtual work of those loads on two test fields, the
/// translation T_V = H(zeta - z) and the rotation T_M = (zeta - z) H(zeta - z) of the part above, written
/// with the integrands of assemble_structure restricted to zeta > z (T_V' = 0: the shear is the horizontal
/// resultant, without the N w' tilt of the axial force):
///   V(z) = omega^2 M[T_V, w] + P,   M(z) = omega^2 M[T_M, w] - G[T_M, w] + P (L - z).
/// At z = 0 on elastic soil T_V = xi_1 and T_M = L xi_2, so V(0), M(0) are the rows of the equations of
/// motion and equal the soil reactions k2 W(0), k4 W'(0). Hydrodynamic loads above z are not included, so
/// this throws InputError unless the sea surface and the contained liquid lie at or below z (wet sections:
/// wet_section_load_above).
struct SectionLoad {
  std::complex<double> shear;   // N (N/m per unit wave amplitude)
  std::complex<double> moment;  // N m, about the section point (z, w(z))
};
SectionLoad section_load_above(const TowerGeometry& geometry, const BeamBasis& basis,
                               const Eigen::VectorXcd& weights, double omega, double z,
                               std::complex<double> tip_force = 0.0);

/// The hydrodynamic rows of the test fields T_V, T_M of one section (hydro/SectionHydro.hpp): impedance
/// rows (external A + (i/omega) B plus contained-liquid A_int) against the basis weights, the excitation
/// X[T] and the sloshing coupling D[., T] against the sloshing amplitudes beta of (58).
struct WetSectionRows {
  Eigen::RowVectorXcd shear_impedance, moment_impedance;                 // Q: kg, kg m
  std::complex<double> shear_excitation = 0.0, moment_excitation = 0.0;  // N/m, N m/m
  Eigen::RowVectorXd shear_coupling, moment_coupling;                    // Q_s: kg/m, kg
};
/// At any section 0 <= z <= L: the dry loads of section_load_above plus the hydrodynamic loads on the part
/// above z, written as the rows of (58) restricted to the test fields (the same signs as the equations of
/// motion: K b = X + omega^2 M_B b + i omega B b + omega^2 D^T beta):
///   V(z) = [dry] + omega^2 Z[T_V] b + omega^2 D[., T_V] . beta + X[T_V],   Z = A + (i/omega) B + A_int,
///   M(z) likewise with T_M.
SectionLoad wet_section_load_above(const TowerGeometry& geometry, const BeamBasis& basis,
                                   const Eigen::VectorXcd& weights, const Eigen::VectorXcd& sloshing,
                                   double omega, double z, const WetSectionRows& rows,
                                   std::complex<double> tip_force = 0.0);
/// The lowest section for section_load_above: max(sea depth, inner liquid level) (0 on a dry tower).
double lowest_dry_section(const TowerGeometry& geometry);

/// E I W''(z) at z (right limit at the basis joints h1, l2), N m.
std::complex<double> bending_moment(const TowerGeometry& geometry, const BeamBasis& basis,
                                    const Eigen::VectorXcd& weights, double z);

}  // namespace monotower
