// Spectrum-compatible synthetic records; see SyntheticRecord.hpp.
#include "ground/SyntheticRecord.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "core/Constants.hpp"
#include "core/Errors.hpp"
#include "core/ValueText.hpp"
#include "ground/GroundMotion.hpp"
#include "ground/ResponseSpectrum.hpp"

namespace monotower {
namespace ground {

double target_psa(const SyntheticSettings& s, double T) {
  if (T < s.tb) return s.pga * (1 + 1.5 * T / s.tb);
  if (T < s.tc) return 2.5 * s.pga;
  if (T < s.td) return 2.5 * s.pga * s.tc / T;
  return 2.5 * s.pga * s.tc * s.td / (T * T);
}

namespace {
void check(bool ok, const std::string& origin, const std::string& key, double v, const std::string& rule) {
  if (!ok) throw InputError(origin, key, number_text(v), rule);
}

/// ln-ln interpolation of y over increasing x (clamped at the ends).
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), at) - x.begin()) - 1;
  const double w = std::log(at / x[i]) / std::log(x[i + 1] / x[i]);
  return std::exp((1 - w) * std::log(y[i]) + w * std::log(y[i + 1]));
}
}  // namespace

SyntheticRecord synthetic_record(const SyntheticSettings& s, const std::string& origin) {
  check(s.pga > 0 && std::isfinite(s.pga), origin, "--pga", s.pga, "must be > 0 (m/s^2)");
  check(s.dt > 0 && s.dt <= 0.02, origin, "--dt", s.dt, "must be in (0, 0.02] s (components up to 25 Hz)");
  check(s.duration >= 10 && s.duration <= 600, origin, "--duration", s.duration, "must be 10 to 600 s");
  check(s.tb > 0 && s.tb < s.tc && s.tc < s.td, origin, "--corner-periods", s.tb, "need 0 < TB < TC < TD");
  check(s.iterations >= 0 && s.iterations <= 100, origin, "--iterations", s.iterations, "must be 0 to 100");
  const double t1 = std::min(s.rise, s.duration / 4), t2 = std::min(s.strong_end, s.duration / 2);
  const std::size_t n = static_cast<std::size_t>(std::llround(s.duration / s.dt)) + 1;
  std::vector<double> envelope(n), t(n);
  for (std::size_t i = 0; i < n; ++i) {
    t[i] = s.dt * static_cast<double>(i);
    envelope[i] = t[i] < t1 ? std::pow(t[i] / t1, 2) : t[i] <= t2 ? 1.0 : std::exp(-s.decay * (t[i] - t2));
  }
  // Components and their phases.
  const double df = 1.0 / s.duration;
  std::vector<double> f, phase, amp;
  std::mt19937_64 rng(s.seed);
  for (int j = static_cast<int>(std::ceil(0.1 / df)); j * df <= 25.0 + 1e-12; ++j) {
    f.push_back(j * df);
    phase.push_back(2 * kPi * static_cast<double>(rng() >> 11) * 0x1.0p-53);
  }
  SyntheticRecord out;
  out.periods = log_spaced_periods(0.05, 4.0, 60);
  for (double T : out.periods) out.target.push_back(target_psa(s, T));
  // Start: a white-ish spectrum shaped by the target (PSA ~ sqrt(psd omega / zeta)), then the corrections.
  for (double fj : f) amp.push_back(target_psa(s, 1 / fj) * std::sqrt(df / fj));
  std::vector<double> a(n);
  auto synthesise = [&] {
    std::fill(a.begin(), a.end(), 0.0);
    for (std::size_t j = 0; j < f.size(); ++j) {
      // cos(w t + phi) by the rotation recurrence (exact to rounding over the few thousand samples).
      const double w = 2 * kPi * f[j];
      const double c = std::cos(w * s.dt), sn = std::sin(w * s.dt);
      double re = std::cos(phase[j]), im = std::sin(phase[j]);
      for (std::size_t i = 0; i < n; ++i) {
        a[i] += amp[j] * re;
        const double r2 = re * c - im * sn;
        im = re * sn + im * c;
        re = r2;
      }
    }
    for (std::size_t i = 0; i < n; ++i) a[i] *= envelope[i];
  };
  auto spectrum = [&] {
    std::vector<double> psa;
    for (const auto& row : response_spectrum(a, s.dt, out.periods, {0.05})) psa.push_back(row.psa);
    return psa;
  };
  // The corrections do not converge monotonically (each pass changes the peaks at every period): the pass
  // with the smallest worst misfit is kept.
  std::vector<double> best_amp = amp;
  double best = INFINITY;
  for (int it = 0; it <= s.iterations; ++it) {
    synthesise();
    out.psa = spectrum();
    double worst = 0;
    for (std::size_t k = 0; k < out.periods.size(); ++k)
      worst = std::max(worst, std::abs(out.psa[k] / out.target[k] - 1));
    if (worst < best) best = worst, best_amp = amp;
    if (it == s.iterations) break;
    std::vector<double> ratio(out.periods.size());
    for (std::size_t k = 0; k < ratio.size(); ++k) ratio[k] = out.target[k] / out.psa[k];
    for (std::size_t j = 0; j < f.size(); ++j) amp[j] *= interpolate(out.periods, ratio, 1 / f[j]);
  }
  amp = best_amp;
  synthesise();
  GroundRecord rec;
  rec.dt = s.dt;
  rec.acceleration = a;
  rec.source = "synthetic";
  GroundMotionSettings lin;
  lin.baseline = BaselineCorrection::Linear;
  out.record = rec;
  out.record.acceleration = prepare_ground_motion(rec, lin).acceleration;
  a = out.record.acceleration;
  out.psa = spectrum();
  for (std::size_t k = 0; k < out.periods.size(); ++k)
    out.worst_misfit = std::max(out.worst_misfit, std::abs(out.psa[k] / out.target[k] - 1));
  return out;
}

}  // namespace ground
}  // namespace monotower
