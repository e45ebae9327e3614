#pragma once
// Model file stage, the structural additions of issue 13: [[tower.point_mass]] and [tower.sections]
// (README, "Section tables and point masses"). Both read after tower.length and tower.profile.
#include "model/Model.hpp"
#include "model/TomlAccess.hpp"

namespace monotower {

/// [[tower.point_mass]] z (0 <= z <= L), mass > 0, inertia >= 0 (default 0).
void read_point_masses(const TomlReader& r, Tower& tower);

/// [tower.sections]: interpolation ("linear" | "stepwise", required), the equal-length arrays z (0 .. L,
/// non-decreasing, a z at most twice), mass_per_length > 0, bending_stiffness > 0, optional
/// rotary_inertia >= 0 and outer_diameter (must equal 2 R_e of the profile: the profile defines the wetted
/// surface); or, instead of the arrays, file = "table.csv" (relative to the model file's folder; CsvTable.hpp)
/// whose header names the same columns (bending_stiffness may be called EI, rotary_inertia
/// rotary_inertia_per_length), SI units.
void read_section_table(const TomlReader& r, Tower& tower);

}  // namespace monotower
