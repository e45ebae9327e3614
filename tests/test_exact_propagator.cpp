// The exact propagator (simulation.integrator = "exact", timedomain/ExactPropagator) and its loads
// (timedomain/LoadSignal), against closed forms and CVODE:
// - undamped and Rayleigh-damped random 4-DOF systems, free and under a switched-on sinusoid: the exact
//   modal solution (support/ModalReference.hpp), 1e-12 of the peak (issue 10);
// - a single oscillator under a rectangular pulse that starts and ends between samples and under a
//   ramp (piecewise-linear load): Duhamel's integral in closed form, 1e-12;
// - a half-sine pulse on the 4-DOF system: CVODE Adams (Newton) at rtol 1e-12, agreement 1e-9 of the peak
//   (issue 10's bound);
// - bad inputs: a convolution or a general load function is refused (InputError).
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "core/Errors.hpp"
#include "support/DampedForcedSystem.hpp"
#include "support/HistoryError.hpp"
#include "support/ModalReference.hpp"
#include "timedomain/ExactPropagator.hpp"
#include "timedomain/LinearIntegrator.hpp"
#include "timedomain/LoadSignal.hpp"
#include "timedomain/RetardationKernel.hpp"

using namespace monotower;
using namespace monotower::testing;

namespace {

IntegratorSettings exact_settings(double duration, double dt) {
  IntegratorSettings o;
  o.method = Method::Exact;
  o.duration = duration;
  o.sample_interval = dt;
  return o;
}

}  // namespace

TEST_CASE("exact propagator: undamped free decay equals the modal solution to 1e-12", "[exact]") {
  const ModalSystem s = make_system({4.0, 1.7, 0.6, 0.25}, 7u);
  const VectorXd q0 = (VectorXd(4) << 0.3, -0.1, 0.2, 0.05).finished();
  const VectorXd v0 = (VectorXd(4) << -0.5, 0.2, 0.1, 1.0).finished();
  const ModalReference ref(s, q0, v0);
  LinearSystem sys;
  sys.M = s.M;
  sys.K = s.K;
  sys.F = MatrixXd::Zero(4, 0);
  // 100 s = 400 periods of the shortest mode, 2000 steps of 0.05 s (not a binary fraction). Longer runs
  // meet the reference's own limit: cos(w t) at w t ~ 1e4 carries ~1e-12 of rounding (measured 1.7e-12
  // at 500 s).
  const IntegrationResult r = integrate(sys, q0, v0, exact_settings(100.0, 0.05));
  INFO(r.message << "\n" << r.stats.describe());
  REQUIRE(r.ok);
  REQUIRE(r.samples.size() == 2001);
  CHECK(r.stats.matrix_exponentials == 1);
  const double err = history_error(r.samples, [&](double t) { return ref.q(t); });
  INFO("relative error " << err);
  CHECK(err < 1e-12);
}

TEST_CASE("exact propagator: damped system under a switched-on sinusoid equals the modal solution",
          "[exact]") {
  const DampedForcedCase c;
  const double Om = c.Om;
  const VectorXd &q0 = c.q0, &v0 = c.v0, &F = c.F;
  const ModalReference ref = c.reference();
  // sin(Om t) from t = 0, as an exact piece.
  const LinearSystem sys = damped_forced_system(c, LoadSignal::pieces({{0.0, 1e9, 0, 0, 1.0, 0}}, Om));
  const IntegrationResult r = integrate(sys, q0, v0, exact_settings(60.0, 0.01));
  REQUIRE(r.ok);
  const double err = history_error(r.samples, [&](double t) { return ref.q(t); });
  INFO("relative error " << err);
  CHECK(err < 1e-12);
  // The sample's load and acceleration are those of the ODE at t.
  const Sample& last = r.samples.back();
  CHECK(last.f_ext(0) == Approx(F(0) * std::sin(Om * last.t)).margin(1e-14));
}

TEST_CASE("exact propagator: rectangular pulse between samples and a ramp, Duhamel in closed form",
          "[exact]") {
  // m x'' + k x = P on [t0, t1): x = P/k (1 - cos w (t - t0)) inside, free vibration after.
  const double m = 2.0, k = 50.0, w = std::sqrt(k / m), P = 3.0, t0 = 0.0123, t1 = 0.4567;
  LinearSystem sys;
  sys.M = MatrixXd::Constant(1, 1, m);
  sys.K = MatrixXd::Constant(1, 1, k);
  sys.F = MatrixXd::Ones(1, 1);
  sys.u = {LoadSignal::rectangular(t0, t1 - t0, P)};
  const VectorXd zero = VectorXd::Zero(1);
  auto pulse = [&](double t) {
    const double a = t <= t0 ? 0.0 : 1.0 - std::cos(w * (t - t0));
    const double b = t <= t1 ? 0.0 : 1.0 - std::cos(w * (t - t1));
    return VectorXd::Constant(1, P / k * (a - b));
  };
  IntegrationResult r = integrate(sys, zero, zero, exact_settings(5.0, 0.1));
  REQUIRE(r.ok);
  double err = history_error(r.samples, pulse);
  INFO("pulse relative error " << err);
  CHECK(err < 1e-12);
  CHECK(r.stats.steps == 50 + 2);  // one break at each end of the pulse

  // Ramp u = c t on [0, 10) s (piecewise linear through 3 points): x = c/k (t - sin(w t)/w).
  const double c = 0.7;
  sys.u = {LoadSignal::piecewise_linear({0.0, 4.0, 10.0}, {0.0, 4.0 * c, 10.0 * c})};
  r = integrate(sys, zero, zero, exact_settings(9.95, 0.05));
  REQUIRE(r.ok);
  err = history_error(r.samples,
                      [&](double t) { return VectorXd::Constant(1, c / k * (t - std::sin(w * t) / w)); });
  INFO("ramp relative error " << err);
  CHECK(err < 1e-12);
}

TEST_CASE("exact propagator: a ramp held as uniform samples, grid finer and coarser than the steps",
          "[exact]") {
  // Undamped m x'' + k x = c t from rest: x = c/k (t - sin(w t)/w) (Duhamel); the linear interpolation of a
  // linear function is the function, so uniform samples carry the ramp exactly.
  const double m = 2.0, k = 50.0, w = std::sqrt(k / m), c = 0.7;
  LinearSystem sys;
  sys.M = MatrixXd::Constant(1, 1, m);
  sys.K = MatrixXd::Constant(1, 1, k);
  sys.F = MatrixXd::Ones(1, 1);
  const VectorXd zero = VectorXd::Zero(1);
  auto ramp = [&](double t) { return VectorXd::Constant(1, c / k * (t - std::sin(w * t) / w)); };
  for (const double dt : {0.05, 0.013, 0.33}) {  // = the output interval, finer, coarser (not aligned)
    const std::size_t n = static_cast<std::size_t>(std::ceil(12.0 / dt)) + 1;
    std::vector<double> u(n);
    for (std::size_t i = 0; i < n; ++i) u[i] = c * dt * static_cast<double>(i);
    sys.u = {LoadSignal::uniform_samples(0.0, dt, u)};
    const IntegrationResult r = integrate(sys, zero, zero, exact_settings(10.0, 0.05));
    REQUIRE(r.ok);
    const double err = history_error(r.samples, ramp);
    INFO("dt " << dt << ": relative error " << err << ", exponentials " << r.stats.matrix_exponentials);
    CHECK(err < 1e-12);
    if (dt == 0.05) CHECK(r.stats.steps == 200);  // aligned grid: no sub-steps
    if (dt != 0.05) CHECK(r.stats.steps > 200);   // grid points inside steps: broken there
  }
}

TEST_CASE("load signals: uniform samples, their pieces, peak and bad samples refused", "[exact]") {
  const LoadSignal s = LoadSignal::uniform_samples(1.0, 0.5, {0.0, 2.0, -1.0});
  CHECK(s(0.999) == 0.0);
  CHECK(s(1.25) == Approx(1.0));
  CHECK(s(1.75) == Approx(0.5));
  CHECK(s(2.0) == 0.0);  // [t0, t0 + (n - 1) dt): zero from the end on
  CHECK(s.peak() == 2.0);
  REQUIRE(s.grid());
  CHECK(s.grid()->count == 3);
  LoadPiece p;
  REQUIRE(s.piece_at(1.5, p));  // a grid point starts the next piece
  CHECK(p.t0 == 1.5);
  CHECK(p.a == 2.0);
  CHECK(p.b == Approx(-6.0));
  CHECK_THROWS_AS(LoadSignal::uniform_samples(0.0, 0.0, {1.0, 2.0}), InputError);
  CHECK_THROWS_AS(LoadSignal::uniform_samples(0.0, 0.1, {1.0}), InputError);
  CHECK_THROWS_AS(LoadSignal::uniform_samples(0.0, 0.1, {1.0, std::numeric_limits<double>::infinity()}),
                  InputError);
}

TEST_CASE("exact propagator: a half-sine pulse agrees with CVODE Adams at rtol 1e-12 to 1e-9", "[exact]") {
  const ModalSystem s = make_system({4.0, 1.7, 0.6, 0.25}, 5u);
  LinearSystem sys;
  sys.M = s.M;
  sys.K = s.K;
  sys.C = 0.02 * s.M + 0.001 * s.K;
  sys.F = (VectorXd(4) << 1.0, -0.4, 0.3, 0.9).finished();
  sys.u = {LoadSignal::half_sine(0.31, 0.52, 2.0)};
  const VectorXd zero = VectorXd::Zero(4);
  const IntegrationResult ex = integrate(sys, zero, zero, exact_settings(30.0, 0.01));
  IntegratorSettings o = exact_settings(30.0, 0.01);
  o.method = Method::CvodeAdams;
  o.adams_newton = true;
  o.rtol = 1e-12;
  o.atol = 1e-16;
  o.max_step = 0.52 / 4;
  const IntegrationResult cv = integrate(sys, zero, zero, o);
  REQUIRE(ex.ok);
  REQUIRE(cv.ok);
  REQUIRE(ex.samples.size() == cv.samples.size());
  double num = 0, den = 0;
  for (std::size_t i = 0; i < ex.samples.size(); ++i) {
    num = std::max(num, (ex.samples[i].q - cv.samples[i].q).cwiseAbs().maxCoeff());
    den = std::max(den, ex.samples[i].q.cwiseAbs().maxCoeff());
  }
  INFO("exact vs CVODE Adams: " << num / den << " of the peak");
  CHECK(num / den < 1e-9);
  CHECK(den > 0);
}

TEST_CASE("exact propagator: convolution radiation and general load functions are refused", "[exact]") {
  LinearSystem sys;
  sys.M = MatrixXd::Identity(1, 1);
  sys.K = MatrixXd::Identity(1, 1);
  sys.F = MatrixXd::Ones(1, 1);
  sys.u = {[](double t) { return std::sin(t); }};  // a general callable: fine for CVODE, not exact
  const VectorXd one = VectorXd::Ones(1);
  CHECK_THROWS_AS(integrate(sys, one, one, exact_settings(1.0, 0.1)), InputError);
  IntegratorSettings cv = exact_settings(1.0, 0.1);
  cv.method = Method::CvodeBdf;
  CHECK(integrate(sys, one, one, cv).ok);
  sys.u = {LoadSignal::rectangular(0.0, 1.0, 1.0)};
  KernelOptions ko;
  ko.allow_truncation = true;
  sys.radiation.model = RadiationModel::Convolution;
  sys.radiation.P = MatrixXd::Ones(1, 1);
  sys.radiation.kernel = std::make_shared<RetardationKernel>(RetardationKernel::from_damping(
      {0.0, 1.0, 2.0}, {MatrixXd::Zero(1, 1), MatrixXd::Ones(1, 1), MatrixXd::Zero(1, 1)}, ko));
  CHECK_THROWS_AS(integrate(sys, one, one, exact_settings(1.0, 0.1)), InputError);
}

TEST_CASE("load signals: values on their pieces and bad pieces refused", "[exact]") {
  const LoadSignal h = LoadSignal::half_sine(1.0, 2.0, 5.0);
  CHECK(h(0.999) == 0.0);
  CHECK(h(2.0) == Approx(5.0).epsilon(1e-15));  // the crest, sin(pi / 2)
  CHECK(h(3.0) == 0.0);                         // [t0, t1): zero from the end on
  const LoadSignal p = LoadSignal::piecewise_linear({0.0, 1.0, 3.0}, {0.0, 2.0, -2.0});
  CHECK(p(0.5) == Approx(1.0));
  CHECK(p(2.0) == Approx(0.0).margin(1e-15));
  CHECK(p(3.5) == 0.0);
  CHECK_THROWS_AS(LoadSignal::piecewise_linear({0.0, 1.0, 1.0}, {0.0, 1.0, 2.0}), InputError);
  CHECK_THROWS_AS(LoadSignal::pieces({{0.0, 2.0, 1, 0, 0, 0}, {1.0, 3.0, 1, 0, 0, 0}}), InputError);
  CHECK_THROWS_AS(LoadSignal::pieces({{0.0, 1.0, std::numeric_limits<double>::quiet_NaN(), 0, 0, 0}}),
                  InputError);
}
