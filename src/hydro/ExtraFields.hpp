#pragma once
// Hydrodynamic-constraint stage: horizontal deformation fields appended to a hydrodynamic solve beside the
// basis functions (SectionHydro's test fields T_V, T_M of a section). Each field gives the solvers exactly
// the data a basis function gives: its horizontal displacement T(z) on the walls (the (46c) wall data, as
// W_i) and its slope T'(z) on a horizontal face at height z (the caisson roof -r T'(l2), the shaft bottom
// -r T'(h1)). The fields need not be smooth: `breakpoints` lists the heights where T jumps, which become
// breakpoints of every quadrature that integrates the data, so that each piece sees smooth data.
#include <functional>
#include <vector>

namespace monotower {

struct ExtraFields {
  int count = 0;
  std::function<void(double z, double* out)> value;  // out[e] = T_e(z), e = 0..count-1
  std::function<void(double z, double* out)> slope;  // out[e] = T_e'(z) (at a horizontal face at z)
  std::vector<double> breakpoints;                   // ascending heights where some T_e jumps, m
};

/// The ascending union of `breaks` and the extra breakpoints (unchanged when there are none).
std::vector<double> with_breakpoints(std::vector<double> breaks, const ExtraFields* extra);

}  // namespace monotower
