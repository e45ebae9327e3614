#pragma once
// State-space stage: the scenario's [simulation] settings and the assembled model -> the integrator's
// settings (method, tolerances with the per-coordinate atol factors, max_step, sampling, duration).
// The one place that maps a scenario onto the integration stage (simulate, the tests and the benchmarks
// use it). Absolute tolerances (README, "Tolerances"):
//   simulation.atol given:  atol_i = atol * atol_scale_i (atol in m; omega_i on the velocity of mode i);
//   absent (default):       atol_i = rtol * max(s_i, 1e-3 s_max) * atol_scale_i, s_i = the coordinate's
//                           scale: max(|q0_i|, |v0_i| / omega_i, |K^-1 F u_peak|_i), s_max = max_i s_i,
// so that the global error falls with rtol instead of stalling at a fixed atol.
#include "scenario/Scenario.hpp"
#include "statespace/TimeDomainModel.hpp"
#include "timedomain/LinearIntegrator.hpp"

namespace monotower {

/// The integration method named by the scenario.
Method integration_method(IntegratorKind kind);

/// Settings for integrate(): the scenario's method, rtol, atol (given, or derived as above, times
/// td.atol_scale), sampling and duration, and td.max_step.
IntegratorSettings integrator_settings(const SimulationSettings& simulation, const TimeDomainModel& td);

/// s_i of the header (m): per displacement coordinate, floored at 1e-3 of the largest (1 m if all are 0).
Eigen::VectorXd coordinate_scale(const TimeDomainModel& td);

}  // namespace monotower
