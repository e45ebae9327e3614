// The FFT's allowance on a damped mode; see PeakAllowance.hpp for the derivation.
#include "spectral/PeakAllowance.hpp"

#include <cmath>
#include <complex>
#include <limits>
#include <numeric>

#include "core/Constants.hpp"

namespace monotower::spectral {
namespace {

/// G(sigma, nu) of the banner: the windowed, decaying phasor summed over the record (nu in Hz).
std::complex<double> lobe(const std::vector<double>& w, double dt, double sigma, double nu) {
  const std::complex<double> step = std::exp(std::complex<double>(-sigma * dt, -2.0 * kPi * nu * dt));
  std::complex<double> z = 1.0, sum = 0.0;
  for (std::size_t n = 0; n < w.size(); ++n) {
    sum += w[n] * z;
    z *= step;
  }
  return sum / std::accumulate(w.begin(), w.end(), 0.0);
}

/// kappa = -|G|''(0) / |G|(0) per bin^2, by a central difference over +-h bins (|G| is even in nu).
double relative_curvature(const std::vector<double>& w, double dt, double sigma, double bin, double h) {
  const double top = std::abs(lobe(w, dt, sigma, 0.0));
  const double side = std::abs(lobe(w, dt, sigma, h * bin));
  return 2.0 * (top - side) / (h * h * top);
}

}  // namespace

PeakAllowance fft_peak_allowance(const std::vector<double>& window, double dt,
                                 const std::vector<LobeMode>& modes, std::size_t k, double fraction) {
  PeakAllowance a;
  const double bin = 1.0 / (double(window.size()) * dt);
  constexpr double h = 0.05;  // bins: well inside every main lobe (an undamped Hann lobe is +-2 bins)
  const LobeMode& m = modes.at(k);
  const double sigma = std::max(m.decay, 0.0);
  const double kappa0 = relative_curvature(window, dt, 0.0, bin, h);
  const double kappa = relative_curvature(window, dt, sigma, bin, h);
  if (!(kappa > 0.0) || !(m.amplitude > 0.0)) {
    a.width_ratio = a.leakage_bins = a.allowed_bins = std::numeric_limits<double>::infinity();
    return a;
  }
  a.width_ratio = std::sqrt(kappa0 / kappa);
  // I'(f_k) of the other modes and of every mirror image, per bin; the own lobe's |G_k''(0)| per bin^2.
  auto interference = [&](double f) {
    std::complex<double> sum = 0.0;
    for (std::size_t j = 0; j < modes.size(); ++j) {
      const double sj = std::max(modes[j].decay, 0.0);
      if (j != k) sum += modes[j].amplitude * lobe(window, dt, sj, f - modes[j].frequency);
      sum += modes[j].amplitude * lobe(window, dt, sj, f + modes[j].frequency);
    }
    return sum;
  };
  const std::complex<double> slope =
      (interference(m.frequency + h * bin) - interference(m.frequency - h * bin)) / (2.0 * h);
  const double own_curvature = m.amplitude * kappa * std::abs(lobe(window, dt, sigma, 0.0));
  a.leakage_bins = std::abs(slope) / own_curvature;
  a.allowed_bins = fraction * a.width_ratio + a.leakage_bins;
  return a;
}

}  // namespace monotower::spectral
