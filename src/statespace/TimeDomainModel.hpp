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
#include "statespace/FoundationDamping.hpp"
#include "timedomain/LinearIntegrator.hpp"
#include "timedomain/RadiationStateSpace.hpp"
#include "timedomain/RetardationKernel.hpp"

namespace monotower {

/// One block of the retardation kernel (horizontal modes, heave) and its two truncation checks.
struct KernelCheck {
  std::string block;                 // "horizontal" | "heave"
  double omega_max = 0, domega = 0;  // rad/s: B(omega) on omega_max * i / N, i = 0..N
  int frequencies = 0;               // N
  double t_trunc = 0, dt = 0;        // s
  double r_omega = 0;                // |B(omega_max)|_F / max |B|_F
  double r_t = 0;                    // |K(t_trunc)|_F / max |K|_F
  double r_nyquist = 0;              // share of int |B| above pi / dt
  double limit = 1e-3;
  bool passed = false;
  std::vector<std::string> warnings;
};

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
  /// Per kernel block: the constant damping d >= 0 added so that Re H(iw) + d >= 0 on the check grid
  /// (passivity enforcement of the state-space fit; its dashpot d P^T P is in system.C).
  std::vector<double> passivity_shift;
  std::vector<double> kernel_omega;  // rad/s grid of B(omega) (horizontal block)
  std::vector<KernelCheck> kernel_checks;
  /// Absolute-tolerance factors for the integrator (IntegratorSettings::atol_scale): 1 on every
  /// displacement (m), omega_i on the velocity of mode i (heave: its own omega), so that atol is a
  /// displacement tolerance in metres throughout.
  Eigen::VectorXd atol_scale;
  double max_step = 0;  ///< s, for the integrator: the scenario's, at most a quarter of the shortest pulse
  /// Per load column of system.F: the height z (m) of a horizontal point load, NaN for any other load
  /// (vertical pulses, wave forces): the section loads count the point loads above a section.
  std::vector<double> load_heights;
  Eigen::VectorXd mode_scale;  // s_i: eta_i (m) = s_i x the mass-normalised coordinate
  Eigen::Vector3d dashpots = Eigen::Vector3d::Zero();  // c_x (N s/m), c_r (N m s/rad), c_z (N s/m)
  /// [damping] soil_dashpots: the foundation's damping (its memory states, if any, follow the
  /// hydrodynamic ones in system.radiation) and the energy estimate of each retained mode's damping
  /// ratio from it (statespace/FoundationDamping.hpp).
  std::shared_ptr<FoundationDamping> foundation;
  FoundationRows foundation_rows;
  std::vector<double> soil_damping_ratios;
  RadiationKind radiation = RadiationKind::Convolution;
};

/// Throws InputError for an unsupported setting, NumericalError when the kernel fails its checks.
/// `fits` (optional) keeps the state-space fits between runs (timedomain/FitStore).
class FitStore;
TimeDomainModel build_time_domain(const EigenAnalysis& analysis, const Scenario& scenario,
                                  const FitStore* fits = nullptr);

}  // namespace monotower
