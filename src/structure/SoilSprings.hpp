#pragma once
// Soil stiffnesses of a rigid circular fundament on an elastic half-space, eq. (3):
//   k1,2 = 8 G_s r4 / (2 - nu_s),  k3 = 4 G_s r4 / (1 - nu_s),  k4,5 = 8 G_s r4^3 / (3 (1 - nu_s)).
#include <Eigen/Core>
#include <cmath>

#include "model/Model.hpp"

namespace monotower {

struct SoilSprings {
  bool rigid = false;
  double horizontal = 0.0;  // k2, N/m
  double vertical = 0.0;    // k3, N/m
  double rocking = 0.0;     // k4, N m/rad
};

inline SoilSprings soil_springs(const Soil& s) {
  SoilSprings k;
  k.rigid = s.rigid;
  if (s.rigid) return k;
  const double G = s.shear_modulus, nu = s.poisson_ratio, r = s.foundation_radius;
  k.horizontal = 8.0 * G * r / (2.0 - nu);
  k.vertical = 4.0 * G * r / (1.0 - nu);
  k.rocking = 8.0 * G * r * r * r / (3.0 * (1.0 - nu));
  return k;
}

/// Frequency-independent radiation dashpots of the same rigid circular foundation (lumped-parameter
/// analogs, Richart, Hall & Woods 1970, "Vibrations of Soils and Foundations", ch. 10; Lysmer's analog
/// for vertical, Hall's for horizontal and rocking motion), V_s = sqrt(G_s / rho_s):
///   c_x = 4.6 / (2 - nu) rho_s V_s r^2,  c_r = 0.4 / (1 - nu) rho_s V_s r^4,  c_z = 3.4 / (1 - nu) rho_s V_s
///   r^2.
/// Returns (c_x N s/m, c_r N m s/rad, c_z N s/m); zeros for a rigid soil.
inline Eigen::Vector3d soil_dashpots(const Soil& s) {
  if (s.rigid) return Eigen::Vector3d::Zero();
  const double nu = s.poisson_ratio, r = s.foundation_radius;
  const double rho_vs = s.density * std::sqrt(s.shear_modulus / s.density);  // rho_s V_s = sqrt(G rho)
  return Eigen::Vector3d(4.6 / (2.0 - nu) * rho_vs * r * r, 0.4 / (1.0 - nu) * rho_vs * r * r * r * r,
                         3.4 / (1.0 - nu) * rho_vs * r * r);
}

}  // namespace monotower
