#pragma once
// The inputs the frequency-domain hydrodynamics depend on, in one canonical text, and its content key
// (issue 10): the wetted profile, caisson/shaft levels, sea depth, inner level, densities, gravity,
// rigid-vs-elastic soil (it changes the basis), the basis and Trefftz sizes, the quadrature, the solver
// levels, the software version. Not in it (they change no hydrodynamic coefficient): the soil's G_s,
// nu_s, r4 and density, the top body, segment E and density, the physics options.
#include <string>

#include "basis/BeamBasis.hpp"
#include "geometry/TowerGeometry.hpp"
#include "hydro/ExternalWater.hpp"
#include "model/Model.hpp"

namespace monotower {

/// "key = value" lines in a fixed order, numbers with 17 significant digits.
/// geometry, basis: of the model (their quadrature breakpoints and basis nodes enter the text).
std::string canonical_hydro_inputs(const Model& model, const TowerGeometry& geometry, const BeamBasis& basis,
                                   HydroLevel external_level, HydroLevel internal_level);

/// 16 hex digits: FNV-1a 64 of the canonical text (not cryptographic; a cache name and a mismatch
/// check, the full text is compared too).
std::string hydro_content_key(const std::string& canonical_inputs);

/// The first line that differs, as "key = <a> (expected <b>)"; empty when equal.
std::string first_hydro_difference(const std::string& found, const std::string& expected);

}  // namespace monotower
