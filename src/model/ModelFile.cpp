// Model file stage: parse (toml++), apply --set overrides, then check every key against its rule.
#include "model/ModelFile.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "core/Errors.hpp"
#include "core/ValueText.hpp"
#include "model/BaseSupport.hpp"
#include "model/ModelKeys.hpp"
#include "model/TomlAccess.hpp"
#include "model/TowerSections.hpp"

namespace monotower {
namespace {

// Every number of the file (after overrides) against its usual range (ModelKeys.hpp): the keys of tables,
// the entries of arrays of tables ([[tower.segment]]), of numbers (tower.sections.z: the first entry outside
// its range, with a count of the others) and of rows (tower.profile's [z, R_e, R_i], by column).
// The entries of the array `key` against its range: the first one outside, with a count of the others (a
// column in the wrong unit is one line, not one per station).
void check_entries(const std::string& key, const std::vector<double>& v, std::vector<ImplausibleInput>& out) {
  std::vector<ImplausibleInput> entries;
  for (std::size_t i = 0; i < v.size(); ++i)
    check_plausible(key + "[" + std::to_string(i) + "]", v[i], entries);
  if (entries.empty()) return;
  entries.front().more = int(entries.size()) - 1;
  out.push_back(entries.front());
}

void collect_implausible(const toml::node& n, const std::string& path, std::vector<ImplausibleInput>& out) {
  if (auto t = n.as_table()) {
    for (const auto& [k, v] : *t)
      collect_implausible(v, path.empty() ? std::string(k.str()) : path + "." + std::string(k.str()), out);
    return;
  }
  if (auto v = n.value<double>(); v && (n.is_floating_point() || n.is_integer())) {
    check_plausible(path, *v, out);
    return;
  }
  const toml::array* a = n.as_array();
  if (!a) return;
  std::vector<double> numbers;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = *a->get(i);
    const std::string at = path + "[" + std::to_string(i) + "]";
    if (e.is_table()) {
      collect_implausible(e, at, out);
    } else if (auto row = e.as_array()) {
      for (const auto& k : model_keys()) {
        const std::string prefix = normalised_key(path) + "[].";
        if (k.kind != ModelKey::Kind::Column || std::string(k.key).rfind(prefix, 0) != 0) continue;
        auto x = k.column < int(row->size()) ? (*row)[std::size_t(k.column)].value<double>() : std::nullopt;
        if (x) check_plausible(at + "." + std::string(k.key).substr(prefix.size()), *x, out);
      }
    } else if (auto x = e.value<double>()) {
      numbers.push_back(*x);
    }
  }
  check_entries(path, numbers, out);
}

// The inputs outside their usual range, as warnings (naming --set for an overridden key) and, farthest
// first, as the suspects of a numerical failure.
void note_implausible(const toml::table& root, const std::vector<Override>& overrides,
                      const std::string& label, Model& m) {
  std::vector<ImplausibleInput> odd;
  collect_implausible(root, "", odd);
  const SectionTable& st = m.tower.sections;
  if (!st.file.empty()) {  // a table read from a CSV file: its columns, under their model-file names
    check_entries("tower.sections.z", st.z, odd);
    check_entries("tower.sections.mass_per_length", st.mass_per_length, odd);
    check_entries("tower.sections.bending_stiffness", st.bending_stiffness, odd);
    check_entries("tower.sections.rotary_inertia", st.rotary_inertia, odd);
  }
  for (const auto& in : odd) {
    bool set = false;
    for (const auto& o : overrides) set = set || o.key == in.key;
    m.warnings.push_back(plausibility_warning(set ? label + " (--set)" : label, in));
  }
  std::stable_sort(odd.begin(), odd.end(),
                   [](const ImplausibleInput& a, const ImplausibleInput& b) { return a.factor > b.factor; });
  for (const auto& in : odd) m.implausible.push_back(in.text());
}

// The model's TOML after overrides, as echoed into outputs: self-contained, so a section table read from a
// file is written inline (its z, m, EI and rho I columns; the outer diameter, checked equal to the profile's,
// is dropped), after a comment naming the file.
std::string echoed_text(toml::table& root, const SectionTable& sections) {
  std::string head;
  if (!sections.file.empty()) {
    toml::table& s = *root["tower"]["sections"].as_table();
    s.erase("file");
    const auto put = [&](const char* key, const std::vector<double>& v) {
      toml::array a;
      for (double x : v) a.push_back(x);
      s.insert_or_assign(key, std::move(a));
    };
    put("z", sections.z);
    put("mass_per_length", sections.mass_per_length);
    put("bending_stiffness", sections.bending_stiffness);
    if (!sections.rotary_inertia.empty()) put("rotary_inertia", sections.rotary_inertia);
    head = "# [tower.sections] read from " + sections.file + "\n";
  }
  std::ostringstream s;
  s << root;
  return head + s.str();
}

}  // namespace

Override parse_override(const std::string& argument) {
  auto eq = argument.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set", argument, "", "expected key=value, e.g. soil.shear_modulus=2.456e8");
  return {argument.substr(0, eq), argument.substr(eq + 1)};
}

Model load_model(const std::string& path, const std::vector<Override>& overrides,
                 std::vector<std::string>* warnings) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "(file)", path, "cannot be read: give an existing model file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return load_model_text(buffer.str(), path, overrides, warnings);
}

Model load_model_text(const std::string& text, const std::string& label,
                      const std::vector<Override>& overrides, std::vector<std::string>* warnings) {
  toml::table root = parse_toml_text(text, label);
  static const std::set<std::string> schema = model_schema();
  for (const auto& o : overrides) apply_override(root, o.key, o.value, schema, label);
  check_known_keys(root, schema, label);

  TomlReader r(root, label);
  r.set_units(model_key_unit);  // messages name the key's unit (ModelKeys.hpp)
  Model m;
  m.source_file = label;
  for (const auto& o : overrides) m.overridden.push_back(o.key + " = " + o.value);
  m.name = r.string("name");

  // [environment]
  auto& env = m.environment;
  env.gravity = r.number("environment.gravity", Rule::NonNegative);
  env.sea_depth = r.number("environment.sea_depth", Rule::NonNegative);
  env.water_density = r.number_or("environment.water_density", 1025.0, Rule::Positive);

  // [tower]
  auto& t = m.tower;
  t.length = r.number("tower.length", Rule::Positive);
  t.caisson_height = r.number("tower.caisson_height", Rule::Positive);
  t.shaft_bottom = r.number("tower.shaft_bottom", Rule::Positive);
  t.inner_liquid_level = r.number("tower.inner_liquid_level", Rule::Positive);
  t.liquid_density = r.number_or("tower.liquid_density", 1025.0, Rule::Positive);
  t.smoothing = r.number_or("tower.smoothing", 0.0, Rule::NonNegative);
  const double L = t.length, l2 = t.caisson_height, h1 = t.shaft_bottom;
  if (!(l2 < L))
    throw InputError(label, "tower.caisson_height", number_text(l2),
                     "must lie below the tower top tower.length = " + number_text(L));
  if (!(h1 < l2))
    throw InputError(label, "tower.shaft_bottom", number_text(h1),
                     "must lie below tower.caisson_height = " + number_text(l2) +
                         " (0 < h1 < l2: the shaft continues into the caisson)");
  if (t.inner_liquid_level < h1 || t.inner_liquid_level >= L)
    throw InputError(label, "tower.inner_liquid_level", number_text(t.inner_liquid_level),
                     "the inner free surface must lie in [shaft_bottom, length) = [" + number_text(h1) +
                         ", " + number_text(L) + ")");

  // tower.profile = [[z, R_e, R_i], ...]
  const toml::array* prof = r.array("tower.profile");
  for (std::size_t i = 0; i < prof->size(); ++i) {
    const std::string key = "tower.profile[" + std::to_string(i) + "]";
    const toml::array* row = (*prof)[i].as_array();
    if (!row || row->size() != 3)
      throw InputError(label, key, r.show((*prof)[i]),
                       "each row must be [z, outer_radius, inner_radius] in m");
    ProfilePoint p;
    double* slots[3] = {&p.z, &p.outer_radius, &p.inner_radius};
    for (int k = 0; k < 3; ++k) {
      auto v = (*row)[k].value<double>();
      if (!v) throw InputError(label, key, r.show((*prof)[i]), "each entry must be a number (m)");
      *slots[k] = *v;
    }
    if (p.outer_radius <= 0)
      throw InputError(label, key + ".outer_radius", number_text(p.outer_radius), "must be > 0 m");
    if (p.inner_radius < 0)
      throw InputError(label, key + ".inner_radius", number_text(p.inner_radius), "must be >= 0 m");
    if (!(p.inner_radius < p.outer_radius))
      throw InputError(label, key + ".inner_radius", number_text(p.inner_radius),
                       "must be below the outer radius " + number_text(p.outer_radius));
    t.profile.push_back(p);
  }
  if (t.profile.size() < 2)
    throw InputError(label, "tower.profile", std::to_string(t.profile.size()) + " rows",
                     "needs at least two rows, from z = 0 to z = length");
  if (t.profile.front().z != 0.0)
    throw InputError(label, "tower.profile[0].z", number_text(t.profile.front().z), "must be 0 (the seabed)");
  if (std::abs(t.profile.back().z - L) > 1e-9 * L)
    throw InputError(label, "tower.profile[" + std::to_string(t.profile.size() - 1) + "].z",
                     number_text(t.profile.back().z), "must equal tower.length = " + number_text(L));
  const bool empty_shaft = !(t.inner_liquid_level > h1);
  for (std::size_t i = 1; i < t.profile.size(); ++i) {
    const auto &a = t.profile[i - 1], &b = t.profile[i];
    const std::string key = "tower.profile[" + std::to_string(i) + "].z";
    if (b.z < a.z)
      throw InputError(label, key, number_text(b.z), "z must not decrease (a repeated z marks a jump)");
    if (b.z == a.z) {
      if (i >= 2 && t.profile[i - 2].z == a.z)
        throw InputError(label, key, number_text(b.z), "a z may appear at most twice (one jump)");
      // R_e may jump anywhere (issue 13; README "Steps anywhere" says what the hydrodynamics assume). R_i
      // may jump anywhere but inside the liquid column: the internal constraints need a continuous wall.
      const bool jump_i = a.inner_radius != b.inner_radius;
      if (jump_i && b.z > h1 && b.z <= t.inner_liquid_level && t.inner_liquid_level > h1)
        throw InputError(label, key, number_text(b.z),
                         "R_i may not jump inside the liquid column (shaft_bottom, inner_liquid_level] = (" +
                             number_text(h1) + ", " + number_text(t.inner_liquid_level) +
                             "]: the internal hydrodynamics need a continuous shaft wall there");
    }
  }
  for (std::size_t i = 0; i < t.profile.size(); ++i) {
    const auto& p = t.profile[i];
    const bool below = p.z < h1 || (p.z == h1 && (i + 1 < t.profile.size() && t.profile[i + 1].z == h1));
    if (!empty_shaft && below && p.inner_radius != 0.0)
      throw InputError(label, "tower.profile[" + std::to_string(i) + "].inner_radius",
                       number_text(p.inner_radius),
                       "must be 0 below tower.shaft_bottom (the shaft holds liquid)");
  }

  // [[tower.segment]]: rho_b(z), E(z) piecewise, covering 0..L without gaps. Optional with a section table,
  // which then holds every structural property (a placeholder segment keeps TowerGeometry's lookups defined).
  if (!r.has("tower.segment") && r.has("tower.sections")) t.segments.push_back({0.0, L, 0.0, 0.0});
  const toml::array empty_array;
  const toml::array* segs = t.segments.empty() ? r.array("tower.segment") : &empty_array;
  double covered = 0.0;
  for (std::size_t i = 0; i < segs->size(); ++i) {
    const std::string base = "tower.segment[" + std::to_string(i) + "]";
    Segment s;
    s.z_from = r.number(base + ".z_from", Rule::NonNegative);
    s.z_to = r.number(base + ".z_to", Rule::Positive);
    s.density = r.number(base + ".density", Rule::Positive);
    s.youngs_modulus = r.number(base + ".youngs_modulus", Rule::Positive);
    if (std::abs(s.z_from - covered) > 1e-9 * L)
      throw InputError(label, base + ".z_from", number_text(s.z_from),
                       "segments must be contiguous and ascending: expected " + number_text(covered));
    if (!(s.z_to > s.z_from))
      throw InputError(label, base + ".z_to", number_text(s.z_to),
                       "must exceed z_from = " + number_text(s.z_from));
    covered = s.z_to;
    t.segments.push_back(s);
  }
  if (t.segments.empty() || (!segs->empty() && std::abs(covered - L) > 1e-9 * L))
    throw InputError(label, "tower.segment", "up to z = " + number_text(covered),
                     "segments must cover 0 <= z <= length = " + number_text(L));

  read_point_masses(r, t);
  read_section_table(r, t);
  if (r.has("tower.direction")) t.direction = r.choice_or("tower.direction", "", {"fore-aft", "side-side"});

  // environment vs tower
  if (env.sea_depth > 0.0 && env.sea_depth < l2)
    throw InputError(
        label, "environment.sea_depth", number_text(env.sea_depth),
        "a sea shallower than the caisson top (d < l2 = " + number_text(l2) + ") is outside the model");
  if (env.sea_depth >= L)
    throw InputError(label, "environment.sea_depth", number_text(env.sea_depth),
                     "the tower top must stand above the sea surface (d < length = " + number_text(L) + ")");
  if (env.gravity == 0.0 && (env.sea_depth > 0.0 || !empty_shaft))
    throw InputError(label, "environment.gravity", "0",
                     "gravity 0 is allowed only with neither sea water nor contained liquid");

  // [soil]
  auto& soil = m.soil;
  soil.rigid = r.boolean_or("soil.rigid", false);
  if (soil.rigid && (r.has("soil.base_stiffness") || has_base_support_keys(r)))
    throw InputError(label, "soil.rigid", "true",
                     "a rigid soil takes no soil.base_* or vertical_stiffness keys");
  if (!soil.rigid) read_base_support(r, soil);
  if (!soil.rigid && !soil.base.present) {
    soil.shear_modulus = r.number("soil.shear_modulus", Rule::Positive);
    soil.poisson_ratio = r.number("soil.poisson_ratio", Rule::NonNegative);
    if (soil.poisson_ratio >= 0.5)
      throw InputError(label, "soil.poisson_ratio", number_text(soil.poisson_ratio), "must lie in [0, 0.5)");
    soil.foundation_radius = r.number("soil.foundation_radius", Rule::Positive);
    soil.density = r.number_or("soil.density", soil.density, Rule::Positive);
  }

  // [top_body]
  auto& tb = m.top_body;
  // Required (issue 9): a forgotten table must not silently mean "no top body".
  if (!r.has("top_body.mass"))
    throw InputError(label, "top_body.mass", "(missing)",
                     "required: give [top_body] mass (kg; mass = 0 for a tower without a top body)");
  tb.mass = r.number("top_body.mass", Rule::NonNegative);
  tb.centre_of_gravity = r.number_or("top_body.centre_of_gravity", 0.0, Rule::Finite);
  const bool has_inertia = r.has("top_body.inertia"), has_rg = r.has("top_body.radius_of_gyration");
  if (has_inertia && has_rg)
    throw InputError(label, "top_body.radius_of_gyration", r.show_key("top_body.radius_of_gyration"),
                     "give either top_body.inertia or top_body.radius_of_gyration, not both");
  if (has_rg) {
    const double rg = r.number("top_body.radius_of_gyration", Rule::NonNegative);
    tb.inertia = tb.mass * (rg * rg + tb.centre_of_gravity * tb.centre_of_gravity);  // Appendix C, Steiner
  } else {
    tb.inertia = r.number_or("top_body.inertia", 0.0, Rule::NonNegative);
  }

  // [discretisation]
  auto& ds = m.discretisation;
  if (r.has("discretisation.beam_functions")) {
    const toml::array* bf = r.array("discretisation.beam_functions");
    if (bf->size() != 3)
      throw InputError(label, "discretisation.beam_functions", r.show_key("discretisation.beam_functions"),
                       "must be [n1, n2, n3], three non-negative integers");
    for (int k = 0; k < 3; ++k) {
      auto v = (*bf)[k].value<int64_t>();
      if (!v || *v < 0 || *v > 60)
        throw InputError(label, "discretisation.beam_functions", r.show_key("discretisation.beam_functions"),
                         "must be [n1, n2, n3], integers in 0..60");
      ds.beam_functions[k] = static_cast<int>(*v);
    }
  }
  ds.internal_trefftz = r.integer_or("discretisation.internal_trefftz", ds.internal_trefftz, 1, 200);
  ds.external_trefftz = r.integer_or("discretisation.external_trefftz", ds.external_trefftz, 1, 200);
  ds.heave_trefftz = r.integer_or("discretisation.heave_trefftz", ds.heave_trefftz, 1, 200);
  ds.sloshing_modes = r.integer_or("discretisation.sloshing_modes", ds.sloshing_modes, 0, 50);
  ds.quadrature_points = r.integer_or("discretisation.quadrature_points", ds.quadrature_points, 2, 64);
  ds.quadrature_max_piece =
      r.number_or("discretisation.quadrature_max_piece", ds.quadrature_max_piece, Rule::Positive);
  ds.basis = r.enum_or("discretisation.basis", ds.basis, kBasisNames);
  ds.element_degree = r.integer_or("discretisation.element_degree", ds.element_degree, 3, 30);
  ds.element_max_length =
      r.number_or("discretisation.element_max_length", ds.element_max_length, Rule::NonNegative);
  if (resolved_basis(m) == BasisKind::Paper &&
      ds.beam_functions[0] + ds.beam_functions[1] + ds.beam_functions[2] + (soil.rigid ? 0 : 2) == 0)
    throw InputError(label, "discretisation.beam_functions", "[0, 0, 0]",
                     "a clamped tower needs at least one beam function");

  // [physics]
  auto& ph = m.physics;
  ph.axial_force = r.enum_or("physics.axial_force", ph.axial_force, kAxialForceNames);
  ph.axial_sign = r.enum_or("physics.axial_sign", ph.axial_sign, kAxialSignNames);
  ph.heave_hydrostatic = r.enum_or("physics.heave_hydrostatic", ph.heave_hydrostatic, kHeaveHydrostaticNames);
  ph.rotary_inertia = r.boolean_or("physics.rotary_inertia", ph.rotary_inertia);

  // Warning: eq. (63) assumes an upright cylinder at the inner free surface.
  if (!empty_shaft) {
    const double zf = t.inner_liquid_level;
    for (std::size_t i = 1; i < t.profile.size(); ++i) {
      const auto &a = t.profile[i - 1], &b = t.profile[i];
      if (a.z < zf + t.smoothing && b.z > zf - t.smoothing && b.z > a.z && a.inner_radius != b.inner_radius) {
        m.warnings.push_back(label + ": tower.inner_liquid_level = " + number_text(zf) +
                             ": R_i is not constant at the inner free surface; eq. (63) assumes an upright "
                             "cylinder there");
        break;
      }
    }
  }
  note_implausible(root, overrides, label, m);
  if (warnings) warnings->insert(warnings->end(), m.warnings.begin(), m.warnings.end());
  m.source_text = echoed_text(root, t.sections);
  return m;
}

}  // namespace monotower
