// `import bmodes`: a BModes v3.00 tower, from its main input file or its section-property file (TowerImport.hpp;
// README, "Importing BModes and ElastoDyn towers", gives every convention with its source line in BModes).
#include <fmt/format.h>

#include <cmath>

#include "core/Errors.hpp"
#include "core/ValueText.hpp"
#include "model/DeckText.hpp"
#include "model/TowerImport.hpp"

namespace monotower {
namespace {

bool is_main_file(const Deck& d) { return d.has("beam_type"); }
bool is_section_file(const Deck& d) { return d.has("n_secs") && d.find_line("sec_loc") < d.lines().size(); }

struct Multipliers {
  double mass = 1, inertia = 1, stiffness = 1;
};

// The section table of `d` (a section-property file) for direction fa (flp_*) or ss (edge_*), scaled.
void read_sections(const Deck& d, bool fa, const Multipliers& mult, double length, ImportedTower& t) {
  if (is_main_file(d))
    throw InputError(d.path(), "beam_type", d.find("beam_type")->text,
                     "this is a BModes main input file where its section-property file (n_secs, a sec_loc "
                     "table) is expected");
  const DeckValue* n = d.find("n_secs");
  if (!n) throw InputError(d.path(), "n_secs", "(missing)", "a line \"N  n_secs ...\" must give the count");
  double count;
  if (!parse_number_text(n->text, count) || count < 2 || count != std::floor(count) || count > 1e6)
    throw InputError(d.path(), Deck::line_key(n->line) + " n_secs", n->text, "must be an integer >= 2");
  const std::size_t header = d.find_line("sec_loc");
  if (header == d.lines().size())
    throw InputError(d.path(), "sec_loc", "(missing)",
                     "the table header line (sec_loc str_tw ...) is missing");
  std::vector<double> fraction;
  std::vector<std::size_t> rows;
  bool edge_differs = false;  // warned once
  for (std::size_t i = header + 2; i < d.lines().size() && fraction.size() < count; ++i) {
    if (deck_tokens(d.lines()[i]).empty()) continue;
    const auto c = d.row(i, 9,
                         "a section row: sec_loc str_tw tw_iner mass_den flp_iner edge_iner flp_stff "
                         "edge_stff tor_stff axial_stff cg_offst sc_offst tc_offst");
    fraction.push_back(c[0]);
    t.mass_per_length.push_back(mult.mass * c[3]);
    t.rotary_inertia.push_back(mult.inertia * (fa ? c[4] : c[5]));
    t.bending_stiffness.push_back(mult.stiffness * (fa ? c[6] : c[7]));
    rows.push_back(i);
    if (!fa && c[7] != c[6] && !edge_differs) {
      edge_differs = true;
      t.warnings.push_back(
          d.path() + ": " + Deck::line_key(i) +
          ": edge_stff differs from flp_stff; BModes v3.00 uses flp_stff for both directions "
          "of a tower (BModes.f90, the tower branch of its section loop): side-side here "
          "takes edge_stff as the file says");
    }
  }
  if (fraction.size() < count)
    throw InputError(d.path(), Deck::line_key(n->line) + " n_secs", n->text,
                     "only " + std::to_string(fraction.size()) + " section rows follow the header");
  check_imported_table(d.path(), rows, t, fraction);
  for (double f : fraction) t.z.push_back(f * length);
}

// Rows [first, first + n) after the line holding `marker` (a matrix header), n numbers each.
std::vector<std::vector<double>> matrix_after(const Deck& d, const std::string& marker, std::size_t n,
                                              std::size_t from) {
  const std::size_t h = d.find_line(marker, from);
  if (h == d.lines().size())
    throw InputError(d.path(), marker, "(missing)",
                     "the tower-support block needs its " + marker + " matrix");
  std::vector<std::vector<double>> m;
  for (std::size_t i = 0; i < n; ++i)
    m.push_back(d.row(h + 1 + i, n,
                      marker + " row " + std::to_string(i + 1) + ": " + std::to_string(n) + " numbers"));
  return m;
}

// The 2 x 2 block of a 6 x 6 platform matrix (surge, sway, heave, roll, pitch, yaw at the reference point)
// on monotower's base freedoms (W(0), W'(0)) p metres above it: BModes' T_pform (BModes.f90, "platform
// related xtions"): fore-aft surge = W - p W', pitch = W'; side-side sway = W - p W', roll = -W'.
BaseMatrix on_base(const std::vector<std::vector<double>>& a, bool fa, double p) {
  const int i = fa ? 0 : 1, j = fa ? 4 : 3;
  const double s = fa ? 1.0 : -1.0;  // the sign of W' in the rotation freedom
  const double aii = a[i][i], aij = 0.5 * (a[i][j] + a[j][i]), ajj = a[j][j];
  // T = [[1, -p], [0, s]]: T^T A T
  BaseMatrix r;
  r.a11 = aii;
  r.a15 = -p * aii + s * aij;
  r.a55 = p * p * aii - 2 * p * s * aij + ajj;
  return r;
}

// The tower-support block (tow_support 1 or 2, see README) into t.base; returns the draft (m).
double read_support(const Deck& d, bool fa, int hub_conn, ImportedTower& t) {
  const DeckValue* ts = d.find("tow_support");
  if (!ts) return 0.0;
  const double kind = d.number("tow_support", true);
  if (kind != 0 && kind != 1 && kind != 2)
    throw InputError(d.path(), Deck::line_key(ts->line) + " tow_support", ts->text, "must be 0, 1 or 2");
  if (kind == 0) {
    if (hub_conn != 1)
      throw InputError(d.path(), "hub_conn", number_text(hub_conn),
                       "frees the tower base but tow_support = 0 gives it no support: use hub_conn = 1");
    return 0.0;
  }
  for (const char* k : {"n_secs_m_distr", "n_secs_k_distr", "n_attachments"})
    if (d.number(k, false) != 0)
      throw InputError(d.path(), Deck::line_key(d.find(k)->line) + " " + k, d.find(k)->text,
                       std::string("not supported by monotower import (distributed added mass, distributed "
                                   "springs and tension wires): give 0"));
  const double draft = d.non_negative("draft", true), cm_pform = d.number("cm_pform", true),
               mass = d.non_negative("mass_pform", true), ref_msl = d.number("ref_msl", true),
               hub_rad = d.number("hub_rad", true);
  const std::size_t from = ts->line;
  const auto inertia = matrix_after(d, "i_matrix_pform", 3, from);
  const auto hydro_m = matrix_after(d, "(hydro_M)", 6, from), hydro_k = matrix_after(d, "(hydro_K)", 6, from),
             mooring_k = matrix_after(d, "(mooring_K)", 6, from);
  if (hub_conn == 1) {
    t.warnings.push_back(d.path() +
                         ": hub_conn = 1 clamps the tower base: the tower-support block has no "
                         "effect (as in BModes); the model is clamped");
    return draft;
  }
  std::vector<std::vector<double>> k(6, std::vector<double>(6));
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) k[i][j] = hydro_k[i][j] + mooring_k[i][j];
  const double p_ref = ref_msl - draft + hub_rad, p_cm = cm_pform - draft + hub_rad;
  t.base.present = true;
  t.base.stiffness = on_base(k, fa, p_ref);
  t.base.added_mass = on_base(hydro_m, fa, p_ref);
  t.base.mass = mass;
  t.base.centre_of_mass = -p_cm;
  t.base.inertia = fa ? inertia[1][1] : inertia[0][0];
  t.base.vertical_stiffness = hub_conn == 2 ? k[2][2] : 0.0;  // hub_conn 3 holds the base axially
  // What a planar model cannot hold: terms coupling the chosen plane with the other freedoms.
  const int i = fa ? 0 : 1, j = fa ? 4 : 3;
  double off = 0;
  const std::vector<std::vector<double>>* mats[] = {&k, &hydro_m};
  for (const auto* m : mats)
    for (int a : {i, j})
      for (int b = 0; b < 6; ++b)
        if (b != i && b != j) off = std::max(off, std::abs((*m)[a][b]) + std::abs((*m)[b][a]));
  if (off > 0)
    t.warnings.push_back(d.path() + ": the support matrices couple the " + t.direction +
                         " plane with other freedoms (largest term " + number_text(off) +
                         "); a planar model neglects them");
  t.notes.push_back(
      fmt::format("tower-support block (tow_support = {}, hub_conn = {}): hydro_K + mooring_K and "
                  "hydro_M moved from the reference point {} m below the flexible base; platform "
                  "mass {} kg with its c.m. {} m below it",
                  number_text(kind), hub_conn, number_text(p_ref), number_text(mass), number_text(p_cm)));
  return draft;
}

// The tip-mass block as a monotower top body in the chosen plane. BModes takes every tip inertia about the
// c.m. and adds the offsets itself (BldVib.f90, "Tip inertia contribution"): fore-aft I = iyy + M (c^2 + a^2),
// side-side I = ixx + M a^2, with c = cm_loc (x, downwind) and a = cm_axial (up).
void read_tip(const Deck& d, bool fa, const std::string& reading, ImportedTower& t) {
  const double M = d.non_negative("tip_mass", true);
  double c = d.number("cm_loc", true), a = d.number("cm_axial", true);
  const double ixx = d.non_negative("ixx_tip", true), iyy = d.non_negative("iyy_tip", true);
  const double izz = d.non_negative("izz_tip", true), ixy = d.number("ixy_tip", true),
               izx = d.number("izx_tip", true), iyz = d.number("iyz_tip", true);
  (void)izz;
  if (reading == "bmodes-v3") {
    // BModes.f90 line 448 reads the cm_axial line into cm_loc: cm_loc = cm_axial, cm_axial = 0.
    c = a, a = 0.0;
    t.notes.push_back(
        "tip c.m. as BModes v3.00 reads it (--tip-reading bmodes-v3): cm_loc = the file's "
        "cm_axial " +
        number_text(c) + " m, cm_axial = 0");
  }
  t.top_mass = M;
  t.top_cg = a;
  t.top_inertia = (fa ? iyy + M * c * c : ixx) + M * a * a;
  const double g = t.gravity > 0 ? t.gravity : 9.80665;  // the static moment is there whatever the model's g
  if (c != 0 && M > 0) {
    if (fa)
      t.warnings.push_back(fmt::format(
          "{}: cm_loc = {} m: the horizontal c.m. offset is folded into the fore-aft inertia (M c^2 = {:.6e} kg "
          "m^2); its static moment M g c = {:.6e} N m (g = {}) and its coupling with axial motion are neglected",
          d.path(), number_text(c), M * c * c, M * g * c, number_text(g)));
    else
      t.warnings.push_back(
          fmt::format("{}: cm_loc = {} m couples side-side bending with twist (M c = {:.6e} kg "
                      "m), which monotower does not model; neglected",
                      d.path(), number_text(c), M * c));
  }
  const double product = fa ? std::abs(ixy) + std::abs(iyz) : std::abs(ixy) + std::abs(izx);
  if (product != 0)
    t.warnings.push_back(
        fmt::format("{}: the tip products of inertia couple {} with other rotations ({}); "
                    "neglected in a planar model",
                    d.path(), t.direction, fa ? "ixy_tip, iyz_tip" : "ixy_tip, izx_tip"));
}

ImportedTower import_bmodes_main(const Deck& d, const BmodesOptions& o, bool fa) {
  ImportedTower t;
  t.direction = fa ? "fore-aft" : "side-side";
  t.gravity = o.gravity;
  t.source = "BModes main input file " + d.path();
  t.name = d.lines().size() > 1 ? d.lines()[1] : "bmodes";
  const double beam_type = d.number("beam_type", true);
  if (beam_type != 2)
    throw InputError(d.path(), Deck::line_key(d.find("beam_type")->line) + " beam_type",
                     d.find("beam_type")->text, "must be 2 (a tower): monotower imports towers");
  if (o.top_mass != 0 || o.top_cg != 0 || o.top_inertia != 0)
    throw InputError(d.path(), "--top-mass/--top-cg/--top-inertia", "(given)",
                     "the main file's tip-mass block gives the tower-top body: drop these options");
  const double hub_conn = d.number("hub_conn", true);
  if (hub_conn != 1 && hub_conn != 2 && hub_conn != 3)
    throw InputError(d.path(), Deck::line_key(d.find("hub_conn")->line) + " hub_conn",
                     d.find("hub_conn")->text,
                     "must be 1 (cantilevered), 2 (free-free) or 3 (axial and torsion held)");
  const double draft = read_support(d, fa, static_cast<int>(hub_conn), t);
  const double radius = d.number("radius", true), hub_rad = d.non_negative("hub_rad", true);
  t.length = radius + draft - hub_rad;  // BModes.f90: radius = radius + draft; bl_len = radius - rroot
  if (!(t.length > 0))
    throw InputError(d.path(), Deck::line_key(d.find("radius")->line) + " radius", d.find("radius")->text,
                     "radius + draft - hub_rad (the flexible length) must be > 0");
  if (o.length > 0 && std::abs(o.length - t.length) > 1e-9 * t.length)
    throw InputError(d.path(), "--length", number_text(o.length),
                     "contradicts the main file's flexible length radius + draft - hub_rad = " +
                         number_text(t.length) + " m: drop --length");
  read_tip(d, fa, o.tip_reading, t);
  Multipliers mult;
  mult.mass = d.non_negative("sec_mass_mult", true);
  mult.inertia = d.non_negative(fa ? "flp_iner_mult" : "lag_iner_mult", true);
  mult.stiffness = d.non_negative(fa ? "flp_stff_mult" : "edge_stff_mult", true);
  const std::string sections = d.file_name("sec_props_file");
  read_sections(Deck(sections), fa, mult, t.length, t);
  t.source += " with its section file " + sections;
  t.notes.push_back(
      fmt::format("direction {}: mass_den x {}, {}_iner x {}, {}_stff x {}; sec_loc x (radius + "
                  "draft - hub_rad) = {} m",
                  t.direction, number_text(mult.mass), fa ? "flp" : "edge", number_text(mult.inertia),
                  fa ? "flp" : "edge", number_text(mult.stiffness), number_text(t.length)));
  return t;
}

}  // namespace

ImportedTower import_bmodes(const std::string& path, const BmodesOptions& o) {
  const bool fa = import_direction(path, o.direction, true) == "fa";
  if (!std::isfinite(o.gravity) || o.gravity < 0)
    throw InputError(path, "--gravity", number_text(o.gravity), "must be a finite number >= 0 (m/s^2)");
  if (o.tip_reading != "file" && o.tip_reading != "bmodes-v3")
    throw InputError(path, "--tip-reading", o.tip_reading, "must be file or bmodes-v3");
  const Deck d(path);
  if (is_main_file(d)) return import_bmodes_main(d, o, fa);
  if (!is_section_file(d))
    throw InputError(
        path, "(file)", path,
        "is neither a BModes main input file (beam_type, sec_props_file ...) nor a section-property "
        "file (n_secs and a sec_loc table)");
  for (double v : {o.length, o.top_mass, o.top_cg, o.top_inertia})
    if (!std::isfinite(v)) throw InputError(path, "--length/--top-*", number_text(v), "must be finite");
  if (!(o.length > 0))
    throw InputError(
        path, "--length", number_text(o.length),
        "a section-property file needs the flexible tower length (m) > 0 (BModes: radius - hub_rad)");
  if (o.top_mass < 0 || o.top_inertia < 0)
    throw InputError(path, o.top_mass < 0 ? "--top-mass" : "--top-inertia",
                     number_text(o.top_mass < 0 ? o.top_mass : o.top_inertia), "must be >= 0");
  ImportedTower t;
  t.direction = fa ? "fore-aft" : "side-side";
  t.gravity = o.gravity;
  t.source = "BModes section-property file " + path;
  t.name = d.lines().empty() ? "bmodes" : d.lines().front();
  t.length = o.length;
  read_sections(d, fa, Multipliers{}, o.length, t);
  t.top_mass = o.top_mass, t.top_cg = o.top_cg, t.top_inertia = o.top_inertia;
  t.notes.push_back(std::string("direction ") + t.direction + ": mass_den, " + (fa ? "flp" : "edge") +
                    "_stff, " + (fa ? "flp" : "edge") + "_iner; sec_loc x length");
  return t;
}

}  // namespace monotower
