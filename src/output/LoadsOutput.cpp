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

}  // namespace monotower
