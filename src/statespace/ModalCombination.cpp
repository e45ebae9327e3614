// Response-spectrum analysis of an earthquake run; see ModalCombination.hpp.
#include "statespace/ModalCombination.hpp"

#include <cmath>

#include "core/Constants.hpp"
#include "eigen/SymmetricDefinite.hpp"
#include "ground/ResponseSpectrum.hpp"
#include "statespace/GroundMotionInput.hpp"

namespace monotower {

double cqc_correlation(double wi, double zi, double wj, double zj) {
  if (wi == wj && zi == zj) return 1.0;
  const double r = wj / wi;
  const double num = 8 * std::sqrt(zi * zj) * (zi + r * zj) * std::pow(r, 1.5);
  const double den = std::pow(1 - r * r, 2) + 4 * zi * zj * r * (1 + r * r) + 4 * (zi * zi + zj * zj) * r * r;
  return den > 0 ? num / den : 1.0;
}

ModalCombination combine_modes(const TimeDomainModel& td, const GroundInput& g, const BaseLoadRows& base,
                               const std::vector<Sample>& samples) {
  ModalCombination out;
  if (g.column < 0) return out;
  const Eigen::Index n = td.system.M.rows();
  const EigenPairs modes = solve_symmetric_definite(td.system.K, td.system.M);
  const Eigen::MatrixXd C = td.system.C.size() ? td.system.C : Eigen::MatrixXd::Zero(n, n);
  std::vector<Eigen::Index> used;
  for (Eigen::Index i = 0; i < n; ++i)
    if (modes.values[i] > 0) used.push_back(i);
  std::vector<double> sd;
  for (Eigen::Index i : used) {
    const double w = std::sqrt(modes.values[i]);
    const Eigen::VectorXd phi = modes.vectors.col(i);
    out.periods.push_back(2 * kPi / w);
    out.dampings.push_back(std::max(0.0, phi.dot(C * phi) / (2 * w)));
    out.participation.push_back(phi.dot(g.modal_load));
    sd.push_back(ground::response_spectrum(g.motion.acceleration, g.motion.dt, {out.periods.back()},
                                           {out.dampings.back()})
                     .front()
                     .sd);
  }
  auto add = [&](const std::string& name, const std::string& units, const Eigen::RowVectorXd& row,
                 const Eigen::RowVectorXd& rate, auto at_sample) {
    ModalCombination::Quantity q{name, units, {}, 0, 0, 0};
    for (std::size_t k = 0; k < used.size(); ++k)
      q.modal.push_back(row.dot(modes.vectors.col(used[k])) * out.participation[k] * sd[k]);
    double srss = 0, cqc = 0;
    for (std::size_t i = 0; i < used.size(); ++i) {
      srss += q.modal[i] * q.modal[i];
      for (std::size_t j = 0; j < used.size(); ++j)
        cqc += cqc_correlation(2 * kPi / out.periods[i], out.dampings[i], 2 * kPi / out.periods[j],
                               out.dampings[j]) *
               q.modal[i] * q.modal[j];
    }
    q.srss = std::sqrt(srss);
    q.cqc = std::sqrt(std::max(cqc, 0.0));
    for (const Sample& s : samples)
      q.time_history = std::max(q.time_history, std::abs(at_sample(s, row, rate)));
    out.quantities.push_back(q);
  };
  const Eigen::RowVectorXd none = Eigen::RowVectorXd::Zero(n);
  auto value = [](const Sample& s, const Eigen::RowVectorXd& row, const Eigen::RowVectorXd& rate) {
    return row.dot(s.q) + rate.dot(s.qd);
  };
  add("tip_displacement", "m", td.tip_displacement, none, value);
  if (base.available) {
    add("base_shear", "N", base.shear_q, base.shear_v, value);
    add("overturning_moment", "N m", base.moment_q, base.moment_v, value);
  }
  return out;
}

}  // namespace monotower
