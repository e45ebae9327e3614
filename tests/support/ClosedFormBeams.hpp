#pragma once
// Two towers with closed-form periods (tests/reference/SteppedBeam, the frequency equation of a stepped
// clamped-free Euler-Bernoulli beam): a 100-m rod with a density and modulus step at 60 m, and a uniform
// 100-m cantilever with a tip mass of half its own. Shared by tests/test_basis_robustness.cpp and
// tests/test_error_estimate.cpp; `discretisation` is appended to the model file.
#include <sstream>
#include <string>
#include <vector>

#include "reference/SteppedBeam.hpp"

namespace test_support::beams {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRe = 3.0, kRi = 2.9;  // m, the tube of both
inline double area() { return kPi * (kRe * kRe - kRi * kRi); }
inline double second_moment() { return kPi / 4 * (kRe * kRe * kRe * kRe - kRi * kRi * kRi * kRi); }

inline std::string dry_tube_head(const std::string& name) {
  return "name = \"" + name +
         "\"\n[environment]\ngravity = 0.0\nsea_depth = 0.0\n[tower]\nlength = 100.0\n"
         "caisson_height = 10.0\nshaft_bottom = 5.0\ninner_liquid_level = 5.0\n"
         "profile = [[0.0, 3.0, 2.9], [100.0, 3.0, 2.9]]\n";
}

inline std::vector<double> exact_periods(const std::vector<reference::BeamSegment>& segs, int count) {
  std::vector<double> t;
  for (double w : reference::stepped_beam_frequencies(segs, count, 400.0)) t.push_back(2 * kPi / w);
  return t;
}

inline std::string rod_toml(const std::string& discretisation) {
  return dry_tube_head("rod") +
         "[[tower.segment]]\nz_from = 0.0\nz_to = 60.0\ndensity = 7850.0\nyoungs_modulus = 2.1e11\n"
         "[[tower.segment]]\nz_from = 60.0\nz_to = 100.0\ndensity = 3000.0\nyoungs_modulus = 0.7e11\n"
         "[soil]\nrigid = true\n[top_body]\nmass = 0.0\n" +
         discretisation;
}

inline std::vector<double> rod_exact(int count) {
  return exact_periods({{60.0, 2.1e11 * second_moment(), 7850.0 * area(), 0, 0},
                        {40.0, 0.7e11 * second_moment(), 3000.0 * area(), 0, 0}},
                       count);
}

inline double cantilever_tip_mass() { return 0.5 * 7850.0 * area() * 100.0; }  // kg

inline std::string cantilever_toml(const std::string& discretisation) {
  std::ostringstream s;
  s.precision(17);
  s << dry_tube_head("cantilever")
    << "[[tower.segment]]\nz_from = 0.0\nz_to = 100.0\ndensity = 7850.0\nyoungs_modulus = 2.1e11\n"
       "[soil]\nrigid = true\n[top_body]\nmass = "
    << cantilever_tip_mass() << "\n"
    << discretisation;
  return s.str();
}

inline std::vector<double> cantilever_exact(int count) {
  return exact_periods({{100.0, 2.1e11 * second_moment(), 7850.0 * area(), cantilever_tip_mass(), 0}}, count);
}

}  // namespace test_support::beams
