#pragma once
// LoadSignal: one scalar load history u(t) of the integrator (LinearIntegrator.hpp, F u(t)).
// Either a general callable (CVODE/IDA only), or an exact description usable by the exact propagator
// (ExactPropagator.hpp): pieces on [t0, t1), zero outside every piece, each
//   u(t) = a + b (t - t0) + c sin(omega (t - t0)) + d cos(omega (t - t0)),
// with one omega per signal (omega = 0: the sine/cosine terms are unused). This holds the scenario's
// rectangular and half-sine pulses exactly, any piecewise-linear history on a time grid (e.g. a wave
// excitation force precomputed on a fine grid), and a sinusoid switched on at t0.
// The exact propagator breaks its steps at every piece boundary, so jumps are integrated exactly.
// A history sampled on a uniform grid (a wave force) is held as its samples (uniform_samples): 8 bytes a
// sample instead of a piece each, its pieces found by index rather than by search, and shared between
// copies, so that a 3-hour 20-Hz force on a dozen channels costs megabytes, not the 250 MB of pieces.
#include <cstddef>
#include <functional>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

namespace monotower {

struct LoadPiece {
  double t0 = 0, t1 = 0;              ///< [s], t0 < t1
  double a = 0, b = 0, c = 0, d = 0;  ///< units of u; b per second
};

class LoadSignal {
 public:
  LoadSignal() = default;
  /// A general load (not exact): the exact propagator refuses it.
  template <class F, class = std::enable_if_t<!std::is_same_v<std::decay_t<F>, LoadSignal>>,
            class = decltype(double(std::declval<const F&>()(0.0)))>
  LoadSignal(F f) : general_(std::function<double(double)>(f)) {}  // NOLINT: implicit, so {lambda} works
  /// A general load with a known bound of |u| (e.g. an interpolated record: the largest |sample|), which
  /// peak() returns: the derived atol scales each coordinate with it (statespace/IntegratorChoice).
  static LoadSignal general(std::function<double(double)> f, double bound) {
    LoadSignal s(std::move(f));
    s.general_bound_ = bound;
    return s;
  }

  /// Exact pieces (sorted, non-overlapping; checked); omega in rad/s shared by every piece.
  static LoadSignal pieces(std::vector<LoadPiece> pieces, double omega = 0.0);
  /// peak on [start, start + duration).
  static LoadSignal rectangular(double start, double duration, double peak);
  /// peak sin(pi (t - start) / duration) on [start, start + duration).
  static LoadSignal half_sine(double start, double duration, double peak);
  /// Linear between the samples (t_i, u_i) (t strictly increasing, >= 2 points), zero outside [t_0, t_last).
  static LoadSignal piecewise_linear(const std::vector<double>& t, const std::vector<double>& u);
  /// Linear between u_i at t0 + i dt, i = 0..n-1 (dt > 0, n >= 2, finite), zero outside [t0, t0 + (n-1) dt).
  static LoadSignal uniform_samples(double t0, double dt, std::vector<double> u);

  double operator()(double t) const;
  explicit operator bool() const { return exact_ || static_cast<bool>(general_); }
  bool exact() const { return exact_; }
  double omega() const { return omega_; }
  /// The piece holding t (t0 <= t < t1) into `out`; false where u = 0 (no piece holds t).
  bool piece_at(double t, LoadPiece& out) const;
  /// The piece boundaries of a piecewise (not uniform) exact signal, appended to `out`.
  void append_breaks(std::vector<double>& out) const;
  /// An upper bound of |u| over its pieces (|a| + |b| span + |c| + |d|); a general load: its stated bound,
  /// else |u(0)|.
  double peak() const;
  /// The uniform grid of a uniform_samples signal: its boundaries are t0 + i dt, i = 0..count-1.
  struct Grid {
    double t0 = 0, dt = 0;
    std::size_t count = 0;
    bool operator==(const Grid& o) const { return t0 == o.t0 && dt == o.dt && count == o.count; }
  };
  /// The grid, or nullptr for any other kind of signal.
  const Grid* grid() const { return samples_ ? &grid_ : nullptr; }

 private:
  std::function<double(double)> general_;
  double general_bound_ = -1;  // < 0: not stated
  bool exact_ = false;
  double omega_ = 0;
  std::shared_ptr<const std::vector<LoadPiece>> pieces_;  // shared: copies of a signal are cheap
  std::shared_ptr<const std::vector<double>> samples_;    // uniform_samples
  Grid grid_;
};

}  // namespace monotower
