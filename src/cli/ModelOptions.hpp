#pragma once
// The options every model-reading command shares: MODEL, --set, --external, --internal.
#include <CLI/CLI.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "core/Errors.hpp"
#include "core/ValueText.hpp"
#include "eigen/EigenAnalysis.hpp"
#include "model/ModelFile.hpp"
#include "output/HydroCache.hpp"

namespace monotower {

/// A command-line level name as an enum (InputError naming the option otherwise).
inline HydroLevel hydro_level(const std::string& option, const std::string& text) {
  HydroLevel level = HydroLevel::Trefftz;
  if (text == "none" || !parse_name(text, kHydroLevelNames, level))
    throw InputError(option, option.substr(2), "\"" + text + "\"", "must be one of \"strip\", \"trefftz\"");
  return level;
}

/// --omega-from, --omega-to, --count: a uniform angular-frequency grid (hydro, rao).
struct OmegaGrid {
  double from = 0.1, to = 6.0;  // rad/s
  int count = 60;

  void add_to(CLI::App* cmd, int max_count, const std::string& count_help) {
    cmd->add_option("--omega-from", from, "first angular frequency, rad/s");
    cmd->add_option("--omega-to", to, "last angular frequency, rad/s");
    cmd->add_option("--count", count, count_help)->check(CLI::Range(1, max_count));
  }
  /// The grid (count == 1: from alone); InputError naming `file` unless 0 < from < to < inf.
  std::vector<double> values(const std::string& file) const {
    if (!(from > 0) || !(to > from) || !std::isfinite(to))
      throw InputError(file, "--omega-from/--omega-to", number_text(from) + " .. " + number_text(to),
                       "need 0 < omega-from < omega-to (rad/s)");
    std::vector<double> w;
    for (int i = 0; i < count; ++i) w.push_back(count == 1 ? from : from + (to - from) * i / (count - 1));
    return w;
  }
};

struct ModelOptions {
  std::string path;
  std::vector<std::string> sets;
  std::string external = "trefftz", internal = "trefftz";
  HydroSource hydro;

  void add_to(CLI::App* cmd) {
    cmd->add_option("model", path, "model file (TOML), e.g. models/draugen.toml")->required();
    cmd->add_option("--set", sets, "override a model key: --set soil.shear_modulus=2.456e8 (repeatable)");
    cmd->add_option("--external", external, "external sea-water level: strip | trefftz ");
    cmd->add_option("--internal", internal, "contained-liquid level: strip | trefftz ");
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
  /// The database of richer_discretisation(model) (DiscretisationError.hpp) for the error estimates: the
  /// cache as for the model (a --hydro file holds the model's own basis only), store_hydro after the run.
  OpenedHydro open_richer_hydro_for(const Model& richer) const {
    const AnalysisOptions a = analysis();
    HydroSource source = hydro;
    source.file.clear();
    return open_hydro(richer, a.external, a.internal, source);
  }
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
