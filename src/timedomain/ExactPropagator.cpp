#include "timedomain/ExactPropagator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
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
    for (const LoadPiece& p : loads_[k].piece_list()) {
      breaks_.push_back(p.t0);
      breaks_.push_back(p.t1);
    }
  }
  std::sort(breaks_.begin(), breaks_.end());
  breaks_.erase(std::unique(breaks_.begin(), breaks_.end()), breaks_.end());
  z_ = Eigen::VectorXd::Zero(4 * static_cast<Eigen::Index>(loads_.size()));
  tmp_.resize(A_.rows());
}

const ExactPropagator::StepMatrices& ExactPropagator::matrices(double h) {
  auto it = cache_.find(h);
  if (it != cache_.end()) return it->second;
  const Eigen::Index N = A_.rows(), p = static_cast<Eigen::Index>(loads_.size()), G = N + 4 * p;
  // [[A, B E], [0, S]]: per load k the generator of z_k (z1' = z2, z2' = 0, z3' = omega z4, z4' = -omega z3)
  // and its input u_k = z1 + z3.
  Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(G, G);
  aug.topLeftCorner(N, N) = A_;
  for (Eigen::Index k = 0; k < p; ++k) {
    const Eigen::Index c = N + 4 * k;
    const double w = loads_[static_cast<std::size_t>(k)].omega();
    aug.col(c).head(N) = B_.col(k);
    aug.col(c + 2).head(N) = B_.col(k);
    aug(c, c + 1) = 1.0;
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
  StepMatrices m{e.topLeftCorner(N, N), e.topRightCorner(N, 4 * p)};
  return cache_.emplace(h, std::move(m)).first->second;
}

void ExactPropagator::step(Eigen::VectorXd& x, double t, double h) {
  const StepMatrices& m = matrices(h);
  tmp_.noalias() = m.Phi * x;
  if (z_.size()) {
    // Every load is on one piece over [t, t + h]: the one holding the midpoint (robust when a boundary
    // coincides with t up to rounding).
    const double mid = t + 0.5 * h;
    for (std::size_t k = 0; k < loads_.size(); ++k) {
      auto zk = z_.segment(4 * static_cast<Eigen::Index>(k), 4);
      const LoadPiece* pc = loads_[k].piece_at(mid);
      if (!pc) {
        zk.setZero();
        continue;
      }
      const double s = t - pc->t0, w = loads_[k].omega();
      const double sn = std::sin(w * s), cs = std::cos(w * s);
      zk << pc->a + pc->b * s, pc->b, pc->c * sn + pc->d * cs, pc->c * cs - pc->d * sn;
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
  for (auto it = std::upper_bound(breaks_.begin(), breaks_.end(), t_from + snap);
       it != breaks_.end() && *it < t_from + h - snap; ++it) {
    const double at = *it - t_from;
    step(x, t_from + done, at - done);
    done = at;
  }
  step(x, t_from + done, done == 0 ? h : h - done);  // no break: exactly h (one exponential per length)
}

}  // namespace monotower
