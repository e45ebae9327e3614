#pragma once
// The spectral-check report as a text table (README, "Spectral check") and as JSON (`verify --json`).
#include <ostream>
#include <string>

#include "spectral/Verification.hpp"

namespace monotower::spectral {

/// The report table: one row per mode, then the log-decrement damping and the verdict.
void print_verification(std::ostream& os, const std::string& file, const VerificationReport& report);

/// The same as one JSON object.
std::string verification_json(const std::string& file, const VerificationReport& report);

}  // namespace monotower::spectral
