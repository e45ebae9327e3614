// Scenario files through the real executable (issue 4, "Tests"): each bad scenario gives exit code 2 and
// a one-line message on stderr naming the file, the key, the value and what is allowed (README, exit codes
// 0/1/2/3). Each file is a short valid scenario with one change; the valid one itself runs (exit 0), so a
// broken base cannot make every case "pass". Issue 9 (item 8) adds sizes that would exhaust memory or
// time (each refused before any work: no output file appears, and the refusal takes well under the
// work it prevents), [verify] labels and channels checked before the run, bad command lines, and bad
// `verify` inputs (a rejected file is left byte for byte as it was).
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "output/Hdf5File.hpp"
#include "scenario/ScenarioLimits.hpp"
#include "support/CliRun.hpp"

namespace {

namespace fs = std::filesystem;
using cli_run::replaced;

// A 2-s Draugen run without sea-water dynamics: quick, and every key the cases change is present once.
std::string base_scenario() {
  const std::string model = (fs::path(MONOTOWER_SOURCE_DIR) / "models" / "draugen.toml").string();
  return "name = \"bad-scenario-base\"\n"
         "model = \"" +
         model +
         "\"\n"
         "[initial]\nkind = \"tip_force\"\nvalue = 1.0e6\n"
         "[[load]]\nkind = \"half_sine\"\nz = 200.0\ndirection = \"horizontal\"\nstart = 0.1\n"
         "duration = 0.5\npeak = 1.0e5\n"
         "[simulation]\nduration = 2.0\nsample_interval = 0.05\nintegrator = \"cvode-bdf\"\n"
         "rtol = 1e-6\natol = 1e-9\nradiation = \"none\"\nmode_cutoff_period = 0.5\n";
}

fs::path write_scenario(const std::string& name, const std::string& text) {
  const fs::path dir = cli_run::work_dir("test_bad_scenarios_files");
  const fs::path p = dir / (name + ".toml");
  std::ofstream(p) << text << "[output]\nfile = \"" << (dir / (name + ".h5")).string() << "\"\n";
  return p;
}

void check_bad(const std::string& name, const std::string& text, const std::vector<std::string>& fragments,
               const std::vector<std::string>& args = {}) {
  cli_run::check_bad_input("simulate", write_scenario(name, text), fragments, args);
}

/// A refusal that must come before the heavy work: exit 2 within `seconds`, and no output file (nor any
/// temporary) beside the scenario.
void check_refused_early(const std::string& name, const std::string& text,
                         const std::vector<std::string>& fragments, double seconds = 10.0) {
  const fs::path dir = cli_run::work_dir("test_bad_scenarios_files");
  const auto t0 = std::chrono::steady_clock::now();
  check_bad(name, text, fragments);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(wall < seconds);
  for (const auto& e : fs::directory_iterator(dir)) {
    INFO("left behind: " << e.path());
    CHECK(e.path().filename().string().rfind(name + ".h5", 0) != 0);
  }
}

/// Exit 2 and one line on stderr holding every fragment, for a command line (no file to name).
void check_bad_command(const std::vector<std::string>& args, const std::vector<std::string>& fragments) {
  const fs::path dir = cli_run::work_dir("test_bad_scenarios_files");
  std::string cmd = "'" + std::string(MONOTOWER_BINARY) + "'";
  for (const auto& a : args) cmd += " '" + a + "'";
  const fs::path err = dir / "command.err";
  const int status = std::system((cmd + " > /dev/null 2> '" + err.string() + "'").c_str());
  const std::string e = cli_run::read_file(err);
  INFO("command: " << cmd << "\nstderr: " << e);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 2);
  REQUIRE(!e.empty());
  CHECK(e.find('\n') == e.size() - 1);
  for (const auto& f : fragments) {
    INFO("expected fragment: " << f);
    CHECK(e.find(f) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("the base scenario of the bad-input cases runs", "[scenario][input]") {
  const cli_run::Run r = cli_run::run("simulate", write_scenario("base", base_scenario()));
  INFO("stderr: " << r.err);
  CHECK(r.code == 0);
}

TEST_CASE("bad scenarios give exit code 2 and a one-line message", "[scenario][input]") {
  const std::string base = base_scenario();
  const std::string model = (fs::path(MONOTOWER_SOURCE_DIR) / "models" / "draugen.toml").string();
  SECTION("unknown model path") {
    check_bad("unknown_model", replaced(base, model, "/nonexistent/draugen-typo.toml"),
              {"model", "draugen-typo.toml", "no model file"});
  }
  SECTION("negative duration") {
    check_bad("negative_duration", replaced(base, "duration = 2.0", "duration = -5.0"),
              {"simulation.duration", "-5"});
  }
  SECTION("sample interval above duration") {
    check_bad("sample_interval", replaced(base, "sample_interval = 0.05", "sample_interval = 10.0"),
              {"simulation.sample_interval", "10", "simulation.duration"});
  }
  SECTION("unknown integrator") {
    check_bad("unknown_integrator", replaced(base, "\"cvode-bdf\"", "\"rk4\""),
              {"simulation.integrator", "rk4", "cvode-bdf", "cvode-adams", "ida"});
  }
  SECTION("the exact propagator with a convolution (issue 10)") {
    // (waves with the exact propagator are accepted since issue 11: tests/test_waves.cpp runs one)
    check_refused_early("exact_convolution",
                        replaced(replaced(base, "\"cvode-bdf\"", "\"exact\""), "\"none\"", "\"convolution\""),
                        {"simulation.integrator", "exact", "convolution"});
  }
  SECTION("a load above the tower top") {
    check_bad("load_above_top", replaced(base, "z = 200.0", "z = 400.0"), {"load[0].z", "400", "length"});
  }
  SECTION("unknown radiation model") {
    check_bad("unknown_radiation", replaced(base, "\"none\"", "\"cummins\""),
              {"simulation.radiation", "cummins", "convolution", "state-space", "frozen"});
  }
  SECTION("a load with both peak and impulse") {
    check_bad("peak_and_impulse", replaced(base, "peak = 1.0e5\n", "peak = 1.0e5\nimpulse = 2.0e4\n"),
              {"load[0].peak", "exactly one of peak"});
  }
  SECTION("an unknown key (a typo)") {
    check_bad("unknown_key", replaced(base, "rtol = 1e-6", "rtoll = 1e-6"),
              {"simulation.rtoll", "unknown key"});
  }
  SECTION("a sloshing mode beyond the model's sloshing modes") {
    check_bad(
        "sloshing_mode",
        replaced(base, "kind = \"tip_force\"\nvalue = 1.0e6", "kind = \"sloshing\"\nmode = 40\nvalue = 1.0"),
        {"initial.mode", "40", "sloshing_modes"});
  }
  SECTION("an unknown foundation damping model") {
    check_bad("unknown_soil_model", base + "[damping]\nsoil_dashpots = true\nsoil_model = \"gazetas\"\n",
              {"damping.soil_model", "gazetas", "matched", "richart", "veletsos-verbic"});
  }
  SECTION("a foundation damping model without soil dashpots") {
    check_bad("soil_model_without_dashpots", base + "[damping]\nsoil_model = \"richart\"\n",
              {"damping.soil_model", "richart", "damping.soil_dashpots = true"});
  }
  SECTION("frequency-dependent foundation with the convolution radiation") {
    check_bad("soil_model_convolution",
              replaced(base, "radiation = \"none\"", "radiation = \"convolution\"") +
                  "[damping]\nsoil_dashpots = true\nsoil_model = \"veletsos-verbic\"\n",
              {"damping.soil_model", "veletsos-verbic", "state-space"});
  }
  SECTION("a bad --set on the command line") {
    check_bad("bad_set", base, {"simulation.duration", "-1"}, {"--set", "simulation.duration=-1"});
  }
  SECTION("a bad model override through --set model.") {
    // The message names the model file, where the key lives, not the scenario.
    const cli_run::Run r = cli_run::run("simulate", write_scenario("bad_model_set", base),
                                        {"--set", "model.soil.shear_modulus=-2"});
    INFO("stderr: " << r.err);
    CHECK(r.code == 2);
    CHECK(r.err.find('\n') == r.err.size() - 1);
    for (const char* f : {"draugen.toml", "soil.shear_modulus", "-2"})
      CHECK(r.err.find(f) != std::string::npos);
  }
}

TEST_CASE("sizes that would exhaust memory or time are refused before any work", "[scenario][input]") {
  const std::string base = base_scenario();
  const std::string with_radiation = replaced(base, "radiation = \"none\"", "radiation = \"convolution\"");
  SECTION("1e12 samples (std::bad_alloc before issue 9)") {
    check_refused_early("samples", replaced(base, "sample_interval = 0.05", "sample_interval = 2e-12"),
                        {"simulation.sample_interval", "2e-12", "samples", "2000000"});
  }
  SECTION("a duration beyond the limit") {
    check_refused_early("duration", replaced(base, "duration = 2.0", "duration = 1e9"),
                        {"simulation.duration", "1000000000", "100000"});
  }
  SECTION("max_step 1e-12 s (a hang before issue 9)") {
    check_refused_early("max_step",
                        replaced(base, "mode_cutoff_period", "max_step = 1e-12\nmode_cutoff_period"),
                        {"simulation.max_step", "1e-12", "steps", "20000000"});
  }
  SECTION("a load pulse so short that a quarter of it forces 1e12 steps") {
    check_refused_early("short_pulse", replaced(base, "duration = 0.5", "duration = 1e-12"),
                        {"load[0].duration", "1e-12", "steps"});
  }
  SECTION("a kernel duration giving millions of B(omega) solves (a hang before issue 9)") {
    check_refused_early(
        "kernel_duration",
        replaced(with_radiation, "mode_cutoff_period", "kernel_duration = 1e6\nmode_cutoff_period"),
        {"simulation.kernel_duration", "1000000", "B(omega)", "10000"});
  }
  SECTION("an omega_max giving millions of B(omega) solves") {
    check_refused_early(
        "kernel_omega_max",
        replaced(with_radiation, "mode_cutoff_period", "kernel_omega_max = 1e6\nmode_cutoff_period"),
        {"simulation.kernel_omega_max", "1000000", "B(omega)"});
  }
  SECTION("a kernel duration shorter than the kernel step (map::at before issue 9)") {
    check_refused_early(
        "kernel_tiny",
        replaced(with_radiation, "mode_cutoff_period", "kernel_duration = 1e-9\nmode_cutoff_period"),
        {"simulation.kernel_duration", "1e-09", "at least 8 kernel steps"});
  }
  SECTION("too many kernel frequencies") {
    check_refused_early(
        "kernel_frequencies",
        replaced(with_radiation, "mode_cutoff_period", "kernel_frequencies = 50000\nmode_cutoff_period"),
        {"simulation.kernel_frequencies", "50000", "10000"});
  }
}

TEST_CASE("values that leave double precision or the output folder are refused", "[scenario][input]") {
  const std::string base = base_scenario();
  SECTION("an initial tip force of 1e308 N (a hang before issue 9)") {
    check_refused_early("huge_value", replaced(base, "value = 1.0e6", "value = 1.0e308"),
                        {"initial.value", "1e+308", "1e+100"});
  }
  SECTION("a load peak of 1e300 N") {
    check_refused_early("huge_peak", replaced(base, "peak = 1.0e5", "peak = 1.0e300"),
                        {"load[0].peak", "1e+300", "1e+100"});
  }
  SECTION("rtol 10 (accepted before issue 9)") {
    check_refused_early("rtol_large", replaced(base, "rtol = 1e-6", "rtol = 10.0"),
                        {"simulation.rtol", "10", "[1e-14, 0.1]"});
  }
  SECTION("rtol below double precision") {
    check_refused_early("rtol_small", replaced(base, "rtol = 1e-6", "rtol = 1e-300"),
                        {"simulation.rtol", "1e-300", "[1e-14, 0.1]"});
  }
  SECTION("a name that leads out of output/ (wrote output/../../x.h5 before issue 9)") {
    check_refused_early("name_path", replaced(base, "name = \"bad-scenario-base\"", "name = \"../../x\""),
                        {"name", "../../x", "plain file name"});
  }
}

// Issue 18: a release without its size ran with 0 (nothing moved, exit 0, and verify said PASS).
TEST_CASE("a release needs initial.value and not 0", "[scenario][input]") {
  const std::string base = base_scenario();
  SECTION("tip_force without value") {
    check_refused_early("no_value", replaced(base, "value = 1.0e6\n", ""),
                        {"initial.value", "(missing)", "required", "tip_force", "N"});
  }
  SECTION("tip_force with value 0") {
    check_refused_early("zero_value", replaced(base, "value = 1.0e6", "value = 0.0"),
                        {"initial.value", "must not be 0", "rest"});
  }
  SECTION("a mode release without value") {
    check_refused_early(
        "no_mode_value",
        replaced(base, "kind = \"tip_force\"\nvalue = 1.0e6\n", "kind = \"mode\"\nmode = 2\n"),
        {"initial.value", "(missing)", "\"mode\"", "m"});
  }
  SECTION("at rest, no value is needed") {
    const fs::path p = write_scenario(
        "rest_no_value", replaced(base, "kind = \"tip_force\"\nvalue = 1.0e6\n", "kind = \"rest\"\n"));
    const cli_run::Run r = cli_run::run("simulate", p);
    INFO(r.out << r.err);
    CHECK(r.code == 0);
  }
}

TEST_CASE("[verify] labels and channels are checked before the run", "[scenario][input]") {
  const std::string base = base_scenario();
  SECTION("a label that is no mode label") {
    check_refused_early("expect_form", base + "[verify]\nexpect = [\"T1\"]\n",
                        {"verify.expect", "T1", "Tc1"});
  }
  SECTION("a mode the file will not hold (9 retained modes)") {
    check_refused_early("expect_range", base + "[verify]\nexpect = [\"Tc99\"]\n",
                        {"verify.expect", "Tc99", "Tc1..Tc"});
  }
  SECTION("an unknown channel") {
    check_refused_early("channel", base + "[verify]\nchannel = \"tip/nothing\"\n",
                        {"verify.channel", "tip/nothing", "tip/displacement"});
  }
  SECTION("a horizontal mode on the heave channel") {
    check_refused_early("heave_channel",
                        base + "[verify]\nchannel = \"heave/displacement\"\nexpect = [\"Tc1\"]\n",
                        {"verify.expect", "Tc1", "Tc0"});
  }
  SECTION("an expect that is not an array of strings") {
    check_refused_early("expect_type", base + "[verify]\nexpect = [1, 2]\n", {"verify.expect", "strings"});
  }
}

TEST_CASE("bad command lines give exit code 2 and one line", "[cli][input]") {
  const std::string scenario =
      (fs::path(MONOTOWER_SOURCE_DIR) / "scenarios" / "draugen-free-decay.toml").string();
  const std::string model = (fs::path(MONOTOWER_SOURCE_DIR) / "models" / "draugen.toml").string();
  check_bad_command({"simulate"}, {"scenario is required"});
  check_bad_command({"simulate", scenario, "--bogus"}, {"--bogus"});
  check_bad_command({"simulate", scenario, "--set", "foo"}, {"--set", "foo", "key=value"});
  check_bad_command({"simulate", scenario, "--set", "simulation.nokey=1"},
                    {"simulation.nokey", "unknown key"});
  check_bad_command({"simulate", "/nonexistent/run.toml"}, {"/nonexistent/run.toml", "cannot be read"});
  check_bad_command({"verify"}, {"file is required"});
  check_bad_command({"verify", "/nonexistent/run.h5"}, {"/nonexistent/run.h5", "does not exist"});
  check_bad_command({"verify", "/nonexistent/run.h5", "--tolerance", "-1"}, {"--tolerance", "-1"});
  check_bad_command({"verify", "/nonexistent/run.h5", "--threshold", "2"}, {"--threshold", "2"});
  check_bad_command({"eigen", model, "--external", "bem"}, {"--external", "bem", "trefftz"});
  check_bad_command({"eigen", model, "--set", "soil.shear_modulus=abc"},
                    {"draugen.toml", "soil.shear_modulus", "abc", "number"});
  check_bad_command(
      {"sweep", model, "--param", "soil.shear_modulus", "--from", "1e7", "--to", "1e9", "--count", "100000"},
      {"--count", "100000", "1000"});
  check_bad_command({"hydro", model, "--omega-from", "0.1", "--omega-to", "2", "--count", "1000000"},
                    {"--count", "1000000", "10000"});
  check_bad_command({"hydro-profile", model, "--period", "-3"}, {"--period", "-3"});
  check_bad_command({"no-such-command"}, {"no-such-command"});
}

namespace {

// A finished 2-s run of the base scenario and a copy of it to spoil.
fs::path good_run() {
  // One file per process: CTest runs each TEST_CASE as its own process, in parallel under -j, and two of
  // them re-simulating one shared verify_base.h5 made "leave it unchanged" fail now and then (the other
  // process's run replaced the file between the two reads).
  static const fs::path file = [] {
    const std::string name = "verify_base_" + std::to_string(::getpid());
    const fs::path scenario = write_scenario(name, base_scenario());
    const cli_run::Run r = cli_run::run("simulate", scenario);
    REQUIRE(r.code == 0);
    return fs::path(cli_run::work_dir("test_bad_scenarios_files") / (name + ".h5"));
  }();
  return file;
}

fs::path spoiled(const std::string& name, const std::function<void(monotower::Hdf5File&)>& spoil) {
  const fs::path p = cli_run::work_dir("test_bad_scenarios_files") / (name + ".h5");
  fs::copy_file(good_run(), p, fs::copy_options::overwrite_existing);
  monotower::Hdf5File f(p.string(), monotower::Hdf5File::Mode::Amend);
  spoil(f);
  f.commit();
  return p;
}

void check_bad_verify(const fs::path& file, const std::vector<std::string>& fragments,
                      const std::vector<std::string>& args = {}) {
  const std::string before = cli_run::read_file(file);
  cli_run::check_bad_input("verify", file, fragments, args);
  CHECK(cli_run::read_file(file) == before);  // a rejected input is never modified
}

}  // namespace

TEST_CASE("bad verify inputs give exit code 2, name the file and leave it unchanged", "[verify][input]") {
  SECTION("NaN in /time (exit 1 and a rewritten file before issue 9)") {
    check_bad_verify(spoiled("nan_time",
                             [](monotower::Hdf5File& f) {
                               std::vector<double> t(41);
                               for (std::size_t i = 0; i < t.size(); ++i) t[i] = 0.05 * double(i);
                               t[7] = std::nan("");
                               f.write("/time", t, "s");
                             }),
                     {"/time", "sample 7", "finite"});
  }
  SECTION("NaN in the channel") {
    check_bad_verify(spoiled("nan_tip",
                             [](monotower::Hdf5File& f) {
                               std::vector<double> x(41, 1e-3);
                               x[3] = std::nan("");
                               f.write("/tip/displacement", x, "m");
                             }),
                     {"/tip/displacement", "sample 3", "finite"});
  }
  SECTION("malformed /eigen/frozen_labels (stoul threw, exit 3, before issue 9)") {
    check_bad_verify(spoiled("frozen_labels",
                             [](monotower::Hdf5File& f) {
                               f.write_strings("/eigen/frozen_labels", {"Tc1", "Tcx", "Tc3", "Tc4", "Tc5",
                                                                        "Tc6", "Tc7", "Tc8", "Tc9"});
                             }),
                     {"/eigen/frozen_labels", "Tcx", "Tc1, Tc2"});
  }
  SECTION("a numeric dataset stored as text") {
    check_bad_verify(spoiled("time_as_text",
                             [](monotower::Hdf5File& f) {
                               f.write_strings("/time", {"zero", "one"});
                             }),
                     {"/time", "numeric"});
  }
  SECTION("an unknown channel") {
    check_bad_verify(good_run(), {"--channel", "tip/nothing"}, {"--channel", "tip/nothing"});
  }
  SECTION("an expected mode that is not among the direct modes (named the file only since issue 9)") {
    check_bad_verify(good_run(), {"Tc42", "not among the direct modes"}, {"--expect", "Tc42"});
  }
  SECTION("a file that is not HDF5") {
    const fs::path p = cli_run::work_dir("test_bad_scenarios_files") / "not_hdf5.h5";
    std::ofstream(p) << "just text\n";
    check_bad_verify(p, {"not a readable HDF5 file"});
  }
}

TEST_CASE("every [verify] channel the scenario checker accepts is a time history of the file", "[verify]") {
  // scenario/ScenarioLimits.cpp lists the channels; output/SimulationOutput.cpp writes them.
  monotower::Hdf5Reader f(good_run().string());
  const auto t = f.read("/time");
  for (const std::string& c : monotower::time_history_channels()) {
    INFO(c);
    REQUIRE(f.exists(std::string("/") + c));
    CHECK(f.read(std::string("/") + c).size() == t.size());
  }
}
