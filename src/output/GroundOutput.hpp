#pragma once
// Output stage: the /ground group of an earthquake run (issue 20): the ground's acceleration, velocity and
// displacement at the samples, the absolute tip response, the ground's energy input, and the prepared record's
// attributes (source, step, scale, baseline, acoustic check). Writes, never computes.
#include "output/Hdf5File.hpp"
#include "statespace/GroundMotionInput.hpp"

namespace monotower {

/// The rows of ground/ResponseSpectrum as the 1-D datasets period, damping, psa, psv, sd under `group` ("" for
/// the root), with units; `of` ends each description (what the spectrum is of).
void write_spectrum_rows(Hdf5File& file, const std::string& group,
                         const std::vector<ground::SpectrumRow>& rows, const std::string& of);

void write_ground_output(Hdf5File& file, const GroundInput& input, const GroundRunRecord& record);

}  // namespace monotower
