// `monotower simulate SCENARIO [--set key=value]... [-o FILE] [--csv] [--verify]`: one time-domain run.
#include <memory>

#include "cli/Commands.hpp"
#include "cli/ModelOptions.hpp"
#include "eigen/DiscretisationError.hpp"
#include "output/FitStoreFile.hpp"
#include "output/HydroCache.hpp"
#include "run/SimulateScenario.hpp"
#include "scenario/Scenario.hpp"

namespace monotower {
namespace {

struct SimulateArgs {
  std::string scenario;
  std::vector<std::string> sets;
  std::string output;
  bool csv = false;
  bool verify = false;
  std::string external = "trefftz", internal = "trefftz";
  HydroSource hydro;
};

int run_simulate(const SimulateArgs& a) {
  std::vector<Override> overrides;
  for (const auto& s : a.sets) overrides.push_back(parse_override(s));
  Scenario sc = load_scenario(a.scenario, overrides);
  print_warnings(sc.model);
  if (!a.output.empty()) sc.output_file = a.output;
  AnalysisOptions opt;
  opt.external = hydro_level("--external", a.external);
  opt.internal = hydro_level("--internal", a.internal);
  const OpenedHydro hydro = open_hydro(sc.model, opt.external, opt.internal, a.hydro);
  const OpenedHydro richer =
      open_richer_hydro(richer_discretisation(sc.model), opt.external, opt.internal, a.hydro);
  // The kernel's state-space fits beside the database's cache entries (not with --no-cache).
  const std::string cache_dir = a.hydro.no_cache ? "" : hydro_cache_directory();
  const FitStoreFile fit_store(cache_dir);
  const FitStore* fits = cache_dir.empty() ? nullptr : &fit_store;
  naming_suspects(
      [&] {
        return simulate_scenario(sc, opt, hydro.database, a.csv || sc.csv, true, richer.database, fits), 0;
      },
      [&] { return suspect_inputs(sc.model); });
  store_hydro(hydro);  // the kernel's B(omega) included
  store_hydro(richer);
  if (a.verify) return run_fitting_checks(sc.output_file);
  return 0;
}

}  // namespace

void register_simulate(CLI::App& app, std::vector<CommandRunner>& runners) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* cmd =
      app.add_subcommand("simulate", "a time-domain run: free decay, impulse test or wave run (HDF5 output)");
  cmd->add_option("scenario", args->scenario, "scenario file (TOML), e.g. scenarios/draugen-free-decay.toml")
      ->required();
  cmd->add_option(
      "--set", args->sets,
      "override a scenario key (simulation.duration=600) or a model key (model.soil.shear_modulus=...)");
  cmd->add_option(
      "-o,--output", args->output,
      "HDF5 output file (default: the scenario's [output] file, else output/<name>.h5; a relative "
      "path is relative to the working directory)");
  cmd->add_flag("--csv", args->csv, "also write the time histories as CSV");
  cmd->add_flag("--verify", args->verify,
                "run the checks that fit the run (verify) on the output file at the end: spectral for a "
                "release or a pulse, the wave check for a wave run, both where both apply");
  cmd->add_option("--external", args->external, "external sea-water level: strip | trefftz");
  cmd->add_option("--internal", args->internal, "contained-liquid level: strip | trefftz");
  ModelOptions::add_hydro_options(cmd, args->hydro);
  runners.push_back({cmd, [args] { return run_simulate(*args); }});
}

}  // namespace monotower
