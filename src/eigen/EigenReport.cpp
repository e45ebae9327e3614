#include "eigen/EigenReport.hpp"

#include <cstdio>

#include "eigen/HeaveEigen.hpp"

namespace monotower {

EigenReport make_eigen_report(const EigenAnalysis& an, int modes, const EigenAnalysis* richer) {
  EigenReport r;
  const auto& m = an.model();
  r.name = m.name;
  r.direction = m.tower.direction;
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
  r.basis_note = basis_choice_note(m);
  const std::string& merged = an.geometry().mesh_note();
  if (!merged.empty()) r.basis_note += (r.basis_note.empty() ? "" : "; ") + merged;
  r.dry = !m.has_sea() && !m.has_liquid();
  if (richer) r.errors = estimate_period_errors(an, r.structural, r.coupled, r.heave_period, *richer);
  return r;
}

std::vector<std::string> discretisation_warnings(const EigenReport& r, const Model& m, double max_error) {
  std::vector<std::string> out;
  if (!r.errors.present) return out;
  const bool paper = resolved_basis(m) == BasisKind::Paper;
  const std::string beam =
      paper ? "raise discretisation.beam_functions (or set discretisation.basis = \"elements\")"
            : "lower discretisation.element_max_length or raise discretisation.element_degree";
  auto check = [&](const std::string& what, double period, double e, const std::string& change) {
    if (!(e > max_error)) return;  // NaN (nothing to estimate) passes
    char line[512];
    std::snprintf(line, sizeof line,
                  "%s: %s (T = %.6g s): estimated discretisation error %.1e > %.1e (--max-error): ",
                  m.source_file.c_str(), what.c_str(), period, e, max_error);
    out.push_back(line + change);
  };
  for (std::size_t k = 0; k < r.structural.size() && k < r.errors.structural.size(); ++k)
    check("structural mode " + std::to_string(k + 1), r.structural[k].period, r.errors.structural[k],
          beam + (m.has_sea() ? "; or raise discretisation.external_trefftz" : ""));
  for (std::size_t k = 0; k < r.coupled.size() && k < r.errors.coupled.size(); ++k)
    check("coupled mode " + std::to_string(k + 1), r.coupled[k].period, r.errors.coupled[k],
          r.coupled[k].kind == "structural"
              ? beam + "; or raise discretisation.internal_trefftz"
              : "raise discretisation.sloshing_modes and discretisation.internal_trefftz; or " + beam);
  for (std::size_t k = 0; k < r.sloshing_periods.size() && k < r.errors.sloshing.size(); ++k)
    check("sloshing mode " + std::to_string(k + 1), r.sloshing_periods[k], r.errors.sloshing[k],
          "raise discretisation.internal_trefftz");
  check("heave T_c0", r.heave_period, r.errors.heave, "raise discretisation.heave_trefftz");
  return out;
}

}  // namespace monotower
