// eigen, hydro and rao for Python: the run stage's eigen_run and rao_run, and the model's hydro database
// (the same file, cache and keys as the command line: output/HydroCache.hpp).
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

#include "eigen/DiscretisationError.hpp"
#include "output/EigenOutput.hpp"
#include "python/Bindings.hpp"
#include "run/EigenRun.hpp"
#include "run/RaoRun.hpp"
#include "scenario/SeaStateSpec.hpp"

namespace monotower::python {
namespace {

Eigen::VectorXd periods(const std::vector<Mode>& modes) {
  Eigen::VectorXd t(static_cast<Eigen::Index>(modes.size()));
  for (std::size_t k = 0; k < modes.size(); ++k) t(static_cast<Eigen::Index>(k)) = modes[k].period;
  return t;
}

// The estimates in the order of `count` periods; NaN where none was made.
Eigen::VectorXd errors_or_nan(const std::vector<double>& e, std::size_t count) {
  Eigen::VectorXd v =
      Eigen::VectorXd::Constant(static_cast<Eigen::Index>(count), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t k = 0; k < std::min(count, e.size()); ++k) v(static_cast<Eigen::Index>(k)) = e[k];
  return v;
}

Eigen::VectorXd to_vector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

// n x Q x Q (C order) from one matrix per frequency.
py::array_t<double> stack(const std::vector<Eigen::MatrixXd>& m, Eigen::Index q) {
  py::array_t<double> a(
      {static_cast<py::ssize_t>(m.size()), static_cast<py::ssize_t>(q), static_cast<py::ssize_t>(q)});
  auto r = a.mutable_unchecked<3>();
  for (std::size_t k = 0; k < m.size(); ++k)
    for (Eigen::Index i = 0; i < q; ++i)
      for (Eigen::Index j = 0; j < q; ++j) r(static_cast<py::ssize_t>(k), i, j) = m[k](i, j);
  return a;
}

std::shared_ptr<EigenRun> run_eigen(const Model& model, int modes, const std::string& external,
                                    const std::string& internal, bool estimate, const std::string& hydro_file,
                                    bool cache, bool interpolated) {
  AnalysisOptions opt;
  opt.interpolated_hydro = interpolated;
  opt.external = level_argument("external", external);
  opt.internal = level_argument("internal", internal);
  if (modes < 1 || modes > 100)
    throw InputError(model.source_file, "modes", std::to_string(modes), "must be 1..100 (as eigen --modes)");
  return released(model, [&] {
    const HydroSource source = hydro_source(hydro_file, cache);
    const OpenedHydro hydro = open_hydro_kept(model, opt.external, opt.internal, source);
    OpenedHydro richer;
    if (estimate) {
      HydroSource rich = source;
      rich.file.clear();  // a database file holds the model's own basis only
      richer = open_hydro_kept(richer_discretisation(model), opt.external, opt.internal, rich);
    }
    std::shared_ptr<EigenRun> run = eigen_run(model, opt, modes, hydro.database, richer.database, estimate);
    store_hydro_kept(hydro);
    if (estimate) store_hydro_kept(richer);
    return run;
  });
}

py::dict run_hydro(const Model& model, const std::vector<double>& omega, const std::string& external,
                   const std::string& internal, const std::string& hydro_file, bool cache) {
  const HydroLevel ext = level_argument("external", external), in = level_argument("internal", internal);
  for (double w : omega)
    if (!(w > 0) || !std::isfinite(w))
      throw InputError(model.source_file, "omega", std::to_string(w), "every frequency must be > 0 (rad/s)");
  std::vector<HydroSample> samples;
  OpenedHydro hydro;
  Eigen::MatrixXd a0, ainf;
  released(model, [&] {
    hydro = open_hydro_kept(model, ext, in, hydro_source(hydro_file, cache));
    for (double w : omega) samples.push_back(hydro.database->sample(w));
    a0 = hydro.database->added_mass_zero();
    ainf = hydro.database->added_mass_infinity();
    store_hydro_kept(hydro);
    return 0;
  });
  const HydroDatabase& db = *hydro.database;
  const Eigen::Index q = db.limits().q;
  std::vector<Eigen::MatrixXd> a, b;
  Eigen::MatrixXcd x(db.has_excitation() ? static_cast<Eigen::Index>(omega.size()) : 0, q);
  Eigen::VectorXd a33(omega.size()), b33(omega.size());
  Eigen::VectorXcd x3 = Eigen::VectorXcd::Zero(static_cast<Eigen::Index>(omega.size()));
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    a.push_back(samples[k].A), b.push_back(samples[k].B);
    a33(i) = samples[k].a33, b33(i) = samples[k].b33, x3(i) = samples[k].x3;
    if (db.has_excitation()) x.row(i) = samples[k].X.transpose();
  }
  py::dict d;
  d["omega"] = to_vector(omega);
  d["A"] = stack(a, q);
  d["B"] = stack(b, q);
  d["X"] = x;
  d["A33"] = a33;
  d["B33"] = b33;
  d["X3"] = x3;
  d["A0"] = a0;
  d["Ainf"] = ainf;
  d["origin"] = hydro.origin;
  d["level"] = std::string(name_of(db.level(), kHydroLevelNames));
  return d;
}

py::dict run_rao(const Model& model, const std::vector<double>& omega, const std::vector<double>& heights,
                 bool dashpots, const std::string& sea_state, double duration, const std::string& internal,
                 const std::string& hydro_file, bool cache) {
  AnalysisOptions opt;
  opt.external = HydroLevel::Trefftz;  // rao needs radiation damping and excitation
  opt.internal = level_argument("internal", internal);
  RaoRequest q;
  q.response.soil_dashpots = dashpots;
  q.response.heights = heights;
  q.sea = !sea_state.empty();
  if (q.sea) q.sea_state = parse_sea_state(sea_state, model.source_file);
  q.duration = duration;
  for (double z : heights)
    if (!(z >= 0.0 && z <= model.tower.length))
      throw InputError(model.source_file, "heights", std::to_string(z), "must lie on the tower, 0 <= z <= L");
  const Eigen::VectorXd w = to_vector(omega);
  for (double x : omega)
    if (!(x > 0) || !std::isfinite(x))
      throw InputError(model.source_file, "omega", std::to_string(x), "every frequency must be > 0 (rad/s)");
  check_rao_request(model, opt, w.size(), q);
  std::unique_ptr<RaoRun> run = released(model, [&] {
    const OpenedHydro hydro =
        open_hydro_kept(model, opt.external, opt.internal, hydro_source(hydro_file, cache));
    auto r = rao_run(model, opt, hydro.database, w, q);
    store_hydro_kept(hydro);
    return r;
  });
  const FrequencyResponse& r = run->response;
  py::dict d;
  d["omega"] = r.omega;
  d["tip"] = r.tip;
  d["tip_acceleration"] = r.tip_acceleration;
  d["wall_elevation"] = r.wall_elevation;
  d["heave"] = r.heave;
  d["base_loads"] = r.base_loads;
  d["base_shear"] = r.base_shear;
  d["overturning_moment"] = r.overturning_moment;
  d["heights"] = to_vector(heights);
  d["bending_moment"] = r.bending_moment;
  d["section_shear"] = r.section_shear;
  d["section_moment"] = r.section_moment;
  d["excitation"] = r.excitation.horizontal;
  d["excitation_heave"] = r.excitation.heave;
  d["equilibrium"] = run->equilibrium;
  if (q.sea) {
    d["wave_spectrum"] = run->S;
    d["sea_state"] = run->sea_text;
    d["share_on_grid"] = run->captured;
    py::dict channels;
    for (const auto& c : run->channels) {
      py::dict s;
      s["units"] = c.units;
      s["spectrum"] = c.stats.spectrum;
      s["std"] = c.stats.sigma;
      s["significant"] = c.stats.significant;
      s["zero_crossing_period"] = c.stats.zero_crossing;
      s["most_probable_maximum"] = c.stats.most_probable_max;
      channels[py::str(c.name)] = s;
    }
    d["channels"] = channels;
  }
  return d;
}

}  // namespace

void bind_analysis(py::module_& m) {
  py::class_<EigenRun, std::shared_ptr<EigenRun>>(m, "_EigenRun")
      .def_property_readonly("structural_periods",
                             [](const EigenRun& r) { return periods(r.report.structural); })
      .def_property_readonly("coupled_periods", [](const EigenRun& r) { return periods(r.report.coupled); })
      .def_property_readonly("coupled_kinds",
                             [](const EigenRun& r) {
                               std::vector<std::string> k;
                               for (const auto& x : r.report.coupled) k.push_back(x.kind);
                               return k;
                             })
      .def_property_readonly("coupled_sloshing_energy_share",
                             [](const EigenRun& r) {
                               Eigen::VectorXd v(static_cast<Eigen::Index>(r.report.coupled.size()));
                               for (std::size_t k = 0; k < r.report.coupled.size(); ++k)
                                 v(static_cast<Eigen::Index>(k)) = r.report.coupled[k].sloshing_energy_share;
                               return v;
                             })
      .def_property_readonly("sloshing_periods",
                             [](const EigenRun& r) { return to_vector(r.report.sloshing_periods); })
      .def_property_readonly("heave_period", [](const EigenRun& r) { return r.report.heave_period; })
      .def_property_readonly("heave_dry_period", [](const EigenRun& r) { return r.report.heave_dry_period; })
      .def_property_readonly("structural_period_errors",
                             [](const EigenRun& r) {
                               return errors_or_nan(r.report.errors.structural, r.report.structural.size());
                             })
      .def_property_readonly(
          "coupled_period_errors",
          [](const EigenRun& r) { return errors_or_nan(r.report.errors.coupled, r.report.coupled.size()); })
      .def_property_readonly("sloshing_period_errors",
                             [](const EigenRun& r) {
                               return errors_or_nan(r.report.errors.sloshing,
                                                    r.report.sloshing_periods.size());
                             })
      .def_property_readonly("heave_period_error", [](const EigenRun& r) { return r.report.errors.heave; })
      .def_property_readonly("error_estimate", [](const EigenRun& r) { return r.report.errors.richer; })
      .def_property_readonly("basis_size", [](const EigenRun& r) { return r.report.basis_size; })
      .def_property_readonly("z", [](const EigenRun& r) { return to_vector(mode_shape_grid(*r.analysis)); })
      .def_property_readonly("structural_shapes",
                             [](const EigenRun& r) {
                               return normalised_mode_shapes(*r.analysis, r.report.structural,
                                                             mode_shape_grid(*r.analysis));
                             })
      .def_property_readonly("coupled_shapes",
                             [](const EigenRun& r) {
                               return normalised_mode_shapes(*r.analysis, r.report.coupled,
                                                             mode_shape_grid(*r.analysis));
                             })
      .def("json", [](const EigenRun& r) { return eigen_report_json(r.report); })
      .def("too_coarse",
           [](const EigenRun& r, double max_error) {
             return discretisation_warnings(r.report, r.analysis->model(), max_error);
           })
      .def("table",
           [](const EigenRun& r) {
             std::ostringstream s;
             print_eigen_table(s, r.report);
             return s.str();
           })
      .def("write",
           [](const EigenRun& r, const std::string& path) { write_eigen_hdf5(path, *r.analysis, r.report); });
  m.def("_eigen", &run_eigen, py::arg("model"), py::arg("modes"), py::arg("external"), py::arg("internal"),
        py::arg("error_estimates"), py::arg("hydro"), py::arg("cache"), py::arg("interpolated"));
  m.def("_hydro", &run_hydro, py::arg("model"), py::arg("omega"), py::arg("external"), py::arg("internal"),
        py::arg("hydro"), py::arg("cache"));
  m.def("_rao", &run_rao, py::arg("model"), py::arg("omega"), py::arg("heights"), py::arg("soil_dashpots"),
        py::arg("sea_state"), py::arg("duration"), py::arg("internal"), py::arg("hydro"), py::arg("cache"));
}

}  // namespace monotower::python
