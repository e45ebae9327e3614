#pragma once
// =====================================================================================================
// Spectral check: how far the refined FFT peak of a damped mode may lie from its true frequency in a
// given record (the FFT's allowance in Verification.hpp), derived from the record and the modes in it.
//
// TAKES   the spectrum's window w_n (n = 0..N-1, AmplitudeSpectrum's), dt, and the modes of the record
//         as the matrix pencil fitted them: damped frequency f_j [Hz], decay rate sigma_j = zeta_j omega_j
//         [1/s] and amplitude A_j at the first sample (units of the record).
// GIVES   for mode k, the allowance in bins (1 / (N dt)):
//             allowed_k = fraction x r_k + delta_k,
//         with
//   r_k     the width of mode k's spectral lobe against an undamped one: the lobe of a decaying mode is
//           the transform of the window times its envelope, G(sigma, nu) = sum_n w_n e^{-sigma t_n}
//           e^{-2 pi i nu t_n} / sum_n w_n, and its width is 1 / sqrt(curvature of |G| at its top, relative
//           to the top), so r_k = sqrt(kappa(0) / kappa(sigma_k)), kappa = -|G|'' / |G| at nu = 0. Every
//           deterministic error of a refined peak (interpolation between grid points, the residual leakage
//           the quarter-bin rule was set for on undamped records) scales with that width: an undamped
//           record keeps the quarter bin (r = 1); a mode that decays over a few tenths of the record has a
//           lobe several bins wide and its peak is that much less sharply located;
//   delta_k the shift of the peak that the other modes (and the mirror image of every mode at -f_j) can
//           cause at the worst phase: the record's spectrum near f_k is S = A_k L(nu) + I(nu),
//           L = G(sigma_k, nu), nu = f - f_k, I = sum_j A_j G(sigma_j, f - f_j) (+ the mirrors); the peak of
//           |S|^2 = A_k^2 |L|^2 + 2 A_k Re(conj(L) I) + |I|^2 moves to where its slope vanishes, by
//             |nu| <= (A_k sum_j |d(conj(L) I_j)/dnu| + |I| |I'|) / (A_k^2 kappa_k |L(0)|^2)
//           to first order in I. The phase rotation of the two lobes (their windows weight different
//           parts of the record) is what pulls a weak, damped mode beside a strong one most: the
//           monopile's sloshing mode T_c1 (2.5 % of T_c2 at t = 0, both at zeta ~ 0.019 over 300 s) sits
//           0.36 bin off, 0.33 of it from this bound, while the pencil, which fits every mode at once,
//           has its period to 7e-7.
// So the FFT stays a coarse, independent check of each period (a mode 1 % off in a 300-s record is many
// allowances away), and the verdict on the period rests on the pencil (Verification.hpp).
// =====================================================================================================
#include <cstddef>
#include <vector>

namespace monotower::spectral {

struct LobeMode {
  double frequency = 0.0;  ///< Hz, damped (where the FFT peak lies)
  double decay = 0.0;      ///< 1/s, sigma = zeta omega_n (>= 0)
  double amplitude = 0.0;  ///< units of the record, at the first sample
};

struct PeakAllowance {
  double width_ratio = 1.0;   ///< r_k of the banner
  double leakage_bins = 0.0;  ///< delta_k of the banner, bins
  double allowed_bins = 0.0;  ///< fraction x r_k + delta_k
};

/// The allowance of mode k of `modes` (see the banner); `fraction` is the quarter bin of an undamped,
/// isolated mode. Modes with zero amplitude add no leakage.
PeakAllowance fft_peak_allowance(const std::vector<double>& window, double dt,
                                 const std::vector<LobeMode>& modes, std::size_t k, double fraction);

}  // namespace monotower::spectral
