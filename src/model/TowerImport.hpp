#pragma once
// Model file stage: the tower descriptions of the wind-energy tools, read into a monotower model file
// (`monotower import`; README, "Importing BModes and ElastoDyn towers" gives the conventions and the
// decisions, each with its source).
//   BModes v3.00 (Bir 2007, NREL/CP-500-41577; source old-NWTC/BModes): the main input file (beam_type 2,
//     radius, hub_rad, the tip-mass block, sec_props_file, the property multipliers, the tower-support
//     block) or its section-property file alone (a title line, "n_secs", a blank line, a header and a units
//     line, then per section sec_loc (fraction of the flexible length), str_tw, tw_iner, mass_den (kg/m),
//     flp_iner, edge_iner (kg m), flp_stff, edge_stff (N m^2), tor_stff, axial_stff, cg_offst, sc_offst,
//     tc_offst), interpolated linearly between sections.
//   OpenFAST ElastoDyn: the tower file ("value Name - description" lines NTwInpSt, AdjTwMa, AdjFASt, AdjSSSt,
//     FAStTunr, SSStTunr, then after DISTRIBUTED TOWER PROPERTIES two header lines and NTwInpSt rows HtFract,
//     TMassDen, TwFAStif, TwSSStif), linear between stations, and optionally the main file with the
//     rotor-nacelle assembly (model/RotorNacelle.hpp) and Gravity.
#include <string>
#include <vector>

#include "model/Model.hpp"

namespace monotower {

struct ImportedTower {
  std::string name;
  std::string source;     // what was read, for the file header
  std::string direction;  // "fore-aft" | "side-side" (tower.direction)
  double length = 0;      // flexible length, m
  double gravity = 9.80665;
  std::vector<double> z, mass_per_length, bending_stiffness, rotary_inertia;  // rotary may be empty
  double top_mass = 0, top_cg = 0, top_inertia = 0;                           // kg, m, kg m^2 (eq. 4)
  BaseSupport base;                   // base.present: the base stands on a matrix; otherwise clamped
  std::vector<std::string> notes;     // comments for the model file
  std::vector<std::string> warnings;  // one line each, for the user (stderr)
};

/// "fa" | "ss" (also "fore-aft", "side-side"; BModes' section-file form also "flap" = fa, "edge" = ss).
/// InputError naming `file` otherwise.
std::string import_direction(const std::string& file, const std::string& given, bool bmodes);

struct BmodesOptions {
  double length = 0;  // m: required with a section file; with a main file it must agree (or be 0)
  std::string direction = "fa";
  double top_mass = 0, top_cg = 0, top_inertia = 0;  // section-file form only
  double gravity = 9.80665;                          // m/s^2 written to the model (BModes itself uses 0)
  /// "file": cm_loc and cm_axial as the file labels them; "bmodes-v3": as BModes v3.00 reads them
  /// (cm_axial's line into cm_loc, cm_axial = 0; BModes.f90 line 448), to reproduce its outputs.
  std::string tip_reading = "file";
};

struct ElastodynOptions {
  std::string main_file;  // optional: TowerHt, TowerBsHt, the rotor-nacelle assembly, Gravity
  double length = 0;      // m; needed without main_file, must agree with it otherwise (or be 0)
  std::string direction = "fa";
  double rotor_mass = 0;  // kg at the hub, without main_file's blade files only (legacy)
  /// "locked": the rotor cannot spin (generator locked), its inertia about the shaft counts in side-side;
  /// "free": it spins freely, that inertia is left out.
  std::string rotor = "locked";
  double gravity = 0;  // m/s^2; 0: the main file's Gravity (9.80665 when it has none, with a warning)
};

/// Throws InputError naming the file, the line or key, the value and the rule.
ImportedTower import_bmodes(const std::string& path, const BmodesOptions& options);
ImportedTower import_elastodyn(const std::string& tower_file, const ElastodynOptions& options);

/// The monotower model file (TOML) of an imported tower: a dry tower (no sea) clamped at its base or on the
/// imported base matrix, the table as [tower.sections] interpolation = "linear", the "elements" basis, a
/// nominal tube profile of outer radius `outer_radius` (the profile defines only the wetted surface and the
/// shaft). With `sections_file` (a path relative to the model file's folder) the table is referred to as
/// file = "..." instead of inline arrays; its content is imported_sections_csv(tower).
std::string imported_model_toml(const ImportedTower& tower, double outer_radius,
                                const std::string& sections_file = "");

/// The section table as a [tower.sections] CSV file (model/CsvTable.hpp): a comment, the header
/// z, mass_per_length, bending_stiffness[, rotary_inertia], one row per station, 17 significant digits.
std::string imported_sections_csv(const ImportedTower& tower);

/// Checks shared by both importers: stations as fractions 0 .. 1, sorted; m, EI > 0; rho I >= 0.
void check_imported_table(const std::string& file, const std::vector<std::size_t>& rows,
                          const ImportedTower& tower, const std::vector<double>& fraction);

}  // namespace monotower
