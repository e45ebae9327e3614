// `monotower compare-hydro MODEL FILE... [--reference-point z] [--ulen L] [--bands N] [-o FILE.csv]`
// (issue 22): a peer's WAMIT .1/.3, BEMIO .h5 or Capytaine .nc against monotower's coefficients for the
// same geometry, per DOF pair and frequency band; the CSV holds every value for tools/plot_hydro_compare.py.
#include <fmt/core.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/Commands.hpp"
#include "cli/ExchangeOptions.hpp"
#include "cli/ModelOptions.hpp"
#include "core/Errors.hpp"
#include "exchange/HydroComparison.hpp"
#include "output/ExchangeFiles.hpp"
#include "output/TextFile.hpp"

namespace monotower {
namespace {

struct CompareArgs {
  ModelOptions model;
  ExchangeOptions exchange;
  std::vector<std::string> files;
  int bands = 4;
  std::string csv;
};

std::string band_text(const ComparisonRow& r) {
  if (r.quantity == "A(0)") return "omega = 0";
  if (r.quantity == "A(inf)") return "omega = inf";
  return fmt::format("{:.4g} .. {:.4g}", r.omega_lo, r.omega_hi);
}

// The CSV rows of one file: every value of both sides (the plot's input).
void csv_rows(std::ostringstream& o, const std::string& file, const ForeignHydro& p, const ExchangeTable& m) {
  for (std::size_t k = 0; k < p.omega.size(); ++k) {
    for (std::size_t i = 0; i < p.dof_names.size(); ++i) {
      const int mi = dof_index(m, p.dof_names[i]);
      if (mi < 0) continue;
      for (std::size_t j = 0; j < p.dof_names.size(); ++j) {
        const int mj = dof_index(m, p.dof_names[j]);
        if (mj < 0) continue;
        const auto I = static_cast<Eigen::Index>(i), J = static_cast<Eigen::Index>(j);
        const double pa = p.added_mass[k](I, J), pb = p.damping[k](I, J);
        const double ma = m.added_mass[k](mi, mj), mb = m.damping[k](mi, mj);
        if ((std::isnan(pa) || pa == 0) && ma == 0 && (std::isnan(pb) || pb == 0) && mb == 0) continue;
        o << fmt::format("{},A,{},{},{:.10e},{:.10e},0,{:.10e},0\n", file, p.dof_names[i], p.dof_names[j],
                         p.omega[k], pa, ma);
        o << fmt::format("{},B,{},{},{:.10e},{:.10e},0,{:.10e},0\n", file, p.dof_names[i], p.dof_names[j],
                         p.omega[k], pb, mb);
      }
      if (!p.excitation.empty()) {
        const auto px = p.excitation[k](static_cast<Eigen::Index>(i)), mx = m.excitation[k](mi);
        o << fmt::format("{},X,{},,{:.10e},{:.10e},{:.10e},{:.10e},{:.10e}\n", file, p.dof_names[i],
                         p.omega[k], px.real(), px.imag(), mx.real(), mx.imag());
      }
    }
  }
}

int run_compare(const CompareArgs& a) {
  a.exchange.check(a.model.path);
  Model model = load_model(a.model.path, a.model.overrides());
  // Read every file first (bad input before any solve).
  std::vector<ForeignHydro> peers;
  for (const auto& f : a.files)
    peers.push_back(
        read_foreign_hydro(f, model.environment.water_density, model.environment.gravity, a.exchange.ulen));
  const OpenedHydro hydro = a.model.open_hydro_for(model);
  std::ostringstream csv;
  csv << "file,quantity,dof_i,dof_j,omega,peer_re,peer_im,monotower_re,monotower_im\n";
  for (std::size_t n = 0; n < peers.size(); ++n) {
    const ForeignHydro& p = peers[n];
    if (p.omega.empty()) throw InputError(a.files[n], "(frequencies)", "none", "at least one omega > 0");
    ExchangeRequest rq;
    rq.omega = p.omega;
    rq.reference_z = a.exchange.reference_z;
    rq.kernel = false;
    rq.modes = p.flexible_modes() > 0 ? ExchangeModeSet::All : ExchangeModeSet::Rigid;
    const ExchangeTable m = exchange_table(model, *hydro.database, rq);
    std::cout << fmt::format(
        "{} ({}: {} frequencies {:.4g} .. {:.4g} rad/s, {} DOFs) against monotower {} (reference point z = {} m, "
        "ULEN = {} m)\n",
        p.source, p.format, p.omega.size(), p.omega.front(), p.omega.back(), p.dof_names.size(), model.name,
        a.exchange.reference_z, a.exchange.ulen);
    if (p.flexible_modes() > 0 && p.flexible_modes() != static_cast<int>(m.dofs.size()) - 6)
      std::cout << fmt::format(
          "note: the file has {} generalised modes, monotower's basis {}: compared by name "
          "(mode_7 ...), meaningful only for the same mode shapes\n",
          p.flexible_modes(), m.dofs.size() - 6);
    std::cout << fmt::format("{:<7} {:<16} {:<20} {:>4} {:>14} {:>14} {:>10}  {}\n", "coeff", "dofs",
                             "band [rad/s]", "n", "max|diff|", "scale", "relative", "units");
    for (const ComparisonRow& r : compare_hydro(p, m, a.bands)) {
      const std::string pair = r.dof_j.empty() ? r.dof_i : r.dof_i + "-" + r.dof_j;
      std::cout << fmt::format("{:<7} {:<16} {:<20} {:>4} {:>14.6e} {:>14.6e} {:>10.3e}  {}\n", r.quantity,
                               pair, band_text(r), r.frequencies, r.difference, r.scale, r.relative, r.units);
    }
    csv_rows(csv, a.files[n], p, m);
  }
  store_hydro(hydro);
  if (!a.csv.empty()) {
    write_text_atomically(a.csv, csv.str(), "-o");
    std::cout << "wrote " << a.csv << " (tools/plot_hydro_compare.py " << a.csv << ")\n";
  }
  return 0;
}

}  // namespace

void register_compare_hydro(CLI::App& app, std::vector<CommandRunner>& runners) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand(
      "compare-hydro", "a peer's WAMIT .1/.3, BEMIO .h5 or Capytaine .nc against monotower's coefficients");
  args->model.add_to(cmd);
  cmd->add_option("files", args->files, "WAMIT root or .1 file, BEMIO .h5, Capytaine .nc")->required();
  args->exchange.add_to(cmd);
  cmd->add_option("--bands", args->bands, "frequency bands per DOF pair (default 4)")
      ->check(CLI::Range(1, 100));
  cmd->add_option("-o,--output", args->csv, "CSV of every value (for tools/plot_hydro_compare.py)");
  runners.push_back({cmd, [args] { return run_compare(*args); }});
}

}  // namespace monotower
