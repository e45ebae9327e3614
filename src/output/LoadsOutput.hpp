#pragma once
// Output stage: /loads of a time-domain run (statespace/BaseLoads.hpp computes them; this only writes).
#include "output/Hdf5File.hpp"
#include "statespace/BaseLoads.hpp"
#include "statespace/SectionLoadHistory.hpp"

namespace monotower {

/// /loads/base_shear (N) and /loads/overturning_moment (N m) at the samples; nothing on rigid soil.
void write_base_loads(Hdf5File& file, const BaseLoadRows& rows, const BaseLoadRecord& record);

/// /loads/section_heights (m), /loads/section_shear (N) and /loads/section_moment (N m), samples x
/// heights; nothing without [section_loads] heights.
void write_section_loads(Hdf5File& file, const SectionLoadRows& rows, const SectionLoadRecord& record);

}  // namespace monotower
