#pragma once
// LinearIntegrator: time integration of an assembled linear second-order system (n DOF)
//   M q'' + C q' + K q + P^T f_r(t) = F u(t),   q(0) = q0, q'(0) = v0,
// with the radiation memory force f_r (m components) acting on v_r = P q' as either
//   none; a direct convolution f_r = int_0^t K_r(t - tau) v_r(tau) dtau (RadiationConvolution);
//   or a state-space realisation x_r' = A_r x_r + B_r v_r, f_r = C_r x_r, x_r(0) = 0.
// It knows no physics: the SUNDIALS callbacks only forward to the assembled matrices.
//
// Takes:  LinearSystem (M SPD, C >= 0, K SPD, F, load functions u_k(t), radiation), q0, v0,
//         IntegratorSettings, and an optional callback called at every output sample.
// Gives:  IntegrationResult: samples (t, q, q', q'', x_r, P^T f_r, F u) at t = k * sample_interval
//         (and at duration), solver statistics, ok/message/last_good_time. A solver failure keeps
//         the samples up to the last good time (ok = false); bad settings throw InputError; a
//         failure before the first step (setup) throws NumericalError.
// Methods (y = [q, v, x_r], v = q'):
//   CvodeBdf   (default) CVODE BDF + Newton + dense direct solver, analytic Jacobian of
//              y' = [v, M^-1 (F u - C v - K q - P^T f_r), A_r x_r + B_r P v] (M factored once, LLT).
//   CvodeAdams CVODE Adams-Moulton; fixed-point iteration (no Jacobian, fine for the non-stiff
//              oscillatory systems it is meant for) unless adams_newton (Newton + dense).
//   Ida        IDA (variable-order BDF) on the residual
//              [q' - v, M v' + C v + K q + P^T f_r - F u, x_r' - A_r x_r - B_r P v] with Jacobian
//              dF/dy + cj dF/dy'; M is never inverted (the initial y' comes from IDACalcIC; q'' in a
//              sample is the derivative of IDA's interpolant).
// Every step is taken in one-step mode (CV_ONE_STEP / IDA_ONE_STEP) with the stop time = duration;
// samples come from CVodeGetDky / IDAGetDky, the convolution history is appended after each
// accepted step only (never at trial times).
//   Exact      linear time-invariant systems only (radiation none or state space; loads given as exact
//              LoadSignal pieces): y(t_{k+1}) = e^{A dt} y(t_k) + Gamma(dt) z(t_k) on the sample grid,
//              broken at every load discontinuity (ExactPropagator); rtol, atol and max_step are unused.
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "timedomain/LoadSignal.hpp"

namespace monotower {

class RetardationKernel;
struct RadiationStateSpace;

enum class Method { CvodeBdf, CvodeAdams, Ida, Exact };
enum class RadiationModel { None, Convolution, StateSpace };

struct Radiation {
  RadiationModel model = RadiationModel::None;
  Eigen::MatrixXd P;                                       ///< m x n: v_r = P q', force P^T f_r
  std::shared_ptr<const RetardationKernel> kernel;         ///< Convolution
  std::shared_ptr<const RadiationStateSpace> state_space;  ///< StateSpace
  bool truncate_history = true;                            ///< Convolution: drop t_j < t - t_trunc
};

struct LinearSystem {
  Eigen::MatrixXd M, C, K;    ///< n x n; an empty C means zero
  Eigen::MatrixXd F;          ///< n x p (p = u.size(); may be empty with p = 0)
  std::vector<LoadSignal> u;  ///< p scalar loads u_k(t) (exact pieces, or a general callable)
  Radiation radiation;
};

struct IntegratorSettings {
  Method method = Method::CvodeBdf;
  bool adams_newton = false;  ///< CvodeAdams: Newton + dense instead of fixed point
  double rtol = 1e-8;         ///< relative tolerance
  double atol = 1e-10;        ///< absolute tolerance (all components)
  /// Optional 2n factors (q, then q'): atol_i = atol * atol_scale_i (e.g. omega_i on the velocity of
  /// mode i, so that atol is a displacement tolerance throughout); empty: all 1.
  Eigen::VectorXd atol_scale;
  double max_step = 0.0;          ///< [s]; 0: no limit
  double sample_interval = 0.01;  ///< [s] output spacing
  double duration = 10.0;         ///< [s] end time (start is 0)
  long max_steps = 50'000'000;    ///< total internal steps before the run stops (ok = false)
  std::string describe() const;
};

/// One output sample. x_rad is empty without state-space radiation.
struct Sample {
  double t = 0.0;
  Eigen::VectorXd q, qd, qdd;  // (the radiation states are not kept: nothing reads them, and at 20 Hz over
                               // 3 h they were a third of a run's memory)
  Eigen::VectorXd f_rad;       ///< generalised radiation force P^T f_r (n)
  Eigen::VectorXd f_ext;       ///< F u(t) (n)
};
using SampleCallback = std::function<void(const Sample&)>;

struct SolverStats {
  long steps = 0, rhs_evals = 0, err_test_fails = 0, nonlin_iters = 0, nonlin_conv_fails = 0;
  long lin_setups = 0, jac_evals = 0;
  long matrix_exponentials = 0;  ///< Exact: distinct step lengths exponentiated
  double last_step = 0.0;        ///< [s]
  double wall_seconds = 0.0;
  std::size_t history_points = 0;  ///< convolution points ever stored (steps + 1)
  std::string describe() const;
};

struct IntegrationResult {
  bool ok = false;
  std::string message;
  double last_good_time = 0.0;
  std::vector<Sample> samples;
  SolverStats stats;
};

/// Integrates on [0, settings.duration]. store_samples = false keeps only the callback's copy.
IntegrationResult integrate(const LinearSystem& system, const Eigen::VectorXd& q0, const Eigen::VectorXd& v0,
                            const IntegratorSettings& settings, const SampleCallback& on_sample = {},
                            bool store_samples = true);

/// The pure-ODE first-order form x' = A x + B u, x = [q, q', x_r] (radiation none or state space),
/// for export as /statespace/A,B,C,x0.
struct FirstOrderForm {
  Eigen::MatrixXd A, B;
  Eigen::VectorXd x0;
  Eigen::Index n = 0, n_rad = 0;
  /// Output matrix for y = Cq q + Cv q' (either may be empty).
  Eigen::MatrixXd output_matrix(const Eigen::MatrixXd& Cq, const Eigen::MatrixXd& Cv = {}) const;
};
FirstOrderForm first_order_form(const LinearSystem& system, const Eigen::VectorXd& q0,
                                const Eigen::VectorXd& v0);

}  // namespace monotower
