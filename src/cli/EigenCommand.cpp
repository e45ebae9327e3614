// `monotower eigen MODEL [--set key=value]... [--json] [-o FILE.h5]`: the eigen table of one structure.
#include <fmt/core.h>

#include <cmath>
#include <iostream>
#include <memory>

#include "cli/Commands.hpp"
#include "cli/ModelOptions.hpp"
#include "core/Errors.hpp"
#include "eigen/EigenAnalysis.hpp"
#include "model/ModelFile.hpp"
#include "output/EigenOutput.hpp"
#include "output/Json.hpp"
#include "response/ModeLoads.hpp"
#include "run/EigenRun.hpp"

namespace monotower {
namespace {

// /loads/modes (structural modes of (57)) and /loads/modes/coupled (coupled modes of (58)): the loads of each
// mode (rows) as response/ModeLoads computed them.
void write_mode_loads(Hdf5File& f, const ModeLoads& m, const std::string& group, const std::string& kind) {
  const std::string per = " per metre of max |W| of the " + kind + " (rows; the eigen table's scaling)";
  const std::string with = kind == "coupled mode" ? "A(sigma), A_int, D beta; no B, as (58)"
                                                  : "A(sigma), A_int; no B, no sloshing, as (57)";
  auto column = [](const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); };
  if (m.base_loads) {
    f.write(group + "/base_shear", column(m.base_shear), "N/m", "soil reaction k2 W(0)" + per);
    f.write(group + "/overturning_moment", column(m.overturning_moment), "N m/m",
            "soil reaction k4 W'(0), about the seabed point O," + per);
  }
  if (m.heights.empty()) return;
  f.write(group + "/heights", m.heights, "m", "section heights z of the columns");
  f.write(group + "/section_shear", m.section_shear, "N/m",
          "shear by equilibrium of the part above z at omega = sigma (" + with + ")," + per);
  f.write(group + "/section_moment", m.section_moment, "N m/m",
          "bending moment by equilibrium of the part above z, about the section point," + per);
  f.write(group + "/bending_moment", m.bending_moment, "N m/m", "structural E I W''(z)," + per);
}

struct EigenArgs {
  ModelOptions model;
  bool json = false;
  std::string output;
  int modes = 8;
  std::vector<double> heights;  // --height: per-mode section loads in -o
  double max_error = 1e-3;      // --max-error: warn above this estimated relative error
  bool strict = false;          // --strict: such a warning is a failed check (exit 1)
  bool no_estimate = false;     // --no-error-estimate
};

int run_eigen(const EigenArgs& a) {
  std::vector<std::string> warnings;
  Model model = a.model.load(&warnings);
  for (const auto& w : warnings) std::cerr << "warning: " << w << "\n";
  for (double z : a.heights)  // before any heavy work
    if (!(z >= 0.0 && z <= model.tower.length))
      throw InputError(model.source_file, "--height", fmt::format("{}", z),
                       fmt::format("must lie on the tower, 0 <= z <= L = {} m", model.tower.length));
  if (!a.heights.empty() && a.output.empty())
    throw InputError(model.source_file, "--height", fmt::format("{}", a.heights.front()),
                     "the per-mode section loads are written to -o FILE.h5: give -o");
  const OpenedHydro hydro = a.model.open_hydro_for(model);
  OpenedHydro richer_hydro;
  if (!a.no_estimate) richer_hydro = a.model.open_richer_hydro_for(richer_discretisation(model));
  const std::unique_ptr<EigenRun> run =
      eigen_run(model, a.model.analysis(), a.modes, hydro.database, richer_hydro.database, !a.no_estimate);
  const EigenAnalysis& an = *run->analysis;
  const EigenReport& report = run->report;
  store_hydro(hydro);
  if (!a.no_estimate) store_hydro(richer_hydro);
  const auto too_coarse = discretisation_warnings(report, model, a.max_error);
  for (const auto& w : too_coarse) std::cerr << "warning: " << w << "\n";
  if (a.json) {
    std::cout << eigen_report_json(report) << "\n";
  } else {
    print_eigen_table(std::cout, report);
  }
  if (!a.output.empty()) {
    const ModeLoads loads = mode_loads(an, report.structural, a.heights);
    const ModeLoads coupled = mode_loads(an, report.coupled, a.heights);
    write_eigen_hdf5(a.output, an, report, [&](Hdf5File& f) {
      write_mode_loads(f, loads, "/loads/modes", "structural mode");
      if (!report.coupled.empty()) write_mode_loads(f, coupled, "/loads/modes/coupled", "coupled mode");
    });
  }
  return a.strict && !too_coarse.empty() ? 1 : 0;
}

}  // namespace

void register_eigen(CLI::App& app, std::vector<CommandRunner>& runners) {
  auto args = std::make_shared<EigenArgs>();
  CLI::App* cmd = app.add_subcommand("eigen", "undamped eigenperiods of one structure (model file)");
  args->model.add_to(cmd);
  cmd->add_flag("--json", args->json, "print one JSON object instead of the table");
  cmd->add_option("-o,--output", args->output, "write mode shapes W(z) to this HDF5 file");
  cmd->add_option("--height", args->heights,
                  "section height z (m) for the per-mode shear and bending moment in -o (repeatable)");
  cmd->add_option("--modes", args->modes, "number of structural modes reported")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  cmd->add_option("--max-error", args->max_error,
                  "warn when a period's estimated relative discretisation error exceeds this")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_flag("--strict", args->strict, "a period above --max-error is a failed check: exit 1");
  cmd->add_flag("--no-error-estimate", args->no_estimate,
                "skip the richer discretisation behind the error estimates (about halves the cost)");
  runners.push_back({cmd, [args] {
                       return naming_suspects([&] { return run_eigen(*args); },
                                              [&] { return args->model.suspects; });
                     }});
}

}  // namespace monotower
