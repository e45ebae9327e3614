// The one table of model-file keys, units and usual ranges; see ModelKeys.hpp.
#include "model/ModelKeys.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "core/ValueText.hpp"
#include "model/TomlAccess.hpp"

namespace monotower {
namespace {

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
using K = ModelKey::Kind;

// The usual ranges are deliberately wide: they hold every tower the field builds (Draugen's concrete shaft,
// steel monopiles, wind-turbine towers, the paper's cases) and reject the slips a user makes (a value in
// MPa, GPa, g/cm^3 or mm for an SI one). A value outside is legal and only warned about (README
// "Plausibility").
const std::vector<ModelKey> kModelKeys = {
    {"name", K::Value, "", kNone, kNone, false, "", -1},
    {"environment", K::Table, "", kNone, kNone, false, "", -1},
    {"environment.gravity", K::Value, "m/s^2", 9.7, 9.9, true,
     "9.78-9.83 on the Earth's surface; 0: a dry tower", -1},
    {"environment.sea_depth", K::Value, "m", 5, 1000, true, "offshore sites; 0: no sea water", -1},
    {"environment.water_density", K::Value, "kg/m^3", 990, 1050, false, "fresh to sea water, 1025 typical",
     -1},
    {"tower", K::Table, "", kNone, kNone, false, "", -1},
    {"tower.length", K::Value, "m", 10, 1000, false, "towers of 10 m to 1 km", -1},
    {"tower.caisson_height", K::Value, "m", 0.5, 500, false, "caissons and transition pieces", -1},
    {"tower.shaft_bottom", K::Value, "m", 0.1, 500, false, "heights on the tower", -1},
    {"tower.inner_liquid_level", K::Value, "m", 0.1, 1000, false, "heights on the tower", -1},
    {"tower.liquid_density", K::Value, "kg/m^3", 600, 2500, false, "oil, water, sea water, drilling mud", -1},
    {"tower.smoothing", K::Value, "m", 0, 20, false, "a few metres (Appendix C: about 3 m)", -1},
    {"tower.profile", K::Value, "m", kNone, kNone, false, "", -1},
    {"tower.profile[].z", K::Column, "m", 0, 1000, false, "heights on the tower", 0},
    {"tower.profile[].outer_radius", K::Column, "m", 0.1, 100, false, "shafts and caissons", 1},
    {"tower.profile[].inner_radius", K::Column, "m", 0.05, 100, true, "shafts; 0: solid", 2},
    {"tower.segment", K::Table, "", kNone, kNone, false, "", -1},
    {"tower.segment[]", K::Table, "", kNone, kNone, false, "", -1},
    {"tower.segment[].z_from", K::Value, "m", 0, 1000, false, "heights on the tower", -1},
    {"tower.segment[].z_to", K::Value, "m", 0, 1000, false, "heights on the tower", -1},
    {"tower.segment[].density", K::Value, "kg/m^3", 500, 10000, false,
     "effective densities: hollow or ballasted concrete 500-3000, steel with outfitting 7850-9000", -1},
    {"tower.segment[].youngs_modulus", K::Value, "N/m^2", 1e9, 3e11, false,
     "concrete 2.5e10-4.5e10, steel 2.1e11", -1},
    {"tower.point_mass", K::Table, "", kNone, kNone, false, "", -1},
    {"tower.point_mass[]", K::Table, "", kNone, kNone, false, "", -1},
    {"tower.point_mass[].z", K::Value, "m", 0, 1000, false, "heights on the tower", -1},
    {"tower.point_mass[].mass", K::Value, "kg", 1, 1e8, false, "flanges, platforms, boat landings", -1},
    {"tower.point_mass[].inertia", K::Value, "kg m^2", 0, 1e12, false, "", -1},
    {"tower.sections", K::Table, "", kNone, kNone, false, "", -1},
    {"tower.sections.interpolation", K::Value, "", kNone, kNone, false, "", -1},
    {"tower.sections.file", K::Value, "", kNone, kNone, false, "", -1},
    {"tower.sections.z", K::Value, "m", 0, 1000, false, "heights on the tower", -1},
    {"tower.sections.mass_per_length", K::Value, "kg/m", 10, 1e8, false,
     "steel towers 1e3-2e4, concrete shafts 1e4-1e6, caissons up to 1e7", -1},
    {"tower.sections.bending_stiffness", K::Value, "N m^2", 1e6, 1e18, false,
     "steel towers 1e10-1e13, concrete shafts 1e13-1e17", -1},
    {"tower.sections.rotary_inertia", K::Value, "kg m", 0, 1e12, false, "", -1},
    {"tower.sections.outer_diameter", K::Value, "m", 0.2, 200, false, "shafts and caissons", -1},
    {"tower.direction", K::Value, "", kNone, kNone, false, "", -1},
    {"soil", K::Table, "", kNone, kNone, false, "", -1},
    {"soil.rigid", K::Value, "", kNone, kNone, false, "", -1},
    {"soil.shear_modulus", K::Value, "N/m^2", 1e6, 1e10, false,
     "soft clay 1e6-1e7, sand and stiff clay 1e7-1e9, rock up to 1e10", -1},
    {"soil.poisson_ratio", K::Value, "1", 0.1, 0.5, false, "soils 0.1-0.5", -1},
    {"soil.foundation_radius", K::Value, "m", 0.5, 200, false, "piles to gravity bases", -1},
    {"soil.density", K::Value, "kg/m^3", 1300, 2500, false, "soils", -1},
    // The base matrix of the wind tools (issue 19, model/BaseSupport.hpp): [K11 K15; K15 K55] and friends.
    {"soil.base_stiffness", K::Value, "N/m, N, N m/rad", kNone, kNone, false, "", -1},
    {"soil.base_damping", K::Value, "N s/m, N s, N m s/rad", kNone, kNone, false, "", -1},
    {"soil.base_added_mass", K::Value, "kg, kg m, kg m^2", kNone, kNone, false, "", -1},
    {"soil.base_mass", K::Value, "kg", 0, 1e10, false, "", -1},
    {"soil.base_centre_of_mass", K::Value, "m", -200, 200, false, "", -1},
    {"soil.base_inertia", K::Value, "kg m^2", 0, 1e15, false, "", -1},
    {"soil.vertical_stiffness", K::Value, "N/m", 1e6, 1e13, false, "", -1},
    {"top_body", K::Table, "", kNone, kNone, false, "", -1},
    {"top_body.mass", K::Value, "kg", 1e3, 1e9, true, "nacelles 1e5-1e6, decks 1e7-1e8; 0: no top body", -1},
    {"top_body.centre_of_gravity", K::Value, "m", -100, 100, false, "above the tower top", -1},
    {"top_body.inertia", K::Value, "kg m^2", 0, 1e14, false, "", -1},
    {"top_body.radius_of_gyration", K::Value, "m", 0, 200, false, "", -1},
    {"discretisation", K::Table, "", kNone, kNone, false, "", -1},
    {"discretisation.beam_functions", K::Value, "1", kNone, kNone, false, "", -1},
    {"discretisation.internal_trefftz", K::Value, "1", kNone, kNone, false, "", -1},
    {"discretisation.external_trefftz", K::Value, "1", kNone, kNone, false, "", -1},
    {"discretisation.heave_trefftz", K::Value, "1", kNone, kNone, false, "", -1},
    {"discretisation.sloshing_modes", K::Value, "1", kNone, kNone, false, "", -1},
    {"discretisation.quadrature_points", K::Value, "1", kNone, kNone, false, "", -1},
    {"discretisation.quadrature_max_piece", K::Value, "m", kNone, kNone, false, "", -1},
    {"discretisation.basis", K::Value, "", kNone, kNone, false, "", -1},
    {"discretisation.element_degree", K::Value, "1", kNone, kNone, false, "", -1},
    {"discretisation.element_max_length", K::Value, "m", kNone, kNone, false, "", -1},
    {"physics", K::Table, "", kNone, kNone, false, "", -1},
    {"physics.axial_force", K::Value, "", kNone, kNone, false, "", -1},
    {"physics.axial_sign", K::Value, "", kNone, kNone, false, "", -1},
    {"physics.heave_hydrostatic", K::Value, "", kNone, kNone, false, "", -1},
    {"physics.rotary_inertia", K::Value, "", kNone, kNone, false, "", -1},
};

std::string last_component(const std::string& key) {
  const auto dot = key.find_last_of('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

}  // namespace

bool ModelKey::has_range() const { return !std::isnan(low) && !std::isnan(high); }

const std::vector<ModelKey>& model_keys() { return kModelKeys; }

std::string normalised_key(const std::string& key) {
  std::string out;
  for (std::size_t i = 0; i < key.size(); ++i) {
    out += key[i];
    if (key[i] == '[') {
      const auto close = key.find(']', i);
      if (close == std::string::npos) return key;  // malformed: left as it is (no row matches it)
      out += ']';
      i = close;
    }
  }
  return out;
}

const ModelKey* find_model_key(const std::string& key) {
  const std::string n = normalised_key(key);
  for (const auto& k : kModelKeys)
    if (n == k.key) return &k;
  return nullptr;
}

std::string model_key_unit(const std::string& key) {
  const ModelKey* k = find_model_key(key);
  return k ? k->unit : "";
}

std::string nearest_model_key(const std::string& key) {
  static const std::set<std::string> values = [] {
    std::set<std::string> v;
    for (const auto& k : kModelKeys)
      if (k.kind == K::Value) v.insert(k.key);
    return v;
  }();
  const std::string near = nearest_key(normalised_key(key), values);
  if (!near.empty()) return near;
  // The right name in the wrong table ("tower.shear_modulus", "shear_modulus").
  for (const auto& k : values)
    if (last_component(k) == last_component(key)) return k;
  return "";
}

std::set<std::string> model_schema() {
  std::set<std::string> keys;
  for (const auto& k : kModelKeys)
    if (k.kind != K::Column) keys.insert(k.key);
  return keys;
}

std::string ImplausibleInput::text() const {
  const std::string unit = row->unit[0] ? std::string(" ") + row->unit : "";
  std::string s = key + " = " + number_text(value) + unit + " (usual " + number_text(row->low, 6) + ".." +
                  number_text(row->high, 6) + unit;
  if (row->usual[0]) s += std::string(": ") + row->usual;
  s += ")";
  if (more > 0) s += " and " + std::to_string(more) + " more entries of the array";
  return s;
}

void check_plausible(const std::string& key, double value, std::vector<ImplausibleInput>& out) {
  const ModelKey* row = find_model_key(key);
  if (!row && !key.empty() && key.back() == ']') row = find_model_key(key.substr(0, key.find_last_of('[')));
  if (!row || !row->has_range() || !std::isfinite(value)) return;
  if ((row->zero_ok && value == 0.0) || (value >= row->low && value <= row->high)) return;
  ImplausibleInput in;
  in.key = key;
  in.value = value;
  in.row = row;
  // How far outside, as a factor beyond the nearer bound of the same sign; a sign or zero slip (no such
  // bound) counts as farther than any factor.
  const double lo = row->low, hi = row->high;
  if (value > hi && hi > 0)
    in.factor = value / hi;
  else if (value < lo && lo > 0 && value > 0)
    in.factor = lo / value;
  else if (value < lo && lo < 0)
    in.factor = value / lo;
  else
    in.factor = 1e30;
  out.push_back(in);
}

std::string plausibility_warning(const std::string& label, const ImplausibleInput& input) {
  return label + ": " + input.text() + ": outside the usual range; check the value and its unit (SI)";
}

std::string suspect_inputs(const Model& model) {
  // Named in order of likelihood: a value outside its usual range (a unit slip, farthest first), else what the
  // user changed from a model file that presumably worked.
  const bool odd = !model.implausible.empty();
  const std::vector<std::string>& items = odd ? model.implausible : model.overridden;
  if (items.empty()) return "";
  std::string s = odd ? "; most likely responsible: "
                      : "; no input lies outside its usual range; changed from " + model.source_file + ": ";
  const std::size_t most = 3;
  for (std::size_t i = 0; i < items.size() && i < most; ++i) s += (i ? "; " : "") + items[i];
  if (items.size() > most) s += " (and " + std::to_string(items.size() - most) + " more)";
  return s;
}

}  // namespace monotower
