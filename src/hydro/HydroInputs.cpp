#include "hydro/HydroInputs.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <map>
#include <sstream>
#include <vector>

#include "core/Fnv1a.hpp"

namespace monotower {
namespace {
std::string num(double x) { return fmt::format("{:.17g}", x); }

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}
std::string key_of(const std::string& line) { return line.substr(0, line.find(" = ")); }
}  // namespace

std::string canonical_hydro_inputs(const Model& m, const TowerGeometry& geometry, const BeamBasis& basis,
                                   HydroLevel external_level, HydroLevel internal_level) {
  std::string s;
  auto put = [&](const std::string& k, const std::string& v) { s += k + " = " + v + "\n"; };
  put("software_version", MONOTOWER_VERSION);
  // Bumped whenever a change of the solvers changes their numbers (even in the last digits), so that no
  // cache entry of the older code is read: 2 = glibc j0/j1/y0/y1 in the Hankel functions; 3 = the Haskind
  // X(omega) stored with every sample and in the panels' acceptance (issue 11; file format 3).
  put("hydro.solver_revision", "3");
  put("hydro.external", name_of(external_level, kHydroLevelNames));
  put("hydro.internal", name_of(internal_level, kHydroLevelNames));
  const auto& e = m.environment;
  put("environment.gravity", num(e.gravity));
  put("environment.sea_depth", num(e.sea_depth));
  put("environment.water_density", num(e.water_density));
  const auto& t = m.tower;
  put("tower.length", num(t.length));
  put("tower.caisson_height", num(t.caisson_height));
  put("tower.shaft_bottom", num(t.shaft_bottom));
  put("tower.inner_liquid_level", num(t.inner_liquid_level));
  put("tower.liquid_density", num(t.liquid_density));
  put("tower.smoothing", num(t.smoothing));
  put("tower.profile.count", std::to_string(t.profile.size()));
  for (std::size_t i = 0; i < t.profile.size(); ++i)
    put(fmt::format("tower.profile[{}]", i),
        fmt::format("{} {} {}", num(t.profile[i].z), num(t.profile[i].outer_radius),
                    num(t.profile[i].inner_radius)));
  // Segment limits may break the quadrature pieces; their E and density change no hydrodynamics.
  put("tower.segments.count", std::to_string(t.segments.size()));
  for (std::size_t i = 0; i < t.segments.size(); ++i)
    put(fmt::format("tower.segments[{}].z", i), num(t.segments[i].z_from) + " " + num(t.segments[i].z_to));
  put("soil.rigid", m.soil.rigid ? "true" : "false");
  // A base matrix without a vertical spring solves no heave problem (the key appears only then, so that
  // the databases of the half-space soil keep their hashes).
  if (!m.soil.rigid && !m.soil.heaves()) put("soil.heaves", "false");
  const auto& d = m.discretisation;
  put("discretisation.beam_functions",
      fmt::format("{} {} {}", d.beam_functions[0], d.beam_functions[1], d.beam_functions[2]));
  put("discretisation.internal_trefftz", std::to_string(d.internal_trefftz));
  put("discretisation.external_trefftz", std::to_string(d.external_trefftz));
  put("discretisation.heave_trefftz", std::to_string(d.heave_trefftz));
  put("discretisation.sloshing_modes", std::to_string(d.sloshing_modes));
  put("discretisation.quadrature_points", std::to_string(d.quadrature_points));
  put("discretisation.quadrature_max_piece", num(d.quadrature_max_piece));
  // The basis itself (issue 13: "paper" sets or elements split at every structural step) and the
  // quadrature breakpoints (steps of R_e, R_i, rho_b, E, section stations, point masses): a structural
  // step moves a breakpoint or an element node and so the projected A(omega), though not its value.
  put("basis", basis.description());
  std::string nodes;
  for (double z : basis.nodes()) nodes += (nodes.empty() ? "" : " ") + num(z);
  put("basis.nodes", nodes);
  std::string breaks;
  for (double z : geometry.breakpoints()) breaks += (breaks.empty() ? "" : " ") + num(z);
  put("geometry.breakpoints", breaks);
  return s;
}

std::string hydro_content_key(const std::string& text) { return fmt::format("{:016x}", fnv1a64(text)); }

std::string first_hydro_difference(const std::string& found, const std::string& expected) {
  const auto a = lines_of(found), b = lines_of(expected);
  std::map<std::string, std::string> in_a;
  for (const auto& l : a) in_a[key_of(l)] = l;
  for (const auto& l : b) {
    auto it = in_a.find(key_of(l));
    if (it == in_a.end()) return key_of(l) + " missing (expected " + l + ")";
    if (it->second != l) return it->second + " (expected " + l.substr(l.find(" = ") + 3) + ")";
  }
  if (a.size() != b.size()) return fmt::format("{} input lines (expected {})", a.size(), b.size());
  return "";
}

}  // namespace monotower
