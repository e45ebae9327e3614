// Issue 18, item 1: a basis that is right on any tower. The default basis ("auto") on towers whose station
// pairs are 1 mm, 1 um or 0 apart (a step written as two stations, as the IEA-15-240-RWT tower deck does),
// on a step away from h1 and l2, and on a uniform cantilever with a tip mass, against closed forms
// (tests/reference/SteppedBeam: the frequency equation of a stepped clamped-free beam) and an independent
// Hermite FE in long double (tests/reference/HermiteBeam). The references include nothing from src/.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "model/ModelFile.hpp"
#include "reference/HermiteBeam.hpp"
#include "reference/SteppedBeam.hpp"
#include "support/StructuralPeriods.hpp"

using namespace monotower;
using test_support::structural_periods;
using test_support::worst_relative;

namespace {
constexpr double kPi = 3.14159265358979323846;

// The IEA-15 tower table (tests/data/iea15-tower/README.md): sec_loc, mass_den, flp_stff.
struct Table {
  std::vector<double> z, m, ei;
};
Table iea15_table(double length) {
  std::ifstream in(std::string(MONOTOWER_SOURCE_DIR) + "/tests/data/iea15-tower/BModes_tower_prop.dat");
  std::string line;
  for (int i = 0; i < 5; ++i) std::getline(in, line);  // title, n_secs, blank, header, units
  Table t;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    double c[13];
    for (double& v : c) s >> v;
    if (!s) continue;
    t.z.push_back(c[0] * length), t.m.push_back(c[3]), t.ei.push_back(c[6]);
  }
  return t;
}

// The same table with every station pair closer than 5 cm moved to `gap` apart about its middle (0: a
// repeated z, a step at the middle of the pair: a linear ramp of width w moves the periods by ~3e-3 w/m
// against a step at its lower end, measured on this tower, but only by O(w^2) against a step at its middle).
Table with_gap(Table t, double gap) {
  for (std::size_t i = 1; i < t.z.size(); ++i)
    if (t.z[i] - t.z[i - 1] < 0.05) {
      const double mid = 0.5 * (t.z[i] + t.z[i - 1]);
      t.z[i - 1] = mid - 0.5 * gap, t.z[i] = mid + 0.5 * gap;
    }
  return t;
}

std::string list(const std::vector<double>& v) {
  std::ostringstream s;
  s.precision(17);
  for (std::size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
  return "[" + s.str() + "]";
}

// A dry clamped tower with the table as its sections (as `import bmodes` writes it, without a basis key).
std::string tower_toml(const Table& t, double length, double gravity, const std::string& extra = "") {
  std::ostringstream s;
  s.precision(17);
  s << "name = \"iea15\"\n[environment]\ngravity = " << gravity
    << "\nsea_depth = 0.0\n[tower]\nlength = " << length << "\ncaisson_height = " << 0.02 * length
    << "\nshaft_bottom = " << 0.01 * length << "\ninner_liquid_level = " << 0.01 * length
    << "\nprofile = [[0.0, 3.0, 2.97], [" << length
    << ", 3.0, 2.97]]\n[tower.sections]\ninterpolation = \"linear\"\nz = " << list(t.z)
    << "\nmass_per_length = " << list(t.m) << "\nbending_stiffness = " << list(t.ei)
    << "\n[soil]\nrigid = true\n[top_body]\nmass = 0.0\n"
    << extra;
  return s.str();
}

std::vector<double> periods(const std::string& toml, int count) {
  return structural_periods(load_model_text(toml, "tower.toml"), count);
}

// Linear interpolation of a table column with repeated z as steps (the value above at a repeated z).
double interpolate(const Table& t, const std::vector<double>& col, double z) {
  for (std::size_t i = 1; i < t.z.size(); ++i)
    if (z < t.z[i] || i + 1 == t.z.size()) {
      const double a = t.z[i - 1], b = t.z[i];
      return b > a ? col[i - 1] + (col[i] - col[i - 1]) * (z - a) / (b - a) : col[i];
    }
  return col.back();
}

// The independent Hermite FE (long double) of the tower with exact steps, its own weight as the axial load.
std::vector<double> hermite_periods(const Table& t, double length, double gravity, int count) {
  reference::HermiteBeamProblem p;
  p.length = length;
  p.breakpoints = t.z;
  p.bending_stiffness = [&](double z) { return interpolate(t, t.ei, z); };
  p.mass_per_length = [&](double z) { return interpolate(t, t.m, z); };
  p.axial_load_per_length = [&](double z) { return gravity * interpolate(t, t.m, z); };
  p.elements = 800;
  return reference::hermite_beam_modes(p, count).periods;
}

constexpr double kLength = 129.386;  // m, BModes: radius - hub_rad
}  // namespace

TEST_CASE("IEA-15 tower: station pairs 1 mm, 1 um and 0 apart give the same periods (1e-6)", "[basis]") {
  // Reference 1: the same tower with exact steps (repeated z). Reference 2: the independent Hermite FE of
  // the stepped tower, 800 elements in long double (O(h^4): the first four periods to ~1e-9). Tolerance
  // 1e-6 (issue 18); the physical difference of a 1-mm ramp from a step is ~1e-7 (its mass and
  // stiffness over 1 mm against the tower's). Gravity 9.81 m/s^2 and 0 (BModes computes without it).
  const Table table = iea15_table(kLength);
  for (double g : {9.81, 0.0}) {
    const Table stepped = with_gap(table, 0.0);
    const auto exact = periods(tower_toml(stepped, kLength, g), 4);
    const auto fe = hermite_periods(stepped, kLength, g, 4);
    INFO("gravity " << g << ": T1 " << exact[0] << " s (f1 " << 1 / exact[0] << " Hz), FE " << fe[0]);
    CHECK(worst_relative(exact, fe) < 1e-6);
    for (double gap : {1e-3, 1e-6}) {
      const auto t = periods(tower_toml(with_gap(table, gap), kLength, g), 4);
      INFO("gap " << gap << " m: T1 " << t[0] << " s");
      for (double v : t) CHECK(std::isfinite(v));
      CHECK(worst_relative(t, exact) < 1e-6);
    }
  }
}

TEST_CASE("IEA-15 tower: 1-cm and 10-cm ramps, merged into steps at their middle, against the FE",
          "[basis]") {
  // A ramp narrower than the merge tolerance (1e-3 L = 13 cm) is one element end at its middle; the
  // properties along it are still integrated. Reference: the Hermite FE of the ramped tower (its ramps
  // are elements of their own, in long double). Tolerance 1e-5: the merge costs about
  // (w / L) (jump of E I / E I)^2 / 12 of energy per ramp (TowerGeometry.cpp), 5e-7 for w = 10 cm.
  for (double w : {0.01, 0.1}) {
    const Table ramps = with_gap(iea15_table(kLength), w);
    const auto t = periods(tower_toml(ramps, kLength, 9.81), 4);
    const auto fe = hermite_periods(ramps, kLength, 9.81, 4);
    INFO("ramps " << w << " m: T1 " << t[0] << " s, FE " << fe[0] << " s");
    CHECK(worst_relative(t, fe) < 1e-5);
  }
}

TEST_CASE("a rod with a density and modulus step at 60 m of 100 m: the default basis to 1e-6", "[basis]") {
  // Reference: the two-segment frequency equation (SteppedBeam.hpp). Before issue 18 a model file without
  // a basis got the paper's global sets: T1 -1.9e-3, silently.
  const double re = 3.0, ri = 2.9, L = 100.0;
  const double area = kPi * (re * re - ri * ri), I = kPi / 4 * (re * re * re * re - ri * ri * ri * ri);
  std::ostringstream s;
  s << "name = \"rod\"\n[environment]\ngravity = 0.0\nsea_depth = 0.0\n[tower]\nlength = 100.0\n"
       "caisson_height = 10.0\nshaft_bottom = 5.0\ninner_liquid_level = 5.0\n"
       "profile = [[0.0, 3.0, 2.9], [100.0, 3.0, 2.9]]\n"
       "[[tower.segment]]\nz_from = 0.0\nz_to = 60.0\ndensity = 7850.0\nyoungs_modulus = 2.1e11\n"
       "[[tower.segment]]\nz_from = 60.0\nz_to = 100.0\ndensity = 3000.0\nyoungs_modulus = 0.7e11\n"
       "[soil]\nrigid = true\n[top_body]\nmass = 0.0\n";
  std::vector<reference::BeamSegment> segs = {{60.0, 2.1e11 * I, 7850.0 * area, 0, 0},
                                              {L - 60.0, 0.7e11 * I, 3000.0 * area, 0, 0}};
  std::vector<double> exact;
  for (double w : reference::stepped_beam_frequencies(segs, 5, 400.0)) exact.push_back(2 * kPi / w);
  const auto t = periods(s.str(), 5);
  INFO("T1 " << t[0] << " s, exact " << exact[0] << " s");
  CHECK(worst_relative(t, exact) < 1e-6);
  // The paper's sets, asked for, are still what they were (1/n on the step).
  const auto paper = periods(s.str() + "[discretisation]\nbasis = \"paper\"\n", 5);
  CHECK(worst_relative(paper, exact) > 1e-4);
}

TEST_CASE("uniform cantilever with a tip mass: elements without element_max_length to 1e-6", "[basis]") {
  // Reference: the frequency equation of a uniform clamped-free beam with an end mass (SteppedBeam.hpp with
  // one segment). Before issue 18 one element of degree 7 gave modes 3-5 +1.7e-4, +2.6 %, +6.4 %.
  const double re = 3.0, ri = 2.9;
  const double area = kPi * (re * re - ri * ri), I = kPi / 4 * (re * re * re * re - ri * ri * ri * ri);
  const double m = 7850.0 * area, tip = 0.5 * m * 100.0;
  std::ostringstream s;
  s.precision(17);
  s << "name = \"cantilever\"\n[environment]\ngravity = 0.0\nsea_depth = 0.0\n[tower]\nlength = 100.0\n"
       "caisson_height = 10.0\nshaft_bottom = 5.0\ninner_liquid_level = 5.0\n"
       "profile = [[0.0, 3.0, 2.9], [100.0, 3.0, 2.9]]\n"
       "[[tower.segment]]\nz_from = 0.0\nz_to = 100.0\ndensity = 7850.0\nyoungs_modulus = 2.1e11\n"
       "[soil]\nrigid = true\n[top_body]\nmass = "
    << tip << "\n[discretisation]\nbasis = \"elements\"\n";
  std::vector<reference::BeamSegment> segs = {{100.0, 2.1e11 * I, m, tip, 0}};
  std::vector<double> exact;
  for (double w : reference::stepped_beam_frequencies(segs, 5, 400.0)) exact.push_back(2 * kPi / w);
  const auto t = periods(s.str(), 5);
  for (int k = 0; k < 5; ++k) INFO("T" << k + 1 << " " << t[k] << " s, exact " << exact[k] << " s");
  CHECK(worst_relative(t, exact) < 1e-6);
}
