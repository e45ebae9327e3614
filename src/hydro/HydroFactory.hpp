#pragma once
// Chooses the hydrodynamic level of each constraint by name ("strip" | "trefftz").
#include <memory>
#include <string>

#include "hydro/ExternalWater.hpp"
#include "hydro/InternalLiquid.hpp"

namespace monotower {

class TowerGeometry;
class BeamBasis;
class SloshingModes;

/// Throws InputError for an unknown level.
InternalLiquid make_internal(const TowerGeometry& geometry, const BeamBasis& basis,
                             const SloshingModes& modes, const std::string& level);
std::unique_ptr<ExternalWater> make_external(const TowerGeometry& geometry, const BeamBasis& basis,
                                             const std::string& level);

}  // namespace monotower
