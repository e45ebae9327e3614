#pragma once
// A synthetic, spectrum-compatible ground-acceleration record (issue 20): the example records of
// scenarios/records/ are made by it, so that they may be redistributed. Not a site's design motion.
// Method (Gasparini & Vanmarcke 1976, SIMQKE): a stationary sum of cosines on the frequency grid
// f_j = j / duration (0.1 Hz <= f_j <= 25 Hz) with phases uniform in [0, 2 pi) from a seeded 64-bit
// Mersenne Twister (std::mt19937_64, whose sequence the C++ standard fixes; a phase is its top 53 bits / 2^53,
// not std::uniform_real_distribution, which is not portable), times the envelope of Saragoni & Hart (1974) in its
// trapezoidal-exponential form: (t / t1)^2 for t < t1, 1 to t2, exp(-decay (t - t2)) after; then the amplitudes
// are corrected `iterations` times by the ratio of the target to the computed 5 % PSA at 1 / f_j (log-linear
// interpolation between the control periods), each pass on the enveloped signal, and finally the linear
// baseline of ground/GroundMotion is removed (the record ends near rest).
// Target (the example shape, stated): PSA(T) = pga [1 + 1.5 T / TB] for T < TB, 2.5 pga to TC, 2.5 pga TC / T to
// TD, 2.5 pga TC TD / T^2 beyond (the form of EN 1998-1's type 1 elastic spectrum at 5 % damping; corner periods
// of its ground type B: TB = 0.15 s, TC = 0.5 s, TD = 2 s, with the soil factor folded into pga).
#include <cstdint>
#include <string>
#include <vector>

#include "ground/GroundRecord.hpp"

namespace monotower {
namespace ground {

struct SyntheticSettings {
  double pga = 0.15 * kStandardGravity;            ///< m/s^2, anchor of the target (its T -> 0 value)
  double tb = 0.15, tc = 0.5, td = 2.0;            ///< s, corner periods of the target
  double duration = 40, dt = 0.01;                 ///< s
  double rise = 2, strong_end = 12, decay = 0.25;  ///< s, s, 1/s: the envelope's t1, t2 and decay rate
  std::uint64_t seed = 1;
  int iterations = 20;
};

/// The target PSA (m/s^2) at period T (s), 5 % damping.
double target_psa(const SyntheticSettings& s, double period);

struct SyntheticRecord {
  GroundRecord record;              ///< dt, acceleration (m/s^2), source "synthetic"
  std::vector<double> periods;      ///< s, the control periods (0.05-4 s)
  std::vector<double> target, psa;  ///< m/s^2 at the control periods: target and achieved (5 %)
  double worst_misfit = 0;          ///< max |psa / target - 1| over the control periods
};

/// InputError (naming `origin` and the option) for settings out of range.
SyntheticRecord synthetic_record(const SyntheticSettings& settings, const std::string& origin);

}  // namespace ground
}  // namespace monotower
