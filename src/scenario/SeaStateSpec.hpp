#pragma once
// Scenario stage: a sea state given on the command line (`rao --sea-state SPEC`), read into the same
// WaveSettings as a scenario's irregular [waves] table, with the same limits:
//   SPEC = jonswap:hs=H,tp=T[,gamma=G]  |  pierson-moskowitz:hs=H,tp=T  (alias pm:...)
//   hs > 0 (m), tp > 0 (s), 1 <= gamma <= 7 (DNV-RP-C205 3.5.5; absent: the DNV default from Tp/sqrt(Hs)).
#include <string>

#include "scenario/WaveSettings.hpp"

namespace monotower {

/// Throws InputError(source, "--sea-state", spec, rule) for anything else.
WaveSettings parse_sea_state(const std::string& spec, const std::string& source);

}  // namespace monotower
