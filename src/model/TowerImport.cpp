#include "model/TowerImport.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "core/Constants.hpp"
#include "core/Errors.hpp"
#include "core/ValueText.hpp"

namespace monotower {
namespace {

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "(file)", path, "cannot be read: give an existing file");
  std::vector<std::string> lines;
  std::string l;
  while (std::getline(in, l)) lines.push_back(l);
  return lines;
}

std::vector<std::string> tokens(const std::string& line) {
  std::istringstream s(line);
  std::vector<std::string> t;
  std::string w;
  while (s >> w) t.push_back(w);
  return t;
}

bool to_number(const std::string& s, double& v) { return parse_number_text(s, v) && std::isfinite(v); }

std::string line_key(std::size_t i) { return "line " + std::to_string(i + 1); }

// The first n numbers of table row i (0-based line index) into c.
void row_numbers(const std::string& path, std::size_t i, const std::string& line, int n, double* c,
                 const char* need) {
  const auto tk = tokens(line);
  if (tk.size() < static_cast<std::size_t>(n)) throw InputError(path, line_key(i), line, need);
  for (int k = 0; k < n; ++k)
    if (!to_number(tk[static_cast<std::size_t>(k)], c[k]))
      throw InputError(path, line_key(i), tk[static_cast<std::size_t>(k)], "must be a number");
}

// The ElastoDyn "value Name - description" lines of one file.
std::map<std::string, std::string> keyed_values(const std::vector<std::string>& lines) {
  std::map<std::string, std::string> m;
  for (const auto& l : lines) {
    const auto t = tokens(l);
    if (t.size() >= 2 && !m.count(t[1])) m[t[1]] = t[0];
  }
  return m;
}

double keyed(const std::map<std::string, std::string>& m, const std::string& file, const std::string& key,
             bool required, double fallback) {
  const auto it = m.find(key);
  if (it == m.end()) {
    if (!required) return fallback;
    throw InputError(file, key, "(missing)", "required ElastoDyn entry (a line \"value " + key + " - ...\")");
  }
  double v;
  if (!to_number(it->second, v)) throw InputError(file, key, it->second, "must be a number");
  return v;
}

// Stations given as fractions of the length: 0 first, 1 last, non-decreasing; values > 0.
void check_table(const std::string& file, const std::vector<std::size_t>& rows, const ImportedTower& t,
                 const std::vector<double>& fraction) {
  const std::size_t n = fraction.size();
  if (n < 2) throw InputError(file, "stations", std::to_string(n), "needs at least two stations");
  if (std::abs(fraction.front()) > 1e-9)
    throw InputError(file, line_key(rows.front()), number_text(fraction.front()),
                     "the first station must be at the tower base (fraction 0)");
  if (std::abs(fraction.back() - 1) > 1e-6)
    throw InputError(file, line_key(rows.back()), number_text(fraction.back()),
                     "the last station must be at the tower top (fraction 1)");
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0 && fraction[i] < fraction[i - 1])
      throw InputError(file, line_key(rows[i]), number_text(fraction[i]),
                       "stations must be sorted, base to top");
    if (!(t.mass_per_length[i] > 0) || !(t.bending_stiffness[i] > 0))
      throw InputError(file, line_key(rows[i]),
                       number_text(t.mass_per_length[i]) + ", " + number_text(t.bending_stiffness[i]),
                       "mass per length and bending stiffness must be > 0");
    if (!t.rotary_inertia.empty() && !(t.rotary_inertia[i] >= 0))
      throw InputError(file, line_key(rows[i]), number_text(t.rotary_inertia[i]),
                       "rotary inertia must be >= 0");
  }
}

}  // namespace

ImportedTower import_bmodes(const std::string& path, const BmodesOptions& o) {
  const auto lines = read_lines(path);
  if (!(o.length > 0))
    throw InputError(path, "--length", number_text(o.length), "give the flexible tower length (m) > 0");
  if (o.direction != "flap" && o.direction != "edge")
    throw InputError(path, "--direction", o.direction, "must be flap or edge");
  ImportedTower t;
  t.source = "BModes section-property file " + path;
  t.name = lines.empty() ? "bmodes" : lines.front();
  t.length = o.length;
  std::size_t count = 0, header = lines.size();
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto tk = tokens(lines[i]);
    if (tk.size() >= 2 && tk[1].rfind("n_secs", 0) == 0) {
      double v;
      if (!to_number(tk[0], v) || v < 2 || v != std::floor(v))
        throw InputError(path, line_key(i) + " n_secs", tk[0], "must be an integer >= 2");
      count = static_cast<std::size_t>(v);
    }
    if (!tk.empty() && tk[0] == "sec_loc") {
      header = i;
      break;
    }
  }
  if (count == 0)
    throw InputError(path, "n_secs", "(missing)", "a line \"N  n_secs ...\" must give the count");
  if (header == lines.size())
    throw InputError(path, "sec_loc", "(missing)", "the table header line (sec_loc str_tw ...) is missing");
  std::vector<double> fraction;
  std::vector<std::size_t> rows;
  for (std::size_t i = header + 2; i < lines.size() && fraction.size() < count; ++i) {
    const auto tk = tokens(lines[i]);
    if (tk.empty()) continue;
    double c[9];
    row_numbers(path, i, lines[i], 9, c, "a section row needs 13 columns (at least 9 read)");
    const bool flap = o.direction == "flap";
    fraction.push_back(c[0]);
    t.mass_per_length.push_back(c[3]);
    t.rotary_inertia.push_back(flap ? c[4] : c[5]);
    t.bending_stiffness.push_back(flap ? c[6] : c[7]);
    rows.push_back(i);
  }
  if (fraction.size() < count)
    throw InputError(path, "n_secs", std::to_string(count),
                     "only " + std::to_string(fraction.size()) + " section rows follow the header");
  check_table(path, rows, t, fraction);
  for (double f : fraction) t.z.push_back(f * o.length);
  t.top_mass = o.top_mass, t.top_cg = o.top_cg, t.top_inertia = o.top_inertia;
  t.notes.push_back(std::string("direction ") + o.direction + ": mass_den, " + o.direction + "_stff, " +
                    o.direction + "_iner; sec_loc x length");
  return t;
}

ImportedTower import_elastodyn(const std::string& path, const ElastodynOptions& o) {
  const auto lines = read_lines(path);
  if (o.direction != "fa" && o.direction != "ss")
    throw InputError(path, "--direction", o.direction, "must be fa or ss");
  const auto kv = keyed_values(lines);
  ImportedTower t;
  t.source = "ElastoDyn tower file " + path;
  t.name = lines.size() > 1 ? lines[1] : "elastodyn";
  const double n = keyed(kv, path, "NTwInpSt", true, 0);
  if (n < 2 || n != std::floor(n))
    throw InputError(path, "NTwInpSt", number_text(n), "must be an integer >= 2");
  const double adj_mass = keyed(kv, path, "AdjTwMa", false, 1.0);
  const double adj_stiff = keyed(kv, path, o.direction == "fa" ? "AdjFASt" : "AdjSSSt", false, 1.0);
  std::size_t start = lines.size();
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i].find("DISTRIBUTED TOWER PROPERTIES") != std::string::npos) start = i + 3;
  if (start >= lines.size())
    throw InputError(path, "DISTRIBUTED TOWER PROPERTIES", "(missing)",
                     "the table section line, two header lines and NTwInpSt rows must follow");
  std::vector<double> fraction;
  std::vector<std::size_t> rows;
  for (std::size_t i = start; i < lines.size() && fraction.size() < static_cast<std::size_t>(n); ++i) {
    double c[4];
    row_numbers(path, i, lines[i], 4, c, "a tower row needs HtFract TMassDen TwFAStif TwSSStif");
    fraction.push_back(c[0]);
    t.mass_per_length.push_back(adj_mass * c[1]);
    t.bending_stiffness.push_back(adj_stiff * (o.direction == "fa" ? c[2] : c[3]));
    rows.push_back(i);
  }
  if (fraction.size() < static_cast<std::size_t>(n))
    throw InputError(path, "NTwInpSt", number_text(n),
                     "only " + std::to_string(fraction.size()) + " rows follow");
  check_table(path, rows, t, fraction);
  t.notes.push_back("direction " + o.direction + ", AdjTwMa = " + number_text(adj_mass) + " and Adj" +
                    (o.direction == "fa" ? "FASt" : "SSSt") + " = " + number_text(adj_stiff) + " applied");
  if (!o.main_file.empty()) {
    const auto main = keyed_values(read_lines(o.main_file));
    const std::string& f = o.main_file;
    t.length = keyed(main, f, "TowerHt", true, 0) - keyed(main, f, "TowerBsHt", true, 0);
    if (!(t.length > 0))
      throw InputError(f, "TowerHt", number_text(keyed(main, f, "TowerHt", true, 0)),
                       "must exceed TowerBsHt");
    // Tower-top point masses in the tower-top frame (x downwind, z up from the yaw bearing).
    const double tilt = keyed(main, f, "ShftTilt", true, 0) * kPi / 180.0;
    const double hub_z =
        keyed(main, f, "Twr2Shft", true, 0) + keyed(main, f, "OverHang", true, 0) * std::sin(tilt);
    const double hub_x = keyed(main, f, "OverHang", true, 0) * std::cos(tilt);
    struct Lump {
      double m, x, z;
    };
    const Lump lumps[] = {{keyed(main, f, "YawBrMass", true, 0), 0.0, 0.0},
                          {keyed(main, f, "NacMass", true, 0), keyed(main, f, "NacCMxn", true, 0),
                           keyed(main, f, "NacCMzn", true, 0)},
                          {keyed(main, f, "HubMass", true, 0) + o.rotor_mass, hub_x, hub_z}};
    double m = 0, mz = 0, mr2 = 0;
    for (const auto& l : lumps) {
      m += l.m, mz += l.m * l.z, mr2 += l.m * (l.x * l.x + l.z * l.z);
    }
    t.top_mass = m;
    t.top_cg = m > 0 ? mz / m : 0.0;
    t.top_inertia = mr2;  // about the tower-top point, lumps as points (eq. 4's I_p11)
    t.notes.push_back("tower-top body from " + f + ": YawBrMass + NacMass + HubMass" +
                      (o.rotor_mass > 0 ? " + --rotor-mass " + number_text(o.rotor_mass) : std::string("")) +
                      " as point masses (own inertias not included)");
  } else {
    if (!(o.length > 0))
      throw InputError(path, "--length", number_text(o.length),
                       "give --main MAINFILE or the flexible length (m) > 0");
    t.length = o.length;
  }
  for (double fr : fraction) t.z.push_back(fr * t.length);
  return t;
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
  s << "# A dry tower clamped at its base: no sea, rigid soil. The section table holds the structure; the\n"
       "# profile is a nominal tube (it defines only the wetted surface and the shaft). h1 and l2, which a\n"
       "# monotower file needs, sit at 1 % and 2 % of the length and only add element ends.\n";
  std::string name = t.name;
  for (auto& c : name)
    if (c == '"' || c == '\\') c = '\'';
  s << "name = \"" << name << "\"\n\n[environment]\ngravity = 9.81\nsea_depth = 0.0\n\n[tower]\n";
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
  s << "\n[soil]\nrigid = true\n\n[top_body]\nmass = " << t.top_mass << "\ncentre_of_gravity = " << t.top_cg
    << "\ninertia = " << t.top_inertia << "\n\n[discretisation]\nbasis = \"elements\"\nelement_degree = 7\n";
  return s.str();
}

}  // namespace monotower
