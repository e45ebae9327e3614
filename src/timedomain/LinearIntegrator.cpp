// LinearIntegrator: integrate() and the first-order form (see the header for the equations and the
// methods): the checks of the input, the exact propagator's driver, and the dispatch to the CVODE and
// IDA drivers (SundialsDrivers.cpp).
#include "timedomain/LinearIntegrator.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <chrono>
#include <cmath>

#include "core/Errors.hpp"
#include "timedomain/AssembledSystem.hpp"
#include "timedomain/ExactPropagator.hpp"
#include "timedomain/IntegrationDrivers.hpp"
#include "timedomain/RadiationStateSpace.hpp"
#include "timedomain/RetardationKernel.hpp"

namespace monotower {
namespace {

using detail::Assembled;
using detail::sample_times;
using detail::Sink;

// ---- Checks of the input ------------------------------------------------------------------------
void check_matrix(const Eigen::MatrixXd& a, Eigen::Index rows, Eigen::Index cols, const char* name) {
  if (a.rows() != rows || a.cols() != cols)
    throw InputError(
        fmt::format("time integration: {} is {}x{}; must be {}x{}", name, a.rows(), a.cols(), rows, cols));
  if (!a.allFinite()) throw InputError(fmt::format("time integration: {} has non-finite entries", name));
}

void check_spd(const Eigen::MatrixXd& a, const char* name) {
  if ((a - a.transpose()).cwiseAbs().maxCoeff() > 1e-10 * a.cwiseAbs().maxCoeff())
    throw InputError(fmt::format("time integration: {} is not symmetric", name));
  Eigen::LLT<Eigen::MatrixXd> llt(a);
  if (llt.info() != Eigen::Success)
    throw InputError(fmt::format("time integration: {} is not positive definite (Cholesky failed)", name));
}

void check_input(const LinearSystem& s, const Eigen::VectorXd& q0, const Eigen::VectorXd& v0,
                 const IntegratorSettings& o) {
  const Eigen::Index n = s.M.rows();
  if (n == 0) throw InputError("time integration: M is empty");
  check_matrix(s.M, n, n, "M");
  check_matrix(s.K, n, n, "K");
  if (s.C.size()) check_matrix(s.C, n, n, "C");
  check_spd(s.M, "M");
  check_spd(s.K, "K");
  const auto p = static_cast<Eigen::Index>(s.u.size());
  if (p > 0 || s.F.size() > 0) check_matrix(s.F, n, p, "F (n x number of load functions)");
  for (std::size_t k = 0; k < s.u.size(); ++k)
    if (!s.u[k]) throw InputError(fmt::format("time integration: load function u[{}] is empty", k));
  check_matrix(q0, n, 1, "q0");
  check_matrix(v0, n, 1, "v0");
  const Radiation& r = s.radiation;
  if (r.model == RadiationModel::Convolution) {
    if (!r.kernel) throw InputError("time integration: convolution radiation without a kernel");
    check_matrix(r.P, r.kernel->dim(), n, "radiation P (m x n, m = kernel size)");
  } else if (r.model == RadiationModel::StateSpace) {
    if (!r.state_space) throw InputError("time integration: state-space radiation without a realisation");
    const auto& ss = *r.state_space;
    const Eigen::Index nr = ss.A.rows(), m = ss.B.cols();
    check_matrix(ss.A, nr, nr, "radiation A_r");
    check_matrix(ss.B, nr, m, "radiation B_r (order x m)");
    check_matrix(ss.C, m, nr, "radiation C_r (m x order)");
    check_matrix(r.P, m, n, "radiation P (m x n)");
  }
  auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  if (!positive(o.rtol) || !positive(o.atol) || !positive(o.duration) || !positive(o.sample_interval) ||
      !(std::isfinite(o.max_step) && o.max_step >= 0.0) || o.max_steps <= 0)
    throw InputError(
        fmt::format("time integration: settings {}: rtol, atol, duration, sample_interval and "
                    "max_steps must be > 0, max_step >= 0",
                    o.describe()));
  if (o.atol_scale.size() &&
      (o.atol_scale.size() != 2 * n || !(o.atol_scale.array() > 0).all() || !o.atol_scale.allFinite()))
    throw InputError(fmt::format("time integration: atol_scale has {} entries; need 2 n = {}, all > 0",
                                 o.atol_scale.size(), 2 * n));
}

void run_exact(const LinearSystem& sys, const Eigen::VectorXd& q0, const Eigen::VectorXd& v0,
               const IntegratorSettings& o, Sink& sink) {
  if (sys.radiation.model == RadiationModel::Convolution)
    throw InputError(
        "time integration: the exact propagator needs a linear time-invariant system (radiation none, frozen "
        "or state-space); a convolution has no finite state");
  const FirstOrderForm f = first_order_form(sys, q0, v0);
  ExactPropagator prop(f.A, f.B, sys.u);
  Assembled a(sys, true);  // the sample's q'', P^T f_r and F u
  IntegrationResult& res = sink.result;
  Eigen::VectorXd y = f.x0;
  const std::vector<double> ts = sample_times(o);
  res.ok = true;
  try {
    if (!sink.put(a.sample(0.0, y.data(), nullptr))) {
      res.ok = false;
      res.message = sink.failure;
      return;
    }
    for (std::size_t k = 1; k < ts.size(); ++k) {
      // The nominal interval on the grid k dt (the state then is at exactly k dt; ts[k] is its
      // rounded label); only a last partial interval differs.
      const double h = ts[k] < static_cast<double>(k) * o.sample_interval * (1 - 1e-12)
                           ? ts[k] - static_cast<double>(k - 1) * o.sample_interval
                           : o.sample_interval;
      prop.advance(y, ts[k - 1], h);
      if (!y.allFinite()) {
        res.ok = false;
        res.message = fmt::format("exact propagator: non-finite state at t = {} s", ts[k]);
        return;
      }
      if (!sink.put(a.sample(ts[k], y.data(), nullptr))) {
        res.ok = false;
        res.message = sink.failure;
        return;
      }
    }
    res.message = fmt::format("exact propagator reached t = {} s", ts.back());
  } catch (const NumericalError& e) {
    res.ok = false;
    res.message = fmt::format("exact propagator stopped after t = {} s: {}", res.last_good_time, e.what());
  }
  res.stats.steps = prop.steps();
  res.stats.matrix_exponentials = prop.exponentials();
  res.stats.last_step = o.sample_interval;
}

const char* method_name(Method m) {
  switch (m) {
    case Method::CvodeBdf:
      return "cvode-bdf";
    case Method::CvodeAdams:
      return "cvode-adams";
    case Method::Ida:
      return "ida";
    case Method::Exact:
      return "exact";
  }
  return "?";
}

}  // namespace

std::string IntegratorSettings::describe() const {
  return fmt::format(
      "method = {}{}, rtol = {}, atol = {}, max_step = {} s, sample_interval = {} s, duration = {} s, "
      "max_steps = {}",
      method_name(method),
      method == Method::CvodeAdams ? (adams_newton ? " (Newton)" : " (fixed point)") : "", rtol, atol,
      max_step, sample_interval, duration, max_steps);
}

std::string SolverStats::describe() const {
  return fmt::format(
      "steps {}, rhs/residual evaluations {}, error-test failures {}, nonlinear iterations {}, nonlinear "
      "convergence failures {}, linear setups {}, Jacobian evaluations {}, last step {:.3g} s, wall {:.3f} "
      "s{}{}",
      steps, rhs_evals, err_test_fails, nonlin_iters, nonlin_conv_fails, lin_setups, jac_evals, last_step,
      wall_seconds, history_points ? fmt::format(", convolution history {} points", history_points) : "",
      matrix_exponentials ? fmt::format(", matrix exponentials {}", matrix_exponentials) : "");
}

IntegrationResult integrate(const LinearSystem& system, const Eigen::VectorXd& q0, const Eigen::VectorXd& v0,
                            const IntegratorSettings& settings, const SampleCallback& on_sample,
                            bool store_samples) {
  check_input(system, q0, v0, settings);
  const auto start = std::chrono::steady_clock::now();
  IntegrationResult result;
  Sink sink{result, on_sample, store_samples, {}};
  if (store_samples)
    result.samples.reserve(static_cast<std::size_t>(settings.duration / settings.sample_interval) + 2);
  if (settings.method == Method::Exact)
    run_exact(system, q0, v0, settings, sink);
  else if (settings.method == Method::Ida)
    detail::run_ida(system, q0, v0, settings, sink);
  else
    detail::run_cvode(system, q0, v0, settings, sink);
  result.stats.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

Eigen::MatrixXd FirstOrderForm::output_matrix(const Eigen::MatrixXd& Cq, const Eigen::MatrixXd& Cv) const {
  const Eigen::Index rows = Cq.size() ? Cq.rows() : Cv.rows();
  if ((Cq.size() && Cq.cols() != n) || (Cv.size() && (Cv.cols() != n || Cv.rows() != rows)))
    throw InputError(fmt::format("first-order form: output matrices {}x{} and {}x{}; need r x {} each",
                                 Cq.rows(), Cq.cols(), Cv.rows(), Cv.cols(), n));
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(rows, 2 * n + n_rad);
  if (Cq.size()) C.leftCols(n) = Cq;
  if (Cv.size()) C.middleCols(n, n) = Cv;
  return C;
}

FirstOrderForm first_order_form(const LinearSystem& s, const Eigen::VectorXd& q0, const Eigen::VectorXd& v0) {
  IntegratorSettings defaults;
  check_input(s, q0, v0, defaults);
  if (s.radiation.model == RadiationModel::Convolution)
    throw InputError("first-order form: a convolution has no finite state; fit a RadiationStateSpace");
  FirstOrderForm f;
  f.n = s.M.rows();
  const Eigen::Index n = f.n;
  const bool ss = s.radiation.model == RadiationModel::StateSpace;
  f.n_rad = ss ? s.radiation.state_space->A.rows() : 0;
  const Eigen::Index N = 2 * n + f.n_rad;
  Eigen::LLT<Eigen::MatrixXd> llt(s.M);
  f.A = Eigen::MatrixXd::Zero(N, N);
  f.A.block(0, n, n, n).setIdentity();
  f.A.block(n, 0, n, n) = -llt.solve(s.K);
  if (s.C.size()) f.A.block(n, n, n, n) = -llt.solve(s.C);
  if (ss) {
    const auto& r = *s.radiation.state_space;
    f.A.block(n, 2 * n, n, f.n_rad) = -llt.solve(s.radiation.P.transpose() * r.C);
    f.A.block(2 * n, n, f.n_rad, n) = r.B * s.radiation.P;
    f.A.block(2 * n, 2 * n, f.n_rad, f.n_rad) = r.A;
  }
  const auto p = static_cast<Eigen::Index>(s.u.size());
  f.B = Eigen::MatrixXd::Zero(N, p);
  if (p) f.B.middleRows(n, n) = llt.solve(s.F);
  f.x0 = Eigen::VectorXd::Zero(N);
  f.x0.head(n) = q0;
  f.x0.segment(n, n) = v0;
  return f;
}

}  // namespace monotower
