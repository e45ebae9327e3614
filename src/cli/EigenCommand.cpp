// `monotower eigen MODEL [--set key=value]... [--json] [-o FILE.h5]`: the eigen table of one structure.
#include <fmt/core.h>

#include <cmath>
#include <iostream>
#include <memory>

#include "cli/Commands.hpp"
#include "cli/ModelOptions.hpp"
#include "eigen/EigenAnalysis.hpp"
#include "model/ModelFile.hpp"
#include "output/EigenOutput.hpp"
#include "output/Json.hpp"

namespace monotower {
namespace {

struct EigenArgs {
  ModelOptions model;
  bool json = false;
  std::string output;
  int modes = 8;
};

int run_eigen(const EigenArgs& a) {
  std::vector<std::string> warnings;
  Model model = load_model(a.model.path, a.model.overrides(), &warnings);
  for (const auto& w : warnings) std::cerr << "warning: " << w << "\n";
  AnalysisOptions opt = a.model.analysis();
  opt.modes = a.modes;
  const OpenedHydro hydro = a.model.open_hydro_for(model);
  EigenAnalysis an(model, opt, hydro.database);
  EigenReport report = make_eigen_report(an, a.modes);
  store_hydro(hydro);
  if (a.json) {
    std::cout << eigen_report_json(report) << "\n";
  } else {
    print_eigen_table(std::cout, report);
  }
  if (!a.output.empty()) write_eigen_hdf5(a.output, an, report);
  return 0;
}

}  // namespace

void register_eigen(CLI::App& app, std::vector<CommandRunner>& runners) {
  auto args = std::make_shared<EigenArgs>();
  CLI::App* cmd = app.add_subcommand("eigen", "undamped eigenperiods of one structure (model file)");
  args->model.add_to(cmd);
  cmd->add_flag("--json", args->json, "print one JSON object instead of the table");
  cmd->add_option("-o,--output", args->output, "write mode shapes W(z) to this HDF5 file");
  cmd->add_option("--modes", args->modes, "number of structural modes reported (default 8)")
      ->check(CLI::Range(1, 100));
  runners.push_back({cmd, [args] { return run_eigen(*args); }});
}

}  // namespace monotower
