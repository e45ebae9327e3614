// `monotower hydro MODEL --omega-from A --omega-to B --count N -o FILE.h5`: the frequency-domain added mass
// A(omega) and radiation damping B(omega) over the basis (the input of the time-domain stage), with the
// limits A(0), A(infinity) and the heave coefficients.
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
  double from = 0.1, to = 6.0;
  int count = 60;
  std::string output = "output/hydro.h5";
};

int run_hydro(const HydroArgs& a) {
  if (!(a.from > 0) || !(a.to > a.from))
    throw InputError("--omega-from/--omega-to", "omega", fmt::format("{} .. {}", a.from, a.to),
                     "need 0 < omega-from < omega-to (rad/s)");
  Model model = load_model(a.model.path, a.model.overrides());
  // The file is the database format (issue 10): the panels over [from, to] plus the samples on the
  // requested grid, both from the model's database (--hydro, the cache or computed).
  const OpenedHydro hydro = a.model.open_hydro_for(model);
  const HydroDatabase& db = *hydro.database;
  db.fill(a.from, a.to);
  std::vector<double> omega;
  std::vector<Eigen::MatrixXd> added, damping;
  std::vector<double> a33, b33;
  for (int i = 0; i < a.count; ++i) {
    const double w = a.count == 1 ? a.from : a.from + (a.to - a.from) * i / (a.count - 1);
    const HydroSample s = db.sample(w);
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
  write_hydro_database(f, db);
  f.commit();
  store_hydro(hydro);
  std::cout << fmt::format(
      "wrote {} ({} frequencies, Q = {}, external level {}; database key {} from {}, {} panels, {} fresh "
      "solves)\n",
      a.output, a.count, db.added_mass_infinity().rows(), name_of(db.level(), kHydroLevelNames), db.key(),
      hydro.origin, db.panels().size(), db.fresh_solves());
  return 0;
}

}  // namespace

void register_hydro(CLI::App& app, std::vector<CommandRunner>& runners) {
  auto args = std::make_shared<HydroArgs>();
  CLI::App* cmd =
      app.add_subcommand("hydro", "added mass A(omega) and damping B(omega) over the basis (HDF5)");
  args->model.add_to(cmd);
  cmd->add_option("--omega-from", args->from, "first angular frequency, rad/s");
  cmd->add_option("--omega-to", args->to, "last angular frequency, rad/s");
  cmd->add_option("--count", args->count,
                  "number of frequencies (at most 10000: ~25 ms of Trefftz solves each)")
      ->check(CLI::Range(1, 10000));
  cmd->add_option("-o,--output", args->output, "HDF5 file");
  runners.push_back({cmd, [args] { return run_hydro(*args); }});
}

}  // namespace monotower
