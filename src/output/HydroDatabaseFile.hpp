#pragma once
// The HydroDatabase on disk (the `hydro` command's file and the cache entries; issue 10), HDF5:
//   /database/panels        P x 3 (lo, hi, n_i): rad/s, rad/s and the panel's number of Chebyshev points
//   /database/omega         sum n_i + E node frequencies (the E exact samples last), rad/s
//   /database/added_mass    (sum n_i + E) x Q^2, row-major Q x Q per row, kg
//   /database/damping       (sum n_i + E) x Q^2, kg/s
//   /database/heave_added_mass, /database/heave_damping   sum n_i + E, kg and kg/s
//   /database/excitation_real, /excitation_imag   (sum n_i + E) x Q, the Haskind X_k(omega), N/m, and
//   /database/heave_excitation   (sum n_i + E) x 2 (real, imaginary), X_3, N/m: only when the attribute
//                                excitation = "true" (sea water, Trefftz level; format 3 on)
//   /database/added_mass_zero, /database/added_mass_infinity   Q x Q, kg
//   /database/heave_added_mass_infinity (1), /database/internal/added_mass (Q x Q), /internal/coupling
//   attributes on /database: format, inputs (the canonical hydro inputs, TOML-like), content_key,
//   software_version, level, internal_level, heave, frequency_dependent, first_nodes, max_nodes,
//   omega_min, octaves, excitation,
//   the tolerances. An older format (1, 2: no X) is refused as "another format" (the cache recomputes).
// Reading checks the key against the model's; a mismatch is an InputError naming the first differing
// input; an unreadable file is an InputError (the cache recomputes instead, CLI).
#include <memory>
#include <string>

#include "hydro/HydroDatabase.hpp"

namespace monotower {

class Hdf5File;

/// Writes the database into an open output file (the caller commits).
void write_hydro_database(Hdf5File& file, const HydroDatabase& db);

/// Reads a database; expected_inputs: the model's canonical inputs (a differing file is refused);
/// make_solver: for octaves the file does not hold.
std::shared_ptr<HydroDatabase> read_hydro_database(const std::string& path,
                                                   const std::string& expected_inputs,
                                                   std::function<HydroDatabase::Solver()> make_solver);

}  // namespace monotower
