// Tests of src/spectral: amplitude spectrum and peaks, matrix pencil, logarithmic decrement.
//
// Reference for every case: synthetic records built here in closed form,
//     x(t) = sum_i A_i exp(-zeta_i omega_i t) cos(omega_d,i t + phi_i),  omega_d = omega sqrt(1 - zeta^2),
// whose damped frequencies f_d = omega_d / (2 pi), damping ratios, amplitudes and phases are known
// exactly; "40 dB" adds white Gaussian noise of rms = rms(x) / 100 (std::mt19937, fixed seed).
// Sampling: dt = 0.05 s (20 Hz), the rate of the simulator's tower-tip output.
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/Constants.hpp"
#include "core/Errors.hpp"
#include "spectral/AmplitudeSpectrum.hpp"
#include "spectral/LogDecrement.hpp"
#include "spectral/MatrixPencil.hpp"

using namespace monotower::spectral;
using monotower::kPi;

namespace {

constexpr double kDt = 0.05;  // s

// Tolerances of the brief, named once.
constexpr double kRawPeakBins = 0.5;             // FFT peak before refinement: half a bin (4x zero padding)
constexpr double kRefinedPeakBins = 0.1;         // after Gaussian refinement: a tenth of a bin
constexpr double kPencilFreqRelTol = 1e-6;       // matrix pencil, noise-free
constexpr double kPencilFreqRelTolNoisy = 1e-4;  // matrix pencil, 40 dB SNR
// damping ratios, noise-free: the pencil recovers them to round-off (measured <= 4.3e-12 over the cases
// below) and the log decrement of a clean decay exactly (2e-16); the issue (25) found 2 % here.
constexpr double kDampingRelTol = 1e-9;
constexpr double kLogDecrementRelTol = 1e-12;
constexpr double kLogDecrementRippleTol = 5e-3;  // with a weak faster mode: its ripple (measured 3.2e-3)
constexpr double kAmplitudeRelTol = 0.01;        // amplitude of a pure sinusoid from the spectrum

struct Mode {
  double frequency;  // Hz, damped
  double damping;    // zeta
  double amplitude;
  double phase;  // rad
};

std::vector<double> record(const std::vector<Mode>& modes, double duration, double snr_db = 0.0,
                           unsigned seed = 7u, double offset = 0.0) {
  const auto n = std::size_t(std::llround(duration / kDt));
  std::vector<double> x(n, offset);
  for (const Mode& m : modes) {
    const double wd = 2.0 * kPi * m.frequency;
    const double sigma = m.damping * wd / std::sqrt(1.0 - m.damping * m.damping);  // zeta omega_n
    for (std::size_t i = 0; i < n; ++i) {
      const double t = double(i) * kDt;
      x[i] += m.amplitude * std::exp(-sigma * t) * std::cos(wd * t + m.phase);
    }
  }
  if (snr_db > 0.0) {
    double power = 0.0;
    for (double v : x) power += (v - offset) * (v - offset);
    const double noise_rms = std::sqrt(power / double(n) / std::pow(10.0, snr_db / 10.0));
    std::mt19937 generator(seed);
    std::normal_distribution<double> normal(0.0, noise_rms);
    for (double& v : x) v += normal(generator);
  }
  return x;
}

// Two well-separated modes, like the first two bending modes of a monotower, with typical damping.
const std::vector<Mode> kDamped = {{0.35, 0.01, 1.0, 0.3}, {1.7, 0.02, 0.3, -1.1}};
// The same, lightly damped. (1) A Hann window weights the middle of the record: a mode that has died out
// by then (kDamped's 1.7-Hz mode lives ~5 s) is lost in a 200-s spectrum. (2) With noise, the
// Cramer-Rao bound on f scales with (decay time)^(-3/2): for kDamped's 1.7-Hz mode at 40 dB it is
// ~5e-5 relative, too close to the 1e-4 tolerance; here it is ~1e-6.
const std::vector<Mode> kLight = {{0.35, 0.002, 1.0, 0.3}, {1.7, 0.001, 0.3, -1.1}};
// A close pair 2 % apart (delta f = 0.01 Hz), lightly damped: the half-power bandwidth 2 zeta f
// (0.001-0.0015 Hz) must stay well below delta f, or no spectrum of any length separates them.
const std::vector<Mode> kClosePair = {{0.50, 0.001, 1.0, 0.2}, {0.51, 0.0015, 0.7, 1.0}};

/// The peak nearest to f.
const SpectralPeak& nearest(const std::vector<SpectralPeak>& peaks, double f) {
  REQUIRE_FALSE(peaks.empty());
  const SpectralPeak* best = &peaks.front();
  for (const SpectralPeak& p : peaks)
    if (std::abs(p.frequency - f) < std::abs(best->frequency - f)) best = &p;
  return *best;
}

/// The modal estimate nearest to f.
const ModalEstimate& nearest(const std::vector<ModalEstimate>& modes, double f) {
  REQUIRE_FALSE(modes.empty());
  const ModalEstimate* best = &modes.front();
  for (const ModalEstimate& m : modes)
    if (std::abs(m.frequency - f) < std::abs(best->frequency - f)) best = &m;
  return *best;
}

double rel(double estimate, double exact) { return std::abs(estimate - exact) / std::abs(exact); }

/// Checks the FFT peaks of `modes` in x: one peak per mode, raw and refined within their bin limits.
void check_spectrum_peaks(const std::vector<Mode>& modes, const std::vector<double>& x) {
  const Spectrum s = amplitude_spectrum(x, kDt);
  const double record_length = double(x.size()) * kDt;
  CHECK(s.bin_width == Approx(1.0 / record_length).epsilon(1e-12));
  CHECK(s.grid_spacing == Approx(s.bin_width / 4.0).epsilon(1e-12));
  // Threshold 5 % of the largest peak and peaks >= 2 bins apart: Hann sidelobes (< -31 dB) and the
  // noise floor stay out.
  const std::vector<SpectralPeak> peaks = find_peaks(s, 0.05, 2.0 * s.bin_width);
  REQUIRE(peaks.size() == modes.size());
  for (const Mode& m : modes) {
    const SpectralPeak& p = nearest(peaks, m.frequency);
    CAPTURE(m.frequency, p.raw_frequency, p.frequency, s.bin_width);
    CHECK(std::abs(p.raw_frequency - m.frequency) / s.bin_width <= kRawPeakBins);
    CHECK(std::abs(p.frequency - m.frequency) / s.bin_width <= kRefinedPeakBins);
  }
}

}  // namespace

// Reference: closed form; a sinusoid a cos(2 pi f t + phi) with an integer number of periods in the
// record gives a one-sided, coherent-gain-corrected peak of exactly a at f (to rounding with Hann; the
// rectangular window's peak also picks up the far leakage of the mirror at -f). Tolerance: 1 % on the
// amplitude, the raw peak on the exact frequency to 1e-9 Hz, the refined one within a tenth of a bin.
TEST_CASE("amplitude_spectrum: a pure sinusoid on whole periods peaks at its amplitude", "[spectral][fft]") {
  const double a = 2.5, f = 0.75;                                                 // 75 periods in 100 s
  const std::vector<double> x = record({{f, 0.0, a, 0.4}}, 100.0, 0.0, 7u, 3.0);  // with a 3.0 offset
  for (const char* window : {"hann", "rectangular"}) {
    SpectrumOptions options;
    options.window = window;
    const Spectrum s = amplitude_spectrum(x, kDt, options);
    const std::vector<SpectralPeak> peaks = find_peaks(s, 0.05);
    REQUIRE_FALSE(peaks.empty());
    CAPTURE(window, peaks.front().raw_frequency, peaks.front().amplitude);
    CHECK(std::abs(peaks.front().raw_frequency - f) < 1e-9);
    CHECK(std::abs(peaks.front().frequency - f) / s.bin_width <= kRefinedPeakBins);
    CHECK(rel(peaks.front().amplitude, a) <= kAmplitudeRelTol);
    CHECK(s.amplitude[0] < 1e-9 * a);  // the mean (offset) is removed
  }
}

// Reference: closed form. A sinusoid between grid points (0.7537 Hz, 75.37 periods): the Hann
// main lobe is sampled off its top; the refined amplitude is still within 1 %, the refined frequency
// within a tenth of a bin.
TEST_CASE("find_peaks: a sinusoid between grid points, refined", "[spectral][fft]") {
  const double a = 1.3, f = 0.7537;
  const Spectrum s = amplitude_spectrum(record({{f, 0.0, a, -0.7}}, 100.0), kDt);
  for (PeakInterpolation method : {PeakInterpolation::gaussian, PeakInterpolation::parabolic}) {
    const std::vector<SpectralPeak> peaks = find_peaks(s, 0.05, 0.0, method);
    REQUIRE(peaks.size() == 1);
    CAPTURE(int(method), peaks.front().frequency, peaks.front().amplitude);
    CHECK(std::abs(peaks.front().raw_frequency - f) / s.bin_width <= kRawPeakBins);
    CHECK(std::abs(peaks.front().frequency - f) / s.bin_width <= kRefinedPeakBins);
    CHECK(rel(peaks.front().amplitude, a) <= kAmplitudeRelTol);
  }
}

// Reference: the exact damped frequencies of kLight. Record 200 s (bin 0.005 Hz; the modes are
// 270 bins apart). Tolerance: half a bin raw, a tenth of a bin refined, with and without 40 dB noise.
TEST_CASE("amplitude_spectrum: two separated decaying modes", "[spectral][fft]") {
  SECTION("noise-free") { check_spectrum_peaks(kLight, record(kLight, 200.0)); }
  SECTION("40 dB SNR") { check_spectrum_peaks(kLight, record(kLight, 200.0, 40.0)); }
}

// Reference: the exact damped frequencies of kClosePair (2 % apart, delta f = 0.01 Hz). The FFT
// resolution is one bin = 1 / record; a Hann main lobe is +-2 bins wide, so for two separate peaks,
// each refined to a tenth of a bin without the other's lobe biasing it, the pair must be >= 4 bins
// apart: record >= 4 / delta f = 400 s. 600 s gives 6 bins. Tolerance as above. A 100-s record (pair
// one bin apart) shows the limit: a single merged peak.
TEST_CASE("amplitude_spectrum: a close pair 2 % apart needs a record >= 4 / delta f", "[spectral][fft]") {
  SECTION("noise-free, 600 s") { check_spectrum_peaks(kClosePair, record(kClosePair, 600.0)); }
  SECTION("40 dB SNR, 600 s") { check_spectrum_peaks(kClosePair, record(kClosePair, 600.0, 40.0)); }
  SECTION("100 s is too short") {
    const Spectrum s = amplitude_spectrum(record(kClosePair, 100.0), kDt);
    const std::vector<SpectralPeak> peaks = find_peaks(s, 0.05, 2.0 * s.bin_width);
    int in_band = 0;
    for (const SpectralPeak& p : peaks) in_band += (p.frequency > 0.48 && p.frequency < 0.53) ? 1 : 0;
    CHECK(in_band == 1);
  }
}

// Reference: the exact modes of kDamped. A 15-s record: 5 periods of the 0.35-Hz mode (an FFT of
// it has 0.067-Hz bins). Noise-free, the pencil is exact to rounding.
// Tolerance: frequency 1e-6 relative, damping 1e-9, amplitude 1e-4 and phase 1e-4 rad (measured ~1e-10).
TEST_CASE("matrix_pencil: noise-free separated modes from a short record", "[spectral][pencil]") {
  const std::vector<ModalEstimate> modes = matrix_pencil(record(kDamped, 15.0), kDt);
  REQUIRE(modes.size() == kDamped.size());
  CHECK(modes[0].amplitude > modes[1].amplitude);  // sorted by amplitude
  for (const Mode& m : kDamped) {
    const ModalEstimate& e = nearest(modes, m.frequency);
    CAPTURE(m.frequency, e.frequency, e.damping_ratio, e.amplitude, e.phase);
    CHECK(rel(e.frequency, m.frequency) <= kPencilFreqRelTol);
    CHECK(rel(e.natural_frequency, m.frequency / std::sqrt(1.0 - m.damping * m.damping)) <=
          kPencilFreqRelTol);
    CHECK(rel(e.damping_ratio, m.damping) <= kDampingRelTol);
    CHECK(rel(e.amplitude, m.amplitude) <= 1e-4);
    CHECK(std::abs(e.phase - m.phase) <= 1e-4);
  }
}

// Reference: the exact modes of kClosePair. A 60-s record: delta f x record = 0.6 bins, which no
// spectrum separates; the pencil has no such limit. Tolerance: frequency 1e-6 relative, damping 1e-9.
// Also the order given explicitly (4 = two conjugate pairs).
TEST_CASE("matrix_pencil: noise-free close pair below the FFT resolution", "[spectral][pencil]") {
  const std::vector<double> x = record(kClosePair, 60.0);
  PencilOptions given;
  given.order = 4;
  for (const PencilOptions& options : {PencilOptions{}, given}) {
    const std::vector<ModalEstimate> modes = matrix_pencil(x, kDt, options);
    REQUIRE(modes.size() == kClosePair.size());
    for (const Mode& m : kClosePair) {
      const ModalEstimate& e = nearest(modes, m.frequency);
      CAPTURE(options.order, m.frequency, e.frequency, e.damping_ratio, e.amplitude);
      CHECK(rel(e.frequency, m.frequency) <= kPencilFreqRelTol);
      CHECK(rel(e.damping_ratio, m.damping) <= kDampingRelTol);
      CHECK(rel(e.amplitude, m.amplitude) <= 1e-4);
    }
  }
}

// Reference: the exact modes; 40 dB SNR (fixed seeds). Records 200 s (separated) and 600 s (close
// pair), 4000 and 12000 samples (the latter decimated by 3 with max_frequency = 1 Hz). The
// Cramer-Rao bound on f at this SNR and length is ~1e-6 relative; tolerance 1e-4 on the frequency,
// and 10 % on the damping (not a requirement of the brief: a regression guard; measured < 1 %).
TEST_CASE("matrix_pencil: modes in 40 dB noise", "[spectral][pencil]") {
  struct Case {
    const char* name;
    const std::vector<Mode>* modes;
    double duration;
    double max_frequency;
  };
  for (const Case& c :
       {Case{"separated", &kLight, 200.0, 0.0}, Case{"close pair", &kClosePair, 600.0, 1.0}}) {
    for (unsigned seed : {7u, 8u, 9u}) {
      PencilOptions options;
      options.max_frequency = c.max_frequency;
      const std::vector<ModalEstimate> modes =
          matrix_pencil(record(*c.modes, c.duration, 40.0, seed), kDt, options);
      REQUIRE(modes.size() >= c.modes->size());
      for (const Mode& m : *c.modes) {
        const ModalEstimate& e = nearest(modes, m.frequency);
        CAPTURE(c.name, seed, m.frequency, e.frequency, e.damping_ratio, e.amplitude);
        CHECK(rel(e.frequency, m.frequency) <= kPencilFreqRelTolNoisy);
        CHECK(rel(e.damping_ratio, m.damping) <= 0.10);
      }
      // The modes come first by amplitude, before anything the noise made.
      for (std::size_t i = 0; i < c.modes->size(); ++i) {
        CAPTURE(c.name, seed, i, modes[i].frequency);
        CHECK(std::abs(modes[i].frequency - (*c.modes)[i].frequency) < 0.001);
      }
    }
  }
}

// Reference: the exact modes of kWithPair: a separated mode and the close pair 2 % apart in one record
// (the situation of a monotower's tip: T_c1, T_c2 close, the next mode well apart), 600 s (the pair 6
// bins apart). Tolerances of the brief: FFT half a bin raw, a tenth of a bin refined (with and without
// 40 dB noise); the pencil (decimated by 3 with max_frequency = 1 Hz) 1e-6 relative and damping 2 %
// noise-free, 1e-4 with noise.
TEST_CASE("spectral: a sum of decaying modes with a close pair among them", "[spectral][fft][pencil]") {
  const std::vector<Mode> kWithPair = {{0.35, 0.002, 0.6, 0.3}, kClosePair[0], kClosePair[1]};
  SECTION("FFT, noise-free") { check_spectrum_peaks(kWithPair, record(kWithPair, 600.0)); }
  SECTION("FFT, 40 dB SNR") { check_spectrum_peaks(kWithPair, record(kWithPair, 600.0, 40.0)); }
  PencilOptions options;
  options.max_frequency = 1.0;
  SECTION("pencil, noise-free") {
    const std::vector<ModalEstimate> modes = matrix_pencil(record(kWithPair, 600.0), kDt, options);
    REQUIRE(modes.size() == kWithPair.size());
    for (const Mode& m : kWithPair) {
      const ModalEstimate& e = nearest(modes, m.frequency);
      CAPTURE(m.frequency, e.frequency, e.damping_ratio);
      CHECK(rel(e.frequency, m.frequency) <= kPencilFreqRelTol);
      CHECK(rel(e.damping_ratio, m.damping) <= kDampingRelTol);
    }
  }
  SECTION("pencil, 40 dB SNR") {
    const std::vector<ModalEstimate> modes = matrix_pencil(record(kWithPair, 600.0, 40.0), kDt, options);
    REQUIRE(modes.size() >= kWithPair.size());
    for (const Mode& m : kWithPair) {
      const ModalEstimate& e = nearest(modes, m.frequency);
      CAPTURE(m.frequency, e.frequency, e.damping_ratio);
      CHECK(rel(e.frequency, m.frequency) <= kPencilFreqRelTolNoisy);
    }
  }
}

// Reference: the exact modes of kDamped. A 1200-s record at 20 Hz (24000 samples): with
// max_frequency = 2 Hz the pencil decimates by 2 (decimated Nyquist 5 Hz >= 2 x 2 Hz) and keeps the
// first 4000 decimated samples (400 s); with 0.8 Hz by 6 (the 1.7-Hz mode, attenuated and aliased,
// is fitted but not reported). Tolerance: frequency 1e-6 relative, damping 1e-9; run time < 1 s
// (measured ~0.1 s).
TEST_CASE("matrix_pencil: a 1200-s record at 20 Hz is decimated and fast", "[spectral][pencil]") {
  const std::vector<double> x = record(kDamped, 1200.0);
  REQUIRE(x.size() == 24000);
  SECTION("max_frequency 2 Hz: both modes") {
    PencilOptions options;
    options.max_frequency = 2.0;
    const auto start = std::chrono::steady_clock::now();
    const std::vector<ModalEstimate> modes = matrix_pencil(x, kDt, options);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    CAPTURE(seconds);
#ifdef NDEBUG
    CHECK(seconds < 1.0);  // optimised build (Release defines NDEBUG)
#else
    CHECK(seconds < 10.0);  // -O0 with Eigen's assertions: measured ~1 s
#endif
    REQUIRE(modes.size() == kDamped.size());
    for (const Mode& m : kDamped) {
      const ModalEstimate& e = nearest(modes, m.frequency);
      CAPTURE(m.frequency, e.frequency, e.damping_ratio, e.amplitude);
      CHECK(rel(e.frequency, m.frequency) <= kPencilFreqRelTol);
      CHECK(rel(e.damping_ratio, m.damping) <= kDampingRelTol);
      CHECK(rel(e.amplitude, m.amplitude) <= 1e-4);
    }
  }
  SECTION("max_frequency 0.8 Hz: the first mode only") {
    PencilOptions options;
    options.max_frequency = 0.8;
    const std::vector<ModalEstimate> modes = matrix_pencil(x, kDt, options);
    REQUIRE(modes.size() == 1);
    CAPTURE(modes[0].frequency, modes[0].damping_ratio, modes[0].amplitude);
    CHECK(rel(modes[0].frequency, kDamped[0].frequency) <= kPencilFreqRelTol);
    CHECK(rel(modes[0].damping_ratio, kDamped[0].damping) <= kDampingRelTol);
  }
}

// Reference: delta = 2 pi zeta / sqrt(1 - zeta^2) exactly for x = a exp(-zeta omega t) cos(omega_d t).
// One mode, 0.4 Hz, zeta = 2 %, 100 s (40 cycles; the fit stops at 5 % of the first amplitude).
// Tolerance: 1e-12 on zeta (measured 2e-16: the peaks of a clean decay give delta exactly), also with a
// static offset (cancelled by the max-min cycle amplitudes); with a weak faster mode (its ripple is skipped,
// what it leaves in the peaks is measured 3.2e-3) 5e-3.
TEST_CASE("log_decrement: damping of a single decaying sinusoid", "[spectral][logdec]") {
  const Mode m{0.4, 0.02, 1.0, 0.5};
  SECTION("plain") {
    const LogDecrementResult r = log_decrement(record({m}, 100.0), kDt);
    CAPTURE(r.damping_ratio, r.log_decrement, r.frequency, r.cycles);
    CHECK(rel(r.damping_ratio, m.damping) <= kLogDecrementRelTol);
    CHECK(rel(r.log_decrement, 2.0 * kPi * m.damping / std::sqrt(1.0 - m.damping * m.damping)) <=
          kLogDecrementRelTol);
    CHECK(rel(r.frequency, m.frequency) <= 1e-3);
    CHECK(r.cycles >= 10);
    CHECK(log_decrement_damping(record({m}, 100.0), kDt) == r.damping_ratio);
  }
  SECTION("with a static offset") {
    const double zeta = log_decrement_damping(record({m}, 100.0, 0.0, 7u, 5.0), kDt);
    CAPTURE(zeta);
    CHECK(rel(zeta, m.damping) <= kLogDecrementRelTol);
  }
  SECTION("with 40 dB noise (a regression guard, tolerance 5 %)") {
    // The floor at 5 % of the first cycle keeps the noise-dominated tail out; the bias left is the
    // noise lifting the smallest peaks (measured about -2 %).
    for (unsigned seed : {7u, 8u, 9u}) {
      const double zeta = log_decrement_damping(record({m}, 100.0, 40.0, seed), kDt);
      CAPTURE(seed, zeta);
      CHECK(rel(zeta, m.damping) <= 0.05);
    }
  }
  SECTION("with a weak faster mode") {
    const double zeta = log_decrement_damping(record({m, {2.3, 0.01, 0.05, 0.0}}, 100.0), kDt);
    CAPTURE(zeta);
    CHECK(rel(zeta, m.damping) <= kLogDecrementRippleTol);
  }
}

// Reference: the rules of the headers. Bad input throws monotower::InputError, never aborts.
TEST_CASE("spectral: bad input throws InputError", "[spectral][errors]") {
  using monotower::InputError;
  const std::vector<double> empty;
  const std::vector<double> x = record(kDamped, 20.0);
  std::vector<double> with_nan = x;
  with_nan[10] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(amplitude_spectrum(empty, kDt), InputError);
  CHECK_THROWS_AS(amplitude_spectrum(x, 0.0), InputError);
  CHECK_THROWS_AS(amplitude_spectrum(x, -kDt), InputError);
  CHECK_THROWS_AS(amplitude_spectrum(with_nan, kDt), InputError);
  CHECK_THROWS_AS(amplitude_spectrum(x, kDt, SpectrumOptions{"hamming", 4}), InputError);
  CHECK_THROWS_AS(amplitude_spectrum(x, kDt, SpectrumOptions{"hann", 0}), InputError);
  const Spectrum s = amplitude_spectrum(x, kDt);
  CHECK_THROWS_AS(find_peaks(s, 1.5), InputError);
  CHECK_THROWS_AS(find_peaks(s, 0.01, -1.0), InputError);
  CHECK_THROWS_AS(matrix_pencil(empty, kDt), InputError);
  CHECK_THROWS_AS(matrix_pencil(x, 0.0), InputError);
  CHECK_THROWS_AS(matrix_pencil({1.0, 2.0, 3.0}, kDt), InputError);
  PencilOptions too_many;
  too_many.order = 1000;
  CHECK_THROWS_AS(matrix_pencil(x, kDt, too_many), InputError);
  PencilOptions negative;
  negative.max_frequency = -1.0;
  CHECK_THROWS_AS(matrix_pencil(x, kDt, negative), InputError);
  CHECK_THROWS_AS(log_decrement_damping(empty, kDt), InputError);
  CHECK_THROWS_AS(log_decrement_damping(x, -1.0), InputError);
  CHECK_THROWS_AS(log_decrement_damping(record({{0.4, 0.02, 1.0, 0.0}}, 4.0), kDt),
                  InputError);                                       // < 3 cycles
  CHECK(matrix_pencil(std::vector<double>(100, 0.0), kDt).empty());  // nothing to find, no error
}
