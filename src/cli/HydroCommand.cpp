// `monotower hydro MODEL [--omega-from A] [--omega-to B] [--count N] [-o FILE.h5]`: the frequency-domain added mass
// A(omega) and radiation damping B(omega) over the basis (the input of the time-domain stage), with the
// limits A(0), A(infinity), the heave coefficients and (sea water, Trefftz level) the Haskind excitation X.
#include <fmt/core.h>

#include <iostream>
#include <memory>

#include "basis/BeamBasis.hpp"
#include "cli/Commands.hpp"
#include "cli/ModelOptions.hpp"
#include "core/Errors.hpp"
#include "output/Hdf5File.hpp"
#include "output/HydroDatabaseFile.hpp"

namespace monotower {
namespace {

struct HydroArgs {
  ModelOptions model;
  OmegaGrid grid;  // 0.1 .. 6 rad/s, 60 frequencies
  std::string output = "output/hydro.h5";
  bool output_given = false;  // else the output line names the default
};

int run_hydro(const HydroArgs& a) {
  const std::vector<double> grid = a.grid.values(a.model.path);
  Model model = a.model.load();
  // The file is the database format (issue 10): the panels over [from, to] plus the samples on the
  // requested grid, both from the model's database (--hydro, the cache or computed).
  const OpenedHydro hydro = a.model.open_hydro_for(model);
  const HydroDatabase& db = *hydro.database;
  db.fill(grid.front(), grid.back());
  std::vector<double> omega;
  std::vector<Eigen::MatrixXd> added, damping;
  std::vector<double> a33, b33;
  const auto n = static_cast<Eigen::Index>(grid.size());
  // The Haskind X of the same solves (sea water, Trefftz level), as rao writes it.
  Eigen::MatrixXd x_re(db.has_excitation() ? n : 0, db.limits().q), x_im(x_re.rows(), x_re.cols()),
      x3(x_re.rows(), 2);
  for (double w : grid) {
    const HydroSample s = db.sample(w);
    if (db.has_excitation()) {
      const auto k = static_cast<Eigen::Index>(omega.size());
      x_re.row(k) = s.X.real().transpose();
      x_im.row(k) = s.X.imag().transpose();
      x3.row(k) << s.x3.real(), s.x3.imag();
    }
    omega.push_back(w);
    added.push_back(s.A);
    damping.push_back(s.B);
    a33.push_back(s.a33);
    b33.push_back(s.b33);
  }
  Hdf5File f(a.output);
  f.attribute("/", "model", model.source_text);
  f.attribute("/", "software_version", std::string(MONOTOWER_VERSION));
  f.attribute("/", "hydro_external", name_of(db.level(), kHydroLevelNames));
  f.attribute("/", "basis", BeamBasis(model).description());
  f.write("/omega", omega, "rad/s", "angular frequency");
  f.write("/added_mass", added, "kg", "A(omega), count x Q x Q over the basis (weights in m)");
  f.write("/damping", damping, "kg/s", "B(omega), count x Q x Q over the basis");
  f.write("/added_mass_zero", db.added_mass_zero(), "kg", "A(0), rigid lid");
  f.write("/added_mass_infinity", db.added_mass_infinity(), "kg", "A(infinity), psi = 0 on the free surface");
  f.write("/heave/added_mass", a33, "kg", "A33(omega), eq. (41)");
  f.write("/heave/damping", b33, "kg/s", "B33(omega)");
  if (db.has_excitation()) {
    f.write("/excitation/horizontal_real", x_re, "N/m",
            "Re X_k(omega), count x Q (Haskind relation, generalised: basis weights in m)");
    f.write("/excitation/horizontal_imag", x_im, "N/m", "Im X_k(omega)");
    f.write("/excitation/heave", x3, "N/m", "X_3(omega): real, imaginary (0 on rigid soil)");
  }
  write_hydro_database(f, db);
  f.commit();
  store_hydro(hydro);
  std::cout << fmt::format(
      "wrote {} ({} {} {:.4g}..{:.4g} rad/s{}{}, Q = {}, external level {}; database key {} from {}, "
      "{} panels, {} fresh solves)\n",
      a.output, grid.size(), grid.size() == 1 ? "frequency" : "frequencies", grid.front(), grid.back(),
      a.grid.defaults_note(), a.output_given ? "" : ", default -o " + a.output,
      db.added_mass_infinity().rows(), name_of(db.level(), kHydroLevelNames), db.key(), hydro.origin,
      db.panels().size(), db.fresh_solves());
  return 0;
}

}  // namespace

void register_hydro(CLI::App& app, std::vector<CommandRunner>& runners) {
  auto args = std::make_shared<HydroArgs>();
  CLI::App* cmd =
      app.add_subcommand("hydro", "added mass A(omega) and damping B(omega) over the basis (HDF5)");
  args->model.add_to(cmd);
  args->grid.add_to(cmd, 10000, "number of frequencies (at most 10000: ~25 ms of Trefftz solves each)");
  cmd->add_option("-o,--output", args->output, "HDF5 file, relative to the working directory")
      ->capture_default_str()
      ->each([args](const std::string&) { args->output_given = true; });
  runners.push_back({cmd, [args] {
                       return naming_suspects([&] { return run_hydro(*args); },
                                              [&] { return args->model.suspects; });
                     }});
}

}  // namespace monotower
