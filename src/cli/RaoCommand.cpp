// `monotower rao MODEL [--omega-from A] [--omega-to B] [--count N] [-o FILE.h5|.csv] [--soil-dashpots]
// [--sea-state SPEC [--duration D]] [--hydro FILE.h5] [--no-cache]`: transfer functions per metre of wave
// amplitude (response/FrequencyResponse.hpp): tip displacement and acceleration, base shear and
// overturning moment (soil reactions, with their global-equilibrium check), inner free-surface elevation at
// the shaft wall, heave, and the excitation X(omega); with a sea state, the response spectra and their
// short-term statistics (response/ResponseStatistics.hpp). A, B, X come from the model's hydro database.
#include <fmt/core.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "cli/Commands.hpp"
#include "cli/ModelOptions.hpp"
#include "core/Constants.hpp"
#include "core/Errors.hpp"
#include "eigen/EigenReport.hpp"
#include "output/EigenOutput.hpp"
#include "output/Hdf5File.hpp"
#include "output/TextFile.hpp"
#include "response/FrequencyResponse.hpp"
#include "run/RaoRun.hpp"
#include "scenario/SeaStateSpec.hpp"

namespace monotower {
namespace {

struct RaoArgs {
  ModelOptions model;
  OmegaGrid grid{0.2, 3.0, 200};
  std::string output = "output/rao.h5";
  bool output_given = false;  // else the output line names the default
  bool dashpots = false;
  std::vector<double> heights;
  std::string sea_state;    // --sea-state SPEC (scenario/SeaStateSpec.hpp)
  double duration = 10800;  // s, for the most probable maximum (default 3 h)
  bool duration_set = false;
};

// A unit as a CSV-name suffix: "m/s^2" -> "m_s2", "N m" -> "Nm".
std::string csv_unit(const std::string& units) {
  std::string s;
  for (char ch : units) {
    if (ch == '/')
      s += '_';
    else if (ch != ' ' && ch != '^')
      s += ch;
  }
  return s;
}

// 2 sqrt(m0): the significant amplitude, half the significant double amplitude 4 sqrt(m0).
double significant_amplitude(const ResponseStatistics& s) { return 2 * s.sigma; }

bool ends_with(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

Eigen::MatrixXd re_im(const Eigen::VectorXcd& v) {
  Eigen::MatrixXd m(v.size(), 2);
  m.col(0) = v.real();
  m.col(1) = v.imag();
  return m;
}

int run_rao(const RaoArgs& a) {
  const std::vector<double> grid = a.grid.values(a.model.path);
  if (!ends_with(a.output, ".h5") && !ends_with(a.output, ".csv"))
    throw InputError(a.model.path, "-o", a.output, "must end in .h5 or .csv");
  WaveSettings sea;
  if (!a.sea_state.empty()) sea = parse_sea_state(a.sea_state, a.model.path);
  if (a.duration_set && a.sea_state.empty())
    throw InputError(a.model.path, "--duration", fmt::format("{}", a.duration), "needs --sea-state");
  Model model = a.model.load();
  const Eigen::VectorXd omega = Eigen::Map<const Eigen::VectorXd>(grid.data(), Eigen::Index(grid.size()));
  RaoRequest q;
  q.response.soil_dashpots = a.dashpots;
  q.response.heights = a.heights;
  q.sea = !a.sea_state.empty();
  q.sea_state = sea;
  q.duration = a.duration;
  check_rao_request(model, a.model.analysis(), omega.size(), q);
  // A, B, X, A33, B33, X_3 from the model's database (--hydro, the cache or computed; stored after).
  const OpenedHydro hydro = a.model.open_hydro_for(model);
  const std::unique_ptr<RaoRun> run = rao_run(model, a.model.analysis(), hydro.database, omega, q);
  store_hydro(hydro);
  const EigenAnalysis& an = *run->analysis;
  const FrequencyResponse& r = run->response;
  const double eq = run->equilibrium, captured = run->captured, wave_m0 = run->wave_m0;
  const std::vector<SeaStateChannel>& channels = run->channels;
  const Eigen::VectorXd& S = run->S;
  const std::string& sea_text = run->sea_text;
  if (ends_with(a.output, ".csv")) {
    // One column pair per channel, "<name>_re_<unit>", "<name>_im_<unit>": the names of the sea-state table
    // and of HDF5; the spectra "S_<name>" of a sea state after them.
    const std::vector<SeaStateChannel> table = response_channels(r, a.heights, true);
    std::string s = "omega_rad_s,period_s";
    for (const auto& c : table) s += fmt::format(",{0}_re_{1},{0}_im_{1}", c.name, csv_unit(c.units));
    if (!channels.empty()) s += ",wave_spectrum_m2s";
    for (const auto& c : channels) s += ",S_" + c.name;
    s += "\n";
    for (int k = 0; k < a.grid.count; ++k) {
      s += fmt::format("{:.10g},{:.10g}", omega(k), 2 * kPi / omega(k));
      for (const auto& c : table) s += fmt::format(",{:.10g},{:.10g}", c.H(k).real(), c.H(k).imag());
      if (!channels.empty()) s += fmt::format(",{:.10g}", S(k));
      for (const auto& c : channels) s += fmt::format(",{:.10g}", c.stats.spectrum(k));
      s += "\n";
    }
    write_text_atomically(a.output, s, "-o");
    if (!channels.empty()) {
      // The statistics beside the table: FILE.csv -> FILE.sea-state.csv.
      std::string t = "# " + sea_text + fmt::format(", duration {:g} s", a.duration) +
                      "; significant = 4 sqrt(m0), a double amplitude (crest to trough, as Hs); "
                      "significant_amplitude = 2 sqrt(m0) and most_probable_maximum are amplitudes\n"
                      "channel,units,std,significant,significant_amplitude,zero_crossing_period_s,cycles,"
                      "most_probable_maximum\n";
      for (const auto& c : channels)
        t += fmt::format("{},{},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}\n", c.name, c.units,
                         c.stats.sigma, c.stats.significant, significant_amplitude(c.stats),
                         c.stats.zero_crossing, c.stats.cycles, c.stats.most_probable_max);
      write_text_atomically(a.output.substr(0, a.output.size() - 4) + ".sea-state.csv", t, "-o");
    }
  } else {
    Hdf5File f(a.output);
    f.attribute("/", "model", model.source_text);
    f.attribute("/", "software_version", std::string(MONOTOWER_VERSION));
    f.attribute("/", "basis", an.basis().description());
    f.attribute(
        "/", "convention",
        std::string("per metre of wave amplitude; time factor exp(-i omega t); incident wave along +y "
                    "with elevation Re{exp(-i omega t)} at the axis; columns: real, imaginary"));
    const std::vector<double> w(omega.data(), omega.data() + omega.size());
    f.write("/rao/omega", w, "rad/s", "angular frequency");
    // The eigenperiods the plot marks (tools/plot_rao.py): the report of `eigen MODEL` (8 modes).
    write_eigen_periods(f, make_eigen_report(an, 8));
    f.write("/rao/tip", re_im(r.tip), "m/m", "tip displacement W(L)");
    f.write("/rao/tip_acceleration", re_im(r.tip_acceleration), "m/s^2/m", "tip acceleration");
    f.write("/rao/wall_elevation", re_im(r.wall_elevation), "m/m", "inner free surface at the shaft wall");
    f.write("/rao/heave", re_im(r.heave), "m/m", "heave displacement (0 on rigid soil)");
    if (r.base_loads) {
      f.write("/loads/base_shear", re_im(r.base_shear), "N/m", "soil reaction k2 W(0) (+ dashpot)");
      f.write("/loads/overturning_moment", re_im(r.overturning_moment), "N m/m",
              "soil reaction k4 W'(0) (+ dashpot), about the seabed point O");
      f.write("/loads/base_shear_equilibrium", re_im(r.base_shear_equilibrium), "N/m",
              "sum of every other load (rigid-translation row)");
      f.write("/loads/overturning_moment_equilibrium", re_im(r.overturning_moment_equilibrium), "N m/m",
              "sum of every other load (rigid-rotation row, with P-Delta)");
    }
    if (!a.heights.empty()) {
      f.write("/loads/heights", a.heights, "m", "z of the bending moments");
      f.write("/loads/bending_moment_real", r.bending_moment.real(), "N m/m",
              "Re E I W''(z), count x heights (structural Ritz moment, docs/theory/section-loads.md)");
      f.write("/loads/bending_moment_imag", r.bending_moment.imag(), "N m/m", "Im E I W''(z)");
      f.write("/loads/section_shear_real", r.section_shear.real(), "N/m",
              "Re shear by equilibrium of the part above z, count x heights (hydrodynamic rows of the "
              "section test fields below the dry limit)");
      f.write("/loads/section_shear_imag", r.section_shear.imag(), "N/m", "Im section shear");
      f.write("/loads/section_moment_real", r.section_moment.real(), "N m/m",
              "Re bending moment by equilibrium of the part above z, about the section point");
      f.write("/loads/section_moment_imag", r.section_moment.imag(), "N m/m", "Im section moment");
      f.attribute("/loads/section_shear_real", "lowest_dry_section_m", r.lowest_dry_section);
    }
    f.write("/excitation/horizontal_real", r.excitation.horizontal.real(), "N/m",
            "Re X_k(omega), count x Q (Haskind relation, generalised: basis weights in m)");
    f.write("/excitation/horizontal_imag", r.excitation.horizontal.imag(), "N/m", "Im X_k(omega)");
    f.write("/excitation/heave", re_im(r.excitation.heave), "N/m", "X_3(omega)");
    if (!channels.empty()) {
      f.write("/sea_state/wave_spectrum", std::vector<double>(S.data(), S.data() + S.size()), "m^2 s/rad",
              "one-sided S(omega) on /rao/omega");
      f.attribute("/sea_state/wave_spectrum", "sea_state", sea_text);
      f.attribute("/sea_state/wave_spectrum", "duration_s", a.duration);
      f.attribute("/sea_state/wave_spectrum", "share_on_grid", captured);
      for (const auto& c : channels) {
        const std::string g = "/sea_state/" + c.name;
        const auto& st = c.stats;
        f.write(g + "/spectrum",
                std::vector<double>(st.spectrum.data(), st.spectrum.data() + st.spectrum.size()),
                "(" + c.units + ")^2 s/rad", "response spectrum |H|^2 S(omega) on /rao/omega");
        f.write(g + "/std", std::vector<double>{st.sigma}, c.units, "sqrt(m0)");
        f.write(g + "/significant", std::vector<double>{st.significant}, c.units,
                "4 sqrt(m0): significant double amplitude (crest to trough, as Hs)");
        f.write(g + "/significant_amplitude", std::vector<double>{significant_amplitude(st)}, c.units,
                "2 sqrt(m0): significant amplitude (compare with most_probable_maximum, an amplitude)");
        f.write(g + "/zero_crossing_period", std::vector<double>{st.zero_crossing}, "s", "2 pi sqrt(m0/m2)");
        f.write(g + "/most_probable_maximum", std::vector<double>{st.most_probable_max}, c.units,
                "sigma sqrt(2 ln N), N = duration / T_z (Rayleigh peaks)");
      }
    }
    f.commit();
  }
  std::cout << fmt::format(
      "wrote {} ({} {} {:.4g}..{:.4g} rad/s{}{}, Q = {}, Q_s = {}); ", a.output, grid.size(),
      grid.size() == 1 ? "frequency" : "frequencies", grid.front(), grid.back(), a.grid.defaults_note(),
      a.output_given ? "" : ", default -o " + a.output, an.basis().size(), an.sloshing().count());
  if (r.base_loads)
    std::cout << fmt::format("base loads: soil reactions = global equilibrium to {:.2e}\n", eq);
  else
    std::cout << "rigid soil: no base loads from soil reactions\n";
  if (!channels.empty()) {
    std::cout << fmt::format(
        "sea state {}, duration {:g} s: {:.4f} % of the wave variance m0 = {:.6g} m^2 lies on "
        "the grid\n",
        sea_text, a.duration, 100 * captured, wave_m0);
    // Amplitudes beside amplitudes: 2 sqrt(m0) and the most probable maximum; 4 sqrt(m0) (as Hs) is a double
    // amplitude, labelled so (issue 24: 0.348 m beside an MPM of 0.334 m read as a contradiction).
    std::cout << fmt::format("  {:<24} {:>14} {:>18} {:>14} {:>10} {:>20}  {}\n", "channel", "std",
                             "ampl. 2 sqrt(m0)", "MPM amplitude", "Tz (s)", "2-ampl. 4 sqrt(m0)", "units");
    for (const auto& c : channels)
      std::cout << fmt::format("  {:<24} {:>14.6g} {:>18.6g} {:>14.6g} {:>10.4f} {:>20.6g}  {}\n", c.name,
                               c.stats.sigma, significant_amplitude(c.stats), c.stats.most_probable_max,
                               c.stats.zero_crossing, c.stats.significant, c.units);
    if (captured < 0.99)
      std::cerr << fmt::format(
          "warning: only {:.2f} % of the wave variance lies on the rao grid {:g}..{:g} "
          "rad/s: widen --omega-from/--omega-to\n",
          100 * captured, a.grid.from, a.grid.to);
  }
  return 0;
}

}  // namespace

void register_rao(CLI::App& app, std::vector<CommandRunner>& runners) {
  auto args = std::make_shared<RaoArgs>();
  CLI::App* cmd = app.add_subcommand("rao", "transfer functions per unit wave amplitude (HDF5 or CSV)");
  args->model.add_to(cmd);
  args->grid.add_to(cmd, 100000, "number of frequencies");
  cmd->add_option("-o,--output", args->output, "output file, .h5 or .csv, relative to the working directory")
      ->capture_default_str()
      ->each([args](const std::string&) { args->output_given = true; });
  cmd->add_option(
      "--height", args->heights,
      "section loads at this height, m (repeatable): E I W''(z), and shear and moment by equilibrium "
      "of the part above (dry or wet heights; a wet one adds one radiation solve per frequency)");
  cmd->add_flag(
      "--soil-dashpots", args->dashpots,
      "add the soil's radiation damping: the foundation dashpots Im S(omega) / omega of the "
      "Veletsos-Verbic impedance at each frequency (docs/theory/time-domain.md, \"Soil dashpots and "
      "foundation impedances\"); elastic soil only");
  cmd->add_option("--sea-state", args->sea_state,
                  "response spectra and statistics in a sea: jonswap:hs=H,tp=T[,gamma=G] | "
                  "pierson-moskowitz:hs=H,tp=T");
  cmd->add_option("--duration", args->duration,
                  "s, duration for the most probable maximum with --sea-state (default 10800)")
      ->each([args](const std::string&) { args->duration_set = true; });
  runners.push_back({cmd, [args] {
                       return naming_suspects([&] { return run_rao(*args); },
                                              [&] { return args->model.suspects; });
                     }});
}

}  // namespace monotower
