#pragma once
// State-space stage: the frequency-domain matrices of the eigen stage -> the linear second-order system
// integrated in the time domain (README, "Time domain"):
//   M q'' + C q' + K q + f_rad(t) = f(t),  q = (b, beta) with M_inf = [[M_B(inf), D^T], [D, E_B]],
//   K = diag(M_A, E_A), f_rad = Cummins' convolution of the retardation kernel with b'.
// It is written in the coordinates eta of the retained lowest coupled modes of the frozen system
// (M_B at omega_0): q = Phi eta. beta_k are scaled to the wall elevation of sloshing mode k at theta = pi/2.
// Heave is one more degree of freedom (32), appended last.
#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

#include "eigen/EigenAnalysis.hpp"
#include "scenario/Scenario.hpp"
#include "timedomain/LinearIntegrator.hpp"
#include "timedomain/RadiationStateSpace.hpp"
#include "timedomain/RetardationKernel.hpp"

namespace monotower {

struct TimeDomainModel {
  LinearSystem system;                   // in modal coordinates (+ heave last when present)
  Eigen::VectorXd q0, v0;                // initial state
  int modes = 0;                         // retained horizontal modes
  bool heave = false;                    // heave DOF present (index modes)
  double frozen_omega = 0;               // omega_0, rad/s
  Eigen::MatrixXd Phi;                   // (Q + Q_s) x modes: q = Phi eta (beta scaled to wall elevation)
  std::vector<double> retained_periods;  // frozen periods of the retained modes, s
  std::vector<double> frozen_periods;    // eigen-periods of the integrated (K, M) pair, s
  std::vector<double> dropped_periods;   // the first few dropped modes, s
  // Output rows over the DOFs: y = row . q
  Eigen::RowVectorXd tip_displacement, tip_rotation, base_displacement, base_rotation, wall_elevation;
  Eigen::MatrixXd structural_block, sloshing_block;  // rows: b_k (Q) and beta_k (Q_s) from the DOFs
  Eigen::RowVectorXd heave_displacement;
  std::shared_ptr<RetardationKernel> kernel;
  std::shared_ptr<RadiationStateSpace> fit;
  std::vector<double> kernel_omega;  // rad/s grid of B(omega)
  std::string radiation;
};

/// Throws InputError for an unsupported setting, NumericalError when the kernel fails its checks.
TimeDomainModel build_time_domain(const EigenAnalysis& analysis, const Scenario& scenario);

}  // namespace monotower
