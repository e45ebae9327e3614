#pragma once
// Response stage: short-term statistics of a linear response in a stationary sea (rao --sea-state).
// For a transfer function H(omega) per metre of wave amplitude and the one-sided wave spectrum S(omega):
//   response spectrum  S_r(omega) = |H(omega)|^2 S(omega),     m_n = int omega^n S_r d omega,
//   standard deviation sigma = sqrt(m0), significant value 4 sqrt(m0) (the significant double amplitude),
//   mean zero-crossing period T_z = 2 pi sqrt(m0 / m2),
//   most probable maximum in a duration D of a narrow-band Gaussian process (Rayleigh peaks, N = D / T_z
//   cycles): x_mpm = sigma sqrt(2 ln N)   (DNV-RP-C205 (2010) 3.5.9 / Ochi; N > 1 required).
// The moments are trapezoid sums on the given (ascending) frequency grid: a spectrum's variance outside the
// grid is not seen (the caller reports the wave spectrum's share on the grid).
#include <Eigen/Dense>

namespace monotower {

struct ResponseStatistics {
  Eigen::VectorXd spectrum;      ///< S_r(omega) on the grid, (response unit)^2 s/rad
  double m0 = 0, m2 = 0;         ///< (unit)^2, (unit)^2 / s^2
  double sigma = 0;              ///< sqrt(m0)
  double significant = 0;        ///< 4 sqrt(m0)
  double zero_crossing = 0;      ///< T_z, s (0 when m2 = 0)
  double cycles = 0;             ///< N = D / T_z
  double most_probable_max = 0;  ///< sigma sqrt(2 ln N) (0 when N <= 1)
};

/// Trapezoid moment int omega^n f d omega on the grid.
double spectral_moment(const Eigen::VectorXd& omega, const Eigen::VectorXd& f, int n);

/// The statistics of the response with transfer function H on the grid omega, wave spectrum S (same
/// grid, m^2 s/rad) and duration D (s).
ResponseStatistics response_statistics(const Eigen::VectorXd& omega, const Eigen::VectorXcd& H,
                                       const Eigen::VectorXd& S, double duration);

}  // namespace monotower
