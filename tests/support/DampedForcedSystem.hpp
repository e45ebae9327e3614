#pragma once
// The integrator's LinearSystem of the shared damped, forced 4-DOF case (ModalReference.hpp):
// M, K, C = ra M + rb K, F, with the load history u given by the test (a sinusoid as an exact piece for
// the exact propagator, a general function for CVODE/IDA).
#include <utility>

#include "support/ModalReference.hpp"
#include "timedomain/LinearIntegrator.hpp"

namespace monotower::testing {

inline LinearSystem damped_forced_system(const DampedForcedCase& c, LoadSignal u) {
  LinearSystem sys;
  sys.M = c.s.M;
  sys.K = c.s.K;
  sys.C = c.ra * c.s.M + c.rb * c.s.K;
  sys.F = c.F;
  sys.u = {std::move(u)};
  return sys;
}

}  // namespace monotower::testing
