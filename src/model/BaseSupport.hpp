#pragma once
// Model file stage: [soil] base_stiffness and its companions (issue 19; README, "Importing BModes and
// ElastoDyn towers"): the foundation as a coupled lateral-rocking matrix at the tower base z = 0.
//   base_stiffness = [[K11, K15], [K15, K55]]   N/m, N/rad, N m/rad; positive definite
//   base_damping = [[C11, C15], [C15, C55]]     optional, positive semi-definite
//   base_added_mass = [[A11, A15], [A15, A55]]  optional, kg, kg m, kg m^2; positive semi-definite
//   base_mass, base_centre_of_mass, base_inertia  optional: kg; z_c (m) of its centre of mass from the base
//                                               (negative below); kg m^2 about that centre
//   vertical_stiffness                          optional, N/m (absent: the base cannot heave)
// They replace shear_modulus, poisson_ratio and foundation_radius (giving both is an error).
#include "model/Model.hpp"
#include "model/TomlAccess.hpp"

namespace monotower {

/// Reads the keys above into soil.base (soil.base.present when base_stiffness is given).
void read_base_support(const TomlReader& r, Soil& soil);

/// True when a base matrix key other than base_stiffness is given (they need base_stiffness).
bool has_base_support_keys(const TomlReader& r);

}  // namespace monotower
