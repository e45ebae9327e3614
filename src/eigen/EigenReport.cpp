#include "eigen/EigenReport.hpp"

#include "eigen/HeaveEigen.hpp"

namespace monotower {

EigenReport make_eigen_report(const EigenAnalysis& an, int modes) {
  EigenReport r;
  const auto& m = an.model();
  r.name = m.name;
  r.hydro_external = name_of(m.has_sea() ? an.external().level() : HydroLevel::None, kHydroLevelNames);
  r.hydro_internal = name_of(an.internal().level, kHydroLevelNames);
  r.structural = an.structural_modes(modes);
  if (an.sloshing().count() > 0) r.coupled = an.coupled_modes(modes);
  for (const Mode& c : r.coupled) {  // the kinematic condition on the mean free surface, f_n(r0) = 1
    double wall = 0;
    for (int n = 0; n < an.sloshing().count() && n < c.sloshing.size(); ++n)
      wall += an.sloshing().kappa(n) * c.sloshing(n);
    r.coupled_wall_elevation.push_back(wall);
  }
  for (int k = 0; k < an.sloshing().count(); ++k) r.sloshing_periods.push_back(an.sloshing().period(k));
  r.heave_dry_period = an.heave_dry_period();
  const HeavePeriod hp = heave_eigen(an);
  r.heave_period = hp.period;
  r.heave_added_mass_ratio = hp.added_mass_ratio;
  r.beam_mass = an.geometry().beam_mass();
  r.liquid_mass = an.geometry().liquid_mass();
  r.top_mass = m.top_body.mass;
  r.top_inertia = m.top_body.inertia;
  r.soil = an.structure().soil;
  r.basis_size = an.basis().size();
  return r;
}

}  // namespace monotower
