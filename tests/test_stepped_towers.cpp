// Issue 13: towers with steps anywhere, point masses, section tables, the "elements" basis and the Rayleigh
// option, checked against closed forms (tests/reference/SteppedBeam: the transcendental frequency equation
// of a stepped clamped-free Euler-Bernoulli beam with point masses) and an independent Hermite FE
// (tests/reference/HermiteBeam). Every reference includes nothing from src/.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/Errors.hpp"
#include "eigen/EigenAnalysis.hpp"
#include "model/ModelFile.hpp"
#include "reference/HermiteBeam.hpp"
#include "reference/SteppedBeam.hpp"
#include "support/StructuralPeriods.hpp"

using namespace monotower;

namespace {
constexpr double kPi = 3.14159265358979323846;

struct Tube {
  double z_to, re, ri, rho, E;  // one piece of a stepped tube, from the previous z_to
  double ei() const { return E * kPi / 4 * (re * re * re * re - ri * ri * ri * ri); }
  double m() const { return rho * kPi * (re * re - ri * ri); }
};

// A dry (no sea, no gravity), clamped stepped tube of length pieces.back().z_to; h1, l2 are set at
// `h1`, `l2` (they only add element ends). `extra` is appended (point masses, discretisation, ...).
std::string stepped_tube(const std::vector<Tube>& pieces, const std::string& extra, double h1 = 5.0,
                         double l2 = 10.0) {
  std::ostringstream s;
  s.precision(17);
  const double L = pieces.back().z_to;
  s << "name = \"stepped\"\n[environment]\ngravity = 0.0\nsea_depth = 0.0\n[tower]\nlength = " << L
    << "\ncaisson_height = " << l2 << "\nshaft_bottom = " << h1 << "\ninner_liquid_level = " << h1
    << "\nprofile = [\n";
  double z = 0;
  for (const auto& p : pieces) {
    s << "  [" << z << ", " << p.re << ", " << p.ri << "],\n  [" << p.z_to << ", " << p.re << ", " << p.ri
      << "],\n";
    z = p.z_to;
  }
  s << "]\n";
  z = 0;
  for (const auto& p : pieces) {
    s << "[[tower.segment]]\nz_from = " << z << "\nz_to = " << p.z_to << "\ndensity = " << p.rho
      << "\nyoungs_modulus = " << p.E << "\n";
    z = p.z_to;
  }
  s << "[soil]\nrigid = true\n" << extra;
  if (extra.find("[top_body]") == std::string::npos) s << "[top_body]\nmass = 0.0\n";  // required table
  return s.str();
}

std::vector<double> periods(const std::string& toml, int count) {
  return test_support::structural_periods(load_model_text(toml, "stepped.toml"), count);
}

std::vector<double> exact_periods(const std::vector<reference::BeamSegment>& segs, int count, double smax) {
  std::vector<double> t;
  for (double w : reference::stepped_beam_frequencies(segs, count, smax)) t.push_back(2 * kPi / w);
  return t;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

using test_support::worst_relative;

const std::vector<Tube> kTwoSegments = {{40.0, 3.0, 2.9, 7850.0, 2.1e11}, {100.0, 2.5, 2.45, 8500.0, 2.0e11}};
const char* kElements =
    "[discretisation]\nbasis = \"elements\"\nelement_degree = 9\nelement_max_length = 30.0\n";
}  // namespace

TEST_CASE("two-segment stepped cantilever: the elements basis matches its frequency equation to 1e-8",
          "[stepped]") {
  // Reference: det = 0 of the transfer-matrix frequency equation (SteppedBeam.hpp), bisected in long double.
  std::vector<reference::BeamSegment> segs;
  double z = 0;
  for (const auto& p : kTwoSegments) {
    segs.push_back({p.z_to - z, p.ei(), p.m(), 0, 0});
    z = p.z_to;
  }
  const auto exact = exact_periods(segs, 4, 200.0);
  const auto got = periods(stepped_tube(kTwoSegments, kElements), 4);
  for (int i = 0; i < 4; ++i) INFO("T" << i + 1 << " = " << got[i] << " s, exact " << exact[i] << " s");
  CHECK(worst_relative(got, exact) < 1e-8);
  // The paper's global basis converges only algebraically across the step at z = 40 (issue 13, "Why"):
  // with as many functions (n1 = 40) it is still far from 1e-8 on T1..T4.
  const auto paper = periods(
      stepped_tube(kTwoSegments, "[discretisation]\nbasis = \"paper\"\nbeam_functions = [40, 4, 3]\n"), 4);
  CHECK(worst_relative(paper, exact) > 1e-7);
}

TEST_CASE("cantilever with a point mass at mid-height and a top mass: closed form to 1e-8", "[stepped]") {
  const Tube t{100.0, 3.0, 2.9, 7850.0, 2.1e11};
  const double mass_mid = 0.5 * t.m() * 100.0, inertia_mid = mass_mid * 4.0;  // r_g = 2 m
  const double top = 0.3 * t.m() * 100.0, top_inertia = top * 9.0;            // at the top, on the axis
  std::vector<reference::BeamSegment> segs = {{50.0, t.ei(), t.m(), mass_mid, inertia_mid},
                                              {50.0, t.ei(), t.m(), top, top_inertia}};
  const auto exact = exact_periods(segs, 4, 200.0);
  std::ostringstream extra;
  extra.precision(17);
  extra << "[top_body]\nmass = " << top << "\ninertia = " << top_inertia << "\n"
        << "[[tower.point_mass]]\nz = 50.0\nmass = " << mass_mid << "\ninertia = " << inertia_mid << "\n"
        << kElements;
  const auto got = periods(stepped_tube({t}, extra.str()), 4);
  for (int i = 0; i < 4; ++i) INFO("T" << i + 1 << " = " << got[i] << " s, exact " << exact[i] << " s");
  CHECK(worst_relative(got, exact) < 1e-8);
}

TEST_CASE("12-segment stepped tower: 6 significant figures of T1..T4 with the elements basis", "[stepped]") {
  // A wind-turbine-like steel tower of 12 cans, 8 m each: thickness and radius step at every can.
  std::vector<Tube> cans;
  std::vector<reference::BeamSegment> segs;
  for (int k = 0; k < 12; ++k) {
    const double re = 3.0 - 0.1 * k, th = 0.040 - 0.002 * k;
    cans.push_back({8.0 * (k + 1), re, re - th, 7850.0, 2.1e11});
    segs.push_back({8.0, cans.back().ei(), cans.back().m(), 0, 0});
  }
  const auto exact = exact_periods(segs, 4, 400.0);
  // degree 5 on the 12 cans (and h1, l2 below the first): Q = 2 * 13 + 2 * 14 = 54 functions.
  const auto got = periods(
      stepped_tube(cans, "[discretisation]\nbasis = \"elements\"\nelement_degree = 6\n", 2.0, 4.0), 4);
  for (int i = 0; i < 4; ++i) INFO("T" << i + 1 << " = " << got[i] << " s, exact " << exact[i] << " s");
  CHECK(worst_relative(got, exact) < 5e-7);
}

TEST_CASE("a section table equal to the tube gives the tube's periods to 1e-10", "[stepped]") {
  // stepwise table at the piece starts: the same m(z), EI(z), rho I(z) as the stepped tube
  const std::vector<Tube> pieces = {{30.0, 3.0, 2.9, 7850.0, 2.1e11},
                                    {70.0, 2.8, 2.72, 7850.0, 2.1e11},
                                    {100.0, 2.5, 2.45, 8500.0, 2.0e11}};
  std::ostringstream table;
  table.precision(17);
  table
      << "[tower.sections]\ninterpolation = \"stepwise\"\nz = [0.0, 30.0, 70.0, 100.0]\nmass_per_length = [";
  for (const auto& p : pieces) table << p.m() << ", ";
  table << pieces.back().m() << "]\nbending_stiffness = [";
  for (const auto& p : pieces) table << p.ei() << ", ";
  table << pieces.back().ei() << "]\nrotary_inertia = [";
  for (const auto& p : pieces) table << p.rho * kPi / 4 * (std::pow(p.re, 4) - std::pow(p.ri, 4)) << ", ";
  table << "0.0]\n";
  for (const char* physics : {"", "[physics]\nrotary_inertia = true\n"}) {
    for (const char* disc : {"", kElements}) {
      const auto tube = periods(stepped_tube(pieces, std::string(physics) + disc), 4);
      const auto tab = periods(stepped_tube(pieces, table.str() + physics + disc), 4);
      INFO(physics << disc << " T1 " << tube[0] << " s vs " << tab[0] << " s");
      CHECK(worst_relative(tab, tube) < 1e-10);
    }
  }
}

TEST_CASE("Rayleigh beam: rotary inertia against the independent Hermite FE", "[stepped]") {
  // Short, thick tube (L/R = 10), where rotary inertia matters: the option against HermiteBeam with
  // -sigma^2 int rho I W' dW' (its own assembly), and it lengthens every period.
  const std::vector<Tube> pieces = {{15.0, 3.0, 2.0, 7850.0, 2.1e11}, {30.0, 2.5, 1.8, 7850.0, 2.1e11}};
  const std::string rayleigh = std::string("[physics]\nrotary_inertia = true\n") + kElements;
  const auto got = periods(stepped_tube(pieces, rayleigh, 2.0, 4.0), 4);
  const auto euler = periods(stepped_tube(pieces, kElements, 2.0, 4.0), 4);
  reference::HermiteBeamProblem p;
  p.length = 30.0;
  p.breakpoints = {15.0};
  const auto piece = [&](double z) -> const Tube& { return z < 15.0 ? pieces[0] : pieces[1]; };
  p.bending_stiffness = [&](double z) { return piece(z).ei(); };
  p.mass_per_length = [&](double z) { return piece(z).m(); };
  p.rotary_inertia_per_length = [&](double z) {
    const auto& t = piece(z);
    return t.rho * kPi / 4 * (std::pow(t.re, 4) - std::pow(t.ri, 4));
  };
  p.elements = 400;
  const auto fe = reference::hermite_beam_modes(p, 4);
  for (int i = 0; i < 4; ++i) {
    INFO("T" << i + 1 << ": " << got[i] << " s, FE " << fe.periods[static_cast<std::size_t>(i)] << " s");
    CHECK(std::abs(got[i] - fe.periods[static_cast<std::size_t>(i)]) < 1e-7 * got[i]);
    CHECK(got[i] > euler[i]);
  }
}

TEST_CASE("bad section tables and point masses are input errors naming the key", "[stepped][input]") {
  const std::vector<Tube> t = {{100.0, 3.0, 2.9, 7850.0, 2.1e11}};
  const auto fails = [&](const std::string& extra, const std::string& key) {
    try {
      load_model_text(stepped_tube(t, extra), "bad.toml");
    } catch (const InputError& e) {
      INFO(e.what());
      CHECK(std::string(e.what()).find(key) != std::string::npos);
      return;
    }
    FAIL("accepted: " << extra);
  };
  const std::string head = "[tower.sections]\ninterpolation = \"linear\"\n";
  fails(head +
            "z = [0.0, 60.0, 50.0, 100.0]\nmass_per_length = [1.0, 1.0, 1.0, 1.0]\n"
            "bending_stiffness = [1.0, 1.0, 1.0, 1.0]\n",
        "tower.sections.z[2]");
  fails(head + "z = [0.0, 100.0]\nmass_per_length = [1.0, -1.0]\nbending_stiffness = [1.0, 1.0]\n",
        "tower.sections.mass_per_length[1]");
  fails(head + "z = [0.0, 100.0]\nmass_per_length = [1.0, 1.0]\n", "tower.sections.bending_stiffness");
  fails(head + "z = [0.0, 120.0]\nmass_per_length = [1.0, 1.0]\nbending_stiffness = [1.0, 1.0]\n",
        "tower.sections.z[1]");
  fails(head + "z = [0.0, 50.0, 100.0]\nmass_per_length = [1.0, 1.0]\nbending_stiffness = [1.0, 1.0, 1.0]\n",
        "tower.sections.mass_per_length");
  fails("[tower.sections]\nz = [0.0, 100.0]\nmass_per_length = [1.0, 1.0]\nbending_stiffness = [1.0, 1.0]\n",
        "tower.sections.interpolation");
  fails(head +
            "z = [0.0, 100.0]\nmass_per_length = [1.0, 1.0]\nbending_stiffness = [1.0, 1.0]\n"
            "outer_diameter = [6.0, 5.0]\n",
        "tower.sections.outer_diameter[1]");
  fails("[[tower.point_mass]]\nz = 120.0\nmass = 1.0\n", "tower.point_mass[0].z");
  fails("[[tower.point_mass]]\nz = 50.0\nmass = -1.0\n", "tower.point_mass[0].mass");
}

TEST_CASE("a step of R_e below the waterline: what the Trefftz and strip constraints neglect", "[stepped]") {
  // Both constraints see the wall r = R_e(z) on both sides of a step but not its horizontal annulus: strip
  // theory is sectional (pi rho_w R_e^2 jumps), the Trefftz fit imposes no no-flux condition on the annulus
  // and drops its pressure work (r xi'(z_s) of a rotating section). The check: the same monopile with its
  // 0.3 m step at z = 30 m (d = 45 m) replaced by a taper over 0.2 m, whose sloped wall carries the annulus'
  // normal (n_z = -R_e') in the Trefftz fit. Measured: T1..T4 change by <= 3e-4 (Trefftz), 2e-5 (strip).
  const std::string base = read_text(MONOTOWER_SOURCE_DIR "/models/monopile.toml");
  const auto variant = [&](const std::string& rows) {
    std::string s = base;
    const std::string a = "  [41.0,  4.25, 4.19],\n", b = "  [51.0,  4.25, 4.19],\n";
    s.replace(s.find(a), a.size(), rows + "  [41.0,  4.0, 3.94],\n");
    s.replace(s.find(b), b.size(), "  [51.0,  4.0, 3.94],\n");
    return s;
  };
  const std::string step = variant("  [30.0,  4.3, 4.24],\n  [30.0,  4.0, 3.94],\n");
  const std::string taper = variant("  [29.9,  4.3, 4.24],\n  [30.1,  4.0, 3.94],\n");
  const std::vector<Override> dry_shaft = {{"tower.inner_liquid_level", "1.0"},
                                           {"discretisation.basis", "\"elements\""},
                                           {"discretisation.element_degree", "7"}};
  for (const HydroLevel level : {HydroLevel::Strip, HydroLevel::Trefftz}) {
    AnalysisOptions o;
    o.external = level;
    std::vector<double> t[2];
    int k = 0;
    for (const auto* text : {&step, &taper}) {
      EigenAnalysis an(load_model_text(*text, "monopile-step.toml", dry_shaft), o);
      for (const auto& mode : an.structural_modes(4)) t[k].push_back(mode.period);
      ++k;
    }
    INFO(name_of(level, kHydroLevelNames)
         << ": T1 " << t[0][0] << " s (step) vs " << t[1][0] << " s (taper)");
    CHECK(worst_relative(t[0], t[1]) < (level == HydroLevel::Strip ? 1e-4 : 1e-3));
  }
}
