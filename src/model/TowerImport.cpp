#include "model/TowerImport.hpp"

#include <cmath>
#include <sstream>

#include "core/Errors.hpp"
#include "core/ValueText.hpp"

namespace monotower {

std::string import_direction(const std::string& file, const std::string& given, bool bmodes) {
  if (given == "fa" || given == "fore-aft" || (bmodes && given == "flap")) return "fa";
  if (given == "ss" || given == "side-side" || (bmodes && given == "edge")) return "ss";
  throw InputError(file, "--direction", given,
                   bmodes ? "must be fa, ss or both (flap = fa, edge = ss)" : "must be fa, ss or both");
}

// Stations given as fractions of the length: 0 first, 1 last, non-decreasing; values > 0.
void check_imported_table(const std::string& file, const std::vector<std::size_t>& rows,
                          const ImportedTower& t, const std::vector<double>& fraction) {
  const std::size_t n = fraction.size();
  const auto line = [](std::size_t i) { return "line " + std::to_string(i + 1); };
  if (n < 2) throw InputError(file, "stations", std::to_string(n), "needs at least two stations");
  if (std::abs(fraction.front()) > 1e-9)
    throw InputError(file, line(rows.front()), number_text(fraction.front()),
                     "the first station must be at the tower base (fraction 0)");
  if (std::abs(fraction.back() - 1) > 1e-6)
    throw InputError(file, line(rows.back()), number_text(fraction.back()),
                     "the last station must be at the tower top (fraction 1)");
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0 && fraction[i] < fraction[i - 1])
      throw InputError(file, line(rows[i]), number_text(fraction[i]), "stations must be sorted, base to top");
    if (!(t.mass_per_length[i] > 0) || !(t.bending_stiffness[i] > 0))
      throw InputError(file, line(rows[i]),
                       number_text(t.mass_per_length[i]) + ", " + number_text(t.bending_stiffness[i]),
                       "mass per length and bending stiffness must be > 0");
    if (!t.rotary_inertia.empty() && !(t.rotary_inertia[i] >= 0))
      throw InputError(file, line(rows[i]), number_text(t.rotary_inertia[i]), "rotary inertia must be >= 0");
  }
}

std::string imported_sections_csv(const ImportedTower& t) {
  std::ostringstream s;
  s.precision(17);
  s << "# Section table imported by `monotower import` from the " << t.source
    << "; SI units: z (m), mass_per_length (kg/m), bending_stiffness (N m^2)"
    << (t.rotary_inertia.empty() ? "" : ", rotary_inertia (kg m)") << "; linear between stations.\n";
  s << "z, mass_per_length, bending_stiffness" << (t.rotary_inertia.empty() ? "" : ", rotary_inertia")
    << "\n";
  for (std::size_t i = 0; i < t.z.size(); ++i) {
    s << t.z[i] << ", " << t.mass_per_length[i] << ", " << t.bending_stiffness[i];
    if (!t.rotary_inertia.empty()) s << ", " << t.rotary_inertia[i];
    s << "\n";
  }
  return s.str();
}

std::string imported_model_toml(const ImportedTower& t, double radius, const std::string& sections_file) {
  std::ostringstream s;
  s.precision(17);
  const double L = t.length;
  s << "# Imported by `monotower import` from the " << t.source << ".\n";
  for (const auto& n : t.notes) s << "# " << n << "\n";
  s << (t.base.present ? "# A dry tower on the imported base matrix, no sea. "
                       : "# A dry tower clamped at its base: no sea, rigid soil. ")
    << "The section table holds the structure; the\n"
       "# profile is a nominal tube (it defines only the wetted surface and the shaft). h1 and l2, which a\n"
       "# monotower file needs, sit at 1 % and 2 % of the length and only add element ends.\n";
  std::string name = t.name;
  for (auto& c : name)
    if (c == '"' || c == '\\') c = '\'';
  s << "name = \"" << name << "\"\n\n[environment]\ngravity = " << t.gravity
    << "\nsea_depth = 0.0\n\n[tower]\n";
  if (!t.direction.empty()) s << "direction = \"" << t.direction << "\"\n";
  s << "length = " << L << "\ncaisson_height = " << 0.02 * L << "\nshaft_bottom = " << 0.01 * L
    << "\ninner_liquid_level = " << 0.01 * L << "\n";
  s << "profile = [[0.0, " << radius << ", " << 0.99 * radius << "], [" << L << ", " << radius << ", "
    << 0.99 * radius << "]]\n\n";
  s << "[tower.sections]\ninterpolation = \"linear\"\n";
  const auto column = [&](const char* key, const std::vector<double>& c) {
    s << key << " = [";
    for (std::size_t i = 0; i < c.size(); ++i) s << (i ? ", " : "") << c[i];
    s << "]\n";
  };
  if (!sections_file.empty()) {
    std::string f = sections_file;
    for (auto& c : f)
      if (c == '"' || c == '\\') c = '/';
    s << "file = \"" << f << "\"  # relative to this file's folder\n";
  } else {
    column("z", t.z);
    column("mass_per_length", t.mass_per_length);
    column("bending_stiffness", t.bending_stiffness);
    if (!t.rotary_inertia.empty()) column("rotary_inertia", t.rotary_inertia);
  }
  s << "\n[soil]\n";
  if (t.base.present) {
    const auto matrix = [&](const char* key, const BaseMatrix& a) {
      s << key << " = [[" << a.a11 << ", " << a.a15 << "], [" << a.a15 << ", " << a.a55 << "]]\n";
    };
    const BaseSupport& b = t.base;
    matrix("base_stiffness", b.stiffness);
    if (b.damping.a11 != 0 || b.damping.a15 != 0 || b.damping.a55 != 0) matrix("base_damping", b.damping);
    if (b.added_mass.a11 != 0 || b.added_mass.a15 != 0 || b.added_mass.a55 != 0)
      matrix("base_added_mass", b.added_mass);
    if (b.mass != 0) s << "base_mass = " << b.mass << "\nbase_centre_of_mass = " << b.centre_of_mass << "\n";
    if (b.inertia != 0) s << "base_inertia = " << b.inertia << "\n";
    if (b.vertical_stiffness != 0) s << "vertical_stiffness = " << b.vertical_stiffness << "\n";
  } else {
    s << "rigid = true\n";
  }
  s << "\n[top_body]\nmass = " << t.top_mass << "\ncentre_of_gravity = " << t.top_cg
    << "\ninertia = " << t.top_inertia << "\n\n[discretisation]\nbasis = \"elements\"\nelement_degree = 7\n";
  return s.str();
}

}  // namespace monotower
