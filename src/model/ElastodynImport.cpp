// `import elastodyn`: an OpenFAST ElastoDyn tower file, with its main file's rotor-nacelle assembly
// (RotorNacelle.hpp) as the tower-top body (TowerImport.hpp; README, "Importing BModes and ElastoDyn towers").
#include <fmt/format.h>

#include <cmath>

#include "core/Errors.hpp"
#include "core/ValueText.hpp"
#include "model/DeckText.hpp"
#include "model/RotorNacelle.hpp"
#include "model/TowerImport.hpp"

namespace monotower {
namespace {

// The tower-top body in the chosen plane from the rigid assembly (tower-top frame x downwind, z up):
// fore-aft rotates about y, side-side about x.
void top_body(const RigidBody& b, bool fa, bool locked, const std::string& file, ImportedTower& t) {
  Eigen::Matrix3d I = b.inertia;
  if (!locked) I -= b.rotor_shaft_inertia * b.shaft_axis * b.shaft_axis.transpose();
  const int axis = fa ? 1 : 0;
  t.top_mass = b.mass;
  t.top_cg = b.centre.z();
  t.top_inertia = I(axis, axis);  // about the tower-top point, eq. (4)'s I_p11
  const double offset = fa ? b.centre.x() : b.centre.y(), across = fa ? b.centre.y() : b.centre.x();
  const double g = t.gravity > 0 ? t.gravity : 9.80665;
  // Offsets below a micrometre are round-off of the blades' azimuths (cos 120 deg), not a design offset.
  const double tiny = 1e-6;
  if (std::abs(offset) > tiny)
    t.warnings.push_back(fmt::format(
        "{}: the tower-top c.m. lies {:.6g} m {} the tower axis: folded into the {} inertia (M d^2 = {:.6e} kg "
        "m^2); its static moment M g d = {:.6e} N m and its coupling with axial motion are neglected",
        file, offset, fa ? "downwind of" : "beside", t.direction, b.mass * offset * offset,
        b.mass * g * offset));
  if (std::abs(across) > tiny)
    t.warnings.push_back(
        fmt::format("{}: the tower-top c.m. lies {:.6g} m {} the tower axis: it couples {} "
                    "bending with twist (M d = {:.6e} kg m), which monotower does not model",
                    file, across, fa ? "beside" : "downwind of", t.direction, b.mass * across));
  t.notes.push_back(fmt::format(
      "tower-top body from {}: mass {:.9g} kg (rotor {:.9g} kg, rotor inertia about "
      "the shaft {:.9g} kg m^2), c.m. ({:.6g}, {:.6g}, {:.6g}) m from the tower top",
      file, b.mass, b.rotor_mass, b.rotor_shaft_inertia, b.centre.x(), b.centre.y(), b.centre.z()));
  t.notes.push_back(fmt::format("{} inertia about the tower top {:.9g} kg m^2 (rotor {}: {})", t.direction,
                                t.top_inertia, locked ? "locked" : "free",
                                locked ? "its inertia about the shaft included (--rotor free leaves it out)"
                                       : "its inertia about the shaft left out"));
}

}  // namespace

ImportedTower import_elastodyn(const std::string& path, const ElastodynOptions& o) {
  const bool fa = import_direction(path, o.direction, false) == "fa";
  if (o.rotor != "locked" && o.rotor != "free")
    throw InputError(path, "--rotor", o.rotor, "must be locked or free");
  for (const auto& [key, v] : {std::pair<const char*, double>{"--rotor-mass", o.rotor_mass},
                               {"--length", o.length},
                               {"--gravity", o.gravity}})
    if (!std::isfinite(v) || v < 0)
      throw InputError(path, key, number_text(v), "must be a finite number >= 0");
  const Deck d(path);
  if (d.has("TowerHt") || d.has("NBlInpSt"))
    throw InputError(
        path, "NTwInpSt", "(missing)",
        std::string("this is an ElastoDyn ") + (d.has("TowerHt") ? "main" : "blade") +
            " file where its tower file is expected" +
            (d.has("TwrFile") ? ": give TwrFile = " + d.find("TwrFile")->text + " (and --main " + path + ")"
                              : std::string()));
  ImportedTower t;
  t.direction = fa ? "fore-aft" : "side-side";
  t.source = "ElastoDyn tower file " + path;
  t.name = d.lines().size() > 1 ? d.lines()[1] : "elastodyn";
  const double n = d.number("NTwInpSt", true);
  if (n < 2 || n != std::floor(n) || n > 1e6)
    throw InputError(path, "NTwInpSt", number_text(n), "must be an integer >= 2");
  const double adj_mass = d.non_negative("AdjTwMa", false, 1.0);
  const double adj_stiff = d.non_negative(fa ? "AdjFASt" : "AdjSSSt", false, 1.0);
  // ElastoDyn's tuners scale the stiffness of its assumed modes; a beam has no such modes.
  for (int k = 1; k <= 2; ++k) {
    const std::string key = std::string(fa ? "FAStTunr(" : "SSStTunr(") + std::to_string(k) + ")";
    const double tuner = d.number(key, false, 1.0);
    if (tuner != 1.0)
      t.warnings.push_back(
          fmt::format("{}: {} = {} tunes ElastoDyn's assumed-mode stiffness; a beam has no "
                      "such modes: ignored",
                      path, key, number_text(tuner)));
  }
  const std::size_t head = d.find_line("DISTRIBUTED TOWER PROPERTIES");
  if (head == d.lines().size())
    throw InputError(path, "DISTRIBUTED TOWER PROPERTIES", "(missing)",
                     "the table section line, two header lines and NTwInpSt rows must follow");
  std::vector<double> fraction;
  std::vector<std::size_t> rows;
  for (std::size_t i = head + 3; fraction.size() < static_cast<std::size_t>(n); ++i) {
    const auto c = d.row(i, 4, "a tower row needs HtFract TMassDen TwFAStif TwSSStif");
    fraction.push_back(c[0]);
    t.mass_per_length.push_back(adj_mass * c[1]);
    t.bending_stiffness.push_back(adj_stiff * (fa ? c[2] : c[3]));
    rows.push_back(i);
  }
  check_imported_table(path, rows, t, fraction);
  t.notes.push_back("direction " + t.direction + ", AdjTwMa = " + number_text(adj_mass) + " and Adj" +
                    (fa ? "FASt" : "SSSt") + " = " + number_text(adj_stiff) + " applied");
  if (!o.main_file.empty()) {
    if (o.rotor_mass != 0)
      throw InputError(o.main_file, "--rotor-mass", number_text(o.rotor_mass),
                       "the blades come from the main file's BldFile entries: drop --rotor-mass");
    const Deck main(o.main_file);
    const RigidBody body = elastodyn_rotor_nacelle(o.main_file);  // checks the main file's kind first
    const double top = main.number("TowerHt", true), base = main.number("TowerBsHt", true);
    t.length = top - base;
    if (!(t.length > 0))
      throw InputError(o.main_file, "TowerHt", number_text(top),
                       "must exceed TowerBsHt = " + number_text(base));
    if (o.length > 0 && std::abs(o.length - t.length) > 1e-9 * t.length)
      throw InputError(o.main_file, "--length", number_text(o.length),
                       "contradicts TowerHt - TowerBsHt = " + number_text(t.length) + " m: drop --length");
    if (o.gravity > 0) {
      t.gravity = o.gravity;
    } else if (main.has("Gravity")) {
      t.gravity = main.non_negative("Gravity", true);
    } else {
      t.gravity = 9.80665;
      t.warnings.push_back(o.main_file +
                           ": no Gravity line (OpenFAST >= 3.5 keeps it in the .fst): 9.80665 "
                           "m/s^2 written; give --gravity to change it");
    }
    for (const char* dof : {"PtfmSgDOF", "PtfmSwDOF", "PtfmRDOF", "PtfmPDOF"}) {
      const DeckValue* v = main.find(dof);
      if (v && (v->text == "True" || v->text == "true" || v->text == "T" || v->text == "t"))
        t.warnings.push_back(o.main_file + ": " + dof +
                             " is on; the platform is not imported: the tower base "
                             "is clamped");
    }
    top_body(body, fa, o.rotor == "locked", o.main_file, t);
  } else {
    if (!(o.length > 0))
      throw InputError(path, "--length", number_text(o.length),
                       "give --main MAINFILE or the flexible length (m) > 0");
    t.length = o.length;
    t.gravity = o.gravity > 0 ? o.gravity : 9.80665;
    t.top_mass = o.rotor_mass;  // legacy: a lumped mass at the tower top
  }
  for (double fr : fraction) t.z.push_back(fr * t.length);
  return t;
}

}  // namespace monotower
