#pragma once
// =====================================================================================================
// Spectral identification, stage 3: damping ratio of the dominant mode from the decay envelope
// (logarithmic decrement; e.g. Chopra, Dynamics of Structures, Sec. 2.2.4).
//
// TAKES   a free-decay record x_n = x(n dt), n = 0..N-1, dt [s], dominated by one mode.
// GIVES   zeta of that mode, with the decrement, the damped frequency and the number of cycles used.
//
// ALGORITHM
//   1. Dominant damped frequency f_0 from the largest peak of amplitude_spectrum (Hann, 4x padding);
//      the mean is removed.
//   2. Extrema: local maxima (minima) of x, each the largest (smallest) within +-0.35 / f_0, so the
//      ripple of weaker, faster modes is skipped; value and time refined by a parabola through the
//      three samples around it.
//   3. Each maximum with the minimum that follows it gives a cycle amplitude a_k = (max - min) / 2 at
//      the mean of their times (a static offset cancels); cycles are used from the first one while
//      a_k >= min_relative_amplitude x a_0 (the tail is noise).
//   4. Least-squares line ln a_k = c - sigma t_k; the damped period T_d is the span of the maxima
//      used over the whole number of periods in it; delta = sigma T_d ( = ln(a_k / a_{k+1}) ),
//      zeta = delta / sqrt(4 pi^2 + delta^2).
//
// Errors: monotower::InputError for an empty record, dt <= 0, a min_relative_amplitude outside (0, 1),
// or fewer than three cycles above the floor.
// =====================================================================================================
#include <vector>

namespace monotower::spectral {

struct LogDecrementResult {
  double damping_ratio = 0.0;  ///< zeta = delta / sqrt(4 pi^2 + delta^2)
  double log_decrement = 0.0;  ///< delta = ln(a_k / a_{k+1}) per damped period
  double frequency = 0.0;      ///< Hz, damped frequency 1 / T_d from the spacing of the maxima
  int cycles = 0;              ///< number of cycle amplitudes in the fit
};

/// Logarithmic decrement of the dominant mode of a free decay (see the banner).
LogDecrementResult log_decrement(const std::vector<double>& x, double dt,
                                 double min_relative_amplitude = 0.05);

/// Convenience: log_decrement(x, dt).damping_ratio.
double log_decrement_damping(const std::vector<double>& x, double dt);

}  // namespace monotower::spectral
