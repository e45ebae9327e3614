#pragma once
// Soil stiffnesses of a rigid circular fundament on an elastic half-space, eq. (3):
//   k1,2 = 8 G_s r4 / (2 - nu_s),  k3 = 4 G_s r4 / (1 - nu_s),  k4,5 = 8 G_s r4^3 / (3 (1 - nu_s)),
// or the coupled base matrix [K11 K15; K15 K55] of [soil] base_stiffness (k2 = K11, k4 = K55, coupling =
// K15, k3 = vertical_stiffness).
#include <cmath>

#include "model/Model.hpp"

namespace monotower {

struct SoilSprings {
  bool rigid = false;
  double horizontal = 0.0;  // k2, N/m
  double vertical = 0.0;    // k3, N/m
  double rocking = 0.0;     // k4, N m/rad
  double coupling = 0.0;    // K15, N/rad (0 on the half-space)
  bool matrix = false;      // from [soil] base_stiffness
  BaseMatrix damping;       // [soil] base_damping: constant C11, C15, C55 (zero on the half-space)
};

inline SoilSprings soil_springs(const Soil& s) {
  SoilSprings k;
  k.rigid = s.rigid;
  if (s.rigid) return k;
  if (s.base.present) {
    k.matrix = true;
    k.horizontal = s.base.stiffness.a11, k.coupling = s.base.stiffness.a15, k.rocking = s.base.stiffness.a55;
    k.vertical = s.base.vertical_stiffness;
    k.damping = s.base.damping;
    return k;
  }
  const double G = s.shear_modulus, nu = s.poisson_ratio, r = s.foundation_radius;
  k.horizontal = 8.0 * G * r / (2.0 - nu);
  k.vertical = 4.0 * G * r / (1.0 - nu);
  k.rocking = 8.0 * G * r * r * r / (3.0 * (1.0 - nu));
  return k;
}

}  // namespace monotower
