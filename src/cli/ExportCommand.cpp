// `monotower export MODEL --format wamit|bemio|capytaine [--omega-from A --omega-to B --count N]
// [--reference-point z] [--modes rigid|all] [--ulen L] -o PATH` (issue 22): the hydrodynamic database in
// the files OpenFAST HydroDyn (WAMIT), WEC-Sim (BEMIO) and Capytaine users read
// (README "Hydrodynamic data exchange").
#include <fmt/core.h>

#include <cmath>
#include <iostream>
#include <memory>

#include "cli/Commands.hpp"
#include "cli/ExchangeOptions.hpp"
#include "cli/ModelOptions.hpp"
#include "core/Errors.hpp"
#include "core/ValueText.hpp"
#include "exchange/ExchangeTable.hpp"
#include "output/ExchangeFiles.hpp"

namespace monotower {
namespace {

struct ExportArgs {
  ModelOptions model;
  OmegaGrid grid;  // 0.1 .. 6 rad/s, 60 frequencies
  ExchangeOptions exchange;
  std::string format, modes = "rigid", output;
};

int run_export(const ExportArgs& a) {
  const std::vector<double> grid = a.grid.values(a.model.path);
  if (a.format != "wamit" && a.format != "bemio" && a.format != "capytaine")
    throw InputError(a.model.path, "--format", "\"" + a.format + "\"", "one of wamit, bemio, capytaine");
  if (a.modes != "rigid" && a.modes != "all")
    throw InputError(a.model.path, "--modes", "\"" + a.modes + "\"", "rigid or all");
  a.exchange.check(a.model.path);
  if (a.format == "wamit" && a.modes == "all" && a.exchange.ulen != 1.0)
    throw InputError(
        a.model.path, "--ulen", number_text(a.exchange.ulen),
        "must be 1 with --modes all (HydroDyn v5 scales generalised modes by rho and rho g only, "
        "WAMITULEN = 1)");
  Model model = load_model(a.model.path, a.model.overrides());
  ExchangeRequest rq;
  rq.omega = grid;
  rq.reference_z = a.exchange.reference_z;
  rq.modes = a.modes == "all" ? ExchangeModeSet::All : ExchangeModeSet::Rigid;
  rq.kernel = a.format == "bemio";
  const OpenedHydro hydro = a.model.open_hydro_for(model);
  const ExchangeTable t = exchange_table(model, *hydro.database, rq);
  const std::string out = !a.output.empty()     ? a.output
                          : a.format == "wamit" ? "output/" + model.name
                          : a.format == "bemio" ? "output/" + model.name + ".h5"
                                                : "output/" + model.name + ".nc";
  ExchangeFileInfo info;
  info.model_name = model.name;
  info.model_file = a.model.path;
  info.software = std::string("monotower ") + MONOTOWER_VERSION;
  std::string written;
  if (a.format == "wamit") {
    for (const auto& p : write_wamit(t, out, a.exchange.ulen)) written += (written.empty() ? "" : ", ") + p;
  } else if (a.format == "bemio") {
    write_bemio(t, out, info);
    written = out;
  } else {
    write_capytaine(t, out, info);
    written = out;
  }
  store_hydro(hydro);
  std::string dofs;
  for (const auto& d : t.dofs) dofs += (dofs.empty() ? "" : " ") + d.name;
  std::cout << fmt::format("wrote {} ({} format; {} frequencies {} .. {} rad/s{}; {} DOFs: {})\n", written,
                           a.format, grid.size(), number_text(grid.front()), number_text(grid.back()),
                           a.format == "wamit" ? " plus PER = -1 (omega = 0) and PER = 0 (omega = inf)" : "",
                           t.dofs.size(), dofs);
  std::cout << fmt::format(
      "ULEN = {} m{}; reference point (0, 0, {}) m: z from the still-water level, up "
      "({} m above the seabed); wave heading 0 along x (monotower's motion plane)\n",
      number_text(a.exchange.ulen), a.format == "wamit" ? "" : " (WAMIT only; this file is dimensional)",
      number_text(a.exchange.reference_z), number_text(model.environment.sea_depth + a.exchange.reference_z));
  std::cout << fmt::format(
      "displaced volume {:.6g} m^3 (HydroDyn PtfmVol0), centre of buoyancy z = {:.6g} m\n",
      t.displaced_volume, t.buoyancy_centre_z);
  std::cout << fmt::format("time factor {}; {}; database key {} from {}, {} fresh solves\n",
                           a.format == "capytaine" ? "e^{-i omega t} (Capytaine)" : "e^{+i omega t} (WAMIT)",
                           t.heave_note, hydro.database->key(), hydro.origin, hydro.database->fresh_solves());
  if (rq.kernel)
    std::cout << fmt::format("K(t): {} samples, dt = {} s, from B(omega) on 0 .. {} rad/s{}\n",
                             t.kernel_time.size(), number_text(rq.kernel_dt),
                             number_text(t.kernel_omega.back()),
                             t.kernel_warnings.empty() ? " (truncation checks passed)" : "");
  for (const auto& w : t.kernel_warnings) std::cout << "warning: K(t): " << w << "\n";
  return 0;
}

}  // namespace

void register_export(CLI::App& app, std::vector<CommandRunner>& runners) {
  auto args = std::make_shared<ExportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "export", "the hydrodynamic database as WAMIT .1/.3/.hst, BEMIO .h5 or Capytaine NetCDF");
  args->model.add_to(cmd);
  args->grid.add_to(cmd, 10000, "number of frequencies (at most 10000)");
  cmd->add_option("--format", args->format, "wamit | bemio | capytaine")->required();
  cmd->add_option("--modes", args->modes,
                  "rigid (6 DOFs) | all (6 + the flexible basis functions as modes 7+)");
  args->exchange.add_to(cmd);
  cmd->add_option("-o,--output", args->output,
                  "WAMIT: the root name (ROOT.1, ROOT.3, ROOT.hst, HydroDyn's PotFile); else the file");
  runners.push_back({cmd, [args] { return run_export(*args); }});
}

}  // namespace monotower
