#pragma once
// =====================================================================================================
// The spectral check on a simulate output file (README, "Spectral check"), from the file alone.
//
// READS   /time, the channel (default tip/displacement, or the scenario's [verify] channel), the root
//         attribute `radiation`, and the direct periods:
//           - heave/displacement: /eigen/heave_period (T_c0 of (40)), label Tc0;
//           - radiation "frozen" or "none": /eigen/frozen_periods with /eigen/frozen_labels (the
//             eigenperiods of the matrices actually integrated, which such a run must reproduce
//             exactly; the heave period Tc0 among them is left out on the horizontal channels);
//           - otherwise (Cummins radiation): /eigen/coupled_periods, the roots of (58);
//         kinds from /eigen/coupled_kinds; the expected modes and the tolerance from
//         /verification/expected_modes (attributes `channel`, `tolerance`), written by simulate from
//         the scenario's [verify] table.
//         A wave run (/wave/elevation; a release in waves): the channel's steady wave response
//         Re sum_j H_j c_j e^{-i omega_j t} (/wave/transfer_function/<channel>, /wave/components) is removed
//         and the record starts at the end of the ramp: what is left is the free response of the linear
//         system, which the check reads as a free decay (attribute `preprocessing`).
// WRITES  /spectrum/frequency (Hz), /spectrum/amplitude (units of the channel) and /verification/...
//         (one dataset per report column), by Hdf5File::Mode::Amend: a copy renamed over the file,
//         every other dataset unchanged.
// Errors: InputError (exit 2) for a missing or unreadable file, an unknown channel, missing direct periods.
// =====================================================================================================
#include <string>
#include <vector>

#include "spectral/Verification.hpp"

namespace monotower::spectral {

struct VerifyRequest {
  std::string channel;              ///< "" : the scenario's channel, else tip/displacement
  double tolerance = 0.0;           ///< <= 0: the scenario's, else 0.005
  double peak_threshold = 0.01;     ///< relative to the largest spectral peak
  std::vector<std::string> expect;  ///< non-empty: replaces the scenario's expected modes
  bool expect_given = false;        ///< `expect` given explicitly (even empty)
  bool write = true;                ///< store the spectrum and the report in the file
};

/// Reads `path`, checks the channel, writes the spectrum and the report into the file (request.write).
VerificationReport verify_file(const std::string& path, const VerifyRequest& request);

}  // namespace monotower::spectral
