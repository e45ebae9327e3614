#pragma once
// Elastic response spectra of a ground-acceleration record (issue 20): the peak relative displacement
// SD(T, zeta) of a linear single-degree-of-freedom oscillator
//   u'' + 2 zeta omega u' + omega^2 u = -a_g(t),   omega = 2 pi / T,   u(0) = u'(0) = 0,
// with PSV = omega SD and PSA = omega^2 SD (Chopra, "Dynamics of Structures", sections 6.6-6.7).
// a_g is linear between its samples, and the response is the exact solution of that input: the
// piecewise-linear recursion of Nigam & Jennings (1969), Chopra's section 5.2,
//   u_{i+1} = A u_i + B u'_i + C p_i + D p_{i+1},   u'_{i+1} = A' u_i + B' u'_i + C' p_i + D' p_{i+1}.
// Its coefficients are taken from the exponential of the augmented system [[0, 1, 0, 0], [-omega^2,
// -2 zeta omega, 1, 0], [0, 0, 0, 1], [0, 0, 0, 0]] dt (Van Loan 1978, as timedomain/ExactPropagator): equal to
// Chopra's table 5.2.1 in exact arithmetic, valid for any zeta >= 0 (table 5.2.1 needs zeta < 1) and free of
// its cancellation when omega dt << 1. The peak is taken at the samples of the record's duration (no free
// vibration after it, as pyrotd and Nigam & Jennings); where T < 10 dt each step is split into
// ceil(10 dt / T) equal substeps of the same linear input, so that the peak between two samples is not missed.
#include <array>
#include <vector>

namespace monotower {
namespace ground {

/// One oscillator's step matrices: {A, B, C, D} for u and {A', B', C', D'} for u' (per unit mass).
struct RecursionCoefficients {
  std::array<double, 4> u{}, v{};
};
RecursionCoefficients recursion_coefficients(double period, double damping, double dt);

/// u(t_i) and u'(t_i) of the oscillator under the input p (m/s^2; p = -a_g for the ground), sampled at dt.
struct OscillatorHistory {
  std::vector<double> u, v;
};
OscillatorHistory oscillator_response(const std::vector<double>& p, double dt, double period, double damping);

struct SpectrumRow {
  double period = 0;   ///< s
  double damping = 0;  ///< 1, fraction of critical
  double psa = 0;      ///< m/s^2, omega^2 SD
  double psv = 0;      ///< m/s, omega SD
  double sd = 0;       ///< m, max |u|
  double sd_time = 0;  ///< s, the time of the peak
};

/// One row per period and damping, periods varying fastest within each damping.
std::vector<SpectrumRow> response_spectrum(const std::vector<double>& ground_acceleration, double dt,
                                           const std::vector<double>& periods,
                                           const std::vector<double>& dampings);

/// `count` periods spaced evenly in log T from `first` to `last` (s).
std::vector<double> log_spaced_periods(double first, double last, int count);

}  // namespace ground
}  // namespace monotower
