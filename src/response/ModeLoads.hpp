#pragma once
// Response stage: the section loads of each eigenmode (issue 11 item 3, "also from eigen -o for each mode").
// A mode b of (57) at sigma satisfies (K - sigma^2 M_B(sigma)) b = 0 (undamped, sloshing neglected as in
// (57): frozen lid, A(sigma) without B); a coupled mode (b, beta) of (58) satisfies
// K b = sigma^2 (M_B(sigma) b + D^T beta). The loads it carries are the inertia loads of that motion (with
// sigma^2 D[., T] . beta for a coupled mode), per unit modal amplitude:
//   base: the soil reactions V_0 = k2 W(0), M_0 = k4 W'(0) (elastic soil);
//   section z: equilibrium of the part above z (loads/SectionLoads.hpp) at omega = sigma with the
//   hydrodynamic rows of the section test fields (hydro/SectionHydro.hpp: A(sigma) and A_int, no
//   excitation, no damping), and the structural E I W''(z).
// Normalisation: the mode as EigenAnalysis returns it and the eigen table prints it, max |W| = 1 m with
// W(L) >= 0, so the loads are N and N m per metre of the largest modal deflection.
#include <Eigen/Dense>
#include <vector>

#include "eigen/EigenAnalysis.hpp"

namespace monotower {

struct ModeLoads {
  std::vector<double> heights;                     // m
  Eigen::VectorXd base_shear, overturning_moment;  // per mode, N/m, N m/m (zero on rigid soil)
  Eigen::MatrixXd section_shear, section_moment;   // modes x heights, N/m, N m/m (about the section point)
  Eigen::MatrixXd bending_moment;                  // modes x heights, E I W''(z), N m/m
  bool base_loads = false;                         // false on rigid soil
};

/// Throws InputError for a height outside [0, L] (key --height), or (SectionHydro) a contained-liquid
/// level other than trefftz with the liquid above a height.
ModeLoads mode_loads(const EigenAnalysis& analysis, const std::vector<Mode>& modes,
                     const std::vector<double>& heights);

}  // namespace monotower
