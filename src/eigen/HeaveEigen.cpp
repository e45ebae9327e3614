// The heave eigenproblem (40); see HeaveEigen.hpp.
#include "eigen/HeaveEigen.hpp"

#include <cmath>

#include "core/Constants.hpp"
#include "core/Errors.hpp"
#include "eigen/EigenAnalysis.hpp"
#include "structure/SoilSprings.hpp"

namespace monotower {

HeavePeriod heave_period(const TowerGeometry& geometry, const HeaveOptions& options) {
  if (!geometry.model().has_sea())
    return heave_period(geometry, std::function<std::pair<double, double>(double)>{});
  const HeaveRadiation heave(geometry, options);
  return heave_period(geometry, [&](double w) {
    const HeaveRadiationResult r = heave.radiation(w);
    return std::make_pair(r.added_mass, r.damping);
  });
}

HeavePeriod heave_period(const TowerGeometry& geometry,
                         const std::function<std::pair<double, double>(double)>& coefficients) {
  const Model& m = geometry.model();
  HeavePeriod p;
  p.mass = geometry.heave_mass();
  if (!m.soil.heaves()) {
    p.note = m.soil.rigid
                 ? "rigid soil: the tower cannot heave (k3 infinite), no heave period"
                 : "soil.base_stiffness without vertical_stiffness: the base cannot heave, no heave period";
    return p;
  }
  p.soil_stiffness = soil_springs(m.soil).vertical;  // k3 = 4 G_s r4 / (1 - nu_s)   (3)
  const bool paper = m.physics.heave_hydrostatic == HeaveHydrostatic::Paper;
  if (m.has_sea()) {
    const double r2 = geometry.r2(), r3 = geometry.r3();
    const double f = kPi * m.environment.water_density * m.environment.gravity * (r2 * r2 - r3 * r3);  // (16)
    p.hydrostatic_stiffness = paper ? f : -f;
  }
  p.note = paper ? "quasi-static force (16) with the printed sign: k3 + pi rho g (r2^2 - r3^2)"
                 : "quasi-static force (16) with the corrected sign (errata 12): k3 - pi rho g (r2^2 - r3^2)";
  const double kv = p.soil_stiffness + p.hydrostatic_stiffness;
  if (!(kv > 0.0) || !(p.mass > 0.0)) {
    p.note += "; the net vertical stiffness is not positive: no heave period";
    return p;
  }
  const double s0sq = kv / p.mass;  // (40), left side
  p.dry_period = 2.0 * kPi / std::sqrt(s0sq);
  if (!m.has_sea()) {
    p.available = true;
    p.period = p.dry_period;
    p.added_mass = 0.0;
    p.added_mass_ratio = 0.0;
    p.damping = 0.0;
    return p;
  }
  double T = p.dry_period;
  for (int it = 1; it <= 200; ++it) {
    const auto [a33, b33] = coefficients(2.0 * kPi / T);
    const double Tn = 2.0 * kPi * std::sqrt((p.mass + a33) / kv);  // (40) right side
    p.iterations = it;
    p.added_mass = a33;
    p.damping = b33;
    const bool done = std::abs(Tn - T) < 1e-10 * Tn;
    T = Tn;
    if (done) {
      p.available = true;
      p.period = T;
      p.added_mass_ratio = p.added_mass / p.mass;
      return p;
    }
  }
  throw NumericalError("heave_period: the root of (40) did not converge in 200 iterations");
}

HeaveCoefficients heave_coefficients(const EigenAnalysis& an, double omega) {
  HeaveCoefficients c;
  if (an.hydro().has_heave()) {
    const HydroSample s = an.kernel_at(omega);
    c.added_mass = s.a33;
    c.damping = std::isfinite(omega) ? s.b33 : 0.0;
  }
  return c;
}

HeavePeriod heave_eigen(const EigenAnalysis& an) {
  if (an.hydro().has_heave())
    return heave_period(an.geometry(), [&](double w) {
      const HydroSample s = an.heave_at(w);
      return std::make_pair(s.a33, s.b33);
    });
  HeavePeriod p;
  if (!an.model().soil.heaves()) {
    p.note = an.model().soil.rigid ? "rigid soil: no heave period" : "the base cannot heave: no heave period";
    return p;
  }
  p.available = true;
  p.note = "no heave added mass at the strip level (T_c0 = T0)";
  p.dry_period = p.period = an.heave_dry_period();
  p.added_mass = p.added_mass_ratio = 0;
  return p;
}

}  // namespace monotower
