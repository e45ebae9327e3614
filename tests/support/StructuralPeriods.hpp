#pragma once
// The first structural periods of a model (EigenAnalysis, (57)) and the worst relative difference of two
// period lists: the comparison the tower tests of issue 13 make against closed forms, FE references and
// other spellings of the same tower.
#include <algorithm>
#include <cmath>
#include <vector>

#include "eigen/EigenAnalysis.hpp"
#include "model/Model.hpp"

namespace test_support {

inline std::vector<double> structural_periods(const monotower::Model& m, int count) {
  monotower::AnalysisOptions o;
  o.modes = count;
  monotower::EigenAnalysis an(m, o);
  std::vector<double> t;
  for (const auto& mode : an.structural_modes(count)) t.push_back(mode.period);
  return t;
}

/// max_i |a_i - b_i| / b_i over the common length.
inline double worst_relative(const std::vector<double>& a, const std::vector<double>& b) {
  double w = 0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    w = std::max(w, std::abs(a[i] - b[i]) / b[i]);
  return w;
}

}  // namespace test_support
