// LinearIntegrator: CVODE (BDF/Adams) and IDA drivers for the assembled linear system.
// See the header for the equations and the methods. Every SUNDIALS object is held by an RAII
// owner declared after the sundials::Context, so that it is freed before the context.
#include "timedomain/LinearIntegrator.hpp"

#include <cvode/cvode.h>
#include <fmt/format.h>
#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>
#include <sunnonlinsol/sunnonlinsol_newton.h>

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <sundials/sundials_context.hpp>
#include <type_traits>

#include "core/Errors.hpp"
#include "timedomain/ExactPropagator.hpp"
#include "timedomain/RadiationConvolution.hpp"
#include "timedomain/RadiationStateSpace.hpp"
#include "timedomain/RetardationKernel.hpp"

namespace monotower {
namespace {

// ---- RAII owners --------------------------------------------------------------------------------
struct NVectorFree {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MatrixFree {
  void operator()(SUNMatrix a) const { SUNMatDestroy(a); }
};
struct LinSolFree {
  void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};
struct NonlinSolFree {
  void operator()(SUNNonlinearSolver s) const { SUNNonlinSolFree(s); }
};
struct CvodeFree {
  void operator()(void* p) const { CVodeFree(&p); }
};
struct IdaFree {
  void operator()(void* p) const { IDAFree(&p); }
};
using NVector = std::unique_ptr<std::remove_pointer_t<N_Vector>, NVectorFree>;
using Matrix = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixFree>;
using LinSol = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinSolFree>;
using NonlinSol = std::unique_ptr<std::remove_pointer_t<SUNNonlinearSolver>, NonlinSolFree>;
using CvodeMem = std::unique_ptr<void, CvodeFree>;
using IdaMem = std::unique_ptr<void, IdaFree>;

template <class T>
T created(T p, const char* what) {
  if (!p) throw NumericalError(fmt::format("time integration: SUNDIALS could not create {}", what));
  return p;
}

std::string flag_name(long flag, bool ida) {
  char* s = ida ? IDAGetReturnFlagName(flag) : CVodeGetReturnFlagName(flag);
  std::string out = s ? s : "unknown flag";
  std::free(s);  // SUNDIALS 6 returns a malloc'ed string
  return out;
}

/// Setup calls: a failure here leaves no samples, so it is a NumericalError.
void check_setup(int flag, const char* call, bool ida) {
  if (flag < 0)
    throw NumericalError(fmt::format("time integration: {} failed: {}", call, flag_name(flag, ida)));
}

void capture_error(int, const char* module, const char* function, char* msg, void* data) {
  *static_cast<std::string*>(data) = fmt::format("{} {}: {}", module, function, msg);
}

// ---- The assembled system: the only place where the equations appear ---------------------------
class Assembled {
 public:
  Assembled(const LinearSystem& s, bool factor_mass) : sys_(s) {
    n_ = s.M.rows();
    const Radiation& r = s.radiation;
    if (r.model != RadiationModel::None) m_ = r.P.rows();
    if (r.model == RadiationModel::StateSpace) nr_ = r.state_space->A.rows();
    C_ = s.C.size() ? s.C : Eigen::MatrixXd::Zero(n_, n_);
    if (r.model == RadiationModel::Convolution) {
      conv_ = std::make_unique<RadiationConvolution>(r.kernel, r.truncate_history);
      PtK0P_ = r.P.transpose() * r.kernel->at(0.0) * r.P;
    }
    if (r.model == RadiationModel::StateSpace) {
      BrP_ = r.state_space->B * r.P;
      PtCr_ = r.P.transpose() * r.state_space->C;
    }
    if (factor_mass) {
      llt_.compute(s.M);
      MinvK_ = llt_.solve(s.K);
      MinvC_ = llt_.solve(C_);
      if (conv_) MinvPtK0P_ = llt_.solve(PtK0P_);
      if (nr_) MinvPtCr_ = llt_.solve(PtCr_);
    }
    fext_.resize(n_);
    fr_.resize(n_);
    vr_.resize(m_);
    frm_.resize(m_);
  }
  Eigen::Index size() const { return 2 * n_ + nr_; }
  /// Absolute tolerances: atol on q and q'; on a radiation state x_i, atol |(B_r P)_i| / |row i of A_r|
  /// (x_i ~ B_r v / |pole|: the same absolute accuracy as the velocities it integrates).
  void absolute_tolerances(double atol, const Eigen::VectorXd& scale, double* out) const {
    for (Eigen::Index i = 0; i < 2 * n_; ++i) out[i] = atol * (scale.size() == 2 * n_ ? scale[i] : 1.0);
    for (Eigen::Index i = 0; i < nr_; ++i) {
      const double b = BrP_.row(i).lpNorm<Eigen::Infinity>();
      const double a = sys_.radiation.state_space->A.row(i).norm();
      out[2 * n_ + i] = b > 0 && a > 0 ? atol * b / a : atol;
    }
  }
  RadiationConvolution* convolution() { return conv_.get(); }
  std::string error;

  /// F u(t) into fext_; non-finite loads are a NumericalError (caught at the callback).
  void loads(double t) {
    fext_.setZero();
    for (std::size_t k = 0; k < sys_.u.size(); ++k) {
      const double uk = sys_.u[k](t);
      if (!std::isfinite(uk))
        throw NumericalError(fmt::format("load function u[{}] returned {} at t = {} s", k, uk, t));
      fext_ += sys_.F.col(static_cast<Eigen::Index>(k)) * uk;
    }
  }
  /// Generalised radiation force P^T f_r into fr_ (state y: q, v, x_r).
  void radiation(double t, const double* y) {
    fr_.setZero();
    const Radiation& r = sys_.radiation;
    if (r.model == RadiationModel::Convolution) {
      vr_.noalias() = r.P * Eigen::Map<const Eigen::VectorXd>(y + n_, n_);
      conv_->force(t, vr_.data(), frm_.data());
      fr_.noalias() = r.P.transpose() * frm_;
    } else if (r.model == RadiationModel::StateSpace) {
      fr_.noalias() = PtCr_ * Eigen::Map<const Eigen::VectorXd>(y + 2 * n_, nr_);
    }
  }
  /// Residual of the force balance without inertia: F u - C v - K q - P^T f_r, into work_.
  void force_balance(double t, const double* y) {
    loads(t);
    radiation(t, y);
    Eigen::Map<const Eigen::VectorXd> q(y, n_), v(y + n_, n_);
    work_ = fext_;
    work_.noalias() -= C_ * v;
    work_.noalias() -= sys_.K * q;
    work_ -= fr_;
  }
  void radiation_rate(const double* y, double* xdot) {
    if (!nr_) return;
    Eigen::Map<Eigen::VectorXd> xd(xdot, nr_);
    xd.noalias() = sys_.radiation.state_space->A * Eigen::Map<const Eigen::VectorXd>(y + 2 * n_, nr_);
    xd.noalias() += BrP_ * Eigen::Map<const Eigen::VectorXd>(y + n_, n_);
  }

  // CVODE: y' = f(t, y)
  void rhs(double t, const double* y, double* ydot) {
    force_balance(t, y);
    Eigen::Map<Eigen::VectorXd>(ydot, n_) = Eigen::Map<const Eigen::VectorXd>(y + n_, n_);
    Eigen::Map<Eigen::VectorXd>(ydot + n_, n_) = llt_.solve(work_);
    radiation_rate(y, ydot + 2 * n_);
  }
  void jacobian(double t, Eigen::Map<Eigen::MatrixXd> J) {
    J.setZero();
    const Eigen::Index n = n_;
    J.block(0, n, n, n).setIdentity();
    J.block(n, 0, n, n) = -MinvK_;
    J.block(n, n, n, n) = -MinvC_;
    if (conv_) J.block(n, n, n, n) -= conv_->segment_weight(t) * MinvPtK0P_;
    if (nr_) {
      J.block(n, 2 * n, n, nr_) = -MinvPtCr_;
      J.block(2 * n, n, nr_, n) = BrP_;
      J.block(2 * n, 2 * n, nr_, nr_) = sys_.radiation.state_space->A;
    }
  }
  // IDA: F(t, y, y') = 0
  void residual(double t, const double* y, const double* yp, double* res) {
    force_balance(t, y);
    Eigen::Map<Eigen::VectorXd>(res, n_) =
        Eigen::Map<const Eigen::VectorXd>(yp, n_) - Eigen::Map<const Eigen::VectorXd>(y + n_, n_);
    Eigen::Map<Eigen::VectorXd> rv(res + n_, n_);
    rv.noalias() = sys_.M * Eigen::Map<const Eigen::VectorXd>(yp + n_, n_);
    rv -= work_;
    if (nr_) {
      radiation_rate(y, res + 2 * n_);
      Eigen::Map<Eigen::VectorXd> rx(res + 2 * n_, nr_);
      rx = Eigen::Map<const Eigen::VectorXd>(yp + 2 * n_, nr_) - rx;
    }
  }
  void residual_jacobian(double t, double cj, Eigen::Map<Eigen::MatrixXd> J) {
    J.setZero();
    const Eigen::Index n = n_;
    J.block(0, 0, n, n).diagonal().setConstant(cj);
    J.block(0, n, n, n).diagonal().setConstant(-1.0);
    J.block(n, 0, n, n) = sys_.K;
    J.block(n, n, n, n) = C_ + cj * sys_.M;
    if (conv_) J.block(n, n, n, n) += conv_->segment_weight(t) * PtK0P_;
    if (nr_) {
      J.block(n, 2 * n, n, nr_) = PtCr_;
      J.block(2 * n, n, nr_, n) = -BrP_;
      J.block(2 * n, 2 * n, nr_, nr_) = -sys_.radiation.state_space->A;
      J.block(2 * n, 2 * n, nr_, nr_).diagonal().array() += cj;
    }
  }
  void accept(double t, const double* y) {
    if (!conv_) return;
    vr_.noalias() = sys_.radiation.P * Eigen::Map<const Eigen::VectorXd>(y + n_, n_);
    conv_->accept(t, vr_.data());
  }
  /// A sample at t from the state y and, for IDA, its derivative yp (nullptr: from the ODE).
  Sample sample(double t, const double* y, const double* yp) {
    Sample s;
    s.t = t;
    s.q = Eigen::Map<const Eigen::VectorXd>(y, n_);
    s.qd = Eigen::Map<const Eigen::VectorXd>(y + n_, n_);
    force_balance(t, y);
    s.qdd = yp ? Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(yp + n_, n_))
               : Eigen::VectorXd(llt_.solve(work_));
    s.f_rad = fr_;
    s.f_ext = fext_;
    return s;
  }

 private:
  const LinearSystem& sys_;
  Eigen::Index n_ = 0, m_ = 0, nr_ = 0;
  Eigen::MatrixXd C_, PtK0P_, BrP_, PtCr_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::MatrixXd MinvK_, MinvC_, MinvPtK0P_, MinvPtCr_;
  std::unique_ptr<RadiationConvolution> conv_;
  Eigen::VectorXd fext_, fr_, vr_, frm_, work_;
};

// ---- SUNDIALS callbacks: forward, and never let an exception cross the C boundary --------------
int cv_rhs(realtype t, N_Vector y, N_Vector ydot, void* data) {
  auto* a = static_cast<Assembled*>(data);
  try {
    a->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
    return 0;
  } catch (const std::exception& e) {
    a->error = e.what();
    return -1;
  }
}
int cv_jac(realtype t, N_Vector, N_Vector, SUNMatrix J, void* data, N_Vector, N_Vector, N_Vector) {
  auto* a = static_cast<Assembled*>(data);
  try {
    const auto N = static_cast<Eigen::Index>(SUNDenseMatrix_Rows(J));
    a->jacobian(t, Eigen::Map<Eigen::MatrixXd>(SUNDenseMatrix_Data(J), N, N));  // column-major
    return 0;
  } catch (const std::exception& e) {
    a->error = e.what();
    return -1;
  }
}
int ida_res(realtype t, N_Vector y, N_Vector yp, N_Vector r, void* data) {
  auto* a = static_cast<Assembled*>(data);
  try {
    a->residual(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), N_VGetArrayPointer(r));
    return 0;
  } catch (const std::exception& e) {
    a->error = e.what();
    return -1;
  }
}
int ida_jac(realtype t, realtype cj, N_Vector, N_Vector, N_Vector, SUNMatrix J, void* data, N_Vector,
            N_Vector, N_Vector) {
  auto* a = static_cast<Assembled*>(data);
  try {
    const auto N = static_cast<Eigen::Index>(SUNDenseMatrix_Rows(J));
    a->residual_jacobian(t, cj, Eigen::Map<Eigen::MatrixXd>(SUNDenseMatrix_Data(J), N, N));
    return 0;
  } catch (const std::exception& e) {
    a->error = e.what();
    return -1;
  }
}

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

std::vector<double> sample_times(const IntegratorSettings& o) {
  std::vector<double> t;
  const auto count = static_cast<long>(std::floor(o.duration / o.sample_interval * (1.0 + 1e-12)));
  for (long k = 0; k <= count; ++k)
    t.push_back(std::min(static_cast<double>(k) * o.sample_interval, o.duration));
  if (t.back() < o.duration * (1.0 - 1e-12)) t.push_back(o.duration);
  return t;
}

/// Stores and forwards samples; a throwing callback stops the run (the samples are kept).
struct Sink {
  IntegrationResult& result;
  const SampleCallback& callback;
  bool store;
  std::string failure;
  bool put(Sample&& s) {
    if (callback) {
      try {
        callback(s);
      } catch (const std::exception& e) {
        failure = fmt::format("the sample callback threw at t = {} s: {}", s.t, e.what());
      }
    }
    result.last_good_time = s.t;
    if (store) result.samples.push_back(std::move(s));
    return failure.empty();
  }
};

// ---- The one-step loop shared by CVODE and IDA ---------------------------------------------------
struct Stepper {
  const char* name = "";
  const char* callback = "";
  std::function<int(double&)> step;                  // one internal step; t = the new time
  std::function<const double*()> state;              // y at the last step
  std::function<bool(double, std::string&)> sample;  // dense output at a sample time
  std::function<std::string(int)> flag;
};

/// Steps to o.duration in one-step mode: after each accepted step the convolution history is
/// appended, then every sample time passed is interpolated. Failures end the loop with ok = false;
/// nothing is thrown, so the samples so far survive.
void drive(Assembled& a, const IntegratorSettings& o, const std::vector<double>& ts, IntegrationResult& res,
           const std::string& sun_msg, const Stepper& s) {
  std::size_t next = 1;
  double t = 0.0;
  long steps = 0;
  res.ok = true;
  try {
    while (next < ts.size()) {
      if (steps >= o.max_steps) {
        res.ok = false;
        res.message = fmt::format("{} stopped: max_steps = {} steps taken at t = {} s before the end ({} s)",
                                  s.name, o.max_steps, t, o.duration);
        return;
      }
      const int flag = s.step(t);
      if (flag < 0) {
        res.ok = false;
        res.message = fmt::format("{} failed after t = {} s: {} ({}){}{}", s.name, res.last_good_time,
                                  s.flag(flag), flag, sun_msg.empty() ? "" : ": " + sun_msg,
                                  a.error.empty() ? "" : "; cause: " + a.error);
        return;
      }
      ++steps;
      a.accept(t, s.state());  // the history gets accepted steps only
      for (std::string err; next < ts.size() && ts[next] <= t; ++next)
        if (!s.sample(ts[next], err)) {
          res.ok = false;
          res.message = err;
          return;
        }
      res.last_good_time = t;
      if (!a.error.empty()) {  // a callback failed at a trial time and the solver only shrank the step
        res.ok = false;
        res.message = fmt::format(
            "{} stopped after t = {} s: the {} failed at a trial time ({}); the solver reduced the step "
            "instead "
            "of stopping (return flag {})",
            s.name, t, s.callback, a.error, s.flag(flag));
        return;
      }
    }
    res.message = fmt::format("{} reached t = {} s", s.name, t);
  } catch (const std::exception& e) {  // e.g. a load that fails at a sample time
    res.ok = false;
    res.message = fmt::format("{} stopped after t = {} s: {}", s.name, res.last_good_time, e.what());
  }
}

// ---- CVODE driver --------------------------------------------------------------------------------
void run_cvode(const LinearSystem& sys, const Eigen::VectorXd& q0, const Eigen::VectorXd& v0,
               const IntegratorSettings& o, Sink& sink) {
  sundials::Context ctx;  // declared first: destroyed last
  Assembled a(sys, true);
  const auto N = a.size();
  std::string sun_msg;
  NVector y(created(N_VNew_Serial(N, ctx), "a vector"));
  NVector ytmp(created(N_VNew_Serial(N, ctx), "a vector"));
  Eigen::Map<Eigen::VectorXd> ym(N_VGetArrayPointer(y.get()), N), ytm(N_VGetArrayPointer(ytmp.get()), N);
  ym.setZero();
  ym.head(q0.size()) = q0;
  ym.segment(q0.size(), v0.size()) = v0;
  if (auto* c = a.convolution()) c->reset(0.0, sys.radiation.P * v0);

  const bool adams = o.method == Method::CvodeAdams;
  const bool newton = !adams || o.adams_newton;
  CvodeMem mem(created(CVodeCreate(adams ? CV_ADAMS : CV_BDF, ctx), "the CVODE memory"));
  void* cv = mem.get();
  check_setup(CVodeSetErrHandlerFn(cv, capture_error, &sun_msg), "CVodeSetErrHandlerFn", false);
  check_setup(CVodeInit(cv, cv_rhs, 0.0, y.get()), "CVodeInit", false);
  check_setup(CVodeSetUserData(cv, &a), "CVodeSetUserData", false);
  NVector abstol(created(N_VNew_Serial(N, ctx), "a vector"));
  a.absolute_tolerances(o.atol, o.atol_scale, N_VGetArrayPointer(abstol.get()));
  check_setup(CVodeSVtolerances(cv, o.rtol, abstol.get()), "CVodeSVtolerances", false);
  check_setup(CVodeSetStopTime(cv, o.duration), "CVodeSetStopTime", false);
  if (o.max_step > 0.0) check_setup(CVodeSetMaxStep(cv, o.max_step), "CVodeSetMaxStep", false);
  Matrix J;
  LinSol ls;
  NonlinSol nls;
  if (newton) {
    J.reset(created(SUNDenseMatrix(N, N, ctx), "a dense matrix"));
    ls.reset(created(SUNLinSol_Dense(y.get(), J.get(), ctx), "the dense linear solver"));
    nls.reset(created(SUNNonlinSol_Newton(y.get(), ctx), "the Newton solver"));
    check_setup(CVodeSetNonlinearSolver(cv, nls.get()), "CVodeSetNonlinearSolver", false);
    check_setup(CVodeSetLinearSolver(cv, ls.get(), J.get()), "CVodeSetLinearSolver", false);
    check_setup(CVodeSetJacFn(cv, cv_jac), "CVodeSetJacFn", false);
  } else {
    nls.reset(created(SUNNonlinSol_FixedPoint(y.get(), 0, ctx), "the fixed-point solver"));
    check_setup(CVodeSetNonlinearSolver(cv, nls.get()), "CVodeSetNonlinearSolver", false);
  }

  const std::vector<double> ts = sample_times(o);
  IntegrationResult& res = sink.result;
  if (!sink.put(a.sample(0.0, ym.data(), nullptr))) {
    res.message = sink.failure;
    return;
  }
  Stepper st_ops;
  st_ops.name = adams ? "CVODE Adams" : "CVODE BDF";
  st_ops.callback = "right-hand side";
  st_ops.step = [&](double& t) { return CVode(cv, o.duration, y.get(), &t, CV_ONE_STEP); };
  st_ops.state = [&]() -> const double* { return ym.data(); };
  st_ops.sample = [&](double ts_, std::string& err) -> bool {
    const int f = CVodeGetDky(cv, ts_, 0, ytmp.get());
    if (f < 0) {
      err = fmt::format("CVodeGetDky at t = {} s: {}", ts_, flag_name(f, false));
      return false;
    }
    if (sink.put(a.sample(ts_, ytm.data(), nullptr))) return true;
    err = sink.failure;
    return false;
  };
  st_ops.flag = [](int f) { return flag_name(f, false); };
  drive(a, o, ts, res, sun_msg, st_ops);
  SolverStats& st = res.stats;
  CVodeGetNumSteps(cv, &st.steps);
  CVodeGetNumRhsEvals(cv, &st.rhs_evals);
  CVodeGetNumErrTestFails(cv, &st.err_test_fails);
  CVodeGetNumNonlinSolvIters(cv, &st.nonlin_iters);
  CVodeGetNumNonlinSolvConvFails(cv, &st.nonlin_conv_fails);
  CVodeGetNumLinSolvSetups(cv, &st.lin_setups);
  if (newton) CVodeGetNumJacEvals(cv, &st.jac_evals);
  CVodeGetLastStep(cv, &st.last_step);
  if (auto* c = a.convolution()) st.history_points = c->accepted_count();
}

// ---- IDA driver ---------------------------------------------------------------------------------
void run_ida(const LinearSystem& sys, const Eigen::VectorXd& q0, const Eigen::VectorXd& v0,
             const IntegratorSettings& o, Sink& sink) {
  sundials::Context ctx;  // declared first: destroyed last
  Assembled a(sys, false);
  const auto N = a.size();
  const Eigen::Index n = q0.size();
  std::string sun_msg;
  NVector y(created(N_VNew_Serial(N, ctx), "a vector"));
  NVector yp(created(N_VNew_Serial(N, ctx), "a vector"));
  NVector ytmp(created(N_VNew_Serial(N, ctx), "a vector"));
  NVector yptmp(created(N_VNew_Serial(N, ctx), "a vector"));
  NVector id(created(N_VNew_Serial(N, ctx), "a vector"));
  Eigen::Map<Eigen::VectorXd> ym(N_VGetArrayPointer(y.get()), N), ypm(N_VGetArrayPointer(yp.get()), N);
  Eigen::Map<Eigen::VectorXd> ytm(N_VGetArrayPointer(ytmp.get()), N),
      yptm(N_VGetArrayPointer(yptmp.get()), N);
  ym.setZero();
  ym.head(n) = q0;
  ym.segment(n, n) = v0;
  ypm.setZero();
  ypm.head(n) = v0;         // v' (and x_r') are found by IDACalcIC
  N_VConst(1.0, id.get());  // every component is differential
  if (auto* c = a.convolution()) c->reset(0.0, sys.radiation.P * v0);

  IdaMem mem(created(IDACreate(ctx), "the IDA memory"));
  void* ida = mem.get();
  check_setup(IDASetErrHandlerFn(ida, capture_error, &sun_msg), "IDASetErrHandlerFn", true);
  check_setup(IDAInit(ida, ida_res, 0.0, y.get(), yp.get()), "IDAInit", true);
  check_setup(IDASetUserData(ida, &a), "IDASetUserData", true);
  NVector abstol(created(N_VNew_Serial(N, ctx), "a vector"));
  a.absolute_tolerances(o.atol, o.atol_scale, N_VGetArrayPointer(abstol.get()));
  check_setup(IDASVtolerances(ida, o.rtol, abstol.get()), "IDASVtolerances", true);
  check_setup(IDASetStopTime(ida, o.duration), "IDASetStopTime", true);
  check_setup(IDASetId(ida, id.get()), "IDASetId", true);
  if (o.max_step > 0.0) check_setup(IDASetMaxStep(ida, o.max_step), "IDASetMaxStep", true);
  Matrix J(created(SUNDenseMatrix(N, N, ctx), "a dense matrix"));
  LinSol ls(created(SUNLinSol_Dense(y.get(), J.get(), ctx), "the dense linear solver"));
  check_setup(IDASetLinearSolver(ida, ls.get(), J.get()), "IDASetLinearSolver", true);
  check_setup(IDASetJacFn(ida, ida_jac), "IDASetJacFn", true);
  const std::vector<double> ts = sample_times(o);
  {
    const int f = IDACalcIC(ida, IDA_YA_YDP_INIT, ts.size() > 1 ? ts[1] : o.duration);
    if (f < 0)
      throw NumericalError(fmt::format("time integration: IDACalcIC (consistent initial q'') failed: {}{}{}",
                                       flag_name(f, true), sun_msg.empty() ? "" : ": " + sun_msg,
                                       a.error.empty() ? "" : "; cause: " + a.error));
    check_setup(IDAGetConsistentIC(ida, y.get(), yp.get()), "IDAGetConsistentIC", true);
  }
  IntegrationResult& res = sink.result;
  if (!sink.put(a.sample(0.0, ym.data(), ypm.data()))) {
    res.message = sink.failure;
    return;
  }
  Stepper st_ops;
  st_ops.name = "IDA";
  st_ops.callback = "residual";
  st_ops.step = [&](double& t) { return IDASolve(ida, o.duration, &t, y.get(), yp.get(), IDA_ONE_STEP); };
  st_ops.state = [&]() -> const double* { return ym.data(); };
  st_ops.sample = [&](double ts_, std::string& err) -> bool {
    int f = IDAGetDky(ida, ts_, 0, ytmp.get());
    if (f >= 0) f = IDAGetDky(ida, ts_, 1, yptmp.get());
    if (f < 0) {
      err = fmt::format("IDAGetDky at t = {} s: {}", ts_, flag_name(f, true));
      return false;
    }
    if (sink.put(a.sample(ts_, ytm.data(), yptm.data()))) return true;
    err = sink.failure;
    return false;
  };
  st_ops.flag = [](int f) { return flag_name(f, true); };
  drive(a, o, ts, res, sun_msg, st_ops);
  SolverStats& st = res.stats;
  IDAGetNumSteps(ida, &st.steps);
  IDAGetNumResEvals(ida, &st.rhs_evals);
  IDAGetNumErrTestFails(ida, &st.err_test_fails);
  IDAGetNumNonlinSolvIters(ida, &st.nonlin_iters);
  IDAGetNumNonlinSolvConvFails(ida, &st.nonlin_conv_fails);
  IDAGetNumLinSolvSetups(ida, &st.lin_setups);
  IDAGetNumJacEvals(ida, &st.jac_evals);
  IDAGetLastStep(ida, &st.last_step);
  if (auto* c = a.convolution()) st.history_points = c->accepted_count();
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
    run_ida(system, q0, v0, settings, sink);
  else
    run_cvode(system, q0, v0, settings, sink);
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
