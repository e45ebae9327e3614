#pragma once
// The exchange files of issue 22 (README "Hydrodynamic data exchange"), written from an ExchangeTable
// (exchange/ExchangeTable.hpp; nothing is computed here but the formats' scalings) and read back into a
// ForeignHydro (exchange/HydroComparison.hpp) for compare-hydro and the tests. Every file goes through a
// temporary name (TemporaryFiles.hpp).
//
// WAMIT (ROOT.1, ROOT.3, ROOT.hst; OpenFAST HydroDyn PotFile = ROOT): no header,
//   .1    PER I J Abar [Bbar]: PER = -1 (omega = 0) and PER = 0 (omega = inf) rows first (4 columns), then
//         the periods 2 pi / omega in descending order (5 columns); every entry that is not exactly 0
//   .3    PER BETA I |Xbar| phase(deg) Re Im: heading 0, every DOF, the same period strings as .1
//   .hst  I J Cbar: every entry of the N x N matrix
//   nondimensional with rho, g, ULEN (WamitScale), WAMIT's time factor e^{+i omega t} (X conjugated).
// BEMIO (WEC-Sim readBEMIOH5.m): /simulation_parameters/{scaled, g, rho, T, w, water_depth, wave_dir},
//   /bem_data/code, /body1/properties/{name, body_number, cg, cb, disp_vol, dof, dof_start, dof_end},
//   /body1/hydro_coeffs/{linear_restoring_stiffness, added_mass/{all, inf_freq}, radiation_damping/{all,
//   impulse_response_fun/{K, t, w}}, excitation/{re, im, mag, phase}}, as MATLAB's h5write leaves them
//   (C order (m, N, Nf)), stored as A/rho, B/(rho omega), K/rho, C/(rho g), X/(rho g) with WAMIT's phase.
// Capytaine (NetCDF-4 layout in HDF5): coordinates omega, radiating_dof, influenced_dof, wave_direction,
//   complex as dimension scales; period, wavenumber, wavelength, freq over omega; scalars g, rho,
//   water_depth, forward_speed; added_mass, radiation_damping (omega, radiating_dof, influenced_dof);
//   excitation_force (complex, omega, wave_direction, influenced_dof) in e^{-i omega t};
//   hydrostatic_stiffness (influenced_dof, radiating_dof).
#include <string>
#include <vector>

#include "exchange/ExchangeTable.hpp"
#include "exchange/HydroComparison.hpp"

namespace monotower {

struct ExchangeFileInfo {
  std::string model_name;  // the body name
  std::string model_file;  // for the files' attributes
  std::string software = "monotower";
};

class Hdf5File;
/// The root attributes both HDF5 layouts carry: software, model_file, body_name, reference_point_z.
void write_exchange_attributes(Hdf5File& file, const ExchangeFileInfo& info, double reference_z);

/// ROOT.1, ROOT.3, ROOT.hst; returns the paths written.
std::vector<std::string> write_wamit(const ExchangeTable& table, const std::string& root, double ulen);
void write_bemio(const ExchangeTable& table, const std::string& path, const ExchangeFileInfo& info);
void write_capytaine(const ExchangeTable& table, const std::string& path, const ExchangeFileInfo& info);

/// WAMIT .1 and .3 (path: ROOT, ROOT.1 or ROOT.3; a missing .3 leaves the excitation empty), dimensional
/// with rho, g, ulen. InputError naming the file and line on a malformed row.
ForeignHydro read_wamit(const std::string& path, double rho, double g, double ulen);
ForeignHydro read_bemio(const std::string& path);
ForeignHydro read_capytaine(const std::string& path);
/// By content: an HDF5 file with /simulation_parameters is BEMIO, with added_mass at the root Capytaine,
/// anything else WAMIT.
ForeignHydro read_foreign_hydro(const std::string& path, double rho, double g, double ulen);

/// The period string of one frequency (".1" and ".3" share it exactly): -1 for omega = 0, 0 for inf.
std::string wamit_period(double omega);

}  // namespace monotower
