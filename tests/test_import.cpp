// `monotower import bmodes|elastodyn`: the shipped examples (models/import-examples/, written for this
// project from a steel tube, D 6 -> 4 m and wall 30 -> 20 mm linear over 80 m, rho 8500, E 2.1e11) become
// model files whose section tables hold the tube's m, EI, rho I at the stations, and whose periods equal
// those of the independent Hermite FE (tests/reference/HermiteBeam) on the same linearly interpolated
// table, with gravity and the tower-top mass of the ElastoDyn main file.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "eigen/EigenAnalysis.hpp"
#include "model/ModelFile.hpp"
#include "reference/HermiteBeam.hpp"
#include "support/CliRun.hpp"

using namespace monotower;
namespace fs = std::filesystem;

namespace {
constexpr double kPi = 3.14159265358979323846;
const fs::path kExamples = fs::path(MONOTOWER_SOURCE_DIR) / "models" / "import-examples";

// A copy of an example in the test's build directory: the runner writes FILE.out and FILE.err beside its
// input, which must not land in the source tree.
fs::path example_copy(const std::string& name) {
  const fs::path to = cli_run::work_dir("test_import") / name;
  fs::copy_file(kExamples / name, to, fs::copy_options::overwrite_existing);
  return to;
}

// The tube the examples were written from, at station fraction f.
struct Station {
  double m, ei, rot;
};
Station tube(double f) {
  const double re = (6.0 - 2.0 * f) / 2, ri = re - (0.030 - 0.010 * f);
  const double a = kPi * (re * re - ri * ri), i = kPi / 4 * (std::pow(re, 4) - std::pow(ri, 4));
  return {8500 * a, 2.1e11 * i, 8500 * i};
}

// Linear interpolation of the tube's station values (6 stations, fractions 0, 0.2, .., 1): the meaning of
// an imported table ("linear" between stations, both tools' convention).
double linear(double z, double L, double Station::*field) {
  const double f = std::min(std::max(z / L, 0.0), 1.0);
  const int k = std::min(4, static_cast<int>(f / 0.2));
  const double fa = 0.2 * k, t = (f - fa) / 0.2;
  return tube(fa).*field + t * (tube(fa + 0.2).*field - tube(fa).*field);
}

std::vector<double> fe_periods(double L, double top_mass, double top_cg, double top_inertia, double g) {
  reference::HermiteBeamProblem p;
  p.length = L;
  for (int k = 1; k < 5; ++k) p.breakpoints.push_back(0.2 * k * L);
  p.bending_stiffness = [L](double z) { return linear(z, L, &Station::ei); };
  p.mass_per_length = [L](double z) { return linear(z, L, &Station::m); };
  p.axial_load_per_length = [L, g](double z) { return g * linear(z, L, &Station::m); };
  p.top_axial_force = top_mass * g;
  p.top_mass = top_mass, p.top_cg = top_cg, p.top_inertia = top_inertia, p.gravity = g;
  p.elements = 400;
  return reference::hermite_beam_modes(p, 3).periods;
}

std::vector<double> model_periods(const Model& m) {
  EigenAnalysis an(m, AnalysisOptions{});
  std::vector<double> t;
  for (const auto& mode : an.structural_modes(3)) t.push_back(mode.period);
  return t;
}
}  // namespace

TEST_CASE("import bmodes: the section table and the periods of the example tower", "[import]") {
  const fs::path out = cli_run::work_dir("test_import") / "bmodes.toml";
  const auto r =
      cli_run::run("import bmodes", example_copy("tower-bmodes.dat"), {"--length", "80", "-o", out});
  INFO(r.err);
  REQUIRE(r.code == 0);
  const Model m = load_model(out.string());
  const auto& s = m.tower.sections;
  REQUIRE(s.z.size() == 6);
  CHECK(s.interpolation == SectionInterpolation::Linear);
  for (std::size_t i = 0; i < 6; ++i) {
    const Station t = tube(0.2 * static_cast<double>(i));
    CHECK(std::abs(s.z[i] - 16.0 * static_cast<double>(i)) < 1e-9);
    CHECK(std::abs(s.mass_per_length[i] / t.m - 1) < 1e-6);  // 7 figures in the file
    CHECK(std::abs(s.bending_stiffness[i] / t.ei - 1) < 1e-6);
    CHECK(std::abs(s.rotary_inertia[i] / t.rot - 1) < 1e-6);
  }
  CHECK(m.environment.gravity == 9.80665);  // the import's default (standard gravity, OpenFAST's)
  CHECK(m.tower.direction == "fore-aft");
  const auto got = model_periods(m), fe = fe_periods(80.0, 0, 0, 0, 9.80665);
  for (int k = 0; k < 3; ++k) {
    INFO("T" << k + 1 << " " << got[k] << " s, FE " << fe[k] << " s");
    CHECK(std::abs(got[k] / fe[k] - 1) < 2e-6);  // the file's 7 figures
  }
}

// The example rotor-nacelle assembly (main-elastodyn.dat, blade-elastodyn.dat), written out by hand in the
// tower-top frame (x downwind, z up): YawBrMass 1e4 at the top; NacMass 1.5e5 at (1.5, 0, 2.0) with
// NacYIner = NacMass 1.5^2 (no own yaw inertia); the apex at OverHang c1 + Twr2Shft z, c1 = (cos t, 0, sin t),
// t = ShftTilt = -6 deg; HubMass 4e4 there with HubIner 2e4 about c1; three blades of 100 kg/m x AdjBlMs
// 1.2 from HubRad 1.5 to TipRad 30 m in 19 ElastoDyn elements (mass at the element mid-points), precone 0:
// their c.m. is the apex and, equally spaced, their second-moment tensor about it is (3/2) J (1 - c1 c1^T)
// with J = sum m_i r_i^2 per blade, so their inertia about the apex is (3/2) J (1 + c1 c1^T).
struct ExampleRna {
  double M, cg, fa, ss_locked, ss_free;
};
ExampleRna example_rna() {
  const double t = -6.0 * kPi / 180, c1x = std::cos(t), c1z = std::sin(t);
  const double ax = -4.0 * c1x, az = 1.8 - 4.0 * c1z;
  double J = 0, mb = 0;
  for (int i = 0; i < 19; ++i) {
    const double dr = 28.5 / 19, r = 1.5 + (i + 0.5) * dr;
    J += 120.0 * dr * r * r, mb += 120.0 * dr;
  }
  const double rotor = 4e4 + 3 * mb, M = 1e4 + 1.5e5 + rotor;
  ExampleRna e;
  e.M = M;
  e.cg = (1.5e5 * 2.0 + rotor * az) / M;
  e.fa = 1.5e5 * (1.5 * 1.5 + 2.0 * 2.0) + rotor * (ax * ax + az * az) + 1.5 * J;
  e.ss_locked = 1.5e5 * 2.0 * 2.0 + rotor * az * az + 2e4 * c1x * c1x + 1.5 * J * (1 + c1x * c1x);
  e.ss_free = e.ss_locked - (2e4 + 3 * J) * c1x * c1x;  // the spin about c1 left out
  return e;
}

TEST_CASE("import elastodyn with the main file: length, adjustment factor and the rotor-nacelle assembly",
          "[import]") {
  const fs::path dir = cli_run::work_dir("test_import");
  const fs::path out = dir / "elastodyn.toml";
  const std::string main_file = (kExamples / "main-elastodyn.dat").string();
  const auto r = cli_run::run("import elastodyn", example_copy("tower-elastodyn.dat"),
                              {"--main", main_file, "-o", out, "--direction", "both"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  const Model m = load_model((dir / "elastodyn-fa.toml").string());
  const Model ss = load_model((dir / "elastodyn-ss.toml").string());
  CHECK(m.tower.direction == "fore-aft");
  CHECK(ss.tower.direction == "side-side");
  CHECK(m.environment.gravity == 9.81);            // the main file's Gravity
  CHECK(std::abs(m.tower.length - 80.0) < 1e-12);  // TowerHt 82 - TowerBsHt 2
  const ExampleRna e = example_rna();
  CHECK(std::abs(m.top_body.mass / e.M - 1) < 1e-14);
  CHECK(std::abs(m.top_body.centre_of_gravity - e.cg) < 1e-12);
  CHECK(std::abs(m.top_body.inertia / e.fa - 1) < 1e-12);
  CHECK(std::abs(ss.top_body.inertia / e.ss_locked - 1) < 1e-12);
  const auto free =
      cli_run::run("import elastodyn", example_copy("tower-elastodyn.dat"),
                   {"--main", main_file, "-o", dir / "free.toml", "--direction", "ss", "--rotor", "free"});
  REQUIRE(free.code == 0);
  CHECK(std::abs(load_model((dir / "free.toml").string()).top_body.inertia / e.ss_free - 1) < 1e-12);
  const auto& s = m.tower.sections;
  REQUIRE(s.z.size() == 6);
  CHECK(s.rotary_inertia.empty());       // ElastoDyn's tower file has none
  for (std::size_t i = 0; i < 6; ++i) {  // TMassDen was written as m / 1.05, AdjTwMa = 1.05
    CHECK(std::abs(s.mass_per_length[i] / tube(0.2 * static_cast<double>(i)).m - 1) < 1e-6);
    CHECK(std::abs(s.bending_stiffness[i] / tube(0.2 * static_cast<double>(i)).ei - 1) < 1e-6);
  }
  const auto got = model_periods(m), fe = fe_periods(80.0, e.M, e.cg, e.fa, 9.81);
  for (int k = 0; k < 3; ++k) {
    INFO("T" << k + 1 << " " << got[k] << " s, FE " << fe[k] << " s");
    CHECK(std::abs(got[k] / fe[k] - 1) < 2e-6);
  }
}

TEST_CASE("import: bad tower files are input errors naming the file and the line", "[import]") {
  const fs::path dir = cli_run::work_dir("test_import");
  std::string text = cli_run::read_file(kExamples / "tower-bmodes.dat");
  // station 0.2 moved to 0.5: the next one, 0.4 on line 8, is out of order
  text = cli_run::replaced(text, "0.2000   ", "0.5000   ");
  const fs::path bad = dir / "unsorted-bmodes.dat";
  std::ofstream(bad) << text;
  cli_run::check_bad_input("import bmodes", bad, {"line 8", "0.4", "sorted"},
                           {"--length", "80", "-o", (dir / "x.toml").string()});
  std::string ed = cli_run::read_file(kExamples / "tower-elastodyn.dat");
  ed = cli_run::replaced(ed, "NTwInpSt", "NTwInpStX");
  const fs::path bad2 = dir / "no-count-elastodyn.dat";
  std::ofstream(bad2) << ed;
  cli_run::check_bad_input("import elastodyn", bad2, {"NTwInpSt", "required"},
                           {"--length", "80", "-o", (dir / "y.toml").string()});
}

TEST_CASE("import --sections-file: the table in a CSV beside the model gives the inline import's periods",
          "[import][sections]") {
  const fs::path dir = cli_run::work_dir("test_import");
  const fs::path inline_model = dir / "inline.toml", file_model = dir / "models" / "with-file.toml",
                 table = dir / "tables" / "sections.csv";
  const fs::path input = example_copy("tower-bmodes.dat");
  REQUIRE(cli_run::run("import bmodes", input, {"--length", "80", "-o", inline_model.string()}).code == 0);
  const auto r =
      cli_run::run("import bmodes", input,
                   {"--length", "80", "-o", file_model.string(), "--sections-file", table.string()});
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(cli_run::read_file(file_model).find("file = \"../tables/sections.csv\"") != std::string::npos);
  const Model a = load_model(inline_model.string()), b = load_model(file_model.string());
  CHECK(b.tower.sections.z == a.tower.sections.z);  // 17 digits both ways: the same doubles
  CHECK(b.tower.sections.bending_stiffness == a.tower.sections.bending_stiffness);
  CHECK(model_periods(b) == model_periods(a));
}
