#pragma once
// =====================================================================================================
// Spectral identification, stage 2: frequencies, damping ratios, amplitudes and phases of the damped
// modes in a record, by the matrix pencil method (Y. Hua, T. K. Sarkar, "Matrix pencil method for
// estimating parameters of exponentially damped/undamped sinusoids in noise", IEEE Trans. ASSP 38(5),
// 814-824, 1990; the SVD-based "total least squares" pencil of their Sec. IV).
//
// TAKES   a real record x_n = x(n dt), n = 0..N-1, dt [s], and PencilOptions.
// GIVES   one ModalEstimate per oscillating mode, fitted to the model
//             x(t) = sum_i A_i exp(-zeta_i omega_i t) cos(omega_d,i t + phi_i),
//             omega_d,i = omega_i sqrt(1 - zeta_i^2),   s_i = -zeta_i omega_i +- i omega_d,i,
//         sorted by decreasing amplitude A_i (t = 0 at the first sample).
//
// ALGORITHM
//   0. Long records (N > max_samples) with max_frequency > 0: three passes of a D-point moving average,
//      then every D-th sample, D = min(ceil(N / max_samples), floor(1 / (4 dt max_frequency))), so the
//      decimated Nyquist frequency stays >= 2 x max_frequency. Filtering and decimating a sum of
//      exponentials gives a sum of exponentials with the same s_i (poles z_i^D): no bias. Whatever is
//      still longer than max_samples is truncated to its first max_samples samples (the strongest part
//      of a free decay). Content that aliases into [0, max_frequency] is attenuated by >= 25 dB
//      (|H(f)| = |sin(pi f D dt) / (D sin(pi f dt))|^3 <= 0.056 there); modes between max_frequency and
//      the decimated Nyquist frequency are fitted but not reported.
//   1. Hankel matrix Y (N-L) x (L+1), Y_jk = x_{j+k}, pencil parameter L = N/3 (Hua & Sarkar: N/3..N/2
//      is least sensitive to noise).
//   2. Right singular vectors of Y: a full BDCSVD when Y has <= 400 columns (N <~ 1200); otherwise a
//      randomised range finder with two power iterations (Halko, Martinsson & Tropp, SIAM Review 53,
//      217-288, 2011), Y applied by FFT correlation (O(N log N) per vector, Y never formed), which
//      returns the leading singular triplets to rounding when the signal rank is below the sketch
//      size (max_order + 10, or order + 10).
//      Model order M = `order`, or the number of singular values above both
//      singular_value_threshold x sigma_1 and noise_floor_factor x (the last singular value of the
//      sketch, which lies in the noise), at most max_order. Noise-free records stop at the threshold;
//      with noise the floor keeps the noise subspace out.
//   3. V1, V2 = the M leading right singular vectors without their last / first row;
//      z_i = eigenvalues of pinv(V1) V2 (M x M, EigenSolver), s_i = ln(z_i) / (D dt).
//   4. Complex amplitudes h_i by linear least squares of x_n = sum_i h_i z_i^n (in real form) on the
//      original samples of the analysed span; A_i = 2 |h_i|, phi_i = arg h_i. Poles with
//      |zeta| > max_damping_ratio and real poles faster than 1 / record are dropped as noise; a static
//      offset (z = 1) is fitted but not reported (it takes one of the M exponentials).
//   5. Only poles with Im s > 0 (one of each conjugate pair) and f_d <= max_frequency are reported.
//
// A record a few periods long suffices: there is no resolution limit 1 / record as for the FFT. With
// noise, longer records lower the variance.
//
// Errors: monotower::InputError for an empty record, fewer than 8 samples, dt <= 0, an option out of
// range, or an order larger than the pencil allows (N/3); monotower::NumericalError if the eigenvalue
// iteration fails. Never aborts.
// =====================================================================================================
#include <cstddef>
#include <vector>

namespace monotower::spectral {

struct PencilOptions {
  int order = 0;                           ///< number of complex exponentials M; 0: from singular values
  double singular_value_threshold = 1e-8;  ///< relative to the largest singular value (order == 0)
  double noise_floor_factor = 3.0;         ///< order == 0: also above this x the noise floor; 0: off
  int max_order = 20;                      ///< upper bound on M when chosen from singular values
  std::size_t max_samples = 4000;          ///< longer: decimated (max_frequency > 0), then truncated
  double max_frequency = 0.0;              ///< Hz, highest frequency of interest; 0: Nyquist, no decimation
  double max_damping_ratio = 0.5;          ///< poles with |zeta| above are noise: not fitted, not reported
};

struct ModalEstimate {
  double frequency = 0.0;          ///< Hz, damped frequency omega_d / (2 pi) = Im(s) / (2 pi)
  double natural_frequency = 0.0;  ///< Hz, undamped omega / (2 pi) = |s| / (2 pi)
  double damping_ratio = 0.0;      ///< zeta = -Re(s) / |s|
  double amplitude = 0.0;          ///< A: units of the signal, at t = 0 (first sample)
  double phase = 0.0;              ///< phi, rad, of the cosine at t = 0
};

/// Modal estimates of the damped sinusoids in x (see the banner). Throws InputError on bad input.
std::vector<ModalEstimate> matrix_pencil(const std::vector<double>& x, double dt,
                                         const PencilOptions& options = {});

}  // namespace monotower::spectral
