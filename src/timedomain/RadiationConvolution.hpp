#pragma once
// RadiationConvolution: the radiation memory force by direct convolution over the history of
// ACCEPTED solver steps,
//   f_r(t) = int_0^t K_r(t - tau) v(tau) dtau,   v = P q'  (m components),
// the rest state (v = 0) being assumed before the first history point.
//
// Takes:  a RetardationKernel (m x m, samples at T_j = j dt); the accepted steps (t_j, v_j) in
//         increasing time, appended by the integrator after each accepted step (never at trial
//         times); the current (t, v).
// Gives:  f_r(t). v is piecewise linear between accepted points (the trapezoid rule of the
//         previous version). Cost O(m^2) per evaluation, O(kernel samples * m^2) per kernel step dt
//         of simulated time, independent of the solver's step size:
//   - history older than the second-to-last accepted point, tau < t_{N-1}: K_r(t - tau) is replaced
//     by its linear interpolant in tau on the kernel grid T_j (hat functions phi_j), so that
//       int K(t - tau) v dtau = sum_j K(t - T_j) mu_j,   mu_j = int phi_j(tau) v(tau) dtau,
//     the hat moments mu_j being integrated exactly (Simpson on each linear piece) from the
//     accepted points. For v = e^{i w tau} this is the trapezoid sum times sinc^2(w dt / 2), an
//     error of (w dt)^2 / 12 (5e-4 at w = 1.5 rad/s, dt = 0.05 s), and there is no aliasing of
//     fast retained modes (the moments average them exactly). The completed part,
//     G(s) = sum_{j <= c} K((c - j) dt + s) mu_j for t = T_c + s, is kept at s = 0, dt, 2 dt, 3 dt
//     and interpolated by a cubic in s; moving T_c on by one dt costs one full sum.
//   - the last two accepted pieces [t_{N-1}, t_N] and [t_N, t] (current v): trapezoid, so that
//     d f_r / d v = (t - t_N)/2 K(0) (segment_weight) as before.
//   K_r is the even extension K(-s) = K(s) inside one hat (K_r is even by its cosine transform).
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

  /// f_r(t) (m) with the current velocity v (m); t >= the second-to-last accepted time.
  void force(double t, const double* v, double* out) const;
  Eigen::VectorXd force(double t, const Eigen::VectorXd& v) const;
  /// (t - t_ref)/2, the weight of K(0) v(t) in force(t, v) (for the Jacobian).
  double segment_weight(double t) const;

  Eigen::Index dim() const { return kernel_->dim(); }
  const RetardationKernel& kernel() const { return *kernel_; }
  std::size_t history_size() const { return (moments_.size() / static_cast<std::size_t>(dim())) - base_; }
  std::size_t accepted_count() const { return accepted_; }  ///< points ever stored
  double last_time() const { return t_last_; }

 private:
  void add_piece(double a, double b, const double* va, const double* vb);
  void advance_to(long c);
  void full_sum(long c, int k, double* out) const;  // sum_{j <= c} K_{c - j + k} mu_j
  double* mu(long j);
  const double* mu(long j) const;
  std::shared_ptr<const RetardationKernel> kernel_;
  bool truncate_ = true;
  double dt_ = 0.0;
  std::size_t accepted_ = 0;
  // Last two accepted points (t_{N-1}, v_{N-1}), (t_N, v_N); the hat moments hold [t0, t_{N-1}].
  double t_prev_ = 0.0, t_last_ = 0.0, t0_ = 0.0;
  std::vector<double> v_prev_, v_last_;
  bool has_prev_ = false;
  // Hat moments mu_j (m each) for j = base_ .. ; split into completed (j <= c_, from cells < c_)
  // and recent (cells >= c_) contributions.
  std::vector<double> moments_;  // completed, indexed j - base_
  std::size_t base_ = 0;
  long c_ = 0;                  // T_c <= t_{N-1}
  std::vector<double> recent_;  // cells c_.. : per cell (left hat, right hat) m each
  std::vector<double> G_;       // 4 x m: G(k dt), k = 0..3
};

}  // namespace monotower
