#pragma once
// State-space stage: the wave-radiation memory of the modal ODE (README, "Time domain", Kernel and State
// space). Per block (horizontal modes; heave) B(omega) on a nested uniform grid gives the retardation kernel
//   K_r(t) = (2/pi) int_0^omega_max B(omega) cos(omega t) d omega
// with its truncation checks (omega_max, t_trunc doubled until both ratios fall below 1e-3); the blocks are
// merged block-diagonally for the convolution, or fitted one by one (ERA) and passivity-shifted for the
// state-space radiation.
#include <Eigen/Dense>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "scenario/Scenario.hpp"
#include "statespace/TimeDomainModel.hpp"
#include "timedomain/RadiationStateSpace.hpp"
#include "timedomain/RetardationKernel.hpp"

namespace monotower {

/// One block of the kernel with its frequency grid and checks.
struct BlockKernel {
  std::vector<double> omega;
  std::shared_ptr<RetardationKernel> kernel;
  KernelCheck check;
};

/// K_r of one block from its damping B(omega) (automatic or scenario grid; InputError when a check fails
/// unless simulation.allow_kernel_truncation).
BlockKernel block_kernel(const std::string& name, const std::function<Eigen::MatrixXd(double)>& damping,
                         const Scenario& scenario);

/// The kernel (convolution) or its fitted state space (state-space) for the blocks, into td.system
/// (radiation, P, C for the passivity shift), td.kernel, td.fit, td.passivity_shift, td.kernel_checks.
/// The fits go through `fits` when given (timedomain/FitStore: a stored fit is the same bits).
class FitStore;
void assemble_radiation(std::vector<BlockKernel> blocks, RadiationKind kind, int n, TimeDomainModel& td,
                        const FitStore* fits = nullptr);

}  // namespace monotower
