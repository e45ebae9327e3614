// Waves in the time domain (issue 11): spectra against DNV-RP-C205 closed forms, the synthesis against an
// independent direct sum and Parseval, a regular wave's steady state and an irregular run's spectrum against
// the transfer function stored by simulate (verify --waves), the energy balance with waves, and bad input.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "model/ModelFile.hpp"
#include "output/Hdf5File.hpp"
#include "support/CliRun.hpp"
#include "support/SteadyState.hpp"
#include "waves/WaveHistory.hpp"
#include "waves/WaveSpectrum.hpp"

using namespace monotower;
namespace fs = std::filesystem;

namespace {
constexpr double kPi = 3.14159265358979323846;

WaveSettings jonswap_settings(double hs, double tp, double gamma) {
  WaveSettings s;
  s.kind = WaveKind::Irregular;
  s.spectrum = WaveSpectrumKind::Jonswap;
  s.hs = hs;
  s.tp = tp;
  s.gamma = gamma;
  s.seed = 7;
  s.source_file = "test";
  return s;
}

fs::path scenario(const std::string& name, const std::string& base,
                  const std::vector<std::pair<std::string, std::string>>& edits,
                  const std::string& extra = "") {
  std::string text = cli_run::read_file(fs::path(MONOTOWER_SOURCE_DIR) / "scenarios" / base);
  text = cli_run::replaced(text, "model = \"../models/", "model = \"" MONOTOWER_SOURCE_DIR "/models/");
  for (const auto& [from, to] : edits) text = cli_run::replaced(text, from, to);
  const fs::path dir = cli_run::work_dir("test_waves_files");
  const fs::path out = dir / (name + ".h5");
  text = cli_run::replaced(text, "file = \"output/" + base.substr(0, base.size() - 5) + ".h5\"",
                           "file = \"" + out.string() + "\"");
  const fs::path p = dir / (name + ".toml");
  std::ofstream(p) << text << extra;
  return p;
}

fs::path output_of(const fs::path& toml) { return fs::path(toml).replace_extension(".h5"); }
}  // namespace

TEST_CASE("Wave spectra: Pierson-Moskowitz and JONSWAP against DNV-RP-C205 closed forms", "[waves]") {
  const double hs = 6.0, tp = 11.0, wp = 2 * kPi / tp;
  // PM (DNV-RP-C205 3.5.5.1): m0 = Hs^2 / 16 exactly; with u = (wp / w)^4 the moments are Gamma functions:
  // m_n = 5/16 Hs^2 wp^n (1/4) Gamma(1 - n/4) (5/4)^(n/4 - 1), so Tz = 2 pi sqrt(m0/m2), T1 = 2 pi m0/m1.
  const auto pm = waves::WaveSpectrum::pierson_moskowitz(hs, tp);
  auto pm_moment = [&](int n) {
    return 5.0 / 16 * hs * hs * std::pow(wp, n) * 0.25 * std::tgamma(1 - n / 4.0) *
           std::pow(1.25, n / 4.0 - 1);
  };
  CHECK(pm.moment(0) == Approx(hs * hs / 16).epsilon(1e-9));
  CHECK(pm.moment(1) == Approx(pm_moment(1)).epsilon(1e-9));
  CHECK(pm.moment(2) == Approx(pm_moment(2)).epsilon(1e-8));
  // The peak is at wp: S'(wp) = 0.
  CHECK(pm.density(wp * (1 + 1e-4)) < pm.density(wp));
  CHECK(pm.density(wp * (1 - 1e-4)) < pm.density(wp));
  // JONSWAP: the peak value is gamma A_gamma S_PM(wp) (3.5.5.2); DNV's fits (3.5.5.4) of the zero-crossing
  // and mean periods, Tz/Tp = 0.6673 + 0.05037 g - 0.006230 g^2 + 0.0003341 g^3 and T1/Tp = 0.7303 + 0.04936
  // g
  // - 0.006556 g^2 + 0.0003610 g^3; and 4 sqrt(m0) = Hs to the accuracy of A_gamma = 1 - 0.287 ln g.
  // Tolerances: measured deviations of DNV's own fits (<= 0.3 % on Tz, T1; <= 1.3 % on Hs over 1..7) plus
  // margin.
  for (double g : {1.0, 2.0, 3.3, 5.0, 7.0}) {
    const auto js = waves::WaveSpectrum::jonswap(hs, tp, g);
    CHECK(js.density(wp) == Approx(g * (1 - 0.287 * std::log(g)) * pm.density(wp)).epsilon(1e-12));
    const double m0 = js.moment(0), m1 = js.moment(1), m2 = js.moment(2);
    const double tz = 2 * kPi * std::sqrt(m0 / m2), t1 = 2 * kPi * m0 / m1;
    INFO("gamma " << g << ": Hs " << 4 * std::sqrt(m0) << " Tz/Tp " << tz / tp << " T1/Tp " << t1 / tp);
    CHECK(tz / tp == Approx(0.6673 + 0.05037 * g - 0.006230 * g * g + 0.0003341 * g * g * g).epsilon(5e-3));
    CHECK(t1 / tp == Approx(0.7303 + 0.04936 * g - 0.006556 * g * g + 0.0003610 * g * g * g).epsilon(5e-3));
    CHECK(4 * std::sqrt(m0) == Approx(hs).epsilon(2e-2));
  }
  // Default gamma (3.5.5.5).
  CHECK(waves::default_gamma(4.0, 7.0) == 5.0);                                  // Tp/sqrt(Hs) = 3.5
  CHECK(waves::default_gamma(4.0, 8.0) == Approx(std::exp(5.75 - 1.15 * 4.0)));  // 4.0
  CHECK(waves::default_gamma(4.0, 10.0) == 1.0);                                 // 5.0
}

TEST_CASE("Wave synthesis: FFT sum equals the direct sum, Parseval and the spectrum", "[waves]") {
  const Model model = load_model(MONOTOWER_SOURCE_DIR "/models/draugen.toml");
  const double duration = 1800.0, dt_out = 0.1;
  const waves::WavePlan p =
      waves::plan_waves(jonswap_settings(5.0, 10.0, 3.3), model, "state-space", duration, dt_out);
  REQUIRE(p.fft);
  REQUIRE(p.omega.size() > 100);
  // Repeat period N dt >= the run.
  CHECK(static_cast<double>(p.fft_size) * p.dt >= duration);
  // Amplitudes: |c_j|^2 / 2 = S(omega_j) d omega (deterministic amplitudes, random phases).
  const auto spectrum = waves::WaveSpectrum::jonswap(5.0, 10.0, 3.3);
  for (Eigen::Index j = 0; j < p.omega.size(); j += 97)
    CHECK(0.5 * std::norm(p.amplitude[j]) == Approx(spectrum.density(p.omega[j]) * p.d_omega).epsilon(1e-12));
  // The discrete variance against m0 (Riemann sum of a smooth spectrum, d omega = 2 pi / N dt ~ 0.003 rad/s).
  CHECK(p.variance == Approx(spectrum.moment(0)).epsilon(1e-3));
  // Two channels with constant X (a complex number each) and heave zero.
  ExcitationCoefficients x;
  x.omega = p.omega;
  x.horizontal = Eigen::MatrixXcd::Constant(p.omega.size(), 1, std::complex<double>(2.0, -1.0));
  x.heave = Eigen::VectorXcd::Constant(p.omega.size(), std::complex<double>(0.0, 3.0));
  const waves::WaveHistory h = waves::synthesise(p, x);
  REQUIRE(h.force.rows() == 2);
  // Independent direct sum Re sum c_j X e^{-i w_j t} at a few times (no FFT): 1e-10 of the amplitude scale.
  const double scale = std::sqrt(2 * p.variance);
  for (Eigen::Index n : {0L, 1L, 777L, 5000L, h.samples() - 1}) {
    std::complex<double> eta = 0;
    for (Eigen::Index j = 0; j < p.omega.size(); ++j)
      eta += p.amplitude[j] * std::exp(std::complex<double>(0, -p.omega[j] * h.time(n)));
    CHECK(std::abs(h.elevation[n] - eta.real()) < 1e-10 * scale);
    CHECK(std::abs(h.force(0, n) - (std::complex<double>(2.0, -1.0) * eta).real()) < 1e-10 * scale);
    CHECK(std::abs(h.force(1, n) - (std::complex<double>(0.0, 3.0) * eta).real()) < 1e-10 * scale);
  }
  // Sample variance over the run against the spectral variance: random phases over 1800 s scatter it by
  // about (2 pi / T int S^2 d omega)^(1/2) / m0 ~ 4 % here (see verify --waves); allow 3 of those.
  const double mean = h.elevation.mean();
  const double s2 = (h.elevation.array() - mean).square().mean();
  CHECK(s2 == Approx(p.variance).epsilon(0.12));
  // The "components" synthesis: direct sum, same checks on the variance.
  WaveSettings c = jonswap_settings(5.0, 10.0, 3.3);
  c.synthesis = WaveSynthesis::Components;
  c.components = 3000;
  const waves::WavePlan pc = waves::plan_waves(c, model, "state-space", duration, dt_out);
  CHECK(pc.omega.size() == 3000);
  // One random frequency per bin (stratified sampling of int S): bins of 0.002 rad/s against the peak
  // width sigma wp = 0.044 rad/s; the scatter of such a sum is ~0.3 % here, allow 1 %.
  CHECK(pc.variance == Approx(spectrum.moment(0)).epsilon(1e-2));
  // Regular: eta = H/2 cos(w t - phase).
  WaveSettings r;
  r.kind = WaveKind::Regular;
  r.height = 2.0;
  r.period = 8.0;
  r.phase = 30.0;
  r.source_file = "test";
  const waves::WavePlan pr = waves::plan_waves(r, model, "frozen", 40.0, 0.05);
  ExcitationCoefficients xr;
  xr.omega = pr.omega;
  xr.horizontal = Eigen::MatrixXcd::Ones(1, 1);
  xr.heave = Eigen::VectorXcd::Zero(1);
  const waves::WaveHistory hr = waves::synthesise(pr, xr);
  for (Eigen::Index n : {0L, 13L, 400L})
    CHECK(hr.elevation[n] == Approx(std::cos(2 * kPi * hr.time(n) / 8.0 - kPi / 6)).margin(1e-12));
  // Between grid points the C1 cubic interpolates a sinusoid sampled at T/100 to ~(w dt)^4 / 50.
  CHECK(hr.at(-1, 3.333) == Approx(std::cos(2 * kPi * 3.333 / 8.0 - kPi / 6)).margin(1e-5));
}

TEST_CASE("Regular waves: steady state equals the transfer function, away from and at resonance",
          "[waves][cli]") {
  // verify --waves: amplitude 0.5 %, phase 1 deg (issue 11). Draugen Tc1 = 4.20 s (state-space radiation).
  // The 10-s case with the strip producer, the resonant one with the Trefftz producer (the default), and
  // the 10-s one through the exact propagator (the force linear between its grid samples).
  using Case = std::tuple<std::string, std::string, std::string, std::string, std::string>;
  for (const auto& [name, period, duration, producer, integrator] :
       std::vector<Case>{{"regular-10s", "10.0", "400.0", "strip", "cvode-bdf"},
                         {"regular-resonance", "4.2", "600.0", "trefftz", "cvode-bdf"},
                         {"regular-exact", "10.0", "400.0", "trefftz", "exact"}}) {
    const fs::path p = scenario(name, "draugen-regular-wave.toml",
                                {{"period = 10.0 ", "period = " + period + " "},
                                 {"duration = 800.0 ", "duration = " + duration + " "},
                                 {"excitation = \"trefftz\"", "excitation = \"" + producer + "\""},
                                 {"integrator = \"cvode-bdf\"", "integrator = \"" + integrator + "\""}});
    const cli_run::Run sim = cli_run::run("simulate", p);
    INFO(sim.err);
    REQUIRE(sim.code == 0);
    const cli_run::Run v = cli_run::run("verify --waves", output_of(p));
    INFO(v.out);
    CHECK(v.code == 0);
    CHECK(v.out.find("FAILED") == std::string::npos);
    // Energy balance: T + V + (radiated + dissipated) = work of the wave force, from rest (trapezoid over
    // 0.05-s samples: error ~ (w h)^2 / 12 ~ 1e-4 of the work at T = 4.2 s).
    Hdf5Reader f(output_of(p).string());
    const auto t = f.read("/energy/kinetic"), v2 = f.read("/energy/potential"),
               r = f.read("/energy/radiated"), w = f.read("/wave/work");
    double worst = 0, wmax = 0;
    for (std::size_t i = 0; i < w.size(); ++i) {
      worst = std::max(worst, std::abs(t[i] + v2[i] + r[i] - w[i]));
      wmax = std::max(wmax, std::abs(w[i]));
    }
    CHECK(wmax > 0);
    CHECK(worst < 2e-4 * wmax);
    CHECK(f.units("/wave/elevation") == "m");
    CHECK(f.units("/wave/force/generalised") == "N");
  }
}

TEST_CASE("Regular waves with the Trefftz excitation reproduce rao's transfer functions",
          "[waves][cli][trefftz][loads]") {
  // waves.excitation = "trefftz" drives the run with the Haskind X(omega) of the matched radiation solve,
  // the X that `rao` uses with the exact A(omega), B(omega). No structural damping (rao has none), T = 10 s
  // (away from Tc1 = 4.2 s), modes down to 0.05 s (15 retained: the base loads of a truncated modal
  // model converge with the cut-off, README "Section loads in the time domain"). The steady state fitted
  // here, y = A cos wt + B sin wt + C over the whole periods of the last third, of the tip displacement
  // and acceleration and of /loads/base_shear and /loads/overturning_moment must equal a * H(omega) of `rao` within the
  // tolerance of the strip test above (verify --waves: 0.5 %, 1 deg); what separates them is the
  // state-space fit of A, B and the modal truncation.
  const double period = 10.0, a = 2.5, w = 2 * kPi / period;  // H = 5 m in draugen-regular-wave.toml
  const fs::path p = scenario("regular-trefftz", "draugen-regular-wave.toml",
                              {{"structural_ratio = 0.01", "structural_ratio = 0.0"},
                               {"mode_cutoff_period = 0.2", "mode_cutoff_period = 0.05"},
                               {"duration = 800.0 ", "duration = 300.0 "}});
  const cli_run::Run sim = cli_run::run("simulate", p);
  INFO(sim.err);
  REQUIRE(sim.code == 0);
  Hdf5Reader f(output_of(p).string());
  CHECK(f.attribute_string("/wave/elevation", "excitation") == "trefftz");
  CHECK(f.units("/loads/base_shear") == "N");
  CHECK(f.units("/loads/overturning_moment") == "N m");
  const auto t = f.read("/time");
  const double start = t.back() - period * std::floor(t.back() / 3 / period);
  auto fitted = [&](const std::string& dataset) {
    const auto y = f.read(dataset);
    return testing::steady_amplitude(t, y, w, start, a);
  };
  // rao on a copy of the model: cli_run writes MODEL.out / MODEL.err beside its input.
  const cli_run::CsvRow v = cli_run::draugen_rao_row(cli_run::work_dir("test_waves_files"), w);
  // CSV columns by name, "<channel>_re_<unit>", "<channel>_im_<unit>" (README "rao").
  for (const auto& [dataset, channel, unit] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"/tip/displacement", "tip", "m"},
           // the integrated acceleration (the ODE's q'', SimulationOutput.cpp) against rao's -omega^2 H: an
           // independent check of what test_wave_response once checked against its own definition (issue 25)
           {"/tip/acceleration", "tip_acceleration", "m_s2"},
           {"/loads/base_shear", "base_shear", "N"},
           {"/loads/overturning_moment", "overturning_moment", "Nm"}}) {
    const std::complex<double> sim_h = fitted(dataset),
                               rao_h(v[channel + "_re_" + unit], v[channel + "_im_" + unit]);
    INFO(dataset << ": fitted " << sim_h << " rao " << rao_h);
    CHECK(std::abs(std::abs(sim_h) / std::abs(rao_h) - 1) < 0.005);
    CHECK(std::abs(std::arg(sim_h / rao_h)) * 180 / kPi < 1.0);
  }
  // verify --waves checks the same loads against the integrated system's transfer function.
  const cli_run::Run check = cli_run::run("verify --waves", output_of(p));
  INFO(check.out);
  CHECK(check.code == 0);
  CHECK(check.out.find("base_shear") != std::string::npos);
  CHECK(check.out.find("overturning_moment") != std::string::npos);
}

TEST_CASE("Irregular waves: response std and Welch spectrum against |H|^2 S", "[waves][cli]") {
  // One hour, modes above 0.5 s (9 of them): verify --waves applies its own statistical limits (3 standard
  // errors of the sample variance; 3 / sqrt(K B_eff) per Welch band).
  const fs::path p = scenario("jonswap-hour", "draugen-jonswap.toml",
                              {{"duration = 10800.0 ", "duration = 3600.0 "},
                               {"mode_cutoff_period = 0.2", "mode_cutoff_period = 0.5"}});
  const cli_run::Run sim = cli_run::run("simulate", p);
  INFO(sim.err);
  REQUIRE(sim.code == 0);
  const cli_run::Run v = cli_run::run("verify --waves", output_of(p));
  INFO(v.out);
  CHECK(v.code == 0);
  CHECK(v.out.find("standard deviation") != std::string::npos);
  CHECK(v.out.find("Welch") != std::string::npos);
}

TEST_CASE("Wave bad input: exit 2 and one line, breaking waves warn", "[waves][input]") {
  using cli_run::check_bad_input;
  auto bad = [](const std::string& name, const std::string& base,
                const std::vector<std::pair<std::string, std::string>>& e,
                const std::vector<std::string>& fragments) {
    check_bad_input("simulate", scenario(name, base, e), fragments);
  };
  bad("period-zero", "draugen-regular-wave.toml", {{"period = 10.0 ", "period = 0.0 "}},
      {"waves.period", "> 0"});
  bad("period-range", "draugen-regular-wave.toml", {{"period = 10.0 ", "period = 0.3 "}},
      {"waves.period", "0.3", "outside the excitation table"});
  bad("hs-zero", "draugen-jonswap.toml", {{"hs = 12.0 ", "hs = -1.0 "}}, {"waves.hs", "> 0"});
  bad("gamma-low", "draugen-jonswap.toml", {{"seed = 1\n", "seed = 1\ngamma = 0.5\n"}},
      {"waves.gamma", "[1, 7]"});
  bad("gamma-high", "draugen-jonswap.toml", {{"seed = 1\n", "seed = 1\ngamma = 8\n"}},
      {"waves.gamma", "[1, 7]"});
  bad("no-water", "draugen-regular-wave.toml", {{"radiation = \"state-space\"", "radiation = \"none\""}},
      {"simulation.radiation", "none", "waves"});
  bad("tp-zero", "draugen-jonswap.toml", {{"tp = 14.0 ", "tp = 0.0 "}}, {"waves.tp", "> 0"});
  bad("excitation-unknown", "draugen-regular-wave.toml",
      {{"excitation = \"trefftz\"", "excitation = \"panel\""}},
      {"waves.excitation", "\"panel\"", "\"strip\", \"trefftz\""});
  // The strip producer has the same frequency table as the Trefftz one (0.52 .. 314 s).
  bad("period-range-strip", "draugen-regular-wave.toml",
      {{"period = 10.0 ", "period = 0.3 "}, {"excitation = \"trefftz\"", "excitation = \"strip\""}},
      {"waves.period", "0.3", "outside the excitation table"});
  bad("no-sea", "draugen-regular-wave.toml",
      {{"[waves]", "[model_overrides]\n\"environment.sea_depth\" = 0.0\n\n[waves]"}},
      {"waves.kind", "no sea", "waves need water"});
  // Elevation records: the message names the data file, the row and the rule.
  const fs::path dir = cli_run::work_dir("test_waves_files");
  auto record = [&](const std::string& name, const std::string& csv,
                    const std::vector<std::string>& fragments) {
    const fs::path data = dir / (name + ".csv");
    std::ofstream(data) << csv;
    const fs::path p =
        scenario(name, "draugen-regular-wave.toml",
                 {{"kind = \"regular\"", "kind = \"elevation\"\nfile = \"" + data.string() + "\""},
                  {"duration = 800.0 ", "duration = 1.0 "}});
    const cli_run::Run r = cli_run::run("simulate", p);
    INFO(r.err);
    CHECK(r.code == 2);
    CHECK(r.err.find('\n') == r.err.size() - 1);
    for (const auto& f : fragments) CHECK(r.err.find(f) != std::string::npos);
  };
  std::string uniform = "time,elevation\n", gap = uniform, nan = uniform;
  for (int i = 0; i < 40; ++i) {
    uniform += std::to_string(0.1 * i) + "," + std::to_string(std::sin(0.3 * i)) + "\n";
    gap += std::to_string(0.1 * i + (i > 20 ? 0.05 : 0.0)) + ",0.1\n";
    nan += std::to_string(0.1 * i) + "," + (i == 17 ? "nan" : "0.2") + "\n";
  }
  record("record-nonuniform", gap, {"record-nonuniform.csv", "uniform"});
  record("record-nan", nan, {"record-nan.csv", "finite", "nan"});
  record("record-short", "time,elevation\n0,0\n0.1,0.1\n0.2,0\n", {"record-short.csv", "at least 16"});
  // A 40-sample record (3.9 s) is shorter than a 10-s run: named on simulation.duration.
  {
    const fs::path data = dir / "record-ok.csv";
    std::ofstream(data) << uniform;
    const fs::path p =
        scenario("record-too-short-for-run", "draugen-regular-wave.toml",
                 {{"kind = \"regular\"", "kind = \"elevation\"\nfile = \"" + data.string() + "\""},
                  {"duration = 800.0 ", "duration = 10.0 "}});
    check_bad_input("simulate", p, {"simulation.duration", "exceeds the elevation record"});
  }
  // H / lambda above Miche's limit: a warning, and the run goes on (exit 0).
  const fs::path steep = scenario("breaking", "draugen-regular-wave.toml",
                                  {{"height = 5.0 ", "height = 30.0 "},
                                   {"period = 10.0 ", "period = 5.0 "},
                                   {"duration = 800.0 ", "duration = 2.0 "},
                                   {"ramp = 100.0 ", "ramp = 1.0 "}});
  const cli_run::Run r = cli_run::run("simulate", steep);
  INFO(r.err);
  CHECK(r.code == 0);
  CHECK(r.err.find("warning:") != std::string::npos);
  CHECK(r.err.find("breaking limit") != std::string::npos);
  // An irregular sea: Hs against lambda(Tp) (Hs = 20 m, Tp = 8 s: H / lambda = 0.20 > 0.142); frozen
  // radiation keeps the run short.
  const fs::path steep_sea = scenario("breaking-sea", "draugen-jonswap.toml",
                                      {{"hs = 12.0 ", "hs = 20.0 "},
                                       {"tp = 14.0 ", "tp = 8.0 "},
                                       {"duration = 10800.0 ", "duration = 2.0 "},
                                       {"radiation = \"state-space\"", "radiation = \"frozen\""}});
  const cli_run::Run rs = cli_run::run("simulate", steep_sea);
  INFO(rs.err);
  CHECK(rs.code == 0);
  CHECK(rs.err.find("warning:") != std::string::npos);
  CHECK(rs.err.find("waves.hs") != std::string::npos);
  CHECK(rs.err.find("breaking limit") != std::string::npos);
}
