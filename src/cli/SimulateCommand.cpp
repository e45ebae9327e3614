// `monotower simulate SCENARIO [--set key=value]... [-o FILE] [--csv] [--verify]`: one time-domain run.
#include <fmt/core.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>

#include "cli/Commands.hpp"
#include "cli/ModelOptions.hpp"
#include "core/Errors.hpp"
#include "core/ProgressLine.hpp"
#include "eigen/DiscretisationError.hpp"
#include "eigen/EigenAnalysis.hpp"
#include "eigen/HeaveEigen.hpp"
#include "output/FitStoreFile.hpp"
#include "output/GroundOutput.hpp"
#include "output/Hdf5File.hpp"
#include "output/HydroCache.hpp"
#include "output/LoadsOutput.hpp"
#include "output/SimulationOutput.hpp"
#include "output/WaveOutput.hpp"
#include "scenario/Scenario.hpp"
#include "scenario/ScenarioLimits.hpp"
#include "spectral/VerificationFile.hpp"
#include "statespace/BaseLoads.hpp"
#include "statespace/GroundMotionInput.hpp"
#include "statespace/IntegratorChoice.hpp"
#include "statespace/SectionLoadHistory.hpp"
#include "statespace/TimeDomainModel.hpp"
#include "statespace/WaveInput.hpp"
#include "statespace/WetSectionHistory.hpp"
#include "timedomain/GlobalError.hpp"
#include "waves/WaveExcitationTable.hpp"
#include "waves/WaveHistory.hpp"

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

void simulate_scenario(const Scenario& sc, const AnalysisOptions& opt,
                       std::shared_ptr<const HydroDatabase> hydro, bool csv_too, bool report,
                       std::shared_ptr<const HydroDatabase> richer_hydro, const FitStore* fits) {
  // [waves]: every check before the heavy work (waves/WaveHistory).
  const waves::WavePlan wave_plan =
      waves::plan_waves(sc.waves, sc.model, name_of(sc.simulation.radiation, kRadiationNames),
                        sc.simulation.duration, sc.simulation.sample_interval);
  for (const auto& w : wave_plan.warnings) std::cerr << "warning: " << w << "\n";
  // [earthquake] (issue 20): the record read, prepared and checked before the heavy work.
  GroundInput ground_input = plan_ground_motion(sc);
  for (const auto& w : ground_input.warnings) std::cerr << "warning: " << w << "\n";
  EigenAnalysis an(sc.model, opt, std::move(hydro));
  if (sc.waves.kind != WaveKind::None && sc.waves.excitation == WaveExcitationKind::Trefftz)
    an.hydro().require_excitation(sc.source_file, "waves.excitation");
  TimeDomainModel td = build_time_domain(an, sc, fits);
  add_ground_motion(td, an, sc, ground_input);  // [earthquake]: the a_g load channel (issue 20)
  const int reported_modes = std::min(td.modes, 12);
  std::vector<Mode> coupled = an.coupled_modes(reported_modes);
  std::vector<double> coupled_errors;  // DiscretisationError.hpp
  std::string richer_text;
  if (richer_hydro) {
    const EigenAnalysis richer(richer_discretisation(sc.model), opt, std::move(richer_hydro));
    const PeriodErrors e = estimate_period_errors(an, {}, coupled, std::nan(""), richer);
    coupled_errors = e.coupled, richer_text = e.richer;
  }
  // The [verify] labels against the modes the file will hold, before the integration starts.
  const bool frozen =
      sc.simulation.radiation == RadiationKind::Frozen || sc.simulation.radiation == RadiationKind::None;
  check_expected_modes(sc, frozen ? td.modes : reported_modes, td.heave);
  std::shared_ptr<const waves::WaveHistory> wave_history;
  Eigen::MatrixXcd wave_excitation;
  if (sc.waves.kind != WaveKind::None) {
    // X(omega) from the producer of waves.excitation on the table grid of the components.
    const ExcitationCoefficients x =
        waves::wave_excitation_table(wave_plan, an.geometry(), an.basis(), an.hydro(), sc.source_file);
    wave_excitation = waves::excitation_at_components(wave_plan, x);
    wave_history = std::make_shared<const waves::WaveHistory>(waves::synthesise(wave_plan, x));
    add_wave_force(td, wave_history, sc.simulation.integrator == IntegratorKind::Exact);
    for (const auto& n : wave_plan.notes) std::cerr << "waves: " << n << "\n";
  }

  const auto& sim = sc.simulation;
  const IntegratorSettings set = integrator_settings(sim, td);
  double last_print = -1;
  const bool progress = report && sim.duration > 0;
  ProgressLine line;
  // The records are built sample by sample as the integrator goes: the samples themselves are kept only
  // for the wet section loads (their hydrodynamic memory convolves the whole history). A 3-h, 20-Hz run
  // then holds its output, not its samples as well (tools/bench_run_path.sh).
  const auto expected = static_cast<std::size_t>(std::floor(sim.duration / sim.sample_interval + 1e-9)) + 1;
  // /loads: base shear and overturning moment from the soil reactions (statespace/BaseLoads).
  const BaseLoadRows base_rows = base_load_rows(td, an.structure().soil);
  // [section_loads] heights: equilibrium of the part above (statespace/SectionLoadHistory), with the
  // hydrodynamic loads above a wet height from the samples (statespace/WetSectionHistory).
  SectionLoadRows section_rows = section_load_rows(td, an.geometry(), an.basis(), sc.section_heights);
  add_ground_section_rows(section_rows, ground_input, an.geometry(), an.basis());  // [earthquake]
  SampleRecorder records(td, expected);
  BaseLoadRecorder base_recorder(base_rows, expected);
  SectionLoadRecorder section_recorder(section_rows, td.system, expected);
  std::optional<WaveRecorder> wave_recorder;
  if (wave_history) wave_recorder.emplace(td, wave_history, expected);
  auto on_sample = [&](const Sample& s) {
    records.add(s);
    base_recorder.add(s);
    section_recorder.add(s);
    if (wave_recorder) wave_recorder->add(s);
    if (progress && s.t - last_print >= sim.duration / 50) {
      line.update(s.t / sim.duration,
                  fmt::format("simulate {}: t = {:.1f} / {:.1f} s", sc.name, s.t, sim.duration));
      last_print = s.t;
    }
  };
  // An earthquake run keeps its samples too (its /ground records and spectra are made from them after the run).
  IntegrationResult res =
      integrate(td.system, td.q0, td.v0, set, on_sample,
                has_wet_sections(sc.model, sc.section_heights) || ground_input.column >= 0);
  line.finish();
  SimulationRecord rec = records.finish();
  const GlobalError ge =
      measure_global_error(td.system, td.q0, td.v0, set, rec.time, rec.tip, td.tip_displacement);
  const BaseLoadRecord base_loads = base_recorder.finish();
  SectionLoadRecord section_loads = section_recorder.finish();
  std::vector<std::string> wet_notes;
  add_wet_section_loads(an, sc, td, sc.waves.kind != WaveKind::None ? &wave_plan : nullptr, res,
                        section_loads, wet_notes);
  if (report)
    for (const auto& n : wet_notes) std::cerr << n << "\n";
  auto write_errors = [&](Hdf5File& f) {
    if (!coupled_errors.empty())
      f.write("/eigen/coupled_period_errors", coupled_errors, "1",
              "estimated relative discretisation error of /eigen/coupled_periods, against a richer "
              "discretisation (" +
                  richer_text + ")");
  };
  const GroundRunRecord ground_record =
      record_ground(td, ground_input, base_rows, res.samples);  // [earthquake]
  std::function<void(Hdf5File&)> extra = [&](Hdf5File& f) {
    write_base_loads(f, base_rows, base_loads);
    write_section_loads(f, section_rows, section_loads);
    write_errors(f);
    if (ground_input.column >= 0) write_ground_output(f, ground_input, ground_record);  // [earthquake]
  };
  if (wave_history) {
    auto wave_record =
        std::make_shared<WaveRunRecord>(wave_recorder->finish(wave_plan, wave_excitation, base_rows));
    extra = [&, wave_record](Hdf5File& f) {
      write_base_loads(f, base_rows, base_loads);
      write_section_loads(f, section_rows, section_loads);
      write_wave_output(f, wave_plan, *wave_record);
      write_errors(f);
    };
  }
  {
    // HDF5 (Debian's serial build) is not thread-safe: campaign threads write one file at a time.
    std::lock_guard<std::mutex> lock(hdf5_mutex());
    write_simulation(sc.output_file, sc, an, td, res, rec, coupled, heave_eigen(an),
                     name_of(sim.integrator, kIntegratorNames), set, ge, extra);
  }
  if (csv_too) {
    std::string csv = sc.output_file;
    if (csv.size() > 3 && csv.substr(csv.size() - 3) == ".h5") csv = csv.substr(0, csv.size() - 3);
    write_simulation_csv(csv + ".csv", rec);
  }
  if (report)
    std::cout << fmt::format("{}: {} samples to t = {:.3f} s, {} retained modes, radiation {}, {} -> {}\n",
                             sc.name, rec.time.size(), res.last_good_time, td.modes,
                             name_of(sim.radiation, kRadiationNames), res.stats.describe(), sc.output_file);
  if (report && ground_input.column >= 0)  // [earthquake] (issue 20): the peaks and their times
    for (const auto& l :
         ground_peak_lines(ground_record, res.samples, base_loads, section_loads, section_rows.heights))
      std::cout << l << "\n";
  if (report && ge.available) {
    std::cout << fmt::format(
        "global error against the exact propagator: {:.3g} of the peak tip displacement ({} sample times)\n",
        ge.max_relative, ge.times.size());
    if (const auto w = global_error_warning(ge, sim.rtol, sim.atol, set.atol))
      std::cerr << "warning: " << *w << "\n";
  }
  if (!res.ok)
    throw NumericalError(res.message + " (last good time " + std::to_string(res.last_good_time) +
                         " s; the samples up to then are in " + sc.output_file + ")");
}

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
