#pragma once
// Model file stage: the tower descriptions of the wind-energy tools, read into a monotower model file
// (`monotower import`; README, "Importing BModes and ElastoDyn towers" gives the conventions).
//   BModes section-property file (Bir 2007, NREL/CP-500-41577; its tower examples): a title line, "n_secs",
//     a blank line, a header and a units line, then per section sec_loc (fraction of the flexible length),
//     str_tw, tw_iner, mass_den (kg/m), flp_iner, edge_iner (kg m), flp_stff, edge_stff (N m^2), tor_stff,
//     axial_stff, cg_offst, sc_offst, tc_offst. BModes interpolates linearly between sections.
//   OpenFAST ElastoDyn tower file: "value Name - description" lines (NTwInpSt, AdjTwMa, AdjFASt, AdjSSSt),
//     then after the DISTRIBUTED TOWER PROPERTIES line two header lines and NTwInpSt rows HtFract (-),
//     TMassDen (kg/m), TwFAStif, TwSSStif (N m^2); ElastoDyn interpolates linearly to its tower nodes and
//     multiplies by the adjustment factors. The main ElastoDyn file gives TowerHt, TowerBsHt and the
//     tower-top masses YawBrMass, NacMass (at NacCMxn, NacCMzn above the yaw bearing), HubMass (at the hub,
//     Twr2Shft + OverHang sin(ShftTilt) above it).
#include <string>
#include <vector>

namespace monotower {

struct ImportedTower {
  std::string name;
  std::string source;  // what was read, for the file header
  double length = 0;   // flexible length, m
  std::vector<double> z, mass_per_length, bending_stiffness, rotary_inertia;  // rotary may be empty
  double top_mass = 0, top_cg = 0, top_inertia = 0;                           // kg, m, kg m^2
  std::vector<std::string> notes;                                             // comments for the file
};

struct BmodesOptions {
  double length = 0;               // m (BModes main file: radius - hub_rad of a tower, the flexible length)
  std::string direction = "flap";  // "flap" | "edge": which stiffness and rotary inertia
  double top_mass = 0, top_cg = 0, top_inertia = 0;
};

struct ElastodynOptions {
  std::string main_file;         // optional: TowerHt, TowerBsHt and the tower-top masses
  double length = 0;             // m; needed without main_file
  std::string direction = "fa";  // "fa" (fore-aft) | "ss" (side-to-side)
  double rotor_mass = 0;  // kg, the blades (they are in the blade files, not the main file), at the hub
};

/// Throws InputError naming the file, the line or key, the value and the rule.
ImportedTower import_bmodes(const std::string& path, const BmodesOptions& options);
ImportedTower import_elastodyn(const std::string& tower_file, const ElastodynOptions& options);

/// The monotower model file (TOML) of an imported tower: a dry clamped tower (no sea, rigid soil), the table
/// as [tower.sections] interpolation = "linear", the "elements" basis, a nominal tube profile of outer
/// radius `outer_radius` (the profile defines only the wetted surface and the shaft). With `sections_file`
/// (a path relative to the model file's folder) the table is referred to as file = "..." instead of inline
/// arrays; its content is imported_sections_csv(tower).
std::string imported_model_toml(const ImportedTower& tower, double outer_radius,
                                const std::string& sections_file = "");

/// The section table as a [tower.sections] CSV file (model/CsvTable.hpp): a comment, the header
/// z, mass_per_length, bending_stiffness[, rotary_inertia], one row per station, 17 significant digits.
std::string imported_sections_csv(const ImportedTower& tower);

}  // namespace monotower
