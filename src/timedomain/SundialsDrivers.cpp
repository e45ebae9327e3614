// CVODE (BDF/Adams) and IDA drivers for the assembled linear system (LinearIntegrator.hpp for the
// methods). Every SUNDIALS object is held by an RAII owner declared after the sundials::Context, so that
// it is freed before the context.
#include <cvode/cvode.h>
#include <fmt/format.h>
#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>
#include <sunnonlinsol/sunnonlinsol_newton.h>

#include <Eigen/Dense>
#include <cstdlib>
#include <functional>
#include <memory>
#include <sundials/sundials_context.hpp>
#include <type_traits>

#include "core/Errors.hpp"
#include "timedomain/AssembledSystem.hpp"
#include "timedomain/IntegrationDrivers.hpp"

namespace monotower::detail {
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

}  // namespace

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

}  // namespace monotower::detail
