#include "model/TowerSections.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "core/Errors.hpp"
#include "core/ValueText.hpp"
#include "model/CsvTable.hpp"

namespace monotower {
namespace {

// One numeric column of [tower.sections]; every entry checked against `rule`.
std::vector<double> column(const TomlReader& r, const std::string& key, Rule rule) {
  const toml::array* a = r.array(key);
  std::vector<double> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const std::string k = key + "[" + std::to_string(i) + "]";
    const toml::node& n = *a->get(i);
    auto v = n.value<double>();
    if (!v || !(n.is_floating_point() || n.is_integer()) || !std::isfinite(*v))
      throw InputError(r.label(), k, r.show(n), "must be a finite number (SI units)");
    if (rule == Rule::Positive && !(*v > 0)) throw InputError(r.label(), k, r.show(n), "must be > 0");
    if (rule == Rule::NonNegative && !(*v >= 0)) throw InputError(r.label(), k, r.show(n), "must be >= 0");
    out.push_back(*v);
  }
  return out;
}

// R_e of the profile at z from the side given (linear between rows; the profile is checked already).
double profile_outer_radius(const std::vector<ProfilePoint>& p, double z, bool above) {
  for (std::size_t i = 1; i < p.size(); ++i) {
    const auto &a = p[i - 1], &b = p[i];
    if (b.z == a.z) continue;
    const bool inside = above ? (z >= a.z && z < b.z) : (z > a.z && z <= b.z);
    if (inside || (i + 1 == p.size() && z >= b.z) || (i == 1 && z <= a.z))
      return a.outer_radius + (b.outer_radius - a.outer_radius) * (z - a.z) / (b.z - a.z);
  }
  return p.back().outer_radius;
}

// The columns of a section table, from the model file's arrays or from a CSV file, before the checks both
// share; `where(column, i)` names entry i of a column in messages, `label` the file it came from.
struct Columns {
  std::string label;
  std::vector<double> z, mass_per_length, bending_stiffness, rotary_inertia, outer_diameter;
  std::function<std::string(const std::string& column, std::size_t i)> where;
  std::function<std::string(const std::string& column)> whole;  // the column as a whole
};

Columns inline_columns(const TomlReader& r) {
  Columns c;
  c.label = r.label();
  c.where = [](const std::string& col, std::size_t i) {
    return "tower.sections." + col + "[" + std::to_string(i) + "]";
  };
  c.whole = [](const std::string& col) { return "tower.sections." + col; };
  for (const char* k : {"z", "mass_per_length", "bending_stiffness"})
    if (!r.has(std::string("tower.sections.") + k))
      throw InputError(c.label, std::string("tower.sections.") + k, "(missing)",
                       "required column of the section table (an array, one entry per station; or give "
                       "tower.sections.file)");
  c.z = column(r, "tower.sections.z", Rule::NonNegative);
  c.mass_per_length = column(r, "tower.sections.mass_per_length", Rule::Positive);
  c.bending_stiffness = column(r, "tower.sections.bending_stiffness", Rule::Positive);
  if (r.has("tower.sections.rotary_inertia"))
    c.rotary_inertia = column(r, "tower.sections.rotary_inertia", Rule::NonNegative);
  if (r.has("tower.sections.outer_diameter"))
    c.outer_diameter = column(r, "tower.sections.outer_diameter", Rule::Positive);
  const std::size_t n = c.z.size();
  const auto same_length = [&](const std::vector<double>& v, const char* key, bool optional) {
    if (optional && v.empty()) return;
    if (v.size() != n)
      throw InputError(c.label, std::string("tower.sections.") + key, std::to_string(v.size()) + " entries",
                       "must have one entry per station (" + std::to_string(n) + ", as tower.sections.z)");
  };
  same_length(c.mass_per_length, "mass_per_length", false);
  same_length(c.bending_stiffness, "bending_stiffness", false);
  same_length(c.rotary_inertia, "rotary_inertia", true);
  same_length(c.outer_diameter, "outer_diameter", true);
  return c;
}

// The columns a section file may hold: the names of the inline arrays, and the names engineers' tables use.
struct FileColumn {
  const char* name;
  const char* alias;
  bool required;
  Rule rule;
  std::vector<double> Columns::*slot;
};
const FileColumn kFileColumns[] = {
    {"z", "z", true, Rule::NonNegative, &Columns::z},
    {"mass_per_length", "mass_per_length", true, Rule::Positive, &Columns::mass_per_length},
    {"bending_stiffness", "EI", true, Rule::Positive, &Columns::bending_stiffness},
    {"rotary_inertia", "rotary_inertia_per_length", false, Rule::NonNegative, &Columns::rotary_inertia},
    {"outer_diameter", "outer_diameter", false, Rule::Positive, &Columns::outer_diameter},
};

std::string file_column_names() {
  std::string s;
  for (const auto& f : kFileColumns)
    s += (s.empty() ? "" : ", ") + std::string(f.name) +
         (std::string(f.alias) != f.name ? " (or " + std::string(f.alias) + ")" : "") +
         (f.required ? "" : " (optional)");
  return s;
}

// [tower.sections] file = "...": a CSV file, relative to the model file's folder (CsvTable.hpp).
Columns file_columns(const TomlReader& r, std::string& resolved) {
  for (const char* k : {"z", "mass_per_length", "bending_stiffness", "rotary_inertia", "outer_diameter"})
    if (r.has(std::string("tower.sections.") + k))
      throw InputError(r.label(), std::string("tower.sections.") + k,
                       r.show_key(std::string("tower.sections.") + k),
                       "give the section table either as tower.sections.file or as inline arrays, not both");
  const std::string given = r.string("tower.sections.file");
  const std::filesystem::path path = std::filesystem::path(given).is_absolute()
                                         ? std::filesystem::path(given)
                                         : std::filesystem::path(r.label()).parent_path() / given;
  resolved = path.string();
  std::ifstream in(path);
  if (given.empty() || !in || std::filesystem::is_directory(path))
    throw InputError(r.label(), "tower.sections.file", "\"" + given + "\"",
                     "cannot be read as " + resolved +
                         " (a CSV file; a relative path is relative to the model file's folder)");
  Columns c;
  c.label = resolved + " (tower.sections.file of " + r.label() + ")";
  const CsvTable csv = read_csv_table(in, c.label);
  std::vector<std::size_t> lines = csv.lines;
  c.where = [lines](const std::string& col, std::size_t i) {
    return "line " + std::to_string(lines[i]) + ", column " + col;
  };
  const std::size_t header_line = csv.header_line;
  c.whole = [header_line](const std::string& col) {
    return "line " + std::to_string(header_line) + " (header), column " + col;
  };
  std::vector<bool> taken(std::size(kFileColumns), false);
  for (std::size_t h = 0; h < csv.header.size(); ++h) {
    const std::string& name = csv.header[h];
    std::size_t k = 0;
    while (k < std::size(kFileColumns) && name != kFileColumns[k].name && name != kFileColumns[k].alias) ++k;
    const std::string at =
        "line " + std::to_string(csv.header_line) + " (header), column " + std::to_string(h + 1);
    if (k == std::size(kFileColumns))
      throw InputError(c.label, at, "\"" + name + "\"", "unknown column; allowed: " + file_column_names());
    if (taken[k]) throw InputError(c.label, at, "\"" + name + "\"", "names a column a second time");
    taken[k] = true;
    const FileColumn& f = kFileColumns[k];
    for (std::size_t i = 0; i < csv.columns[h].size(); ++i) {
      const double v = csv.columns[h][i];
      const std::string key = "line " + std::to_string(csv.lines[i]) + ", column " + name;
      if (f.rule == Rule::Positive && !(v > 0)) throw InputError(c.label, key, number_text(v), "must be > 0");
      if (f.rule == Rule::NonNegative && !(v >= 0))
        throw InputError(c.label, key, number_text(v), "must be >= 0");
    }
    c.*(f.slot) = csv.columns[h];
  }
  for (std::size_t k = 0; k < std::size(kFileColumns); ++k)
    if (kFileColumns[k].required && !taken[k])
      throw InputError(c.label, "line " + std::to_string(csv.header_line) + " (header)",
                       "(no " + std::string(kFileColumns[k].name) + ")",
                       "a required column is missing; the header names the columns " + file_column_names());
  return c;
}

// The checks both sources share: at least two stations from 0 to L, sorted, a z at most twice, the outer
// diameter equal to the profile's.
void check_columns(const Columns& c, const Tower& t) {
  const std::string& label = c.label;
  const std::size_t n = c.z.size();
  if (n < 2)
    throw InputError(label, c.whole("z"), std::to_string(n) + " stations",
                     "needs at least two stations, from z = 0 to z = tower.length");
  const double L = t.length;
  if (c.z.front() != 0.0)
    throw InputError(label, c.where("z", 0), number_text(c.z.front()), "must be 0 (the seabed)");
  if (std::abs(c.z.back() - L) > 1e-9 * L)
    throw InputError(
        label, c.where("z", n - 1), number_text(c.z.back()),
        "must equal tower.length = " + number_text(L) + " (stations cover the tower, none outside)");
  for (std::size_t i = 1; i < n; ++i) {
    const std::string key = c.where("z", i);
    if (c.z[i] < c.z[i - 1])
      throw InputError(label, key, number_text(c.z[i]),
                       "stations must be sorted by z (non-decreasing; a repeated z marks a jump)");
    if (c.z[i] == c.z[i - 1] && i >= 2 && c.z[i - 2] == c.z[i])
      throw InputError(label, key, number_text(c.z[i]), "a z may appear at most twice (one jump)");
    if (c.z[i] == c.z[i - 1] && t.sections.interpolation == SectionInterpolation::Stepwise)
      throw InputError(label, key, number_text(c.z[i]),
                       "a stepwise table steps at every station: a repeated z is not needed (nor allowed)");
  }
  for (std::size_t i = 0; i < c.outer_diameter.size(); ++i) {
    // Which side of a profile jump the station stands for: the second of a repeated z is the one above.
    const bool above = !(i + 1 < n && c.z[i + 1] == c.z[i]);
    const double re = profile_outer_radius(t.profile, c.z[i], above);
    if (std::abs(c.outer_diameter[i] - 2 * re) > 1e-6 * 2 * re)
      throw InputError(label, c.where("outer_diameter", i), number_text(c.outer_diameter[i]),
                       "must equal 2 R_e = " + number_text(2 * re) + " of tower.profile at z = " +
                           number_text(c.z[i]) + " (the profile defines the wetted surface)");
  }
}

}  // namespace

void read_point_masses(const TomlReader& r, Tower& t) {
  if (!r.has("tower.point_mass")) return;
  const toml::array* a = r.array("tower.point_mass");
  for (std::size_t i = 0; i < a->size(); ++i) {
    const std::string base = "tower.point_mass[" + std::to_string(i) + "]";
    PointMass p;
    p.z = r.number(base + ".z", Rule::NonNegative);
    if (p.z > t.length)
      throw InputError(r.label(), base + ".z", number_text(p.z),
                       "must lie on the tower, 0 <= z <= tower.length = " + number_text(t.length));
    p.mass = r.number(base + ".mass", Rule::Positive);
    p.inertia = r.number_or(base + ".inertia", 0.0, Rule::NonNegative);
    t.point_masses.push_back(p);
  }
}

void read_section_table(const TomlReader& r, Tower& t) {
  if (!r.has("tower.sections")) return;
  const std::string& label = r.label();
  if (!r.table("tower.sections"))
    throw InputError(label, "tower.sections", r.show_key("tower.sections"),
                     "must be a table with interpolation and either file or the arrays z, mass_per_length, "
                     "bending_stiffness");
  auto& s = t.sections;
  s.present = true;
  if (!r.has("tower.sections.interpolation"))
    throw InputError(label, "tower.sections.interpolation", "(missing)",
                     "required: \"linear\" or \"stepwise\" (how the properties vary between stations)");
  s.interpolation =
      r.enum_or("tower.sections.interpolation", SectionInterpolation::Linear, kSectionInterpolationNames);
  const Columns c = r.has("tower.sections.file") ? file_columns(r, s.file) : inline_columns(r);
  check_columns(c, t);
  s.z = c.z;
  s.z.back() = t.length;
  s.mass_per_length = c.mass_per_length;
  s.bending_stiffness = c.bending_stiffness;
  s.rotary_inertia = c.rotary_inertia;
}

}  // namespace monotower
