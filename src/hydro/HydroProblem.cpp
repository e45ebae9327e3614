#include "hydro/HydroProblem.hpp"

#include <limits>

#include "hydro/ExternalTrefftz.hpp"
#include "hydro/HydroFactory.hpp"
#include "hydro/HydroInputs.hpp"
#include "hydro/TrefftzExcitation.hpp"

namespace monotower {

HydroProblem::HydroProblem(const Model& model, HydroLevel external, HydroLevel internal)
    : model_(model),
      geometry_(model_),
      basis_(model_),
      sloshing_(geometry_, model_.has_liquid() ? model_.discretisation.sloshing_modes : 0) {
  inputs_ = canonical_hydro_inputs(model_, geometry_, basis_, external, internal);
  limits_.internal = make_internal(geometry_, basis_, sloshing_, internal);
  external_ = make_external(geometry_, basis_, external);
  limits_.level = external_->level();
  limits_.q = basis_.size();
  limits_.frequency_dependent = external == HydroLevel::Trefftz && model_.has_sea();
  // The Haskind X of the same solves: only the Trefftz solver gives the far field, only sea water a wave.
  limits_.excitation = limits_.frequency_dependent;
  if (limits_.excitation)
    limits_.excitation_phase = {geometry_.r3(), model_.environment.gravity, model_.environment.sea_depth};
  if (external == HydroLevel::Trefftz && model_.has_sea() && model_.soil.heaves()) {
    heave_ = std::make_unique<HeaveRadiation>(geometry_, HeaveOptions::from_model(model_));
    limits_.heave = true;
  }
}

HydroSample HydroProblem::solve_horizontal(double omega) const {
  HydroSample s;
  s.omega = omega;
  if (const auto* t = dynamic_cast<const TrefftzExternal*>(external_.get())) {
    const RadiationResult r = t->radiation(omega);  // A and B from one solve
    s.A = r.added_mass;
    s.B = 0.5 * (r.damping + r.damping.transpose());
    if (limits_.excitation) {
      const auto& e = model_.environment;
      s.X = haskind_horizontal(r, e.water_density, e.gravity, e.sea_depth);  // same solve, no extra work
    }
  } else {
    s.A = external_->added_mass(omega);
    s.B = external_->damping(omega);
  }
  return s;
}

HeaveSample HydroProblem::solve_heave(double omega) const {
  HeaveSample out;
  if (!heave_) return out;
  const HeaveRadiationResult h = heave_->radiation(omega);
  out.a33 = h.added_mass;
  out.b33 = h.damping;
  const auto& e = model_.environment;
  if (limits_.excitation) out.x3 = haskind_heave(h, e.water_density, e.gravity, e.sea_depth);
  return out;
}

HydroSample HydroProblem::solve(double omega) const {
  HydroSample s = solve_horizontal(omega);
  const HeaveSample h = solve_heave(omega);
  s.a33 = h.a33;
  s.b33 = h.b33;
  s.x3 = h.x3;
  return s;
}

void HydroProblem::solve_limits(HydroLimits& L) const {
  L.added_mass_zero = external_->added_mass_zero();
  L.added_mass_infinity = external_->added_mass_infinity();
  L.heave_added_mass_infinity =
      heave_ ? heave_->radiation(std::numeric_limits<double>::infinity()).added_mass : 0.0;
}

HydroDatabase::Solver HydroProblem::solver_of(std::shared_ptr<const HydroProblem> p) {
  HydroDatabase::Solver f;
  f.horizontal = [p](double w) { return p->solve_horizontal(w); };
  f.heave = [p](double w) { return p->solve_heave(w); };
  f.limits = [p](HydroLimits& L) { p->solve_limits(L); };
  return f;
}

std::string hydro_inputs_of(const Model& model, HydroLevel external, HydroLevel internal) {
  const TowerGeometry geometry(model);
  return canonical_hydro_inputs(model, geometry, BeamBasis(model), external, internal);
}

std::function<HydroDatabase::Solver()> hydro_solver_factory(const Model& model, HydroLevel external,
                                                            HydroLevel internal) {
  return [model, external, internal]() -> HydroDatabase::Solver {
    return HydroProblem::solver_of(std::make_shared<const HydroProblem>(model, external, internal));
  };
}

std::shared_ptr<HydroDatabase> make_hydro_database(const Model& model, HydroLevel external,
                                                   HydroLevel internal) {
  auto p = std::make_shared<const HydroProblem>(model, external, internal);
  const HydroDatabase::Solver solve = HydroProblem::solver_of(p);
  return std::make_shared<HydroDatabase>(p->inputs(), p->limits(), [solve] { return solve; });
}

}  // namespace monotower
