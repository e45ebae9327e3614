#include "scenario/Scenario.hpp"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "core/Constants.hpp"
#include "core/Errors.hpp"
#include "core/ValueText.hpp"
#include "model/ModelKeys.hpp"
#include "model/TomlAccess.hpp"
#include "scenario/ScenarioKeys.hpp"
#include "scenario/ScenarioLimits.hpp"
#include "scenario/ScenarioText.hpp"

namespace monotower {
namespace {
/// What initial.value is for each kind of release (README, "Time domain").
std::string initial_value_meaning(InitialKind kind) {
  switch (kind) {
    case InitialKind::TipForce:
      return "the static tip force released at t = 0, N";
    case InitialKind::TipDisplacement:
      return "the tip displacement released at t = 0, m";
    case InitialKind::Mode:
      return "the tip displacement of the coupled mode initial.mode, m";
    case InitialKind::Sloshing:
      return "the wall elevation of sloshing mode initial.mode, m";
    case InitialKind::Heave:
      return "the heave displacement released at t = 0, m";
    case InitialKind::Rest:
      break;
  }
  return "nothing (at rest)";
}
}  // namespace

Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "(file)", path, "cannot be read: give an existing scenario file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return load_scenario_text(buffer.str(), path, overrides);
}

Scenario load_scenario_text(const std::string& toml_text, const std::string& path,
                            const std::vector<Override>& overrides) {
  toml::table root = parse_toml_text(toml_text, path);
  std::vector<Override> model_overrides;
  for (const auto& o : overrides) {
    if (o.key.rfind("model.", 0) == 0) {
      model_overrides.push_back({o.key.substr(6), o.value});
      continue;
    }
    // A model key without the prefix: say how to write it rather than "unknown key".
    if (!scenario_schema().count(normalised_key(o.key)) && find_model_key(o.key))
      throw InputError(
          "--set " + o.key, o.key, o.value,
          "a key of the model, not of the scenario " + path + ": write --set model." + o.key + "=" + o.value);
    apply_override(root, o.key, o.value, scenario_schema(), path);
  }
  // [model_overrides] is free-form (model keys, checked by the model loader), so skip it here.
  toml::table checked = root;
  checked.erase("model_overrides");
  check_known_keys(checked, scenario_schema(), path);
  TomlReader r(root, path);
  Scenario s;
  s.source_file = path;
  s.name = r.string("name");
  const std::string model_rel = r.string("model");
  namespace fs = std::filesystem;
  s.model_path = (fs::path(path).parent_path() / model_rel).lexically_normal().string();
  if (!fs::exists(s.model_path))
    throw InputError(path, "model", "\"" + model_rel + "\"",
                     "no model file at " + s.model_path + " (the path is relative to the scenario)");
  std::vector<Override> all;
  if (auto mo = r.table("model_overrides")) {
    for (const auto& [k, v] : *mo) {
      std::ostringstream val;
      if (auto str = v.as_string())
        val << '"' << str->get() << '"';
      else if (auto d = v.as_floating_point()) {
        val.precision(17);
        val << d->get();
      } else if (auto i = v.as_integer())
        val << i->get();
      else if (auto b = v.as_boolean())
        val << (b->get() ? "true" : "false");
      else
        throw InputError(path, "model_overrides." + std::string(k.str()), "(table or array)",
                         "give a number, a string or a boolean (an array: use --set model.KEY=[...])");
      all.push_back({std::string(k.str()), val.str()});
    }
  }
  for (const auto& o : model_overrides) all.push_back(o);
  s.model = load_model(s.model_path, all);

  // [initial]
  s.initial.kind = r.enum_or("initial.kind", InitialKind::Rest, kInitialKindNames);
  // A release needs its size: without it (or with 0) nothing moves and the run means nothing.
  if (s.initial.kind != InitialKind::Rest) {
    const std::string kind = "\"" + std::string(name_of(s.initial.kind, kInitialKindNames)) + "\"";
    if (!r.has("initial.value"))
      throw InputError(path, "initial.value", "(missing)",
                       "required with initial.kind = " + kind + ": " + initial_value_meaning(s.initial.kind));
    s.initial.value = r.number("initial.value", Rule::Finite);
    if (s.initial.value == 0.0)
      throw InputError(path, "initial.value", r.show_key("initial.value"),
                       "must not be 0 with initial.kind = " + kind + " (nothing would move): give " +
                           initial_value_meaning(s.initial.kind) + ", or initial.kind = \"rest\"");
  }
  s.initial.mode = r.integer_or("initial.mode", 1, 1, 1000);
  if (s.initial.kind == InitialKind::Sloshing && s.initial.mode > s.model.discretisation.sloshing_modes)
    throw InputError(path, "initial.mode", std::to_string(s.initial.mode),
                     "must be at most discretisation.sloshing_modes = " +
                         std::to_string(s.model.discretisation.sloshing_modes));

  // [[load]]
  if (r.has("load")) {
    const toml::array* loads = r.array("load");
    for (std::size_t i = 0; i < loads->size(); ++i) {
      const std::string b = "load[" + std::to_string(i) + "]";
      Load l;
      l.kind = r.enum_or(b + ".kind", PulseShape::HalfSine, kPulseShapeNames);
      l.direction = r.enum_or(b + ".direction", LoadDirection::Horizontal, kLoadDirectionNames);
      l.z = r.number_or(b + ".z", s.model.tower.length, Rule::NonNegative);
      if (l.z > s.model.tower.length)
        throw InputError(path, b + ".z", number_text(l.z),
                         "must lie on the tower, 0 <= z <= length = " + number_text(s.model.tower.length));
      l.start = r.number_or(b + ".start", 0.0, Rule::NonNegative);
      l.duration = r.number(b + ".duration", Rule::Positive);
      const bool has_peak = r.has(b + ".peak"), has_impulse = r.has(b + ".impulse");
      if (has_peak == has_impulse)
        throw InputError(path, b + ".peak", has_peak ? r.show_key(b + ".peak") : "(missing)",
                         "give exactly one of peak (N) or impulse (N s)");
      if (has_peak) {
        l.peak = r.number(b + ".peak", Rule::Finite);
      } else {
        const double j = r.number(b + ".impulse", Rule::Finite);
        // half-sine: J = 2 P T / pi; rectangular: J = P T
        l.peak = l.kind == PulseShape::HalfSine ? j * kPi / (2 * l.duration) : j / l.duration;
      }
      s.loads.push_back(l);
    }
  }

  s.waves = read_wave_settings(r, path);             // [waves] (scenario/WaveSettings.cpp)
  s.earthquake = read_earthquake_settings(r, path);  // [earthquake] (scenario/EarthquakeSettings.cpp)

  // [simulation]
  auto& sim = s.simulation;
  sim.duration = r.number_or("simulation.duration", sim.duration, Rule::Positive);
  sim.sample_interval = r.number_or("simulation.sample_interval", sim.sample_interval, Rule::Positive);
  if (sim.sample_interval > sim.duration)
    throw InputError(path, "simulation.sample_interval", number_text(sim.sample_interval),
                     "must not exceed simulation.duration = " + number_text(sim.duration));
  sim.integrator = r.enum_or("simulation.integrator", sim.integrator, kIntegratorNames);
  sim.rtol = r.number_or("simulation.rtol", sim.rtol, Rule::Positive);
  // Absent: 0, derived per coordinate from rtol and the coordinate's scale (README, "Tolerances").
  if (r.has("simulation.atol")) sim.atol = r.number_or("simulation.atol", sim.atol, Rule::Positive);
  sim.max_step = r.number_or("simulation.max_step", sim.max_step, Rule::NonNegative);
  sim.radiation = r.enum_or("simulation.radiation", sim.radiation, kRadiationNames);
  if (sim.integrator == IntegratorKind::Exact && sim.radiation == RadiationKind::Convolution)
    throw InputError(
        path, "simulation.integrator", "\"exact\"",
        "needs a linear time-invariant run: simulation.radiation = \"state-space\", \"frozen\" or "
        "\"none\" (a convolution has no finite state), not \"convolution\"");
  // [waves] with the exact propagator: the wave force is handed over as exact pieces, linear between the
  // samples of its fine grid (statespace/WaveInput, add_wave_force).
  sim.frozen_omega = r.number_or("simulation.frozen_omega", sim.frozen_omega, Rule::NonNegative);
  sim.mode_cutoff_period =
      r.number_or("simulation.mode_cutoff_period", sim.mode_cutoff_period, Rule::Positive);
  sim.mode_count = r.integer_or("simulation.mode_count", 0, 0, 1000);
  sim.kernel_omega_max = r.number_or("simulation.kernel_omega_max", 0.0, Rule::NonNegative);
  sim.kernel_duration = r.number_or("simulation.kernel_duration", 0.0, Rule::NonNegative);
  sim.kernel_frequencies = r.integer_or("simulation.kernel_frequencies", sim.kernel_frequencies, 0, 100000);
  if (sim.kernel_frequencies > 0 && sim.kernel_frequencies < 8)
    throw InputError(path, "simulation.kernel_frequencies", std::to_string(sim.kernel_frequencies),
                     "must be 0 (automatic: d omega = pi / kernel_duration) or at least 8");
  sim.allow_kernel_truncation = r.boolean_or("simulation.allow_kernel_truncation", false);

  s.damping.structural_ratio = r.number_or("damping.structural_ratio", 0.0, Rule::NonNegative);
  if (s.damping.structural_ratio >= 1)
    throw InputError(path, "damping.structural_ratio", number_text(s.damping.structural_ratio),
                     "must lie in [0, 1)");
  s.damping.soil_dashpots = r.boolean_or("damping.soil_dashpots", false);
  const std::string soil_model =
      r.choice_or("damping.soil_model", "matched", {"matched", "richart", "veletsos-verbic"});
  s.damping.soil_model = soil_model == "richart"           ? SoilModel::Richart
                         : soil_model == "veletsos-verbic" ? SoilModel::VeletsosVerbic
                                                           : SoilModel::Matched;
  if (s.damping.soil_model == SoilModel::VeletsosVerbic && sim.radiation == RadiationKind::Convolution)
    throw InputError(path, "damping.soil_model", "\"veletsos-verbic\"",
                     "needs simulation.radiation = \"state-space\", \"frozen\" or \"none\" (the analog's "
                     "internal masses are states; the convolution form has none)");
  if (r.has("damping.soil_model") && !s.damping.soil_dashpots)
    throw InputError(path, "damping.soil_model", r.show_key("damping.soil_model"),
                     "needs damping.soil_dashpots = true (it chooses how the foundation is damped)");

  // [section_loads] heights: equilibrium of the part above each height (statespace/SectionLoadHistory);
  // at a wet height (below the sea surface or the contained liquid) with the hydrodynamic loads on the part
  // above (statespace/WetSectionHistory, README "Section loads along the shaft in the time domain").
  if (r.has("section_loads.heights")) {
    const std::string key = "section_loads.heights";
    s.section_heights = r.number_array(key);
    const Model& m = s.model;
    if (s.section_heights.size() > kMaxSectionHeights)
      throw InputError(path, key, std::to_string(s.section_heights.size()) + " heights",
                       "at most " + std::to_string(kMaxSectionHeights) + " heights");
    for (double z : s.section_heights) {
      if (!(z >= 0.0 && z <= m.tower.length))
        throw InputError(
            path, key, number_text(z),
            "each height must lie on the tower, 0 <= z <= length = " + number_text(m.tower.length) + " m");
      // The wave force on a wet part comes from the Haskind X of its test fields (Trefftz): with the
      // strip excitation driving the run it would not be the force the run felt.
      if (m.has_sea() && z < m.environment.sea_depth && s.waves.kind != WaveKind::None &&
          s.waves.excitation != WaveExcitationKind::Trefftz)
        throw InputError(path, key, number_text(z),
                         "a height below the sea surface (" + number_text(m.environment.sea_depth) +
                             " m) in a wave run needs waves.excitation = \"trefftz\" (the test fields' wave "
                             "force is the Trefftz Haskind X)");
    }
  }
  s.output_file = r.string_or("output.file", "output/" + s.name + ".h5");
  s.csv = r.boolean_or("output.csv", false);
  if (r.has("verify.expect")) {
    const toml::array* e = r.array("verify.expect");
    for (std::size_t i = 0; i < e->size(); ++i) {
      auto v = (*e)[i].value<std::string>();
      if (!v)
        throw InputError(path, "verify.expect", r.show_key("verify.expect"),
                         "must be an array of strings like \"Tc1\"");
      s.expect.push_back(*v);
    }
  }
  s.verify_tolerance = r.number_or("verify.tolerance", 0.005, Rule::Positive);
  s.verify_channel = r.string_or("verify.channel", "tip/displacement");
  std::ostringstream text;
  text << root;
  s.source_text = text.str();
  check_scenario(s);  // sizes, labels, channel: before any heavy work
  return s;
}

}  // namespace monotower
