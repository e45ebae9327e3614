#pragma once
// The options every model-reading command shares: MODEL, --set, --external, --internal.
#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "core/Errors.hpp"
#include "core/ValueText.hpp"
#include "eigen/EigenAnalysis.hpp"
#include "model/ModelFile.hpp"
#include "model/ModelKeys.hpp"
#include "output/HydroCache.hpp"

namespace monotower {

/// A command-line level name as an enum (InputError naming the option otherwise).
inline HydroLevel hydro_level(const std::string& option, const std::string& text) {
  HydroLevel level = HydroLevel::Trefftz;
  if (text == "none" || !parse_name(text, kHydroLevelNames, level))
    throw InputError(option, option.substr(2), "\"" + text + "\"", "must be one of \"strip\", \"trefftz\"");
  return level;
}

/// --omega-from, --omega-to, --count: a uniform angular-frequency grid (hydro, rao). Each has a default
/// (shown in --help); the command's output line names the defaults it used (defaults_note).
struct OmegaGrid {
  double from = 0.1, to = 6.0;  // rad/s
  int count = 60;
  bool from_given = false, to_given = false, count_given = false;

  void add_to(CLI::App* cmd, int max_count, const std::string& count_help) {
    cmd->add_option("--omega-from", from, "first angular frequency, rad/s")
        ->capture_default_str()
        ->each([this](const std::string&) { from_given = true; });
    cmd->add_option("--omega-to", to,
                    "last angular frequency, rad/s (with --count 1: --omega-from alone is used)")
        ->capture_default_str()
        ->each([this](const std::string&) { to_given = true; });
    cmd->add_option("--count", count, count_help)
        ->check(CLI::Range(1, max_count))
        ->capture_default_str()
        ->each([this](const std::string&) { count_given = true; });
  }
  /// The grid; InputError naming `file` unless 0 < from < to < inf, or with count 1 (the one frequency
  /// from, as the output line says) 0 < from <= to < inf: equal bounds are the natural way to ask for one.
  std::vector<double> values(const std::string& file) const {
    const bool ordered = count == 1 ? to >= from : to > from;
    if (!(from > 0) || !ordered || !std::isfinite(to))
      throw InputError(file, "--omega-from/--omega-to", number_text(from) + " .. " + number_text(to),
                       count == 1 ? "need 0 < omega-from <= omega-to (rad/s); --count 1 is omega-from alone"
                                  : "need 0 < omega-from < omega-to (rad/s), or --count 1 with omega-to = "
                                    "omega-from");
    std::vector<double> w;
    for (int i = 0; i < count; ++i) w.push_back(count == 1 ? from : from + (to - from) * i / (count - 1));
    return w;
  }
  /// ", default --omega-from 0.2 --count 200" for the options left at their defaults ("" when all given).
  std::string defaults_note() const {
    std::string s;
    if (!from_given) s += " --omega-from " + number_text(from);
    if (!to_given && count > 1) s += " --omega-to " + number_text(to);
    if (!count_given) s += " --count " + std::to_string(count);
    return s.empty() ? s : ", default" + s;
  }
};

/// The loader's warnings of a model, one "warning: ..." line each on stderr, before any heavy work.
inline void print_warnings(const Model& model) {
  for (const auto& w : model.warnings) std::cerr << "warning: " << w << "\n";
}

/// run(); a numerical failure (exit 3) gets the inputs most likely responsible appended: `suspects()` is
/// read when it fails (issue 18 item 6; ModelKeys.hpp, suspect_inputs).
template <class Run, class Suspects>
int naming_suspects(Run&& run, Suspects&& suspects) {
  try {
    return run();
  } catch (const NumericalError& e) {
    throw NumericalError(std::string(e.what()) + suspects());
  }
}

/// The database of richer_discretisation(model) (DiscretisationError.hpp) for the error estimates: the
/// cache as for the model (a --hydro file holds the model's own basis only), store_hydro after the run.
inline OpenedHydro open_richer_hydro(const Model& richer, HydroLevel external, HydroLevel internal,
                                     HydroSource source) {
  source.file.clear();
  return open_hydro(richer, external, internal, source);
}

struct ModelOptions {
  std::string path;
  std::vector<std::string> sets;
  std::string external = "trefftz", internal = "trefftz";
  HydroSource hydro;

  void add_to(CLI::App* cmd) {
    cmd->add_option("model", path, "model file (TOML), e.g. models/draugen.toml")->required();
    cmd->add_option("--set", sets, "override a model key: --set soil.shear_modulus=2.456e8 (repeatable)");
    cmd->add_option("--external", external, "external sea-water level: strip | trefftz")
        ->capture_default_str();
    cmd->add_option("--internal", internal, "contained-liquid level: strip | trefftz")->capture_default_str();
    add_hydro_options(cmd, hydro);
  }
  static void add_hydro_options(CLI::App* cmd, HydroSource& hydro) {
    cmd->add_option("--hydro", hydro.file,
                    "hydrodynamic database (HDF5 from `monotower hydro` or the cache) for this model");
    cmd->add_flag("--no-cache", hydro.no_cache,
                  "neither read nor write the hydro cache ($MONOTOWER_CACHE, else $XDG_CACHE_HOME/monotower, "
                  "else ~/.cache/monotower)");
  }
  /// The model's database: --hydro, the cache or computed (store_hydro after the run).
  OpenedHydro open_hydro_for(const Model& model) const {
    const AnalysisOptions a = analysis();
    return open_hydro(model, a.external, a.internal, hydro);
  }
  OpenedHydro open_richer_hydro_for(const Model& richer) const {
    const AnalysisOptions a = analysis();
    return open_richer_hydro(richer, a.external, a.internal, hydro);
  }
  /// The model with the --set overrides. Its warnings (an input outside its usual range, ModelKeys.hpp) go
  /// to stderr, or into `warnings` when given; the inputs a numerical failure would name are kept
  /// (naming_suspects).
  Model load(std::vector<std::string>* warnings = nullptr) const {
    Model m = load_model(path, overrides());
    if (warnings)
      warnings->insert(warnings->end(), m.warnings.begin(), m.warnings.end());
    else
      print_warnings(m);
    suspects = suspect_inputs(m);
    return m;
  }
  mutable std::string suspects;  // of the model last loaded (suspect_inputs)
  std::vector<Override> overrides() const {
    std::vector<Override> o;
    for (const auto& s : sets) o.push_back(parse_override(s));
    return o;
  }
  AnalysisOptions analysis() const {
    AnalysisOptions a;
    a.external = hydro_level("--external", external);
    a.internal = hydro_level("--internal", internal);
    return a;
  }
};

}  // namespace monotower
