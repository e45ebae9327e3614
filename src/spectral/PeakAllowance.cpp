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
  // The record's spectrum near f_k is S = A_k L(nu) + sum_j I_j(nu), L = G(sigma_k, nu), nu = f - f_k; the
  // peak of |S|^2 = A_k^2 |L|^2 + 2 A_k Re(conj(L) I) + |I|^2 moves from nu = 0 to where its slope vanishes:
  //   |nu| <= (A_k sum_j |d(conj(L) I_j)/dnu| + |I| |I'|) / (A_k^2 kappa |L|^2)   (first order in I),
  // each I_j at the worst relative phase (the derivative of conj(L) I_j holds the phase rotation of both
  // lobes, which is what pulls a weak peak most). Derivatives by central differences over +-h bins.
  const double hz = h * bin;
  const std::complex<double> own_up = lobe(window, dt, sigma, hz), own_down = lobe(window, dt, sigma, -hz);
  const double top = std::abs(lobe(window, dt, sigma, 0.0));
  double cross = 0.0, size = 0.0, slope = 0.0;
  for (std::size_t j = 0; j < modes.size(); ++j) {
    const double sj = std::max(modes[j].decay, 0.0), aj = modes[j].amplitude;
    for (const double image : {-1.0, 1.0}) {  // the mode at +f_j (not for j = k) and its mirror at -f_j
      if (j == k && image < 0) continue;
      const double at = m.frequency + image * modes[j].frequency;
      const std::complex<double> i_up = aj * lobe(window, dt, sj, at + hz),
                                 i_down = aj * lobe(window, dt, sj, at - hz);
      cross += std::abs(std::conj(own_up) * i_up - std::conj(own_down) * i_down) / (2.0 * h);
      size += std::abs(aj * lobe(window, dt, sj, at));
      slope += std::abs(i_up - i_down) / (2.0 * h);
    }
  }
  a.leakage_bins = (m.amplitude * cross + size * slope) / (m.amplitude * m.amplitude * kappa * top * top);
  a.allowed_bins = fraction * a.width_ratio + a.leakage_bins;
  return a;
}

}  // namespace monotower::spectral
