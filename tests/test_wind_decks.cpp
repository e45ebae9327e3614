// Issue 19: public wind-tool decks (tests/data/, README there: source, commit, licence) imported as their
// authors meant them and checked against the tools' own outputs: BModes' .out of the IEA-15 tower
// (ptrbortolotti/IEA15_BModes), ElastoDyn's summary (OpenFAST/r-test) and an OpenFAST linearisation
// (OpenFAST/openfast_toolbox) of the NREL 5-MW onshore turbine.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "eigen/EigenAnalysis.hpp"
#include "model/ModelFile.hpp"
#include "reference/AssumedModes.hpp"
#include "reference/WindToolOutputs.hpp"
#include "support/CliRun.hpp"

using namespace monotower;
namespace fs = std::filesystem;

namespace {
constexpr double kPi = 3.14159265358979323846;
const fs::path kData = fs::path(MONOTOWER_SOURCE_DIR) / "tests" / "data";

// A copy of a deck folder in the build tree (the runner writes FILE.out/.err beside its input, which would
// overwrite BModes' own .out in the source tree).
// One copy per test case: CTest runs the cases as parallel processes, and a case that copied the folder
// while another read the FILE.out it had just written beside its input made that one fail now and then.
fs::path deck_copy(const std::string& folder) {
  const std::string test = Catch::getResultCapture().getCurrentTestName();
  const fs::path to = cli_run::work_dir("test_wind_decks") /
                      ("case-" + std::to_string(std::hash<std::string>{}(test))) / folder;
  fs::create_directories(to);
  fs::copy(kData / folder, to, fs::copy_options::overwrite_existing | fs::copy_options::recursive);
  return to;
}

std::vector<double> frequencies(const fs::path& model, int count,
                                const std::vector<Override>& overrides = {}) {
  const Model m = load_model(model.string(), overrides);
  EigenAnalysis an(m, AnalysisOptions{});
  std::vector<double> f;
  for (const auto& mode : an.structural_modes(count)) f.push_back(mode.omega / (2 * kPi));
  return f;
}

// The NREL 5-MW onshore deck of the linearisation (ws00.0_ED.dat with its blade and tower files) imported in
// both directions as STEM-fa.toml and STEM-ss.toml; returns the folder.
fs::path import_nrel5mw(const std::string& stem) {
  const fs::path dir = deck_copy("nrel5mw");
  const fs::path tower = dir / "5MW_Baseline" / "NRELOffshrBsline5MW_Onshore_ElastoDyn_Tower.dat";
  const fs::path main = dir / "linearization_outputs" / "ws00.0_ED.dat";
  const auto r =
      cli_run::run("import elastodyn", tower,
                   {"--main", main.string(), "--direction", "both", "-o", (dir / (stem + ".toml")).string()});
  INFO(r.out << r.err);
  REQUIRE(r.code == 0);
  return dir;
}
}  // namespace

TEST_CASE("IEA-15 tower without RNA: BModes main file against BModes' own output, f1..f3 within 0.5 %",
          "[import][decks]") {
  const fs::path dir = deck_copy("iea15-bmodes");
  const fs::path out = dir / "rna-off.toml";
  // --gravity 0: BModes v3.00 computes towers without gravity.
  const auto r = cli_run::run("import bmodes", dir / "RNAoff" / "BModes_tower.bmi",
                              {"--gravity", "0", "--direction", "both", "-o", out.string()});
  INFO(r.out << r.err);
  REQUIRE(r.code == 0);
  const Model m = load_model((dir / "rna-off-fa.toml").string());
  CHECK(std::abs(m.tower.length - (144.386 - 15.0)) < 1e-9);  // radius - hub_rad
  CHECK(m.top_body.mass == 0.0);
  const auto modes =
      reference::bmodes_out_modes((kData / "iea15-bmodes/RNAoff/BModes_tower.out").string(), 1.0);
  for (const char* d : {"fa", "ss"}) {
    const auto bm = reference::bmodes_frequencies(modes, d[0] == 'f' ? 'f' : 's', 3);
    REQUIRE(bm.size() == 3);
    const auto f = frequencies(dir / (std::string("rna-off-") + d + ".toml"), 3);
    for (int k = 0; k < 3; ++k) {
      std::cout << "IEA-15 RNA off " << d << k + 1 << ": monotower " << f[k] << " Hz, BModes " << bm[k]
                << " Hz (" << 100 * (f[k] / bm[k] - 1) << " %)\n";
      CHECK(std::abs(f[k] / bm[k] - 1) <
            0.005);  // issue 19: 0.5 % (BModes: 61 elements, mid-point properties)
    }
  }
  // The gravity BModes leaves out: the import (default 9.80665) states its effect on f1.
  const auto g =
      cli_run::run("import bmodes", dir / "RNAoff" / "BModes_tower.bmi", {"-o", (dir / "g.toml").string()});
  REQUIRE(g.code == 0);
  CHECK(g.out.find("BModes computes without gravity") != std::string::npos);
  const double f_g = frequencies(dir / "g.toml", 1)[0], f_0 = frequencies(dir / "rna-off-fa.toml", 1)[0];
  std::cout << "IEA-15 RNA off: gravity 9.80665 moves f1 by " << 100 * (f_g / f_0 - 1) << " %\n";
  CHECK(f_g < f_0);  // compression softens
}

TEST_CASE("NREL 5-MW onshore: the rotor-nacelle assembly of the ElastoDyn deck against ElastoDyn's summary",
          "[import][decks]") {
  const fs::path dir = import_nrel5mw("5mw");
  const Model fa = load_model((dir / "5mw-fa.toml").string()),
              ss = load_model((dir / "5mw-ss.toml").string());
  CHECK(fa.environment.gravity == 9.80665);  // the deck's Gravity
  // ED.sum (r-test 5MW_Land_DLL_WTurb, the same blade, hub and nacelle): tower-top mass 349389.842 kg
  // (printed to 1 g), flexible tower length 87.600 m, tower mass 347460.232 kg.
  CHECK(std::abs(fa.top_body.mass / 349389.842 - 1) < 1e-6);
  CHECK(std::abs(fa.tower.length - 87.6) < 1e-12);
  EigenAnalysis an(fa, AnalysisOptions{});
  CHECK(std::abs(an.geometry().beam_mass() / 347460.232 - 1) < 1e-6);
  // The c.m. height above the tower top from ED.sum's blade mass and first mass moment (17536.614 kg,
  // 362132.653 kg m about the root) and the deck's geometry: nacelle 240000 kg at NacCMzn 1.75 m, hub
  // 56780 kg at the apex, z_apex = Twr2Shft + OverHang sin(ShftTilt), blade c.m. at HubRad + FM / M along
  // the coned axis, whose mean over the three blades is sin(PreCone) c1, c1_z = sin(ShftTilt).
  const double t = -5.0 * kPi / 180, cone = -2.5 * kPi / 180;
  const double apex_z = 1.96256 + (-5.0191) * std::sin(t);
  const double mb = 17536.614, rb = 1.5 + 362132.653 / 17536.614;
  const double cg =
      (240000 * 1.75 + 56780 * apex_z + 3 * mb * (apex_z + rb * std::sin(cone) * std::sin(t))) / 349389.842;
  INFO("c.m. " << fa.top_body.centre_of_gravity << " m, from ED.sum " << cg << " m");
  CHECK(std::abs(fa.top_body.centre_of_gravity / cg - 1) < 1e-6);
  CHECK(std::abs(ss.top_body.centre_of_gravity - fa.top_body.centre_of_gravity) < 1e-12);
  // The note in the file states the rotor's inertia about the shaft; ED.sum: 38677040.613 kg m^2.
  CHECK(cli_run::read_file(dir / "5mw-fa.toml").find("38677040.") != std::string::npos);
  // Fore-aft and side-side about their own axes: they differ (the rotor's spin inertia is in side-side).
  CHECK(ss.top_body.inertia > 1.2 * fa.top_body.inertia);
}

TEST_CASE("IEA-15 tower with RNA: BModes' cm_axial reading reproduces its output, the file's reading differs",
          "[import][decks]") {
  const fs::path dir = deck_copy("iea15-bmodes");
  const auto modes =
      reference::bmodes_out_modes((kData / "iea15-bmodes/RNAon/BModes_tower.out").string(), 1.0);
  for (const char* reading : {"bmodes-v3", "file"}) {
    const fs::path out = dir / (std::string("rna-on-") + reading + ".toml");
    const auto r =
        cli_run::run("import bmodes", dir / "RNAon" / "BModes_tower.bmi",
                     {"--gravity", "0", "--direction", "both", "--tip-reading", reading, "-o", out.string()});
    INFO(r.out << r.err);
    REQUIRE(r.code == 0);
    CHECK(r.err.find("folded into the fore-aft inertia") != std::string::npos);  // the c.m. offset, stated
    for (const char* d : {"fa", "ss"}) {
      const auto bm = reference::bmodes_frequencies(modes, d[0] == 'f' ? 'f' : 's', 3);
      REQUIRE(bm.size() == 3);
      const auto f = frequencies(dir / (std::string("rna-on-") + reading + "-" + d + ".toml"), 3);
      for (int k = 0; k < 3; ++k) {
        std::cout << "IEA-15 RNA on, tip reading " << reading << ", " << d << k + 1 << ": monotower " << f[k]
                  << " Hz, BModes " << bm[k] << " Hz (" << 100 * (f[k] / bm[k] - 1) << " %)\n";
        // BModes' own reading (cm_axial read into cm_loc): within 0.5 % though monotower has no axial and
        // no twist freedom (BModes couples them through M c, the c.m. offset; their effect is below the
        // 0.36 % the same comparison shows without RNA).
        if (std::string(reading) == "bmodes-v3") CHECK(std::abs(f[k] / bm[k] - 1) < 0.005);
      }
      // The file's reading puts the c.m. 4.58 m up and 7.17 m upwind: more inertia, a lower first mode.
      if (std::string(reading) == "file") CHECK(f[0] < bm[0] * 0.97);
    }
  }
}

TEST_CASE("NREL 5-MW onshore: first fore-aft and side-side frequencies against OpenFAST's linearisation",
          "[import][decks]") {
  const fs::path dir = import_nrel5mw("lin");
  // ws00.0.1.lin: OpenFAST v2.5 at 0 rpm, generator DOF off, drivetrain flexible; states 1 and 2 are the
  // 1st tower fore-aft and side-side modes (its header).
  const Eigen::MatrixXd A =
      reference::lin_state_matrix((kData / "nrel5mw/linearization_outputs/ws00.0.1.lin").string());
  REQUIRE(A.rows() == 30);
  const double of_fa = reference::lin_frequency_of_state(A, 0),
               of_ss = reference::lin_frequency_of_state(A, 1);
  const double fa = frequencies(dir / "lin-fa.toml", 1)[0], ss = frequencies(dir / "lin-ss.toml", 1)[0];
  std::cout << "NREL 5-MW FA1: monotower " << fa << " Hz, OpenFAST " << of_fa << " Hz ("
            << 100 * (fa / of_fa - 1) << " %); SS1: monotower " << ss << " Hz, OpenFAST " << of_ss << " Hz ("
            << 100 * (ss / of_ss - 1) << " %)\n";
  CHECK(std::abs(of_fa - 0.3244) < 5e-5);  // the reading of the same file
  CHECK(std::abs(of_ss - 0.3141) < 5e-5);
  // Side-side: the same physics (locked rotor; the drivetrain mode, ~0.75 Hz, lies above SS1).
  CHECK(std::abs(ss / of_ss - 1) < 0.005);
  // Fore-aft: 2.5 % below. The two causes, separated: ElastoDyn's two assumed shapes (the tower file's
  // TwFAM1Sh, TwFAM2Sh) on the same imported tower and top body, by Rayleigh-Ritz (tests/reference/
  // AssumedModes.hpp), lie above monotower's converged beam (an upper bound, as it must) by about 3.4 %;
  // OpenFAST's FA1 lies below that estimate by the blades' flap flexibility (its eigenvector holds more
  // blade flap than tower bending), which monotower's rigid rotor does not have.
  CHECK(fa < of_fa);
  CHECK(std::abs(fa / of_fa - 1) < 0.03);
  const Model m = load_model((dir / "lin-fa.toml").string());
  reference::AssumedModeTower t;
  t.length = m.tower.length, t.gravity = m.environment.gravity;
  t.top_mass = m.top_body.mass, t.top_cg = m.top_body.centre_of_gravity, t.top_inertia = m.top_body.inertia;
  for (std::size_t i = 0; i < m.tower.sections.z.size(); ++i) {
    t.fraction.push_back(m.tower.sections.z[i] / m.tower.length);
    t.mass_per_length.push_back(m.tower.sections.mass_per_length[i]);
    t.bending_stiffness.push_back(m.tower.sections.bending_stiffness[i]);
  }
  t.shapes = {{{0.7004, 2.1963, -5.6202, 6.2275, -2.504}, {-70.5319, -63.7623, 289.737, -176.513, 22.0706}}};
  const double rr = reference::assumed_mode_frequencies(t)[0];
  std::cout << "NREL 5-MW FA1 by ElastoDyn's assumed shapes on rigid blades: " << rr << " Hz ("
            << 100 * (rr / fa - 1) << " % above monotower, OpenFAST " << 100 * (of_fa / rr - 1)
            << " % from it)\n";
  CHECK(rr > fa);                           // Rayleigh-Ritz is an upper bound
  CHECK(std::abs(of_fa / rr - 1) < 0.012);  // the rest: blade flexibility, about 1 %
}

namespace {
// Exit code 2 and one line on stderr holding every fragment (the file named may be a referenced one).
void bad(const std::string& command, const fs::path& file, const std::vector<std::string>& args,
         const std::vector<std::string>& fragments) {
  const auto r = cli_run::run(command, file, args);
  INFO(command << " " << file.string() << ": stderr " << r.err);
  CHECK(r.code == 2);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  for (const auto& f : fragments) {
    INFO("expected fragment: " << f);
    CHECK(r.err.find(f) != std::string::npos);
  }
}
void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }
}  // namespace

TEST_CASE(
    "import of wind-tool decks: bad input is exit 2 with one line naming the file, the line and the rule",
    "[import][decks]") {
  const fs::path dir = deck_copy("iea15-bmodes") / "RNAon";
  const std::string main_text = cli_run::read_file(dir / "BModes_tower.bmi");
  const std::string o = (dir / "x.toml").string();
  const auto variant = [&](const std::string& name, const std::string& from, const std::string& to) {
    write(dir / name, cli_run::replaced(main_text, from, to));
    return dir / name;
  };
  bad("import bmodes", variant("neg-mass.bmi", "950057.799       tip_mass", "-950057.799       tip_mass"),
      {"-o", o}, {"neg-mass.bmi", "line 19 tip_mass", "-950057.799", ">= 0"});
  bad("import bmodes", variant("nan-radius.bmi", "144.386   radius", "nan   radius"), {"-o", o},
      {"nan-radius.bmi", "line 9 radius", "finite"});
  bad("import bmodes", variant("neg-radius.bmi", "144.386   radius", "-144.386   radius"), {"-o", o},
      {"neg-radius.bmi", "radius", "flexible length"});
  bad("import bmodes", dir / "BModes_tower.bmi", {"--length", "120", "-o", o},
      {"BModes_tower.bmi", "--length", "120", "contradicts", "129.386"});
  bad("import bmodes", variant("no-sections.bmi", "'BModes_tower_prop.dat'", "'missing_prop.dat'"), {"-o", o},
      {"no-sections.bmi", "line 31 sec_props_file", "missing_prop.dat", "cannot be read"});
  // the main file named as its own section file: a main file where a section file is expected
  bad("import bmodes", variant("self.bmi", "'BModes_tower_prop.dat'", "'self.bmi'"), {"-o", o},
      {"self.bmi", "main input file where its section-property file", "expected"});
  std::string prop = cli_run::read_file(dir / "BModes_tower_prop.dat");
  write(dir / "broken_prop.dat",
        cli_run::replaced(prop,
                          "0.000000000000000E+00     0.0000              0.0000      1.031484441173360E+04",
                          "0.000000000000000E+00     0.0000              0.0000      1.0314x4441E+04"));
  bad("import bmodes", variant("broken.bmi", "'BModes_tower_prop.dat'", "'broken_prop.dat'"), {"-o", o},
      {"broken_prop.dat", "line 6", "1.0314x4441E+04", "finite number"});
  bad("import bmodes", dir / "BModes_tower_prop.dat", {"-o", o},
      {"BModes_tower_prop.dat", "--length", "> 0"});
  bad("import bmodes", dir / "BModes_tower.bmi", {"--top-mass", "1e5", "-o", o}, {"--top-mass", "drop"});

  const fs::path five = deck_copy("nrel5mw");
  const fs::path tower = five / "5MW_Baseline" / "NRELOffshrBsline5MW_Onshore_ElastoDyn_Tower.dat";
  const fs::path main = five / "linearization_outputs" / "ws00.0_ED.dat";
  const std::string ed = cli_run::read_file(main);
  const std::string oe = (five / "x.toml").string();
  bad("import elastodyn", tower, {"--main", main.string(), "--rotor-mass", "-5", "-o", oe},
      {"--rotor-mass", "-5", ">= 0"});
  bad("import elastodyn", tower, {"--main", main.string(), "--length", "50", "-o", oe},
      {"ws00.0_ED.dat", "--length", "50", "contradicts", "87.6"});
  bad("import elastodyn", main, {"-o", oe},
      {"ws00.0_ED.dat", "main file where its tower file is expected", "TwrFile"});
  bad("import elastodyn", tower, {"--main", tower.string(), "-o", oe},
      {"Tower.dat", "tower file where the main file", "--main"});
  const auto ed_variant = [&](const std::string& name, const std::string& from, const std::string& to) {
    write(five / "linearization_outputs" / name, cli_run::replaced(ed, from, to));
    return (five / "linearization_outputs" / name).string();
  };
  bad("import elastodyn", tower,
      {"--main", ed_variant("neg-hub.dat", "      56780   HubMass", "     -56780   HubMass"), "-o", oe},
      {"neg-hub.dat", "HubMass", "-56780", ">= 0"});
  bad("import elastodyn", tower,
      {"--main",
       ed_variant("no-blade.dat", "NRELOffshrBsline5MW_Blade.dat\"    BldFile(2)",
                  "NoSuchBlade.dat\"    BldFile(2)"),
       "-o", oe},
      {"no-blade.dat", "BldFile(2)", "NoSuchBlade.dat", "cannot be read"});
  bad("import elastodyn", tower,
      {"--main",
       ed_variant("tower-as-blade.dat", "NRELOffshrBsline5MW_Blade.dat\"    BldFile(3)",
                  "NRELOffshrBsline5MW_Onshore_ElastoDyn_Tower.dat\"    BldFile(3)"),
       "-o", oe},
      {"Tower.dat", "tower file where a blade file"});
  const std::string blade = cli_run::read_file(five / "5MW_Baseline" / "NRELOffshrBsline5MW_Blade.dat");
  write(five / "5MW_Baseline" / "bad_blade.dat",
        cli_run::replaced(blade, "6.7893500E+02  1.8110000E+10  1.8113600E+10\n3.25",
                          "6.789x500E+02  1.8110000E+10  1.8113600E+10\n3.25"));
  bad("import elastodyn", tower,
      {"--main",
       ed_variant("bad-blade.dat", "NRELOffshrBsline5MW_Blade.dat\"    BldFile(1)",
                  "bad_blade.dat\"    BldFile(1)"),
       "-o", oe},
      {"bad_blade.dat", "line 17", "6.789x500E+02", "finite number"});
}

TEST_CASE("BModes tower-support block: CS_Monopile's mudline matrix becomes soil.base_stiffness",
          "[import][decks]") {
  const fs::path dir = deck_copy("bmodes-examples");
  const auto r = cli_run::run("import bmodes", dir / "CS_Monopile.bmi",
                              {"--gravity", "0", "--direction", "both", "-o", (dir / "cs.toml").string()});
  INFO(r.out << r.err);
  REQUIRE(r.code == 0);
  const Model fa = load_model((dir / "cs-fa.toml").string()), ss = load_model((dir / "cs-ss.toml").string());
  CHECK(std::abs(fa.tower.length - (87.6 + 20.0)) < 1e-9);  // radius + draft - hub_rad (BModes.f90)
  // mooring_K rows/columns surge-pitch (1, 5) and sway-roll (2, 4) at ref_msl = draft (p = 0); roll = -W'.
  REQUIRE(fa.soil.base.present);
  CHECK(fa.soil.base.stiffness.a11 == 2574800000.0);
  CHECK(fa.soil.base.stiffness.a15 == -22532500000.0);
  CHECK(fa.soil.base.stiffness.a55 == 262912300000.0);
  CHECK(ss.soil.base.stiffness.a15 == -22532500000.0);  // -K24
  CHECK(!fa.soil.heaves());                             // hub_conn 3 holds the base axially
  // The coupling matters: without K15 the first two fore-aft modes rise by about 10 % and 18 %.
  const auto with = frequencies(dir / "cs-fa.toml", 2);
  const auto without = frequencies(dir / "cs-fa.toml", 2,
                                   {{"soil.base_stiffness", "[[2574800000.0, 0.0], [0.0, 262912300000.0]]"}});
  std::cout << "CS_Monopile FA1 " << with[0] << " Hz, without K15 " << without[0] << " Hz ("
            << 100 * (without[0] / with[0] - 1) << " %); FA2 " << with[1] << ", " << without[1] << " Hz ("
            << 100 * (without[1] / with[1] - 1) << " %)\n";
  CHECK(without[0] > 1.05 * with[0]);
  // A reference point p = 10 m below the flexible base: T_pform moves the matrix up, K' = T^T K T with
  // T = [[1, -p], [0, 1]]: K11, K15 - p K11, K55 - 2 p K15 + p^2 K11.
  std::string text = cli_run::read_file(dir / "CS_Monopile.bmi");
  text = cli_run::replaced(text, "20.0       ref_msl", "30.0       ref_msl");
  std::ofstream(dir / "CS_ref30.bmi") << text;
  REQUIRE(cli_run::run("import bmodes", dir / "CS_ref30.bmi", {"-o", (dir / "cs30.toml").string()}).code ==
          0);
  const Model m30 = load_model((dir / "cs30.toml").string());
  const double p = 10, k11 = 2574800000.0, k15 = -22532500000.0, k55 = 262912300000.0;
  CHECK(std::abs(m30.soil.base.stiffness.a15 / (k15 - p * k11) - 1) < 1e-14);
  CHECK(std::abs(m30.soil.base.stiffness.a55 / (k55 - 2 * p * k15 + p * p * k11) - 1) < 1e-14);
}

TEST_CASE("ElastoDyn tuners are warned in one line each, and the imported direction reaches eigen's report",
          "[import][decks]") {
  const fs::path dir = import_nrel5mw("tuned");
  const fs::path tower = dir / "5MW_Baseline" / "NRELOffshrBsline5MW_Onshore_ElastoDyn_Tower.dat";
  std::string text = cli_run::read_file(tower);
  text = cli_run::replaced(text, "          1   FAStTunr(1)", "       1.05   FAStTunr(1)");
  const fs::path tuned = dir / "5MW_Baseline" / "tuned_tower.dat";
  std::ofstream(tuned) << text;
  const auto r = cli_run::run("import elastodyn", tuned,
                              {"--main", (dir / "linearization_outputs" / "ws00.0_ED.dat").string(), "-o",
                               (dir / "tuned.toml").string()});
  REQUIRE(r.code == 0);
  CHECK(r.err.find("warning: " + tuned.string() +
                   ": FAStTunr(1) = 1.05 tunes ElastoDyn's assumed-mode stiffness") != std::string::npos);
  const auto e = cli_run::run("eigen", dir / "tuned-ss.toml", {"--json"});
  REQUIRE(e.code == 0);
  CHECK(e.out.find("\"direction\": \"side-side\"") != std::string::npos);
  const auto t = cli_run::run("eigen", dir / "tuned-fa.toml");
  REQUIRE(t.code == 0);
  CHECK(t.out.find("\n  direction: fore-aft (tower.direction)\n") != std::string::npos);
}
