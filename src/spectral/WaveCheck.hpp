#pragma once
// =====================================================================================================
// `verify --waves`: a wave run's response against the transfer function stored in the same file
// (README, "Waves"), from the file alone.
// READS  /time, /tip/displacement, /heave/displacement, /wave/elevation (attribute kind, ramp),
//        /wave/components/omega, /wave/components/amplitude (c_j), /wave/transfer_function/<channel>.
// Regular wave: the steady state over the last third of the run (whole periods, least squares
//   y = A cos(w t) + B sin(w t) + C) against H(w) c: amplitude within 0.5 %, phase within 1 deg.
// Irregular / recorded sea (after the ramp and 10 % of the run): the standard deviation against
//   sqrt(sum |H_j c_j|^2 / 2) within 3 standard errors of a sample variance over the window,
//   Var(s^2) = (2 pi / T) int S_y^2 d omega; and the Welch spectrum (Hann, 50 % overlap) integrated over
//   bands of >= 10 % of the response variance and >= 8 Welch bins against sum_band |H_j c_j|^2 / 2
//   within 3 / sqrt(K B_eff) (K segments; B_eff = (sum P_b)^2 / sum P_b^2 of the expected spectrum on the
//   band's Welch bins: the chi-square scatter of an averaged periodogram) plus half the variance share
//   of the lines within 2 bins of the band edges (Hann leakage).
// =====================================================================================================
#include <complex>
#include <string>
#include <vector>

namespace monotower {
class Hdf5Reader;
}

namespace monotower::spectral {

struct WaveCheckRow {
  std::string channel, quantity;  // e.g. "tip_displacement", "amplitude"
  double measured = 0, expected = 0, error = 0, limit = 0;
  std::string units;
  bool passed = false;
};

struct WaveCheckReport {
  std::string kind;
  std::vector<WaveCheckRow> rows;
  std::vector<std::string> notes;
  bool passed() const;
};

/// A complex column pair [Re, Im] of the file (the components' amplitudes c_j, a transfer function H_j).
std::vector<std::complex<double>> read_complex_rows(const Hdf5Reader& file, const std::string& name);

/// Throws InputError (exit 2) when the file is not a wave run.
WaveCheckReport check_waves(const std::string& path);

}  // namespace monotower::spectral
