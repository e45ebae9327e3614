// Response spectra and their short-term statistics; see ResponseStatistics.hpp.
#include "response/ResponseStatistics.hpp"

#include <cmath>

#include "core/Constants.hpp"

namespace monotower {

double spectral_moment(const Eigen::VectorXd& omega, const Eigen::VectorXd& f, int n) {
  double m = 0;
  for (Eigen::Index k = 1; k < omega.size(); ++k)
    m += 0.5 * (std::pow(omega(k - 1), n) * f(k - 1) + std::pow(omega(k), n) * f(k)) *
         (omega(k) - omega(k - 1));
  return m;
}

ResponseStatistics response_statistics(const Eigen::VectorXd& omega, const Eigen::VectorXcd& H,
                                       const Eigen::VectorXd& S, double duration) {
  ResponseStatistics r;
  r.spectrum = H.cwiseAbs2().cwiseProduct(S);
  r.m0 = spectral_moment(omega, r.spectrum, 0);
  r.m2 = spectral_moment(omega, r.spectrum, 2);
  r.sigma = std::sqrt(r.m0);
  r.significant = 4.0 * r.sigma;
  if (r.m2 > 0) {
    r.zero_crossing = 2.0 * kPi * std::sqrt(r.m0 / r.m2);
    r.cycles = duration / r.zero_crossing;
  }
  // Rayleigh peaks: the mode of the largest of N maxima is sigma sqrt(2 ln N).
  if (r.cycles > 1) r.most_probable_max = r.sigma * std::sqrt(2.0 * std::log(r.cycles));
  return r;
}

}  // namespace monotower
