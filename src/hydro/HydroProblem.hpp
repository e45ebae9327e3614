#pragma once
// The producer of a HydroDatabase: the model's wetted geometry, basis, sloshing modes and the solvers of
// the hydrodynamic-constraint stage (external Trefftz or strip, heave Trefftz, contained liquid), owned
// together (the geometry refers to the model copy held here, so the object never moves: shared_ptr).
// The API the commands and campaigns use:
//   make_hydro_database(model, external, internal)  a fresh database (panels built on demand);
//   hydro_inputs_of(model, external, internal)      the canonical inputs (key = hydro_content_key(...));
//   hydro_solver_factory(...)                        the lazy solver of a database read from a file.
#include <memory>
#include <string>

#include "basis/BeamBasis.hpp"
#include "geometry/TowerGeometry.hpp"
#include "hydro/ExternalWater.hpp"
#include "hydro/HeaveRadiation.hpp"
#include "hydro/HydroDatabase.hpp"
#include "hydro/InternalLiquid.hpp"
#include "model/Model.hpp"
#include "sloshing/SloshingModes.hpp"

namespace monotower {

class HydroProblem {
 public:
  HydroProblem(const Model& model, HydroLevel external, HydroLevel internal);
  HydroProblem(const HydroProblem&) = delete;
  HydroProblem& operator=(const HydroProblem&) = delete;
  /// The internal-liquid matrices and the flags (computed by the constructor; A(0), A(inf), A33(inf) by
  /// solve_limits, when the database first needs them).
  const HydroLimits& limits() const { return limits_; }
  /// The canonical hydro inputs of this problem (HydroInputs.hpp).
  const std::string& inputs() const { return inputs_; }
  /// One fresh solve at omega > 0: A, B (B symmetrised: the near-field integral is symmetric up to
  /// quadrature) and the Haskind X of its far field (TrefftzExcitation.hpp; with sea water at the Trefftz
  /// level); the heave A33, B33, X_3 (0 without heave).
  HydroSample solve_horizontal(double omega) const;
  HeaveSample solve_heave(double omega) const;
  /// A(0), A(inf), A33(inf) into L.
  void solve_limits(HydroLimits& L) const;
  /// Both, as a HydroDatabase solves a panel node.
  HydroSample solve(double omega) const;
  /// The database's producer over this problem (kept alive by the functions).
  static HydroDatabase::Solver solver_of(std::shared_ptr<const HydroProblem> problem);

 private:
  Model model_;
  TowerGeometry geometry_;
  BeamBasis basis_;
  SloshingModes sloshing_;
  std::unique_ptr<ExternalWater> external_;
  std::unique_ptr<HeaveRadiation> heave_;
  HydroLimits limits_;
  std::string inputs_;
};

std::string hydro_inputs_of(const Model& model, HydroLevel external, HydroLevel internal);

/// A solver factory that builds its HydroProblem when first called (a warm database never calls it).
std::function<HydroDatabase::Solver()> hydro_solver_factory(const Model& model, HydroLevel external,
                                                            HydroLevel internal);

/// A fresh database for the model (the limits computed now, the panels on demand).
std::shared_ptr<HydroDatabase> make_hydro_database(const Model& model, HydroLevel external,
                                                   HydroLevel internal);

}  // namespace monotower
