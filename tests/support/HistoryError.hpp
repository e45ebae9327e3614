#pragma once
// The relative error of a sampled history q(t) against a reference function, shared by the time-domain
// tests: max_t |q - q_ref|_inf / max_t |q_ref|_inf over the samples (any sample type with .t and .q).
#include <Eigen/Dense>
#include <algorithm>
#include <vector>

namespace monotower::testing {

template <class SampleT, class Ref>
double history_error(const std::vector<SampleT>& samples, const Ref& ref) {
  double num = 0.0, den = 0.0;
  for (const auto& s : samples) {
    const Eigen::VectorXd r = ref(s.t);
    num = std::max(num, (s.q - r).cwiseAbs().maxCoeff());
    den = std::max(den, r.cwiseAbs().maxCoeff());
  }
  return num / den;
}

}  // namespace monotower::testing
