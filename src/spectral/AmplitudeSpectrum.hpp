#pragma once
// =====================================================================================================
// Spectral identification, stage 1: the one-sided amplitude spectrum of a sampled record and its peaks.
//
// TAKES   a real record x_n = x(n dt), n = 0..N-1 (e.g. a tower-tip displacement after a free decay),
//         the constant sampling interval dt [s], a window ("hann" or "rectangular") and a zero-padding
//         factor p (the DFT length is M = p N).
// GIVES   the amplitude spectrum A(f_k) on f_k = k / (M dt), k = 0..M/2 [Hz], in the units of x, and
//         its peaks refined between grid points.
//
// ALGORITHM
//   1. Remove the mean, multiply by the window w_n (periodic Hann w_n = (1 - cos(2 pi n / N)) / 2, or
//      w_n = 1), append (p - 1) N zeros and take the real-to-complex DFT X_k (FFTW3, FFTW_ESTIMATE).
//   2. Scale by the coherent gain: A_k = 2 |X_k| / sum_n w_n (|X_k| / sum_n w_n at k = 0 and at M/2).
//      A sinusoid a cos(2 pi f t + phi) with an integer number of periods in the record then gives a
//      peak of exactly a at f.
//   3. Peaks: local maxima (A_{k-1} < A_k >= A_{k+1}) above `relative_threshold` x max_k A_k; of two
//      peaks closer than `min_separation_hz` the smaller is dropped.
//   4. Refinement: a parabola through the three grid points around each maximum, fitted to ln A
//      (Gaussian interpolation, the default: exact for a Gaussian lobe, close to the Hann lobe) or to A
//      itself; its vertex gives the refined frequency and amplitude.
//
// RESOLUTION  The spectral resolution is the bin width 1 / (N dt) (one over the record length); zero
//   padding only interpolates between bins (grid spacing 1 / (M dt) = bin / p). A Hann window separates
//   two equal sinusoids about two bins apart; for refinement to a tenth of a bin, keep them >= 4 bins
//   apart, i.e. a record of at least 4 / delta_f.
//
// Errors: monotower::InputError for an empty record, dt <= 0 or not finite, an unknown window or a
// zero-padding factor < 1. Plan creation in FFTW is not thread-safe: call from one thread at a time.
// =====================================================================================================
#include <string>
#include <vector>

namespace monotower::spectral {

struct SpectrumOptions {
  std::string window = "hann";  ///< "hann" (periodic Hann) or "rectangular"
  int zero_padding = 4;         ///< DFT length = zero_padding x record length (>= 1)
};

struct Spectrum {
  std::vector<double> frequency;  ///< Hz, k / (M dt), k = 0..M/2
  std::vector<double> amplitude;  ///< units of the signal (one-sided, coherent-gain corrected)
  double bin_width = 0.0;         ///< Hz, 1 / (N dt): the resolution (one over the record length)
  double grid_spacing = 0.0;      ///< Hz, 1 / (M dt) = bin_width / zero_padding
};

/// The window w_n, n = 0..n-1, that amplitude_spectrum applies ("hann": periodic Hann; "rectangular": 1).
/// Throws InputError for another name.
std::vector<double> spectral_window(const std::string& name, std::size_t n);

/// One-sided amplitude spectrum of x sampled at dt [s]. Throws InputError on bad input.
Spectrum amplitude_spectrum(const std::vector<double>& x, double dt, const SpectrumOptions& options = {});

enum class PeakInterpolation {
  gaussian,   ///< parabola through ln A at the three grid points around the maximum
  parabolic,  ///< parabola through A itself
};

struct SpectralPeak {
  double frequency = 0.0;      ///< Hz, refined between grid points
  double raw_frequency = 0.0;  ///< Hz, the grid point of the local maximum
  double amplitude = 0.0;      ///< units of the signal, at the refined frequency
};

/// Peaks of `spectrum` above relative_threshold x (largest amplitude), at least min_separation_hz
/// apart, refined by `interpolation`; sorted by decreasing amplitude. The first and last grid points
/// (0 Hz and Nyquist) are never peaks. Throws InputError for a threshold outside [0, 1) or a negative
/// separation.
std::vector<SpectralPeak> find_peaks(const Spectrum& spectrum, double relative_threshold = 0.01,
                                     double min_separation_hz = 0.0,
                                     PeakInterpolation interpolation = PeakInterpolation::gaussian);

}  // namespace monotower::spectral
