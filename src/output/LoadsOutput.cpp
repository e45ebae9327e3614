// Writes /loads of a time-domain run; see LoadsOutput.hpp.
#include "output/LoadsOutput.hpp"

namespace monotower {

void write_base_loads(Hdf5File& f, const BaseLoadRows& rows, const BaseLoadRecord& r) {
  if (!rows.available) return;
  f.write("/loads/base_shear", r.shear, "N", "base shear V_0 from the soil reactions (statespace/BaseLoads)");
  f.write("/loads/overturning_moment", r.moment, "N m",
          "overturning moment M_0 about the seabed point O from the soil reactions");
  f.attribute("/loads/base_shear", "note", rows.note);
}

void write_section_loads(Hdf5File& f, const SectionLoadRows& rows, const SectionLoadRecord& r) {
  if (rows.heights.empty()) return;
  f.write("/loads/section_heights", rows.heights, "m", "[section_loads] heights z of the sections");
  f.write("/loads/section_shear", r.shear, "N",
          "shear force at each section (columns: section_heights) by equilibrium of the part above: "
          "inertia, gravity and point loads (statespace/SectionLoadHistory)");
  f.write("/loads/section_moment", r.moment, "N m",
          "bending moment about each section point by equilibrium of the part above");
}

}  // namespace monotower
