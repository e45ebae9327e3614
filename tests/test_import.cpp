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

std::vector<double> fe_periods(double L, double top_mass, double top_cg, double top_inertia) {
  reference::HermiteBeamProblem p;
  p.length = L;
  for (int k = 1; k < 5; ++k) p.breakpoints.push_back(0.2 * k * L);
  p.bending_stiffness = [L](double z) { return linear(z, L, &Station::ei); };
  p.mass_per_length = [L](double z) { return linear(z, L, &Station::m); };
  p.axial_load_per_length = [L](double z) { return 9.81 * linear(z, L, &Station::m); };
  p.top_axial_force = top_mass * 9.81;
  p.top_mass = top_mass, p.top_cg = top_cg, p.top_inertia = top_inertia, p.gravity = 9.81;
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
  const auto got = model_periods(m), fe = fe_periods(80.0, 0, 0, 0);
  for (int k = 0; k < 3; ++k) {
    INFO("T" << k + 1 << " " << got[k] << " s, FE " << fe[k] << " s");
    CHECK(std::abs(got[k] / fe[k] - 1) < 2e-6);  // the file's 7 figures
  }
}

TEST_CASE("import elastodyn with the main file: length, adjustment factor and tower-top mass", "[import]") {
  const fs::path out = cli_run::work_dir("test_import") / "elastodyn.toml";
  const auto r = cli_run::run("import elastodyn", example_copy("tower-elastodyn.dat"),
                              {"--main", (kExamples / "main-elastodyn.dat").string(), "-o", out});
  INFO(r.err);
  REQUIRE(r.code == 0);
  const Model m = load_model(out.string());
  CHECK(std::abs(m.tower.length - 80.0) < 1e-12);  // TowerHt 82 - TowerBsHt 2
  // YawBrMass 1e4 at the yaw bearing, NacMass 1.5e5 at (1.5, 2.0), HubMass 4e4 at the hub
  // (OverHang cos(ShftTilt), Twr2Shft + OverHang sin(ShftTilt)) = (-4 cos 6 deg, 1.8 + 4 sin 6 deg).
  const double tilt = -6.0 * kPi / 180, hx = -4.0 * std::cos(tilt), hz = 1.8 - 4.0 * std::sin(tilt);
  const double M = 2.0e5, cg = (1.5e5 * 2.0 + 4e4 * hz) / M;
  const double I = 1.5e5 * (1.5 * 1.5 + 2.0 * 2.0) + 4e4 * (hx * hx + hz * hz);
  CHECK(std::abs(m.top_body.mass - M) < 1e-6);
  CHECK(std::abs(m.top_body.centre_of_gravity - cg) < 1e-12);
  CHECK(std::abs(m.top_body.inertia / I - 1) < 1e-12);
  const auto& s = m.tower.sections;
  REQUIRE(s.z.size() == 6);
  CHECK(s.rotary_inertia.empty());       // ElastoDyn's tower file has none
  for (std::size_t i = 0; i < 6; ++i) {  // TMassDen was written as m / 1.05, AdjTwMa = 1.05
    CHECK(std::abs(s.mass_per_length[i] / tube(0.2 * static_cast<double>(i)).m - 1) < 1e-6);
    CHECK(std::abs(s.bending_stiffness[i] / tube(0.2 * static_cast<double>(i)).ei - 1) < 1e-6);
  }
  const auto got = model_periods(m), fe = fe_periods(80.0, M, cg, I);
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
