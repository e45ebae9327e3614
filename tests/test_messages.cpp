// What a new user meets around the numbers (issue 24, "Messages, defaults and files"; issue 18 item 6,
// plausibility), through the real executable: errors that point the right way, defaults that are shown and
// named, one name per quantity, warnings for values outside their usual range and numerical failures that
// name the likely inputs, progress lines without '\r' in a log, output paths relative to the working
// directory, JSON null where there is no value. Each case is one of the observations; the expected
// texts are the rules README states, not output copied from the code.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "model/ModelFile.hpp"
#include "model/ModelKeys.hpp"
#include "output/Hdf5File.hpp"
#include "spectral/VerificationText.hpp"
#include "support/CliRun.hpp"

namespace {

namespace fs = std::filesystem;
using cli_run::read_file;

fs::path dir() { return cli_run::work_dir("test_messages_files"); }
std::string source(const std::string& rel) { return (fs::path(MONOTOWER_SOURCE_DIR) / rel).string(); }

/// `monotower ARGS...` run in `cwd` (a single-quoted shell line; stdout, stderr to cwd/tag.out, .err);
/// `terminal`: under a pseudo-terminal of util-linux `script`, which copies the terminal's bytes to stdout.
cli_run::Run run_in(const fs::path& cwd, const std::string& tag, const std::vector<std::string>& args,
                    bool terminal = false) {
  std::string cmd = "'" + std::string(MONOTOWER_BINARY) + "'";
  for (const auto& a : args) cmd += " '" + a + "'";
  const fs::path out = cwd / (tag + ".out"), err = cwd / (tag + ".err");
  if (terminal) cmd = "script -qec \"" + cmd + "\" /dev/null";
  const std::string line =
      "cd '" + cwd.string() + "' && " + cmd + " > '" + out.string() + "' 2> '" + err.string() + "'";
  const int status = std::system(line.c_str());
  cli_run::Run r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}
cli_run::Run run(const std::string& tag, const std::vector<std::string>& args) {
  return run_in(dir(), tag, args);
}

bool has(const std::string& text, const std::string& fragment) {
  return text.find(fragment) != std::string::npos;
}
int lines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

/// Exit 2, one line on stderr, every fragment in it.
void check_refused(const cli_run::Run& r, const std::vector<std::string>& fragments) {
  INFO("stderr: " << r.err);
  CHECK(r.code == 2);
  CHECK(lines(r.err) == 1);
  for (const auto& f : fragments) {
    INFO("expected fragment: " << f);
    CHECK(has(r.err, f));
  }
}

// Draugen with the strip levels: the eigen-analysis in a fraction of a second (no Trefftz solves).
const std::vector<std::string> kStrip = {"--external", "strip", "--internal", "strip"};
std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

TEST_CASE("messages: a model key given to simulate without the model. prefix says how to write it",
          "[messages]") {
  const auto r = run("no_prefix", {"simulate", source("scenarios/draugen-free-decay.toml"), "--set",
                                   "soil.shear_modulus=1e8"});
  check_refused(
      r, {"--set soil.shear_modulus", "1e8", "a key of the model", "--set model.soil.shear_modulus=1e8"});
  CHECK(!has(r.err, "unknown key"));
  // With the prefix and a typo: the model loader names the nearest key.
  const auto t = run("prefix_typo", {"simulate", source("scenarios/draugen-free-decay.toml"), "--set",
                                     "model.soil.shear_modulos=1e8"});
  check_refused(t, {"soil.shear_modulos", "unknown key", "did you mean soil.shear_modulus?"});
}

TEST_CASE("messages: a sweep --param typo names --param and the nearest key", "[messages]") {
  const auto r =
      run("param_typo", with({"sweep", source("models/draugen.toml"), "--param", "soil.shear_modulos",
                              "--from", "1e8", "--to", "2e8", "--count", "2"},
                             kStrip));
  check_refused(r, {"--param", "soil.shear_modulos", "did you mean soil.shear_modulus?"});
  CHECK(!has(r.err, "--set"));
  // The right name in the wrong table.
  check_refused(run("param_table", {"sweep", source("models/draugen.toml"), "--param", "tower.shear_modulus",
                                    "--from", "1e8", "--to", "2e8"}),
                {"--param", "tower.shear_modulus", "did you mean soil.shear_modulus?"});
  // A key that is not a number.
  check_refused(run("param_text", {"sweep", source("models/draugen.toml"), "--param", "discretisation.basis",
                                   "--from", "1", "--to", "2"}),
                {"--param", "discretisation.basis", "numeric key"});
}

TEST_CASE("messages: verify on an eigen file says it is not a simulate file", "[messages][verify]") {
  const fs::path eig = dir() / "eigen_for_verify.h5";
  const auto e =
      run("eigen_for_verify", with({"eigen", source("models/draugen.toml"), "-o", eig.string()}, kStrip));
  INFO(e.err);
  REQUIRE(e.code == 0);
  const std::string before = read_file(eig);
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{}, std::vector<std::string>{"--waves"}}) {
    const auto r = run("verify_eigen", with({"verify", eig.string()}, extra));
    check_refused(r, {eig.string(), "not a simulate file", "eigen file"});
    CHECK(!has(r.err, "--channel"));
  }
  CHECK(read_file(eig) == before);  // a refused file is left as it was
}

TEST_CASE("messages: hydro --count 1 takes equal bounds, and the output line names the defaults it used",
          "[messages][defaults]") {
  // Run in a fresh working directory without -o: the default output/hydro.h5 lands there (README: output
  // paths are relative to the working directory) and the output line says it was the default.
  const fs::path cwd = dir() / "hydro_cwd";
  fs::remove_all(cwd);
  fs::create_directories(cwd);
  const auto r = run_in(
      cwd, "hydro",
      {"hydro", source("models/draugen.toml"), "--omega-from", "1", "--omega-to", "1", "--count", "1"});
  INFO(r.out << r.err);
  REQUIRE(r.code == 0);
  CHECK(has(r.out, "default -o output/hydro.h5"));
  REQUIRE(fs::exists(cwd / "output/hydro.h5"));
  const monotower::Hdf5Reader f((cwd / "output/hydro.h5").string());
  CHECK(f.read("/omega") == std::vector<double>{1.0});
  // --count 1 is the frequency --omega-from; bounds in the wrong order are refused, naming the rule.
  check_refused(run_in(cwd, "hydro_reversed",
                       {"hydro", source("models/draugen.toml"), "--omega-from", "2", "--omega-to", "1",
                        "--count", "1"}),
                {"--omega-from/--omega-to", "--count 1"});
}

TEST_CASE("messages: --help shows every default, and the manual shows those options as optional",
          "[messages][defaults]") {
  struct Case {
    std::string command;
    std::vector<std::string> defaults;  // each as CLI11 prints a captured default: "=VALUE"
  };
  const std::vector<Case> cases = {
      {"rao", {"=0.2", "=3", "=200", "=output/rao.h5", "=trefftz"}},
      {"hydro", {"=0.1", "=6", "=60", "=output/hydro.h5"}},
      {"sweep", {"=10", "=output/sweep.csv", "=4"}},
  };
  // The synopses of the commands are in the manual's reference (docs/reference/outputs.md).
  const std::string readme = read_file(source("docs/reference/outputs.md"));
  for (const auto& c : cases) {
    const auto r = run("help_" + c.command, {c.command, "--help"});
    INFO(c.command << " --help:\n" << r.out);
    CHECK(r.code == 0);
    for (const auto& d : c.defaults) {
      INFO("expected default " << d);
      CHECK(has(r.out, d));
    }
    // The command's synopsis shows --count and -o in brackets (optional).
    const auto row = readme.find("`monotower " + c.command + " MODEL");
    REQUIRE(row != std::string::npos);
    const std::string line = readme.substr(row, readme.find('\n', row) - row);
    INFO(line.substr(0, 200));
    CHECK(has(line, "[--count N]"));
    CHECK(has(line, "[-o FILE"));
  }
  CHECK(has(run("help_simulate", {"simulate", "--help"}).out, "wave"));
  CHECK(has(readme, "eigen MODEL"));
  CHECK(has(readme, "[--modes N]"));
}

TEST_CASE(
    "plausibility: a value outside its usual range warns before the run, naming key, value, unit, range",
    "[messages][plausibility]") {
  const auto r =
      run("water_density",
          with({"eigen", source("models/draugen.toml"), "--json", "--set", "environment.water_density=1.025"},
               kStrip));
  INFO(r.err);
  CHECK(r.code == 0);
  REQUIRE(lines(r.err) >= 1);
  const std::string first = r.err.substr(0, r.err.find('\n'));
  for (const char* f : {"warning:", "draugen.toml (--set)", "environment.water_density = 1.025 kg/m^3", "990",
                        "1050 kg/m^3", "outside the usual range"}) {
    INFO("expected fragment: " << f);
    CHECK(has(first, f));
  }
}

TEST_CASE("plausibility: the usual unit slips warn and the shipped models do not",
          "[messages][plausibility]") {
  // Every model the project ships (and the import examples) lies in the usual ranges: no false alarm.
  for (const auto& folder : {"models", "models/import-examples"})
    for (const auto& e : fs::directory_iterator(source(folder))) {
      if (e.path().extension() != ".toml") continue;
      const monotower::Model m = monotower::load_model(e.path().string());
      INFO(e.path() << ": " << (m.warnings.empty() ? "" : m.warnings.front()));
      CHECK(m.implausible.empty());
      CHECK(m.warnings.empty());
    }
  // A value in another unit than SI: MPa, GPa, g/cm^3, mm, t/m^3.
  struct Slip {
    std::string key, value, unit;
  };
  for (const Slip& s :
       {Slip{"soil.shear_modulus", "500", "N/m^2"}, Slip{"tower.segment[1].youngs_modulus", "32.5", "N/m^2"},
        Slip{"tower.segment[1].density", "2.45", "kg/m^3"}, Slip{"soil.foundation_radius", "52100", "m"},
        Slip{"tower.liquid_density", "1.025", "kg/m^3"}, Slip{"top_body.radius_of_gyration", "28000", "m"}}) {
    const std::vector<monotower::Override> o = {{s.key, s.value}};
    std::vector<std::string> warnings;
    const monotower::Model m = monotower::load_model(source("models/draugen.toml"), o, &warnings);
    INFO(s.key << " = " << s.value);
    REQUIRE(m.implausible.size() >= 1);
    CHECK(has(m.implausible.front(), s.key + " = " + s.value + " " + s.unit));
    REQUIRE(!warnings.empty());
    CHECK(has(warnings.front(), "(--set)"));
  }
}

TEST_CASE("plausibility: a numerical failure names the inputs most likely responsible",
          "[messages][plausibility]") {
  // Issue 18: --set soil.shear_modulus=500 (meant as MPa) ended in exit 3 naming no key or value.
  const auto r =
      run("soft_soil", {"eigen", source("models/draugen.toml"), "--set", "soil.shear_modulus=500"});
  INFO(r.err);
  if (r.code == 3) {
    const std::string last = r.err.substr(r.err.rfind("numerical failure"));
    CHECK(has(last, "most likely responsible: soil.shear_modulus = 500 N/m^2"));
  } else {
    // The eigen-analysis may converge on such a soil: then the warning alone names it, before the run.
    CHECK(r.code == 0);
    CHECK(has(r.err, "soil.shear_modulus = 500 N/m^2"));
  }
  // Farthest from its range first: G = 500 Pa is 2000 times below 1e6 Pa, rho = 2.45 kg/m^3 200 times below
  // 500 kg/m^3.
  const monotower::Model two = monotower::load_model(
      source("models/draugen.toml"), {{"tower.segment[1].density", "2.45"}, {"soil.shear_modulus", "500"}});
  REQUIRE(two.implausible.size() == 2);
  CHECK(has(two.implausible[0], "soil.shear_modulus"));
  CHECK(has(monotower::suspect_inputs(two), "most likely responsible: soil.shear_modulus = 500 N/m^2"));
  // Nothing implausible: the keys changed from the model file are named instead.
  const monotower::Model m =
      monotower::load_model(source("models/draugen.toml"), {{"soil.shear_modulus", "3e8"}});
  const std::string s = monotower::suspect_inputs(m);
  CHECK(has(s, "no input lies outside its usual range"));
  CHECK(has(s, "soil.shear_modulus = 3e8"));
  CHECK(monotower::suspect_inputs(monotower::load_model(source("models/draugen.toml"))).empty());
}

TEST_CASE("progress: no carriage return unless stderr is a terminal", "[messages]") {
  const std::vector<std::string> sweep =
      with({"sweep", source("models/draugen.toml"), "--param", "soil.shear_modulus", "--from", "3e8", "--to",
            "5e8", "--count", "3", "-o", (dir() / "progress.csv").string()},
           kStrip);
  const auto file = run("progress_file", sweep);
  INFO(file.err);
  REQUIRE(file.code == 0);
  CHECK(!has(file.err, "\r"));
  CHECK(has(file.err, "sweep draugen: 3/3"));
  // Under a pseudo-terminal (util-linux `script`), the line is rewritten in place.
  if (std::system("command -v script > /dev/null 2>&1") == 0) {
    const auto tty = run_in(dir(), "progress_tty", sweep, true);
    INFO(tty.out);
    CHECK(tty.code == 0);
    CHECK(has(tty.out, "\rsweep draugen: 3/3"));  // script copies the terminal's bytes to its stdout
  } else {
    WARN("no `script` command: the terminal case is not checked");
  }
}

TEST_CASE("output paths: [output] file is relative to the working directory, model to the scenario",
          "[messages][paths]") {
  const fs::path scenario_dir = dir() / "paths_scenarios", cwd = dir() / "paths_cwd";
  fs::remove_all(scenario_dir);
  fs::remove_all(cwd);
  fs::create_directories(scenario_dir / "models");
  fs::create_directories(cwd);
  fs::copy_file(source("models/draugen.toml"), scenario_dir / "models/draugen.toml");
  std::ofstream(scenario_dir / "run.toml")
      << "name = \"paths\"\nmodel = \"models/draugen.toml\"\n"
         "[initial]\nkind = \"tip_force\"\nvalue = 1.0e6\n"
         "[simulation]\nduration = 1.0\nsample_interval = 0.05\nradiation = \"none\"\nmode_cutoff_period = 0.5\n"
         "[output]\nfile = \"results/run.h5\"\n";
  const auto r = run_in(cwd, "paths", {"simulate", (scenario_dir / "run.toml").string()});
  INFO(r.out << r.err);
  REQUIRE(r.code == 0);
  CHECK(fs::exists(cwd / "results/run.h5"));
  CHECK(!fs::exists(scenario_dir / "results/run.h5"));
  CHECK(has(r.out, "-> results/run.h5"));
  CHECK(!has(r.err, "\r"));  // stderr is a file here
}

TEST_CASE("rao: the CSV columns carry the sea-state channel names", "[messages][vocabulary]") {
  const fs::path csv = dir() / "rao_names.csv";
  const auto r = run("rao_names", {"rao", source("models/draugen.toml"), "--omega-from", "0.5", "--omega-to",
                                   "0.6", "--count", "2", "--height", "100", "--sea-state",
                                   "jonswap:hs=2,tp=8", "-o", csv.string()});
  INFO(r.err);
  REQUIRE(r.code == 0);
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  std::ifstream sea(dir() / "rao_names.sea-state.csv");
  std::string line;
  std::getline(sea, line);  // the comment
  CHECK(has(line, "double amplitude"));
  std::getline(sea, line);  // the column names
  CHECK(has(line, "significant_amplitude"));
  int channels = 0;
  while (std::getline(sea, line)) {
    const std::string name = line.substr(0, line.find(','));
    INFO("sea-state channel " << name << "; rao header " << header);
    CHECK(has(header, "," + name + "_re_"));
    CHECK(has(header, "," + name + "_im_"));
    CHECK(has(header, ",S_" + name));
    ++channels;
  }
  CHECK(channels >= 9);  // tip, acceleration, wall, heave, base shear, overturning, and the 100-m loads
  CHECK(has(header, "overturning_moment_re_Nm"));
  CHECK(has(header, "bending_moment_z100_re_Nm"));
  CHECK(!has(header, ",moment_re_Nm"));
}

TEST_CASE("eigen: a sloshing mode is described by its wall elevation", "[messages]") {
  const auto r = run("sloshing_described", with({"eigen", source("models/draugen.toml")}, kStrip));
  INFO(r.out << r.err);
  REQUIRE(r.code == 0);
  std::istringstream table(r.out);
  int sloshing = 0;
  for (std::string line; std::getline(table, line);) {
    if (!has(line, " sloshing ") || !has(line, "%")) continue;  // a row of the coupled table
    ++sloshing;
    CHECK(has(line, "wall elevation +1 m: tip "));
    CHECK(!has(line, "tip +1.000 m"));
    // A mode with >= 90 % of its kinetic energy in the liquid: the structure moves far less than the
    // free surface (per metre of wall elevation, the tip moves less than 0.1 m).
    const double tip = std::stod(line.substr(line.find("tip ") + 4));
    CHECK(std::abs(tip) < 0.1);
  }
  CHECK(sloshing >= 1);
}

TEST_CASE("verify --json: null where there is no value", "[messages][vocabulary]") {
  monotower::spectral::VerificationReport r;
  monotower::spectral::ModeCheck m;
  m.label = "Tc0";
  m.direct_period = 5.0;  // no coupled period, no FFT peak, no pencil estimate
  r.modes.push_back(m);
  const std::string json = monotower::spectral::verification_json("f.h5", r);
  INFO(json);
  for (const char* k : {"coupled_period", "fft_period", "pencil_period", "pencil_coupled_relative_difference",
                        "log_decrement_damping"})
    CHECK(has(json, "\"" + std::string(k) + "\": null"));
  CHECK(has(json, "\"direct_period\": 5"));
}
