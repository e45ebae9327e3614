#pragma once
// RadiationConvolution: the radiation memory force by direct convolution over the history of
// ACCEPTED solver steps,
//   f_r(t) = int_0^t K_r(t - tau) v(tau) dtau,   v = P q'  (m components),
// the rest state (v = 0) being assumed before the first history point.
//
// Takes:  a RetardationKernel (m x m); the accepted steps (t_j, v_j) in increasing time, appended
//         by the integrator after each accepted step (never at trial times); the current (t, v).
// Gives:  f_r(t) by the trapezoid rule over the stored history points t_j <= t plus the last
//         segment [t_N, t] with the current velocity v(t):
//           f_r = sum_j (t_{j+1}-t_j)/2 [K(t-t_j) v_j + K(t-t_{j+1}) v_{j+1}]
//               + (t-t_N)/2 [K(t-t_N) v_N + K(0) v(t)],
//         with K_r interpolated (cubic) between its samples and zero beyond t_trunc. The last term
//         makes f_r depend on the current velocity: d f_r / d v = (t-t_N)/2 K(0) (segment_weight).
// Cost:   O(history) per evaluation; with truncate_history, points older than t - t_trunc (but
//         the one spanning the window edge) are dropped, so the memory stays bounded.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "timedomain/RetardationKernel.hpp"

namespace monotower {

class RadiationConvolution {
 public:
  explicit RadiationConvolution(std::shared_ptr<const RetardationKernel> kernel,
                                bool truncate_history = true);

  /// Clears the history and stores the initial point (t0, v0).
  void reset(double t0, const Eigen::VectorXd& v0);
  /// Appends an accepted step; t must exceed the last stored time (InputError otherwise).
  void accept(double t, const double* v);
  void accept(double t, const Eigen::VectorXd& v) { accept(t, v.data()); }

  /// f_r(t) (m) with the current velocity v (m); uses the history points with t_j <= t.
  void force(double t, const double* v, double* out) const;
  Eigen::VectorXd force(double t, const Eigen::VectorXd& v) const;
  /// (t - t_N)/2, the weight of K(0) v(t) in force(t, v) (for the Jacobian).
  double segment_weight(double t) const;

  Eigen::Index dim() const { return kernel_->dim(); }
  const RetardationKernel& kernel() const { return *kernel_; }
  std::size_t history_size() const { return times_.size() - start_; }  ///< points held now
  std::size_t accepted_count() const { return accepted_; }             ///< points ever stored
  double last_time() const { return times_.empty() ? 0.0 : times_.back(); }

 private:
  std::size_t last_index_at_or_before(double t) const;
  std::shared_ptr<const RetardationKernel> kernel_;
  bool truncate_ = true;
  std::vector<double> times_;
  std::vector<double> values_;  // m per point
  std::size_t start_ = 0;       // first live point
  std::size_t accepted_ = 0;
};

}  // namespace monotower
