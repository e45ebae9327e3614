#pragma once
// Output stage: the /ground group of an earthquake run (issue 20): the ground's acceleration, velocity and
// displacement at the samples, the absolute tip response, the ground's energy input, and the prepared record's
// attributes (source, step, scale, baseline, acoustic check). Writes, never computes.
#include "output/Hdf5File.hpp"
#include "statespace/GroundMotionInput.hpp"

namespace monotower {

void write_ground_output(Hdf5File& file, const GroundInput& input, const GroundRunRecord& record);

}  // namespace monotower
