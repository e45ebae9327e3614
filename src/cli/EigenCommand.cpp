// `monotower eigen MODEL [--set key=value]... [--json] [-o FILE.h5]`: the eigen table of one structure.
#include <fmt/core.h>

#include <cmath>
#include <iostream>
#include <memory>

#include "cli/Commands.hpp"
#include "eigen/EigenAnalysis.hpp"
#include "model/ModelFile.hpp"
#include "output/EigenOutput.hpp"
#include "output/Json.hpp"

namespace monotower {
namespace {

struct EigenArgs {
  std::string model;
  std::vector<std::string> sets;
  bool json = false;
  std::string output;
  std::string external = "strip", internal = "strip";
  int modes = 8;
};

int run_eigen(const EigenArgs& a) {
  std::vector<Override> overrides;
  for (const auto& s : a.sets) overrides.push_back(parse_override(s));
  std::vector<std::string> warnings;
  Model model = load_model(a.model, overrides, &warnings);
  for (const auto& w : warnings) std::cerr << "warning: " << w << "\n";
  AnalysisOptions opt;
  opt.external = a.external;
  opt.internal = a.internal;
  opt.modes = a.modes;
  EigenAnalysis an(model, opt);
  EigenReport report = make_eigen_report(an, a.modes);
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
  cmd->add_option("model", args->model, "model file (TOML), e.g. models/draugen.toml")->required();
  cmd->add_option("--set", args->sets, "override a model key: --set soil.shear_modulus=2.456e8 (repeatable)");
  cmd->add_flag("--json", args->json, "print one JSON object instead of the table");
  cmd->add_option("-o,--output", args->output, "write mode shapes W(z) to this HDF5 file");
  cmd->add_option("--external", args->external, "external sea-water level: strip | trefftz");
  cmd->add_option("--internal", args->internal, "contained-liquid level: strip | trefftz");
  cmd->add_option("--modes", args->modes, "number of structural modes reported (default 8)")
      ->check(CLI::Range(1, 100));
  runners.push_back({cmd, [args] { return run_eigen(*args); }});
}

}  // namespace monotower
