// One-sided amplitude spectrum with FFTW3 and peak refinement; see AmplitudeSpectrum.hpp.
#include "spectral/AmplitudeSpectrum.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <memory>
#include <numeric>
#include <sstream>

#include "core/Constants.hpp"
#include "core/Errors.hpp"
#include "spectral/CheckRecord.hpp"

namespace monotower::spectral {
namespace {

struct FftwFree {
  void operator()(void* p) const { fftw_free(p); }
};
struct FftwPlanDestroy {
  void operator()(fftw_plan_s* p) const { fftw_destroy_plan(p); }
};

}  // namespace

std::vector<double> spectral_window(const std::string& name, std::size_t n) {
  std::vector<double> w(n, 1.0);
  if (name == "hann") {
    // Periodic ("DFT-even") Hann: its coherent gain is exactly 1/2 and a sinusoid on an integer number
    // of periods leaks into the two neighbouring bins only.
    for (std::size_t i = 0; i < n; ++i) w[i] = 0.5 - 0.5 * std::cos(2.0 * kPi * double(i) / double(n));
  } else if (name != "rectangular") {
    throw InputError("amplitude_spectrum: window = \"" + name + "\": must be \"hann\" or \"rectangular\"");
  }
  return w;
}

Spectrum amplitude_spectrum(const std::vector<double>& x, double dt, const SpectrumOptions& options) {
  detail::check_record(x, dt, 2, "amplitude_spectrum");
  if (options.zero_padding < 1)
    throw InputError("amplitude_spectrum: zero_padding = " + std::to_string(options.zero_padding) +
                     ": must be an integer >= 1");
  const std::size_t n = x.size();
  const std::size_t m = n * std::size_t(options.zero_padding);
  if (m > std::size_t(std::numeric_limits<int>::max()))
    throw InputError("amplitude_spectrum: record x zero_padding = " + std::to_string(m) +
                     " samples: must fit in an int (FFTW)");
  const std::vector<double> w = spectral_window(options.window, n);
  const double mean = std::accumulate(x.begin(), x.end(), 0.0) / double(n);
  const double window_sum = std::accumulate(w.begin(), w.end(), 0.0);

  std::unique_ptr<double, FftwFree> in(static_cast<double*>(fftw_malloc(sizeof(double) * m)));
  std::unique_ptr<fftw_complex, FftwFree> out(
      static_cast<fftw_complex*>(fftw_malloc(sizeof(fftw_complex) * (m / 2 + 1))));
  if (!in || !out) throw std::bad_alloc();
  // Plan before filling: FFTW_ESTIMATE does not touch the arrays, but other flags would.
  std::unique_ptr<fftw_plan_s, FftwPlanDestroy> plan(
      fftw_plan_dft_r2c_1d(int(m), in.get(), out.get(), FFTW_ESTIMATE));
  if (!plan) throw std::runtime_error("amplitude_spectrum: FFTW could not make a plan");
  for (std::size_t i = 0; i < n; ++i) in.get()[i] = (x[i] - mean) * w[i];
  std::fill(in.get() + n, in.get() + m, 0.0);
  fftw_execute(plan.get());

  Spectrum s;
  const std::size_t k_count = m / 2 + 1;
  s.frequency.resize(k_count);
  s.amplitude.resize(k_count);
  s.bin_width = 1.0 / (double(n) * dt);
  s.grid_spacing = 1.0 / (double(m) * dt);
  for (std::size_t k = 0; k < k_count; ++k) {
    const std::complex<double> xk(out.get()[k][0], out.get()[k][1]);
    const bool single = (k == 0) || (m % 2 == 0 && k == m / 2);  // DC and Nyquist have no mirror
    s.frequency[k] = double(k) * s.grid_spacing;
    s.amplitude[k] = (single ? 1.0 : 2.0) * std::abs(xk) / window_sum;
  }
  return s;
}

std::vector<SpectralPeak> find_peaks(const Spectrum& spectrum, double relative_threshold,
                                     double min_separation_hz, PeakInterpolation interpolation) {
  if (!(relative_threshold >= 0.0 && relative_threshold < 1.0)) {
    std::ostringstream message;
    message << "find_peaks: relative_threshold = " << relative_threshold << ": must be in [0, 1)";
    throw InputError(message.str());
  }
  if (!(min_separation_hz >= 0.0)) {
    std::ostringstream message;
    message << "find_peaks: min_separation_hz = " << min_separation_hz << ": must be >= 0";
    throw InputError(message.str());
  }
  const std::vector<double>& a = spectrum.amplitude;
  if (a.size() != spectrum.frequency.size())
    throw InputError("find_peaks: the spectrum has different numbers of frequencies and amplitudes");
  std::vector<SpectralPeak> peaks;
  if (a.size() < 3) return peaks;
  const double floor = relative_threshold * *std::max_element(a.begin(), a.end());
  const double h = spectrum.frequency[1] - spectrum.frequency[0];

  for (std::size_t k = 1; k + 1 < a.size(); ++k) {
    if (!(a[k] > a[k - 1] && a[k] >= a[k + 1] && a[k] > floor)) continue;
    // Vertex of the parabola through (-1, alpha), (0, beta), (1, gamma): offset p in grid points.
    double alpha = a[k - 1], beta = a[k], gamma = a[k + 1];
    if (interpolation == PeakInterpolation::gaussian) {
      const double tiny = std::numeric_limits<double>::min();
      alpha = std::log(std::max(alpha, tiny));
      beta = std::log(beta);
      gamma = std::log(std::max(gamma, tiny));
    }
    const double curvature = alpha - 2.0 * beta + gamma;  // < 0 at a strict maximum
    const double p = curvature < 0.0 ? std::clamp(0.5 * (alpha - gamma) / curvature, -0.5, 0.5) : 0.0;
    const double top = beta - 0.25 * (alpha - gamma) * p;
    SpectralPeak peak;
    peak.raw_frequency = spectrum.frequency[k];
    peak.frequency = spectrum.frequency[k] + p * h;
    peak.amplitude = interpolation == PeakInterpolation::gaussian ? std::exp(top) : top;
    peaks.push_back(peak);
  }
  std::stable_sort(peaks.begin(), peaks.end(),
                   [](const SpectralPeak& l, const SpectralPeak& r) { return l.amplitude > r.amplitude; });
  if (min_separation_hz > 0.0) {
    std::vector<SpectralPeak> kept;
    for (const SpectralPeak& peak : peaks) {
      const bool close = std::any_of(kept.begin(), kept.end(), [&](const SpectralPeak& q) {
        return std::abs(q.frequency - peak.frequency) < min_separation_hz;
      });
      if (!close) kept.push_back(peak);
    }
    peaks.swap(kept);
  }
  return peaks;
}

}  // namespace monotower::spectral
