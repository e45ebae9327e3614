#pragma once
// =====================================================================================================
// The checks that fit a simulate output file, and their verdict (simulate --verify, verify without
// --spectral/--waves, a campaign's verification/passed).
//
// WHICH CHECKS  read off the file:
//   - waves:    the run had [waves] (/wave/elevation): `verify --waves` (WaveCheck.hpp), the response
//               against the transfer function stored beside it;
//   - spectral: the run was released or pulsed (the scenario stored in the root attribute `scenario`
//               has an [initial] kind other than "rest", or a [[load]]), or it had no waves: the
//               spectral check (Verification.hpp). A run with neither waves, a release nor a pulse gets
//               the spectral check, which fails it ("nothing moved").
//   - ground:   the run had [earthquake] (/energy/ground_work, issue 20): the energy balance of the relative
//               motion (GroundCheck.hpp); the spectral check only with a release or a pulse as well (a forced
//               response holds the record's periods, not the eigenperiods).
//   Both where both apply (a release in a sea state). A forced wave response holds the wave periods,
//   not the eigenperiods, so the spectral check on a pure wave run would fail a correct run.
// Errors: InputError (exit 2) for a file that is not a simulate output or whose checks cannot read it.
// =====================================================================================================
#include <string>

#include "spectral/GroundCheck.hpp"
#include "spectral/VerificationFile.hpp"
#include "spectral/WaveCheck.hpp"

namespace monotower::spectral {

struct RunChecks {
  bool spectral = false, waves = false, ground = false;
  std::string reason;  ///< one line: why these checks, e.g. "a release (initial tip_force) in a regular sea"
};

/// The checks that fit the run in `path` (see the banner).
RunChecks checks_for_run(const std::string& path);

struct RunVerification {
  RunChecks checks;
  VerificationReport spectral;  ///< when checks.spectral
  WaveCheckReport waves;        ///< when checks.waves
  GroundCheckReport ground;     ///< when checks.ground
  bool passed() const;
};

/// Runs `checks` on `path`; the spectral check with `request` (it writes its report into the file
/// when request.write).
RunVerification verify_run(const std::string& path, const RunChecks& checks, const VerifyRequest& request);

}  // namespace monotower::spectral
