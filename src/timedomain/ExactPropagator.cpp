#include "timedomain/ExactPropagator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unsupported/Eigen/MatrixFunctions>

#include "core/Errors.hpp"

namespace monotower {

ExactPropagator::ExactPropagator(Eigen::MatrixXd A, Eigen::MatrixXd B, std::vector<LoadSignal> loads)
    : A_(std::move(A)), B_(std::move(B)), loads_(std::move(loads)) {
  if (A_.rows() != A_.cols() || B_.rows() != A_.rows() ||
      B_.cols() != static_cast<Eigen::Index>(loads_.size()))
    throw InputError(fmt::format("exact propagator: A {}x{}, B {}x{} and {} loads; need N x N, N x p, p",
                                 A_.rows(), A_.cols(), B_.rows(), B_.cols(), loads_.size()));
  for (std::size_t k = 0; k < loads_.size(); ++k) {
    if (!loads_[k].exact())
      throw InputError(
          fmt::format("exact propagator: load u[{}] is a general function; the exact integrator needs "
                      "piecewise-linear or "
                      "sinusoidal pieces (LoadSignal::pieces, rectangular, half_sine, piecewise_linear)",
                      k));
    loads_[k].append_breaks(breaks_);
    if (const LoadSignal::Grid* g = loads_[k].grid())
      if (std::find(grids_.begin(), grids_.end(), *g) == grids_.end()) grids_.push_back(*g);
    // A load without sine/cosine terms (omega = 0) needs only the ramp states z1, z2 of its generator.
    offset_.push_back(width_);
    width_ += loads_[k].omega() == 0 ? 2 : 4;
  }
  std::sort(breaks_.begin(), breaks_.end());
  breaks_.erase(std::unique(breaks_.begin(), breaks_.end()), breaks_.end());
  z_ = Eigen::VectorXd::Zero(width_);
  tmp_.resize(A_.rows());
}

const ExactPropagator::StepMatrices& ExactPropagator::matrices(double h, double tol) {
  // Sub-steps between grid points differ by the rounding of t_{i+1} - t_i; lengths within `tol` (the snap
  // of advance(), 1e-12 of the time) share one exponential: the same tolerance within which advance()
  // already treats two boundaries as one time.
  auto it = cache_.lower_bound(h - tol);
  if (it != cache_.end() && it->first <= h + tol) return it->second;
  const Eigen::Index N = A_.rows(), p = static_cast<Eigen::Index>(loads_.size()), G = N + width_;
  // [[A, B E], [0, S]]: per load k the generator of z_k (z1' = z2, z2' = 0, z3' = omega z4, z4' = -omega z3)
  // and its input u_k = z1 + z3 (z3, z4 only when omega != 0).
  Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(G, G);
  aug.topLeftCorner(N, N) = A_;
  for (Eigen::Index k = 0; k < p; ++k) {
    const Eigen::Index c = N + offset_[static_cast<std::size_t>(k)];
    const double w = loads_[static_cast<std::size_t>(k)].omega();
    aug.col(c).head(N) = B_.col(k);
    aug(c, c + 1) = 1.0;
    if (w == 0) continue;
    aug.col(c + 2).head(N) = B_.col(k);
    aug(c + 2, c + 3) = w;
    aug(c + 3, c + 2) = -w;
  }
  aug *= h;
  // In long double (Eigen uses its degree-17 Pade there): the step matrices are then exact to double
  // rounding, and the error of k steps grows like k eps instead of k times the error of a double exp()
  // (measured: 3.5e-10 of the peak after 20000 steps of a frozen Draugen decay in double, README).
  const Eigen::MatrixXd e = aug.cast<long double>().exp().cast<double>();
  if (!e.allFinite())
    throw NumericalError(fmt::format("exact propagator: exp(A h) is not finite at h = {} s", h));
  StepMatrices m{e.topLeftCorner(N, N), e.topRightCorner(N, width_)};
  return cache_.emplace(h, std::move(m)).first->second;
}

void ExactPropagator::step(Eigen::VectorXd& x, double t, double h, double tol) {
  const StepMatrices& m = matrices(h, tol);
  tmp_.noalias() = m.Phi * x;
  if (z_.size()) {
    // Every load is on one piece over [t, t + h]: the one holding the midpoint (robust when a boundary
    // coincides with t up to rounding).
    const double mid = t + 0.5 * h;
    LoadPiece pc;
    for (std::size_t k = 0; k < loads_.size(); ++k) {
      const Eigen::Index o = offset_[k];
      const double w = loads_[k].omega();
      if (!loads_[k].piece_at(mid, pc)) {
        z_.segment(o, w == 0 ? 2 : 4).setZero();
        continue;
      }
      const double s = t - pc.t0;
      z_[o] = pc.a + pc.b * s;
      z_[o + 1] = pc.b;
      if (w == 0) continue;
      const double sn = std::sin(w * s), cs = std::cos(w * s);
      z_[o + 2] = pc.c * sn + pc.d * cs;
      z_[o + 3] = pc.c * cs - pc.d * sn;
    }
    tmp_.noalias() += m.Gamma * z_;
  }
  x.swap(tmp_);
  ++steps_;
}

void ExactPropagator::advance(Eigen::VectorXd& x, double t_from, double h) {
  if (!(h > 0)) return;
  // Boundaries within 1e-12 of an end of the interval lie on it (the piece is chosen at each sub-step's
  // midpoint, so rounding never selects the wrong piece).
  const double snap = 1e-12 * std::max(std::abs(t_from) + h, 1.0);
  double done = 0;  // sub-steps taken, s from t_from
  auto it = std::upper_bound(breaks_.begin(), breaks_.end(), t_from + snap);
  for (;;) {
    // The next boundary after t_from + done: of a piece list or of a uniform grid (by index, no search).
    double next = it != breaks_.end() ? *it : std::numeric_limits<double>::infinity();
    for (const LoadSignal::Grid& g : grids_) next = std::min(next, next_grid_point(g, t_from + done + snap));
    if (!(next < t_from + h - snap)) break;
    const double at = next - t_from;
    step(x, t_from + done, at - done, snap);
    done = at;
    while (it != breaks_.end() && *it <= next + snap) ++it;
  }
  step(x, t_from + done, done == 0 ? h : h - done, snap);  // no break: exactly h (one exponential per length)
}

double ExactPropagator::next_grid_point(const LoadSignal::Grid& g, double t) {
  const double x = std::floor((t - g.t0) / g.dt) + 1;
  std::size_t i = x > 0 ? static_cast<std::size_t>(x) : 0;
  if (i < g.count && g.t0 + static_cast<double>(i) * g.dt <= t) ++i;  // rounding of x
  return i < g.count ? g.t0 + static_cast<double>(i) * g.dt : std::numeric_limits<double>::infinity();
}

}  // namespace monotower
