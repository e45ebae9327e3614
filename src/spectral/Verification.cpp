// Spectral check of a record against direct eigenperiods; see Verification.hpp for the rules.
#include "spectral/Verification.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/Constants.hpp"
#include "core/Errors.hpp"
#include "core/ValueText.hpp"
#include "spectral/LogDecrement.hpp"
#include "spectral/MatrixPencil.hpp"
#include "spectral/PeakAllowance.hpp"

namespace monotower::spectral {
namespace {

constexpr std::size_t kMinSamples = 16;
/// A record whose spread is below this fraction of its magnitude has not moved: rounding, not motion.
constexpr double kStillRecord = 1e-12;

/// dt of a uniform time axis; InputError when the spacing varies by more than 1e-6 relative.
double uniform_step(const std::vector<double>& t) {
  const double dt = (t.back() - t.front()) / double(t.size() - 1);
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw InputError("verify: time axis from " + number_text(t.front(), 6) + " s to " +
                     number_text(t.back(), 6) + " s: must increase");
  for (std::size_t i = 1; i < t.size(); ++i)
    if (std::abs(t[i] - t[i - 1] - dt) > 1e-6 * dt)
      throw InputError(
          "verify: time step " + number_text(t[i] - t[i - 1], 6) + " s at t = " + number_text(t[i], 6) +
          " s: the spectral check needs a uniform sample interval (" + number_text(dt, 6) + " s)");
  return dt;
}

// A report row for direct mode d, before any estimate is attached.
ModeCheck check_of(const DirectMode& d) {
  ModeCheck m;
  m.label = d.label;
  m.kind = d.kind;
  m.direct_period = d.period;
  m.coupled_period = d.coupled;
  return m;
}

/// Index of the direct mode nearest to f (Hz) in frequency.
std::size_t nearest_direct(const std::vector<DirectMode>& direct, double f) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < direct.size(); ++i)
    if (std::abs(1.0 / direct[i].period - f) < std::abs(1.0 / direct[best].period - f)) best = i;
  return best;
}

/// The peaks (by decreasing amplitude) less the sidelobes of larger ones: a peak within kSidelobeBins
/// of a larger kept peak and below kSidelobeLevel of it. The periodic Hann window's highest sidelobe is
/// -31.5 dB (2.7 %) at 2.5 bins, and they fall by 18 dB per octave (Harris, Proc. IEEE 66(1), 1978); the
/// sidelobes of a neighbouring mode add to it (measured up to 3.9 % on the monopile's close pair), hence
/// 5 %. Also dropped: peaks below two bins, which no record resolves from the removed mean.
std::vector<SpectralPeak> without_sidelobes(const std::vector<SpectralPeak>& peaks, double bin) {
  constexpr double kSidelobeBins = 10.0, kSidelobeLevel = 0.05;
  // The peaks below two bins are no modes, but their sidelobes are sidelobes (a slow drift, a creep).
  std::vector<SpectralPeak> larger, kept;
  for (const SpectralPeak& p : peaks) {
    const bool sidelobe = std::any_of(larger.begin(), larger.end(), [&](const SpectralPeak& big) {
      return std::abs(p.frequency - big.frequency) <= kSidelobeBins * bin &&
             p.amplitude < kSidelobeLevel * big.amplitude;
    });
    if (sidelobe) continue;
    larger.push_back(p);
    if (p.frequency >= 2.0 * bin) kept.push_back(p);
  }
  return kept;
}

}  // namespace

int VerificationReport::failures() const {
  return int(std::count_if(modes.begin(), modes.end(), [](const ModeCheck& m) { return !m.passed; }));
}

VerificationReport verify_record(const std::vector<double>& t, const std::vector<double>& x,
                                 const std::vector<DirectMode>& direct,
                                 const std::vector<std::string>& expected, const VerificationOptions& o) {
  if (x.size() != t.size())
    throw InputError("verify: the record has " + std::to_string(x.size()) + " samples and the time axis " +
                     std::to_string(t.size()));
  if (x.size() < kMinSamples)
    throw InputError("verify: the record has " + std::to_string(x.size()) + " samples; at least " +
                     std::to_string(kMinSamples) + " are needed");
  if (direct.empty()) throw InputError("verify: no direct eigenperiods to check against");
  for (const DirectMode& d : direct)
    if (!(d.period > 0.0) || !std::isfinite(d.period))
      throw InputError("verify: direct period " + d.label + " = " + number_text(d.period, 6) +
                       " s: must be > 0");
  if (!(o.tolerance > 0.0))
    throw InputError("verify: --tolerance = " + number_text(o.tolerance, 6) + ": must be > 0");
  if (!(o.peak_threshold > 0.0 && o.peak_threshold < 1.0))
    throw InputError("verify: --threshold = " + number_text(o.peak_threshold, 6) + ": must lie in (0, 1)");
  for (const std::string& e : expected)
    if (std::none_of(direct.begin(), direct.end(), [&](const DirectMode& d) { return d.label == e; })) {
      std::string known;
      for (const DirectMode& d : direct) known += (known.empty() ? "" : ", ") + d.label;
      throw InputError("verify: expected mode \"" + e + "\" is not among the direct modes (" + known + ")");
    }

  VerificationReport r;
  r.dt = uniform_step(t);
  r.record_length = double(x.size()) * r.dt;
  r.tolerance = o.tolerance;
  r.spectrum = amplitude_spectrum(x, r.dt, o.spectrum);
  r.bin_width = r.spectrum.bin_width;

  // Detection (FFT): peaks at least two bins apart (a Hann main lobe is +-2 bins), without the
  // sidelobes of larger peaks.
  const std::vector<SpectralPeak> peaks =
      without_sidelobes(find_peaks(r.spectrum, o.peak_threshold, 2.0 * r.bin_width), r.bin_width);

  // High resolution (matrix pencil) up to 1.5 x the highest detected frequency.
  std::vector<ModalEstimate> pencil;
  if (!peaks.empty()) {
    double f_top = 0.0;
    for (const SpectralPeak& p : peaks) f_top = std::max(f_top, p.frequency);
    PencilOptions po;
    po.max_frequency = std::min(1.5 * f_top, 0.5 / r.dt);
    pencil = matrix_pencil(x, r.dt, po);
  }

  // Damping of the dominant mode from the decay envelope.
  if (!peaks.empty()) {
    try {
      const LogDecrementResult ld = log_decrement(x, r.dt);
      r.log_decrement_damping = ld.damping_ratio;
      r.log_decrement_period = ld.frequency > 0 ? 1.0 / ld.frequency : 0.0;
    } catch (const InputError&) {
      r.log_decrement_damping = -1.0;  // fewer than three cycles above the floor
    }
  }

  // The pencil's modes as the FFT sees them: damped frequency, decay rate, amplitude (PeakAllowance).
  std::vector<LobeMode> lobes;
  for (const ModalEstimate& c : pencil)
    lobes.push_back(
        {c.frequency, std::max(c.damping_ratio, 0.0) * 2.0 * kPi * c.natural_frequency, c.amplitude});
  const std::vector<double> window = spectral_window(o.spectrum.window, x.size());

  std::vector<bool> taken(direct.size(), false);
  for (const SpectralPeak& p : peaks) {  // by decreasing amplitude
    const std::size_t k = nearest_direct(direct, p.frequency);
    const DirectMode& d = direct[k];
    ModeCheck m = check_of(d);
    m.found = true;
    m.amplitude = p.amplitude;
    m.fft_period = 1.0 / p.frequency;
    m.fft_relative = (m.fft_period - d.period) / d.period;
    std::size_t e = pencil.size();
    for (std::size_t c = 0; c < pencil.size(); ++c)
      if (e == pencil.size() ||
          std::abs(pencil[c].frequency - p.frequency) < std::abs(pencil[e].frequency - p.frequency))
        e = c;
    // The FFT peak of a damped mode lies at its damped frequency f sqrt(1 - zeta^2); the allowance widens
    // with its lobe and the leakage of its neighbours (PeakAllowance.hpp). Without a pencil estimate: the
    // undamped rule.
    m.fft_allowed_bins = o.fft_bin_fraction;
    double zeta = 0.0;
    if (e < pencil.size()) {
      const PeakAllowance a = fft_peak_allowance(window, r.dt, lobes, e, o.fft_bin_fraction);
      if (std::abs(pencil[e].frequency - p.frequency) <= r.bin_width * std::max(1.0, a.allowed_bins)) {
        m.pencil_period = 1.0 / pencil[e].natural_frequency;
        m.pencil_relative = (m.pencil_period - d.period) / d.period;
        if (d.coupled > 0) m.pencil_coupled_relative = (m.pencil_period - d.coupled) / d.coupled;
        m.damping_ratio = pencil[e].damping_ratio;
        m.fft_allowed_bins = a.allowed_bins;
        zeta = std::clamp(m.damping_ratio, 0.0, 1.0);
      }
    }
    m.fft_bins = std::abs(p.frequency - std::sqrt(1.0 - zeta * zeta) / d.period) / r.bin_width;
    std::vector<std::string> why;
    if (taken[k]) why.push_back("a second peak nearest to " + d.label);
    if (m.fft_bins > m.fft_allowed_bins)
      why.push_back("FFT " + number_text(m.fft_bins, 6) + " bins off (allowed " +
                    number_text(m.fft_allowed_bins, 6) + ")");
    if (m.pencil_period == 0.0)
      why.push_back("no high-resolution estimate within its lobe");
    else if (std::abs(m.pencil_relative) > o.tolerance)
      why.push_back("high-res " + number_text(m.pencil_relative, 6) + " relative (allowed " +
                    number_text(o.tolerance, 6) + ")");
    for (const std::string& w : why) m.note += (m.note.empty() ? "" : "; ") + w;
    m.passed = why.empty();
    taken[k] = true;
    r.modes.push_back(m);
  }
  for (const std::string& e : expected) {
    bool seen = false;
    for (ModeCheck& m : r.modes)
      if (m.label == e && !seen) m.expected = true, seen = true;  // the largest peak of that mode
    if (seen) continue;
    const DirectMode& d =
        *std::find_if(direct.begin(), direct.end(), [&](const DirectMode& dm) { return dm.label == e; });
    ModeCheck m = check_of(d);
    m.expected = true;
    m.note = "expected, but no spectral peak above " + number_text(o.peak_threshold, 6) + " x the largest";
    r.modes.push_back(m);
  }
  // A check that has nothing to check is no pass: a record that never moved (a run that excited
  // nothing), or one whose spectrum matched no mode while none was expected.
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  if (!(*hi - *lo > kStillRecord * std::max(std::abs(*lo), std::abs(*hi))))
    r.note = "nothing moved: the record is constant (" + number_text(*lo, 6) + ") over its " +
             number_text(r.record_length, 6) + " s";
  else if (r.modes.empty())
    r.note = "no mode matched: no spectral peak above " + number_text(o.peak_threshold, 6) +
             " x the largest and no expected mode";
  r.passed = r.failures() == 0 && r.note.empty();
  return r;
}

}  // namespace monotower::spectral
