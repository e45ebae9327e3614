#pragma once
// =====================================================================================================
// Spectral check: the periods hidden in a simulated record against the directly computed eigenperiods.
//
// TAKES   a sampled record x(t) (e.g. the tower-tip displacement of a free decay), the direct modes (label
//         "Tc1", period, kind) that the frequency-domain analysis gives for the system integrated, and
//         the labels of the modes the run must show.
// GIVES   per mode: the direct period, the FFT period, the high-resolution (matrix pencil) period, their
//         relative differences, the damping ratio, the kind and pass / fail; the damping of the dominant
//         mode from the decay envelope; the amplitude spectrum.
//
// WHICH ESTIMATE FOR WHAT
//   - FFT (AmplitudeSpectrum: Hann, 4x zero padding, Gaussian peak refinement): detection, and a coarse
//     check of each period. Every peak above `peak_threshold` x the largest is a mode of the record,
//     except the window's sidelobes (a peak within 10 bins of a larger one and below 5 % of it) and
//     peaks below two bins; it is paired with the nearest direct period (in frequency) and must lie
//     within its allowance of the direct mode's damped frequency f sqrt(1 - zeta^2) (zeta: the pencil's):
//     `fft_bin_fraction` (a quarter) of a bin 1 / record for an undamped, isolated mode, widened by the
//     lobe of a decaying mode and by the leakage of its neighbours (PeakAllowance.hpp derives it).
//   - Matrix pencil (MatrixPencil): the verdict on the period and the damping ratio of each detected
//     mode; the period is the undamped one, 2 pi / |s| (the direct eigenperiods are undamped), and must
//     agree with the direct period within `tolerance` (relative). The pencil estimate nearest to the
//     FFT peak is used; none within a bin (or the mode's allowance, if wider) fails the mode.
//   - Logarithmic decrement (LogDecrement): the damping ratio of the dominant mode, a cross-check of the
//     pencil's (meaningless when two modes of similar amplitude beat, e.g. Draugen's T_c1, T_c2).
//   - An expected mode without a peak paired to it is a failure: a run that excites nothing cannot pass.
//     Nor can a check with nothing in it: a constant record ("nothing moved") or a spectrum that matched
//     no mode while none was expected fails as a whole (VerificationReport::note).
//     Several peaks paired with one direct mode: the largest is that mode, the others fail (a peak the
//     direct analysis does not explain).
//
// Errors: monotower::InputError for a record shorter than 16 samples, a non-uniform time axis, no direct
// modes, an expected label that is not among the direct modes, or an option out of range. A record
// with nothing in it (all samples equal) is not an error: the check fails (note "nothing moved").
// =====================================================================================================
#include <string>
#include <vector>

#include "spectral/AmplitudeSpectrum.hpp"

namespace monotower::spectral {

struct DirectMode {
  std::string label;    ///< "Tc1", ..., "Tc0" for heave
  double period = 0.0;  ///< s, the reference the record is checked against
  std::string kind;     ///< structural | sloshing | mixed | heave | unclassified
  double coupled =
      0.0;  ///< s, the coupled period (58) of the same mode when `period` is another one; 0: none
};

struct VerificationOptions {
  double tolerance = 0.005;        ///< relative, on the high-resolution (pencil) period
  double fft_bin_fraction = 0.25;  ///< undamped, isolated mode: the FFT within this fraction of a bin
  double peak_threshold = 0.01;    ///< relative to the largest spectral peak (sidelobes are dropped)
  SpectrumOptions spectrum;        ///< Hann, 4x zero padding
};

struct ModeCheck {
  std::string label, kind;
  double direct_period = 0.0;            ///< s
  double coupled_period = 0.0;           ///< s, 0: not given
  double fft_period = 0.0;               ///< s, 0: no peak
  double pencil_period = 0.0;            ///< s, undamped 2 pi / |s|; 0: no estimate
  double fft_relative = 0.0;             ///< (T_fft - T_direct) / T_direct
  double fft_bins = 0.0;                 ///< |f_fft - f_direct sqrt(1 - zeta^2)| / bin
  double fft_allowed_bins = 0.0;         ///< the FFT's allowance for this mode (PeakAllowance.hpp)
  double pencil_relative = 0.0;          ///< (T_pencil - T_direct) / T_direct
  double pencil_coupled_relative = 0.0;  ///< (T_pencil - T_coupled) / T_coupled, when coupled_period > 0
  double damping_ratio = 0.0;            ///< pencil
  double amplitude = 0.0;                ///< FFT peak amplitude, units of the record
  bool expected = false, found = false, passed = false;
  std::string note;  ///< why it failed ("" when it passed)
};

struct VerificationReport {
  std::string channel;        ///< e.g. "tip/displacement"
  std::string reference;      ///< which direct periods: "frozen_periods", "coupled_periods", "heave_period"
  std::string units;          ///< of the record
  std::string preprocessing;  ///< what was done to the record before the check ("" : nothing)
  double record_length = 0.0, dt = 0.0, bin_width = 0.0, tolerance = 0.0;
  std::vector<ModeCheck> modes;  ///< detected modes by decreasing amplitude, then missing expected ones
  double log_decrement_damping = -1.0;  ///< dominant mode; < 0: not available
  double log_decrement_period = 0.0;    ///< s, damped period of the dominant mode from the extrema
  Spectrum spectrum;
  bool passed = false;
  std::string note;  ///< why the record as a whole fails ("" otherwise): nothing moved, no mode matched
  int failures() const;
};

/// The check of the banner on the record x sampled at the times t (uniform spacing).
VerificationReport verify_record(const std::vector<double>& t, const std::vector<double>& x,
                                 const std::vector<DirectMode>& direct,
                                 const std::vector<std::string>& expected,
                                 const VerificationOptions& options = {});

}  // namespace monotower::spectral
