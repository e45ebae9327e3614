#pragma once
// Modal-matrix stage, structural part: over the basis xi_k,
//   M_A (56a): int (E I xi'' zeta'' - N xi' zeta') dz - z_Cp M_p g xi'(L) zeta'(L) + k2 xi(0) zeta(0) + k4
//   xi'(0) zeta'(0) (errata 1: -N, compression softens; model.physics.axial_sign = "paper" gives the printed
//   +N), M_B, structural and top-body part of (56b): int rho_b S_b xi zeta dz + M_p xi(L) zeta(L) + M_p z_Cp
//   (xi'(L) zeta(L) + xi(L) zeta'(L)) + I_p11 xi'(L) zeta'(L),
//   plus, per point mass, M xi(z_p) zeta(z_p) + J xi'(z_p) zeta'(z_p), and with physics.rotary_inertia the
//   Rayleigh term int rho I xi' zeta' dz. E I, rho_b S_b, rho I come from TowerGeometry (tube or section
//   table). With [soil] base_stiffness the soil terms are K11 xi(0) zeta(0) + K15 (xi(0) zeta'(0) + xi'(0)
//   zeta(0)) + K55 xi'(0) zeta'(0), and M_B gets the support's mass, inertia and added mass in the same form.
#include <Eigen/Dense>

#include "structure/SoilSprings.hpp"

namespace monotower {

class TowerGeometry;
class BeamBasis;

struct StructuralMatrices {
  Eigen::MatrixXd stiffness;  // M_A, N/m (weights in m)
  Eigen::MatrixXd mass;       // structural + top-body part of M_B, kg
  Eigen::MatrixXd geometric;  // the N and z_Cp M_p g terms alone (already inside stiffness), N/m
  SoilSprings soil;
};

StructuralMatrices assemble_structure(const TowerGeometry& geometry, const BeamBasis& basis);

}  // namespace monotower
