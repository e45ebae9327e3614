#pragma once
// The structure described by one model file (models/*.toml), every quantity SI.
// Symbols follow Faltinsen & Timokha (2016): L, l2, h1, h, d, r4, M_p, z_Cp, I_p11.
#include <algorithm>
#include <string>
#include <vector>

#include "core/OptionNames.hpp"

namespace monotower {

struct Environment {
  double gravity = 9.81;        // g, m/s^2
  double sea_depth = 0.0;       // d, m (0: no sea water)
  double water_density = 1025;  // rho_w, kg/m^3
};

/// One row of the piecewise-linear profile; a repeated z marks a jump (second row holds the values above).
struct ProfilePoint {
  double z = 0.0;
  double outer_radius = 0.0;  // R_e, m
  double inner_radius = 0.0;  // R_i, m
};

struct Segment {
  double z_from = 0.0, z_to = 0.0;  // m
  double density = 0.0;             // rho_b, kg/m^3
  double youngs_modulus = 0.0;      // E, N/m^2
};

/// A concentrated mass on the tower (flange, platform, boat landing), eqs. (56a,b) get its point terms.
struct PointMass {
  double z = 0.0;        // height of its centre of gravity on the axis, m
  double mass = 0.0;     // kg
  double inertia = 0.0;  // rotary inertia about the horizontal axis through its centre, kg m^2
};

/// [tower.sections]: the structural properties at stations, overriding rho_b S_b, E I (and rho_b I) of the
/// tube; the profile still defines the wetted surface and the shaft. A repeated z marks a jump.
/// How a section table's properties vary between stations: "linear" (BModes' and ElastoDyn's convention)
/// or "stepwise" (station i holds up to station i + 1).
enum class SectionInterpolation { Linear, Stepwise };
inline constexpr NameTable<SectionInterpolation, 2> kSectionInterpolationNames{
    {{SectionInterpolation::Linear, "linear"}, {SectionInterpolation::Stepwise, "stepwise"}}};

struct SectionTable {
  bool present = false;
  SectionInterpolation interpolation = SectionInterpolation::Linear;
  std::string file;       // the CSV file the table was read from, as resolved ("": the model file's arrays)
  std::vector<double> z;  // m, ascending, from 0 to L
  std::vector<double> mass_per_length;    // m(z), kg/m
  std::vector<double> bending_stiffness;  // EI(z), N m^2
  std::vector<double> rotary_inertia;     // rho I(z), kg m (empty: m(z) (R_e^2 + R_i^2) / 4 of the tube)
};

struct Tower {
  double length = 0.0;              // L, m
  double caisson_height = 0.0;      // l2, m
  double shaft_bottom = 0.0;        // h1, m
  double inner_liquid_level = 0.0;  // h1 + h, m (== shaft_bottom: empty shaft)
  double liquid_density = 1025;     // rho_l, kg/m^3
  double smoothing = 0.0;           // epsilon of the C1 smoothing at interior kinks, m (Appendix C)
  std::vector<ProfilePoint> profile;
  std::vector<Segment> segments;
  std::vector<PointMass> point_masses;  // [[tower.point_mass]], ascending z
  SectionTable sections;
  /// tower.direction: the bending plane a wind-tool import describes, "fore-aft" or "side-side" ("": not
  /// said). Only echoed into reports; the physics is planar either way.
  std::string direction;
  double liquid_depth() const { return inner_liquid_level - shaft_bottom; }  // h
};

/// A 2 x 2 symmetric matrix on the base freedoms (W(0), W'(0)): [[a11, a15], [a15, a55]] (wind-tool
/// notation: 1 the lateral translation, 5 the rocking rotation).
struct BaseMatrix {
  double a11 = 0.0, a15 = 0.0, a55 = 0.0;
};

/// [soil] base_stiffness (issue 19): the foundation given as the wind tools give it, a coupled lateral-
/// rocking stiffness matrix at z = 0 (p-y analyses, BModes' tower-support block) instead of the half-space
/// springs (3), with its damping, the support's own mass and inertia and a constant added-mass matrix.
struct BaseSupport {
  bool present = false;
  BaseMatrix stiffness;             // K11 N/m, K15 N/rad, K55 N m/rad
  BaseMatrix damping;               // C11 N s/m, C15 N s/rad, C55 N m s/rad
  BaseMatrix added_mass;            // A11 kg, A15 kg m, A55 kg m^2
  double vertical_stiffness = 0.0;  // N/m; 0: the base cannot heave
  double mass = 0.0;                // kg, its point moves by W(0) + z_c W'(0)
  double centre_of_mass = 0.0;      // z_c, m, of the support's centre of mass from the base (< 0: below)
  double inertia = 0.0;             // kg m^2, about its centre of mass, rotating with W'(0)
};

struct Soil {
  bool rigid = false;
  double shear_modulus = 0.0;      // G_s, N/m^2
  double poisson_ratio = 0.0;      // nu_s
  double foundation_radius = 0.0;  // r4, m
  double density = 2000.0;         // rho_s, kg/m^3 (soil dashpots only; default: a dense sand or clay)
  BaseSupport base;                // present: replaces G_s, nu_s, r4
  /// Whether the tower can heave on this soil (rigid soil and a base matrix without a vertical stiffness
  /// cannot).
  bool heaves() const { return !rigid && (!base.present || base.vertical_stiffness > 0.0); }
};

struct TopBody {
  double mass = 0.0;               // M_p, kg
  double centre_of_gravity = 0.0;  // z_Cp above the tower top, m
  double inertia = 0.0;            // I_p11 about the tower-top point (eq. 4), kg m^2
};

/// discretisation.basis: "paper", the global sets (59)-(62); "elements", C1 elements split at every breakpoint;
/// "auto" (the default), whichever of the two converges on the model (resolved_basis below).
enum class BasisKind { Auto, Paper, Elements };
inline constexpr NameTable<BasisKind, 3> kBasisNames{
    {{BasisKind::Auto, "auto"}, {BasisKind::Paper, "paper"}, {BasisKind::Elements, "elements"}}};

struct Discretisation {
  int beam_functions[3] = {14, 4, 3};  // n1, n2, n3: sets (59), (60), (61)
  int internal_trefftz = 40;           // q1
  int external_trefftz = 40;           // q2
  int heave_trefftz = 30;              // q3
  int sloshing_modes = 5;              // Q_s
  int quadrature_points = 16;          // Gauss points per piece (pieces at most quadrature_max_piece m)
  double quadrature_max_piece = 10.0;  // m
  /// "paper": the global sets (59)-(62) split at h1 and l2; "elements": C1 hierarchical elements split at
  /// every breakpoint of the geometry (BeamBasis.hpp); "auto": resolved_basis(model).
  BasisKind basis = BasisKind::Auto;
  int element_degree = 7;           // polynomial degree p >= 3 on each element
  double element_max_length = 0.0;  // m; longer elements are cut into equal parts (0: automatic, L / 10)
};

/// N(z): "weight-above" integrates what lies above z (effective axial force, errata 2);
/// "local-section" is the paper's (21)-(23), S(z)(L - z).
enum class AxialForce { WeightAbove, LocalSection };
inline constexpr NameTable<AxialForce, 2> kAxialForceNames{
    {{AxialForce::WeightAbove, "weight-above"}, {AxialForce::LocalSection, "local-section"}}};
/// "compression-softens": m_A gets -N xi' zeta' (errata 1, from delta A2 moved to the left);
/// "paper": +N as printed in (43)/(56a).
enum class AxialSign { CompressionSoftens, Paper };
inline constexpr NameTable<AxialSign, 2> kAxialSignNames{
    {{AxialSign::CompressionSoftens, "compression-softens"}, {AxialSign::Paper, "paper"}}};
/// Quasi-static heave force (16): "destabilising" (corrected sign, errata 12) or "paper".
enum class HeaveHydrostatic { Destabilising, Paper };
inline constexpr NameTable<HeaveHydrostatic, 2> kHeaveHydrostaticNames{
    {{HeaveHydrostatic::Destabilising, "destabilising"}, {HeaveHydrostatic::Paper, "paper"}}};

/// Decisions on the paper's formulas (paper-errata.md); README explains each.
struct Physics {
  AxialForce axial_force = AxialForce::WeightAbove;
  AxialSign axial_sign = AxialSign::CompressionSoftens;
  HeaveHydrostatic heave_hydrostatic = HeaveHydrostatic::Destabilising;
  /// Rayleigh beam: the rotary inertia of the sections, int rho I xi' zeta' dz in M_B (off: Euler-Bernoulli,
  /// the paper's model).
  bool rotary_inertia = false;
};

struct Model {
  std::string name;
  std::string source_file;  // path as given
  std::string source_text;  // the full TOML after overrides
  Environment environment;
  Tower tower;
  Soil soil;
  TopBody top_body;
  Discretisation discretisation;
  Physics physics;
  /// What the loader noticed and the commands print before the run ("warning: ..."): an inner free surface
  /// where R_i varies, each input outside its usual range (ModelKeys.hpp).
  std::vector<std::string> warnings;
  /// The inputs outside their usual range, farthest first, as "key = value unit (usual lo..hi unit: what)";
  /// a numerical failure names them (suspect_inputs in ModelKeys.hpp).
  std::vector<std::string> implausible;
  /// The keys set over the file's values (--set, a sweep value, a campaign sample), in order.
  std::vector<std::string> overridden;

  bool has_sea() const { return environment.sea_depth > 0.0; }
  bool has_liquid() const { return tower.inner_liquid_level > tower.shaft_bottom; }
  /// The lowest height with neither sea water nor contained liquid above it: max(d, h1 + h), 0 when dry.
  double lowest_dry_height() const {
    double z = has_sea() ? environment.sea_depth : 0.0;
    return has_liquid() ? std::max(z, tower.inner_liquid_level) : z;
  }
};

/// The basis a model is discretised with: "paper" and "elements" as asked; "auto" gives the paper's sets
/// where they converge spectrally (every jump of a structural property at h1 or l2, the only places where
/// their second derivative may jump; no point masses, no section table) and elements everywhere else (a
/// step at another height converges like 1/n in the global sets: README, "Choosing the basis").
BasisKind resolved_basis(const Model& model);
/// One line saying which basis "auto" chose and why ("" when the file named the basis).
std::string basis_choice_note(const Model& model);

}  // namespace monotower
