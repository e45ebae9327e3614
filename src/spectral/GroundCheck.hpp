#pragma once
// The check that fits an earthquake run (issue 20, simulate --verify / verify): the energy balance of the
// motion relative to the ground, from the file alone,
//   W_g(t) = T(t) + V(t) + D(t)   (from rest),
// /energy/ground_work against /energy/kinetic + /energy/potential + /energy/radiated (the last holds the
// dissipated and radiated work), at every sample. Both sides are trapezoid integrals on the samples, so they
// agree to O((omega h)^2 / 12) of the energy at the response's frequencies omega and sample interval h:
// measured 1.1e-3 (scenarios/draugen-earthquake.toml) and 6.3e-3 (monopile-earthquake) at h = 0.01 s.
// Tolerance kGroundEnergyTolerance of the peak |W_g|.
#include <string>

namespace monotower::spectral {

constexpr double kGroundEnergyTolerance = 0.01;

struct GroundCheckReport {
  double residual = 0;   ///< max |W_g - (T + V + D)| / max |W_g|
  double peak_work = 0;  ///< J
  double time = 0;       ///< s, where the residual is largest
  bool passed = false;
};

/// InputError (exit 2) when the file has no ground-motion energy (not an earthquake run).
GroundCheckReport check_ground(const std::string& path);

}  // namespace monotower::spectral
