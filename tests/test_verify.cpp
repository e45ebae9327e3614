// Tests of the spectral check (src/spectral/Verification*, `monotower verify`).
//
// 1. The matching rules on synthetic records (closed-form sums of sinusoids, exact periods known).
// 2. End to end through the executable (MONOTOWER_BINARY): simulate writes a file, verify reads it back.
//    Reference: the direct eigenperiods in the same file. A radiation = "frozen" run integrates
//    M q'' + K q = 0 with constant matrices, so its free decay is an exact sum of the eigenmodes of
//    (K, M): the periods recovered from the record must equal /eigen/frozen_periods (the eigenvalues of
//    those matrices) to the accuracy of the integrator and the estimator, 1e-4 relative by issue 5; and the
//    coupled periods of (58), each at its own sigma^2, within 0.1 % (issue 5: the frozen added mass
//    A(omega_0) differs from A(omega_k) only through the frequency dependence of A near omega_0).
//    Settings for speed (each run a few seconds): cvode-adams, rtol = 1e-7 (the phase error it leaves
//    over 2000 s is ~1e-7 relative, far below 1e-4).
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/Constants.hpp"
#include "core/Errors.hpp"
#include "eigen/EigenAnalysis.hpp"
#include "model/ModelFile.hpp"
#include "output/Hdf5File.hpp"
#include "spectral/Verification.hpp"

namespace fs = std::filesystem;
using namespace monotower;
using namespace monotower::spectral;

namespace {

// ---------------------------------------------------------------------------------------------------
// Synthetic records
std::vector<double> times(double duration, double dt) {
  std::vector<double> t;
  for (std::size_t i = 0; i < std::size_t(std::llround(duration / dt)); ++i) t.push_back(double(i) * dt);
  return t;
}
std::vector<double> sum_of_cosines(const std::vector<double>& t, const std::vector<double>& periods,
                                   const std::vector<double>& amplitudes) {
  std::vector<double> x(t.size(), 0.0);
  for (std::size_t k = 0; k < periods.size(); ++k)
    for (std::size_t i = 0; i < t.size(); ++i)
      x[i] += amplitudes[k] * std::cos(2 * kPi * t[i] / periods[k] + 0.3);
  return x;
}
/// sum_k A_k exp(-zeta_k omega_k t) cos(omega_k sqrt(1 - zeta_k^2) t + phase), omega_k = 2 pi / T_k (undamped).
std::vector<double> damped_modes(const std::vector<double>& t, const std::vector<double>& periods,
                                 const std::vector<double>& zetas, const std::vector<double>& amplitudes,
                                 double phase) {
  std::vector<double> x(t.size(), 0.0);
  for (std::size_t k = 0; k < periods.size(); ++k) {
    const double w = 2 * kPi / periods[k], wd = w * std::sqrt(1 - zetas[k] * zetas[k]);
    for (std::size_t i = 0; i < t.size(); ++i)
      x[i] += amplitudes[k] * std::exp(-zetas[k] * w * t[i]) * std::cos(wd * t[i] + phase);
  }
  return x;
}
const ModeCheck* find_mode(const VerificationReport& r, const std::string& label) {
  for (const ModeCheck& m : r.modes)
    if (m.label == label) return &m;
  return nullptr;
}

// ---------------------------------------------------------------------------------------------------
// The executable
struct Workspace {
  fs::path dir = fs::temp_directory_path() / ("monotower_test_verify_" + std::to_string(::getpid()));
  Workspace() { fs::create_directories(dir); }
  ~Workspace() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  std::string file(const std::string& name) const { return (dir / name).string(); }
};
const Workspace& workspace() {
  static Workspace w;
  return w;
}

struct RunResult {
  int code = -1;
  std::string output;
};
RunResult run(const std::string& args) {
  const std::string log = workspace().file("log.txt");
  const std::string cmd = std::string(MONOTOWER_BINARY) + " " + args + " >" + log + " 2>&1";
  const int status = std::system(cmd.c_str());
  RunResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  std::stringstream s;
  s << in.rdbuf();
  r.output = s.str();
  return r;
}

// Overrides for the frozen runs (see the banner).
const std::string kFrozen =
    " --set simulation.radiation=frozen --set simulation.integrator=cvode-adams --set simulation.rtol=1e-7";

/// simulate SCENARIO with the frozen settings and `extra`, into FILE; requires success.
std::string simulate(const std::string& scenario, const std::string& name, const std::string& extra = "") {
  const std::string file = workspace().file(name + ".h5");
  const RunResult r = run("simulate " + scenario + kFrozen + extra + " -o " + file);
  INFO(r.output);
  REQUIRE(r.code == 0);
  return file;
}

/// One row of the report stored in /verification.
struct StoredMode {
  std::string kind;
  double direct = 0, coupled = 0, fft = 0, pencil = 0, bins = 0, passed = 0, zeta = 0;
};
StoredMode stored(const std::string& file, const std::string& label) {
  const Hdf5Reader f(file);
  const std::vector<std::string> labels = f.read_strings("/verification/label");
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (labels[i] == label)
      return {f.read_strings("/verification/kind")[i],   f.read("/verification/direct_period")[i],
              f.read("/verification/coupled_period")[i], f.read("/verification/fft_period")[i],
              f.read("/verification/pencil_period")[i],  f.read("/verification/fft_bin_offset")[i],
              f.read("/verification/passed")[i],         f.read("/verification/damping_ratio")[i]};
  FAIL("mode " << label << " is not in the report of " << file);
  return {};
}

/// The direct period labelled `label` in /eigen/frozen_periods.
double frozen_period(const std::string& file, const std::string& label) {
  const Hdf5Reader f(file);
  const std::vector<std::string> labels = f.read_strings("/eigen/frozen_labels");
  const std::vector<double> periods = f.read("/eigen/frozen_periods");
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (labels[i] == label) return periods[i];
  FAIL("no frozen period " << label);
  return 0;
}
double coupled_period(const std::string& file, int k) {
  return Hdf5Reader(file).read("/eigen/coupled_periods").at(std::size_t(k - 1));
}

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

/// The checks of the banner on mode Tc<k> of `file` (verify already run on it).
void check_mode_against_direct(const std::string& file, int k) {
  const std::string label = "Tc" + std::to_string(k);
  const StoredMode m = stored(file, label);
  const double tf = frozen_period(file, label), tc = coupled_period(file, k);
  CAPTURE(file, label, m.kind, tf, tc, m.fft, m.pencil, m.bins);
  // (verify's /verification/direct_period is a copy of /eigen/frozen_periods: comparing the two checked
  // nothing, issue 25; a mode paired with the wrong direct period fails the pencil check below instead.)
  CHECK(m.passed == 1.0);
  CHECK(rel(m.pencil, tf) <= 1e-4);  // issue 5: high-resolution within 1e-4 of the frozen periods
  CHECK(rel(m.pencil, tc) <= 1e-3);  // issue 5: within 0.1 % of the coupled periods (58)
  CHECK(m.bins <= 0.25);             // issue 5: the FFT within a quarter bin
}

}  // namespace

// Reference: closed form, x = cos(2 pi t / 4.2 + 0.3) + 0.5 cos(2 pi t / 3.9 + 0.3), 600 s at 0.05 s
// (the pair 7.7 % apart, 11 bins); the direct periods are exact. Both modes pass with the pencil on
// them to 1e-6 (its noise-free accuracy, tests/test_spectral.cpp) and the FFT within a quarter bin.
TEST_CASE("verify_record: exact direct periods pass, a missing expected mode fails", "[verify]") {
  const std::vector<double> t = times(600.0, 0.05);
  const std::vector<double> x = sum_of_cosines(t, {4.2, 3.9}, {1.0, 0.5});
  const std::vector<DirectMode> direct = {
      {"Tc1", 4.2, "mixed", 0}, {"Tc2", 3.9, "mixed", 0}, {"Tc3", 2.38, "sloshing", 0}};
  SECTION("both modes found and expected") {
    const VerificationReport r = verify_record(t, x, direct, {"Tc1", "Tc2"});
    CHECK(r.passed);
    REQUIRE(r.modes.size() == 2);
    CHECK(r.modes[0].label == "Tc1");  // by decreasing amplitude
    for (const ModeCheck& m : r.modes) {
      CAPTURE(m.label, m.fft_period, m.pencil_period, m.fft_bins, m.note);
      CHECK(m.expected);
      CHECK(std::abs(m.pencil_relative) <= 1e-6);
      CHECK(m.fft_bins <= 0.25);
      CHECK(std::abs(m.damping_ratio) <= 1e-6);
    }
    CHECK(r.bin_width == Approx(1.0 / 600.0).epsilon(1e-9));
  }
  SECTION("an expected mode absent from the spectrum fails") {
    const VerificationReport r = verify_record(t, x, direct, {"Tc1", "Tc3"});
    CHECK_FALSE(r.passed);
    CHECK(r.failures() == 1);
    const ModeCheck* m = find_mode(r, "Tc3");
    REQUIRE(m != nullptr);
    CHECK_FALSE(m->found);
    CHECK(m->expected);
  }
  SECTION("a record with nothing in it fails its expected modes, without an error") {
    const VerificationReport r = verify_record(t, std::vector<double>(t.size(), 0.0), direct, {"Tc1"});
    CHECK_FALSE(r.passed);
    REQUIRE(r.modes.size() == 1);
    CHECK_FALSE(r.modes[0].found);
  }
  SECTION("an unknown expected label is bad input") {
    CHECK_THROWS_AS(verify_record(t, x, direct, {"Tc9"}), InputError);
  }
}

// Reference: the same closed form, the direct periods moved by 1 % (a 1 % error of the eigen-analysis):
// the pencil is then 1e-2 off (above the default tolerance 0.005) and the FFT 0.24 Hz x 1e-2 / (1/600 Hz)
// = 1.4 bins off. A peak the direct analysis does not explain (a second peak nearest to one mode) fails.
TEST_CASE("verify_record: a wrong direct period or an unexplained peak fails", "[verify]") {
  const std::vector<double> t = times(600.0, 0.05);
  SECTION("direct periods 1 % off") {
    const std::vector<double> x = sum_of_cosines(t, {4.2, 3.9}, {1.0, 0.5});
    const VerificationReport r =
        verify_record(t, x, {{"Tc1", 4.2 * 1.01, "mixed", 0}, {"Tc2", 3.9 * 1.01, "mixed", 0}}, {});
    CHECK_FALSE(r.passed);
    for (const ModeCheck& m : r.modes) {
      CAPTURE(m.label, m.pencil_relative, m.fft_bins);
      CHECK_FALSE(m.passed);
      CHECK(std::abs(m.pencil_relative) == Approx(1.0 - 1.0 / 1.01).margin(1e-5));
      CHECK(m.fft_bins > 1.0);
    }
  }
  SECTION("three peaks, two direct modes") {
    const std::vector<double> x = sum_of_cosines(t, {4.2, 3.9, 1.5}, {1.0, 0.5, 0.3});
    const VerificationReport r =
        verify_record(t, x, {{"Tc1", 4.2, "mixed", 0}, {"Tc2", 3.9, "mixed", 0}}, {});
    CHECK_FALSE(r.passed);
    CHECK(r.modes.size() == 3);
    CHECK(r.failures() == 1);
  }
}

// Reference: closed form, two damped modes as in the monopile campaign's sample 0 (issue 18: its 300-s
// record, structural damping 1.87 %, failed "FFT 0.339818 bins off (allowed 0.25)" on the weak sloshing
// mode T_c1 although its pencil period was within 6.8e-7): T = 2.616708 s (zeta 0.0193, 98.1 mm) and
// T = 3.033907 s (zeta 0.0188, 1.58 mm), both released in phase (the least-squares fit of these two modes
// to that record: residual 3.6e-4 of the peak), 300 s at 0.05 s; exact direct periods. The weak, damped mode
// is pulled off its frequency by the strong one's leakage (the old quarter-bin rule rejects it); with
// the allowance derived from the record (PeakAllowance.hpp) both pass, the pencil within 1e-5 of the
// true periods (its accuracy on a noise-free record, tests/test_spectral.cpp); and direct periods 1 % off
// (a wrong eigen-analysis) still fail both modes: the pencil 1e-2 off (tolerance 0.005) and the FFT
// beyond its allowance.
TEST_CASE("verify_record: a correct damped close pair passes, the same 1 % off fails", "[verify]") {
  const std::vector<double> t = times(300.0, 0.05);
  const std::vector<double> x =
      damped_modes(t, {2.616708, 3.033907}, {0.0193, 0.0188}, {0.0981, 0.00158}, 0.0);
  SECTION("exact direct periods pass") {
    const VerificationReport r = verify_record(
        t, x, {{"Tc1", 3.033907, "sloshing", 0}, {"Tc2", 2.616708, "structural", 0}}, {"Tc1", "Tc2"});
    CHECK(r.passed);
    REQUIRE(r.modes.size() == 2);
    for (const ModeCheck& m : r.modes) {
      CAPTURE(m.label, m.fft_bins, m.fft_allowed_bins, m.pencil_relative, m.damping_ratio, m.note);
      CHECK(m.passed);
      CHECK(std::abs(m.pencil_relative) <= 1e-5);
      CHECK(m.fft_bins <= m.fft_allowed_bins);
    }
    const ModeCheck* weak = find_mode(r, "Tc1");
    REQUIRE(weak != nullptr);
    CHECK(weak->fft_bins > 0.25);  // the case of the issue: the quarter-bin rule would fail it
    CHECK(weak->damping_ratio == Approx(0.0188).epsilon(1e-3));
  }
  SECTION("direct periods 1 % off fail") {
    const VerificationReport r = verify_record(
        t, x, {{"Tc1", 3.033907 * 1.01, "sloshing", 0}, {"Tc2", 2.616708 * 1.01, "structural", 0}}, {});
    CHECK_FALSE(r.passed);
    REQUIRE(r.modes.size() == 2);
    for (const ModeCheck& m : r.modes) {
      CAPTURE(m.label, m.fft_bins, m.fft_allowed_bins, m.pencil_relative, m.note);
      CHECK_FALSE(m.passed);
      CHECK(std::abs(m.pencil_relative) == Approx(1.0 - 1.0 / 1.01).margin(1e-5));
      CHECK(m.fft_bins > m.fft_allowed_bins);
    }
  }
}

// Reference: the rule of issue 18, "a check that matched no mode, or a run in which nothing moved, is a
// failure with its reason": before, both printed "PASS (0 modes, 0 expected, 0 failed)".
TEST_CASE("verify_record: nothing moved or no mode matched is a failure with its reason", "[verify]") {
  const std::vector<double> t = times(300.0, 0.05);
  const std::vector<DirectMode> direct = {{"Tc1", 4.2, "mixed", 0}};
  SECTION("a record at rest, nothing expected") {
    const VerificationReport r = verify_record(t, std::vector<double>(t.size(), 0.0), direct, {});
    CHECK_FALSE(r.passed);
    CHECK(r.modes.empty());
    CHECK(r.note.find("nothing moved") != std::string::npos);
  }
  SECTION("a constant offset (a static deflection that never moves)") {
    const VerificationReport r = verify_record(t, std::vector<double>(t.size(), 0.37), direct, {});
    CHECK_FALSE(r.passed);
    CHECK(r.note.find("nothing moved") != std::string::npos);
  }
  SECTION("a creep without an oscillation, nothing expected") {
    std::vector<double> x(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) x[i] = 1.0 - std::exp(-t[i] / 100.0);
    const VerificationReport r = verify_record(t, x, direct, {});
    CAPTURE(r.modes.size());
    CHECK_FALSE(r.passed);
    CHECK(r.modes.empty());
    CHECK(r.note.find("no mode matched") != std::string::npos);
  }
  SECTION("an oscillating record still passes") {
    const VerificationReport r = verify_record(t, sum_of_cosines(t, {4.2}, {1.0}), direct, {});
    CHECK(r.passed);
    CHECK(r.note.empty());
  }
}

// Reference: the frozen eigenperiods of the same run (banner). Draugen, 1200 s (issue 5: >= 1200 s, to
// separate the mixed pair T_c1, T_c2, 0.018 Hz = 21 bins apart), released from a 1 MN tip force.
TEST_CASE("verify: frozen Draugen free decay recovers T_c1, T_c2", "[verify][simulate]") {
  // simulate --verify checks the scenario's expectations (Tc1, Tc2, tolerance 0.005) at the end of the run.
  const std::string file = simulate("scenarios/draugen-free-decay.toml", "draugen_frozen", " --verify");
  const RunResult v = run("verify " + file + " --tolerance 1e-4");
  INFO(v.output);
  CHECK(v.code == 0);
  check_mode_against_direct(file, 1);
  check_mode_against_direct(file, 2);
  CHECK(stored(file, "Tc1").kind == "mixed");  // section 5.2 of the paper: a mixed pair
  CHECK(stored(file, "Tc2").kind == "mixed");
  // The file keeps its time histories and gains the spectrum.
  const Hdf5Reader f(file);
  CHECK(f.read("/time").size() == 24001);
  CHECK(f.units("/spectrum/frequency") == "Hz");
  CHECK(f.units("/spectrum/amplitude") == "m");
  CHECK(f.attribute_string("/verification", "passed") == "true");
}

// Reference: as above. The sample monopile, 2000 s (issue 5: >= 2000 s), released from 0.1 m at the tip.
// With the stated r4 = 20 m: T_c1 (sloshing type, 1.5 % of the tip amplitude) and T_c2 (structural);
// with r4 = 5 m (the paper's regime, README "Results against the paper"): the mixed pair T_c1, T_c2,
// 7 % apart.
TEST_CASE("verify: frozen monopile free decay recovers T_c1, T_c2", "[verify][simulate]") {
  SECTION("stated model") {
    const std::string file = simulate("scenarios/monopile-free-decay.toml", "monopile_frozen");
    const RunResult v = run("verify " + file + " --tolerance 1e-4");  // the scenario expects Tc1, Tc2
    INFO(v.output);
    CHECK(v.code == 0);
    check_mode_against_direct(file, 1);
    check_mode_against_direct(file, 2);
    CHECK(stored(file, "Tc1").kind == "sloshing");
    CHECK(stored(file, "Tc2").kind == "structural");
  }
  SECTION("r4 = 5 m: the mixed pair") {
    const std::string file = simulate("scenarios/monopile-free-decay.toml", "monopile_r4_5",
                                      " --set model.soil.foundation_radius=5");
    const RunResult v = run("verify " + file + " --tolerance 1e-4");
    INFO(v.output);
    CHECK(v.code == 0);
    check_mode_against_direct(file, 1);
    check_mode_against_direct(file, 2);
    CHECK(stored(file, "Tc1").kind == "mixed");
    CHECK(stored(file, "Tc2").kind == "mixed");
  }
}

// Reference: as above; the paper's section 5.2: the sloshing-type coupled periods T_c3..T_c5 equal the
// natural sloshing periods T_s2..T_s4 (2.38, 1.88, 1.61 s) to the printed digits, and T_s1 (4.05 s)
// is replaced by the mixed pair T_c1, T_c2. An initial wall elevation of 0.1 m in sloshing mode k,
// read on /sloshing/wall_elevation, 300 s (the mixed pair 5 bins apart).
TEST_CASE("verify: an initial sloshing elevation of Draugen recovers T_c3..T_c5", "[verify][simulate]") {
  const std::string common =
      " --set simulation.duration=300 --set initial.kind=sloshing --set initial.value=0.1 --set "
      "initial.mode=";
  for (int k = 2; k <= 4; ++k) {
    const std::string file = simulate("scenarios/draugen-free-decay.toml", "sloshing" + std::to_string(k),
                                      common + std::to_string(k));
    const std::string label = "Tc" + std::to_string(k + 1);
    const RunResult v =
        run("verify " + file + " --channel sloshing/wall_elevation --tolerance 1e-4 --expect " + label);
    INFO(v.output);
    CHECK(v.code == 0);
    check_mode_against_direct(file, k + 1);
    CHECK(stored(file, label).kind == "sloshing");
  }
  // Sloshing mode 1 shows the mixed pair, not T_s1 = 4.0488 s (3-4 % from either).
  const std::string file = simulate("scenarios/draugen-free-decay.toml", "sloshing1", common + "1");
  const RunResult v =
      run("verify " + file + " --channel sloshing/wall_elevation --tolerance 1e-4 --expect Tc1 Tc2");
  INFO(v.output);
  CHECK(v.code == 0);
  check_mode_against_direct(file, 1);
  check_mode_against_direct(file, 2);
}

// Reference: /eigen/heave_period, T_c0 of (40), which the frozen heave equation (A33 at T_c0) must
// reproduce; 60 s sampled at 200 Hz (130 periods of 0.463 s).
TEST_CASE("verify: a heave decay recovers T_c0 on /heave/displacement", "[verify][simulate]") {
  const std::string file = simulate("scenarios/draugen-heave-decay.toml", "heave");
  const RunResult v = run("verify " + file + " --channel heave/displacement --tolerance 1e-4 --expect Tc0");
  INFO(v.output);
  CHECK(v.code == 0);
  const StoredMode m = stored(file, "Tc0");
  const double th = Hdf5Reader(file).read("/eigen/heave_period").at(0);
  CAPTURE(th, m.pencil, m.fft, m.bins);
  CHECK(m.kind == "heave");
  CHECK(rel(m.pencil, th) <= 1e-4);
  CHECK(m.bins <= 0.25);
}

// Reference: the rule of issue 5, "a run that excites nothing cannot pass"; exit codes of README.
TEST_CASE("verify: exit 1 when nothing is excited, 2 on bad input", "[verify][simulate]") {
  const std::string file = simulate("scenarios/draugen-free-decay.toml", "rest",
                                    " --set simulation.duration=100 --set initial.kind=rest");
  const RunResult v = run("verify " + file);  // the scenario expects Tc1, Tc2
  INFO(v.output);
  CHECK(v.code == 1);
  CHECK(v.output.find("FAIL") != std::string::npos);
  CHECK(v.output.find("nothing moved") != std::string::npos);  // issue 18: the reason, not only the modes
  CHECK(run("verify " + workspace().file("no-such-file.h5")).code == 2);
  const RunResult channel = run("verify " + file + " --channel tip/no_such_channel");
  INFO(channel.output);
  CHECK(channel.code == 2);
  CHECK(channel.output.find("tip/no_such_channel") != std::string::npos);
  CHECK(std::count(channel.output.begin(), channel.output.end(), '\n') == 1);  // one-line error
}

// Reference: the frequency-domain analysis of the same model. Periods: the roots T_ck of (58), issue 5:
// within 0.5 % (the time-domain system with Cummins' kernel has A(omega) and B(omega) at every frequency;
// light damping shifts the undamped period by O(zeta^2)). Damping: the modal estimate from B(omega) at
// the eigenfrequency, zeta_k = c_k / (2 omega_k m_k) with c_k = b^T B(omega_k) b and, by (58),
// m_k = x^T [M_A 0; 0 E_A] x / omega_k^2, x = (b, beta) the coupled mode; README ("Spectral check"): the
// pencil agrees within 0.10 % (T_c1) and 0.19 % (T_c2), held here to 0.25 % (issue 5 asked 10 %) for the
// modes with zeta > 1e-3. Draugen free decay as shipped (direct convolution, cvode-bdf, rtol 1e-8), the
// coupled modes above 0.5 s retained (for speed: 3 s instead of 13 s; T_c1, T_c2 move by < 1e-6).
TEST_CASE("verify: with radiation, T_c1, T_c2 within 0.5 % of (58) and damping within 0.25 % of B(omega)",
          "[verify][simulate][radiation]") {
  const std::string file = workspace().file("draugen_convolution.h5");
  const RunResult r =
      run("simulate scenarios/draugen-free-decay.toml --set simulation.mode_cutoff_period=0.5 -o " + file +
          " --verify");
  INFO(r.output);
  REQUIRE(r.code == 0);
  REQUIRE(Hdf5Reader(file).attribute_string("/", "radiation") == "convolution");

  AnalysisOptions options;
  options.external = options.internal = HydroLevel::Trefftz;  // as simulate
  const EigenAnalysis an(load_model("models/draugen.toml"), options);
  const std::vector<Mode> modes = an.coupled_modes(2);
  const Eigen::MatrixXd& ma = an.structure().stiffness;
  const Eigen::VectorXd ea = an.sloshing().stiffness_diagonal();
  int damped = 0;
  for (int k = 1; k <= 2; ++k) {
    const Mode& m = modes[std::size_t(k - 1)];
    const StoredMode s = stored(file, "Tc" + std::to_string(k));
    const double c = m.weights.dot(an.external().damping(m.omega) * m.weights);
    const double stiffness = m.weights.dot(ma * m.weights) + m.sloshing.dot(ea.asDiagonal() * m.sloshing);
    const double zeta_fd = m.omega * c / (2.0 * stiffness);
    CAPTURE(k, m.period, s.pencil, s.fft, s.zeta, zeta_fd);
    CHECK(s.direct == m.period);
    CHECK(rel(s.pencil, m.period) <= 5e-3);
    CHECK(s.bins <= 0.25);
    if (zeta_fd > 1e-3) {
      ++damped;
      CHECK(rel(s.zeta, zeta_fd) <= 2.5e-3);
    }
  }
  CHECK(damped == 2);  // both modes of the mixed pair radiate (zeta ~ 2e-3)
}

// Issue 18: `simulate --verify` ran the free-decay check on wave runs ("Tc1 ... FAIL: FFT 110.532 bins
// off") although `verify --waves` passed them. It now runs the checks that fit the run (README, "Spectral
// check"): the wave check on a wave run; both on a release in waves, the spectral one on the record less
// its steady wave response (the free response of the linear system). References: the wave check's own
// limits (0.5 %, 1 deg against the stored transfer function) and the direct periods in the file.
// Draugen, T = 10 s, 400 s, strip excitation, modes above 0.5 s (the 10-s case of tests/test_waves.cpp).
TEST_CASE("simulate --verify runs the checks that fit the run", "[verify][simulate][waves]") {
  const std::string wave =
      "simulate scenarios/draugen-regular-wave.toml --set simulation.duration=400 --set "
      "waves.excitation=strip --set simulation.mode_cutoff_period=0.5 --verify";
  SECTION("a wave run: the wave check") {
    const std::string file = workspace().file("regular_wave.h5");
    const RunResult r = run(wave + " -o " + file);
    INFO(r.output);
    CHECK(r.code == 0);
    CHECK(r.output.find("a wave run: the wave check") != std::string::npos);
    CHECK(r.output.find("verify --waves") != std::string::npos);
    CHECK(r.output.find("monotower verify") == std::string::npos);  // no spectral table
    CHECK(r.output.find("FAIL") == std::string::npos);
    // verify without a choice does the same; --spectral asks for the spectral check explicitly.
    const RunResult v = run("verify " + file);
    INFO(v.output);
    CHECK(v.code == 0);
    CHECK(v.output.find("a wave run: the wave check") != std::string::npos);
  }
  SECTION("a release in waves: both checks") {
    const std::string file = workspace().file("regular_wave_release.h5");
    const RunResult r =
        run(wave + " --set initial.kind=tip_displacement --set initial.value=0.01 -o " + file);
    INFO(r.output);
    CHECK(r.code == 0);
    CHECK(r.output.find("the spectral and the wave check") != std::string::npos);
    CHECK(r.output.find("steady wave response") != std::string::npos);
    CHECK(r.output.find("verify: spectral check PASS, wave check PASS") != std::string::npos);
    const Hdf5Reader f(file);
    CHECK(f.attribute_string("/verification", "passed") == "true");
    CHECK(f.read_strings("/verification/label").size() >= 1);  // the release shows its modes
  }
}

// End-to-end damping at the estimator's floor (issue 25, item 5). A state-space run integrates the linear
// ODE x' = A x + B u, which the file stores (/statespace/A): its poles are known exactly (eigenvalues of A,
// computed here with Eigen, not by the program). The free decay is a sum of damped modes of that system, so
// the pencil's zeta and undamped period 2 pi / |s| of T_c1, T_c2 must match the nearest poles up to what the
// estimator reaches on a clean record of this length (the floor: the integrator's rtol 1e-8 and the 0.05-s
// sampling of a 1200-s record; noise-free synthetic records reach 4e-12, test_spectral). The remaining gap
// to the frequency-domain estimate from B(omega_k) (the previous case) is that estimate's own first-order
// error (the damping matrix is not proportional and B varies across the resonance), not the estimator's.
// Measured (modes above 0.5 s): T_c1 period 4.0e-10, zeta 2.8e-7 (2.082026e-3); T_c2 5.2e-10, 1.9e-7
// (1.695715e-3). Tolerances: period 1e-8, zeta 1e-6 (the estimator 2 % and end to end 10 %).
TEST_CASE("verify: identified damping of a state-space run against the exact poles of its system",
          "[verify][simulate][radiation]") {
  const std::string file = workspace().file("draugen_statespace.h5");
  const RunResult r =
      run("simulate scenarios/draugen-free-decay.toml --set simulation.radiation=state-space"
          " --set simulation.mode_cutoff_period=0.5 -o " +
          file + " --verify");
  INFO(r.output);
  REQUIRE(r.code == 0);
  const Eigen::MatrixXd A = Hdf5Reader(file).read_matrix("/statespace/A");
  const Eigen::VectorXcd poles = Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues();
  for (int k = 1; k <= 2; ++k) {
    const StoredMode s = stored(file, "Tc" + std::to_string(k));
    std::complex<double> best = 0.0;
    for (int i = 0; i < poles.size(); ++i)
      if (poles(i).imag() > 0.0 && std::abs(2.0 * kPi / std::abs(poles(i)) - s.pencil) <
                                       std::abs(2.0 * kPi / std::abs(best) - s.pencil))
        best = poles(i);
    const double zeta = -best.real() / std::abs(best), period = 2.0 * kPi / std::abs(best);
    CAPTURE(k, s.pencil, period, s.zeta, zeta);
    CHECK(rel(s.pencil, period) < 1e-8);
    CHECK(rel(s.zeta, zeta) < 1e-6);
  }
}
