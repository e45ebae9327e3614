// Tests of src/timedomain/: retardation kernel, radiation convolution and state space, the CVODE/IDA
// integrator and the energy balance. Every reference is computed here, independently of the code
// under test: modal superposition of random SPD systems, analytic kernel/damping/added-mass
// triples of damped modes, and matrix exponentials of exactly augmented systems.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <complex>
#include <limits>
#include <random>
#include <unsupported/Eigen/MatrixFunctions>

#include "core/Constants.hpp"
#include "core/Errors.hpp"
#include "support/DampedForcedSystem.hpp"
#include "support/HistoryError.hpp"
#include "support/ModalReference.hpp"
#include "timedomain/EnergyBalance.hpp"
#include "timedomain/LinearIntegrator.hpp"
#include "timedomain/RadiationConvolution.hpp"
#include "timedomain/RadiationStateSpace.hpp"
#include "timedomain/RetardationKernel.hpp"

using namespace monotower;
using namespace monotower::testing;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

double history_difference(const std::vector<Sample>& a, const std::vector<Sample>& b) {
  REQUIRE(a.size() == b.size());
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    REQUIRE(a[i].t == Approx(b[i].t).margin(1e-12));
    num = std::max(num, (a[i].q - b[i].q).cwiseAbs().maxCoeff());
    den = std::max(den, b[i].q.cwiseAbs().maxCoeff());
  }
  return num / den;
}

// ---- The analytic radiation pair: sum of damped modes ------------------------------------------
// K(t) = sum_k a_k v_k v_k^T e^{-al t} (cos be t + (al/be) sin be t)
//   = inverse Laplace of H(s) = sum_k a_k v_k v_k^T (s + 2 al) / (s^2 + 2 al s + w0^2), w0^2 = al^2 + be^2;
// B(w) = Re H(iw) = sum 2 a al w0^2 / D,  A(w) - A(inf) = Im H(iw) / w = sum a (w0^2 - w^2 - 4 al^2) / D,
// D = (w0^2 - w^2)^2 + 4 al^2 w^2. B > 0: the kernel is passive; its exact state-space order is 4.
struct KernelMode {
  double a, al, be;
  Eigen::Vector2d v;
};
const std::vector<KernelMode>& kernel_modes() {
  static const std::vector<KernelMode> modes{{1.0, 0.3, 1.0, Eigen::Vector2d(1.0, 0.4)},
                                             {0.6, 0.25, 2.2, Eigen::Vector2d(-0.5, 1.0)}};
  return modes;
}
MatrixXd K_exact(double t) {
  MatrixXd K = MatrixXd::Zero(2, 2);
  for (const auto& m : kernel_modes())
    K += m.a * m.v * m.v.transpose() * std::exp(-m.al * t) *
         (std::cos(m.be * t) + m.al / m.be * std::sin(m.be * t));
  return K;
}
MatrixXd B_exact(double w) {
  MatrixXd B = MatrixXd::Zero(2, 2);
  for (const auto& m : kernel_modes()) {
    const double w02 = m.al * m.al + m.be * m.be;
    const double D = std::pow(w02 - w * w, 2) + 4.0 * m.al * m.al * w * w;
    B += m.v * m.v.transpose() * (2.0 * m.a * m.al * w02 / D);
  }
  return B;
}
MatrixXd A_exact(double w) {
  MatrixXd A = MatrixXd::Zero(2, 2);
  for (const auto& m : kernel_modes()) {
    const double w02 = m.al * m.al + m.be * m.be;
    const double D = std::pow(w02 - w * w, 2) + 4.0 * m.al * m.al * w * w;
    A += m.v * m.v.transpose() * (m.a * (w02 - w * w - 4.0 * m.al * m.al) / D);
  }
  return A;
}
/// Exact realisation of K: per mode x1' = x2, x2' = -w0^2 x1 - 2 al x2 + v^T u, f = v a (2 al x1 + x2).
void exact_realisation(MatrixXd& A, MatrixXd& B, MatrixXd& C) {
  const auto& ms = kernel_modes();
  const Eigen::Index r = 2 * static_cast<Eigen::Index>(ms.size());
  A = MatrixXd::Zero(r, r);
  B = MatrixXd::Zero(r, 2);
  C = MatrixXd::Zero(2, r);
  for (std::size_t k = 0; k < ms.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(2 * k);
    const auto& m = ms[k];
    A(i, i + 1) = 1.0;
    A(i + 1, i) = -(m.al * m.al + m.be * m.be);
    A(i + 1, i + 1) = -2.0 * m.al;
    B.row(i + 1) = m.v.transpose();
    C.col(i) = m.v * m.a * 2.0 * m.al;
    C.col(i + 1) = m.v * m.a;
  }
}

std::shared_ptr<const RetardationKernel> analytic_kernel_from_damping() {
  static std::shared_ptr<const RetardationKernel> k = [] {
    std::vector<double> w;
    std::vector<MatrixXd> B;
    for (int i = 0; i <= 6000; ++i) {  // 0..30 rad/s, dw = 0.005
      w.push_back(0.005 * i);
      B.push_back(B_exact(w.back()));
    }
    KernelOptions o;
    o.dt = 0.02;
    o.t_trunc = 50.0;
    return std::make_shared<const RetardationKernel>(RetardationKernel::from_damping(w, B, o));
  }();
  return k;
}

// The radiating 3-DOF system: periods 8, 3, 1.5 s, radiation through P (2 x 3).
struct RadiatingCase {
  ModalSystem s = make_system({8.0, 3.0, 1.5}, 7u);
  MatrixXd P = (MatrixXd(2, 3) << 0.9, -0.3, 0.5, 0.2, 0.8, -0.6).finished();
  VectorXd q0 = (VectorXd(3) << 0.5, -0.2, 0.3).finished();
  VectorXd v0 = (VectorXd(3) << 0.0, 0.4, -0.1).finished();
};

/// The exact response with the exact kernel realisation: z' = Z z, z = [q, v, x], z(t) = e^{Zt} z0.
MatrixXd exact_radiating_matrix(const RadiatingCase& c) {
  MatrixXd Ar, Br, Cr;
  exact_realisation(Ar, Br, Cr);
  const Eigen::Index n = 3, r = Ar.rows();
  const MatrixXd Mi = c.s.M.inverse();
  MatrixXd Z = MatrixXd::Zero(2 * n + r, 2 * n + r);
  Z.block(0, n, n, n).setIdentity();
  Z.block(n, 0, n, n) = -Mi * c.s.K;
  Z.block(n, 2 * n, n, r) = -Mi * c.P.transpose() * Cr;
  Z.block(2 * n, n, r, n) = Br * c.P;
  Z.block(2 * n, 2 * n, r, r) = Ar;
  return Z;
}

LinearSystem radiating_system(const RadiatingCase& c, RadiationModel model) {
  LinearSystem sys;
  sys.M = c.s.M;
  sys.K = c.s.K;
  sys.radiation.model = model;
  sys.radiation.P = c.P;
  sys.radiation.kernel = analytic_kernel_from_damping();
  if (model == RadiationModel::StateSpace)
    sys.radiation.state_space =
        std::make_shared<const RadiationStateSpace>(fit_state_space(*sys.radiation.kernel));
  return sys;
}

}  // namespace

// ------------------------------------------------------------------------------------------------
// Reference: modal superposition q(t) = Phi (eta0 cos wt + etad0/w sin wt) of a 5-DOF random SPD
// system (seed 2024, periods 5, 2, 0.8, 0.3, 0.1 s), 100 s = 1000 periods of the fastest mode.
// Tolerance: max|dq| / max|q| < 1e-6 for BDF, Adams and IDA at rtol 1e-10 (global error of an
// undamped oscillation grows to ~100-600 x rtol over many periods, toolchain notes); velocities,
// dominated by the 0.1-s mode (w = 63 rad/s), max|dv| / max|v| < 1e-5.
TEST_CASE("undamped 5-DOF system matches modal superposition (BDF, Adams, IDA)", "[integrator]") {
  constexpr double kRelTol = 1e-6, kVelTol = 1e-5;
  const ModalSystem s = make_system({5.0, 2.0, 0.8, 0.3, 0.1}, 2024u);
  VectorXd eta0(5), etad0(5);
  eta0 << 1.0, -0.7, 0.5, 0.3, 0.2;
  etad0 << 0.3, 0.5, -1.0, 2.0, -4.0;
  const VectorXd q0 = s.Phi * eta0, v0 = s.Phi * etad0;
  const ModalReference ref(s, q0, v0);
  LinearSystem sys;
  sys.M = s.M;
  sys.K = s.K;
  IntegratorSettings o;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  o.duration = 100.0;
  o.sample_interval = 0.01;
  for (Method m : {Method::CvodeBdf, Method::CvodeAdams, Method::Ida}) {
    o.method = m;
    const IntegrationResult r = integrate(sys, q0, v0, o);
    INFO(o.describe() << "\n" << r.message << "\n" << r.stats.describe());
    REQUIRE(r.ok);
    REQUIRE(r.samples.size() == 10001);
    CHECK(r.samples.back().t == 100.0);
    CHECK(r.last_good_time == 100.0);
    const double err = history_error(r.samples, [&](double t) { return ref.q(t); });
    // velocities too
    double verr = 0.0, vden = 0.0;
    for (const auto& smp : r.samples) {
      verr = std::max(verr, (smp.qd - ref.qd(smp.t)).cwiseAbs().maxCoeff());
      vden = std::max(vden, ref.qd(smp.t).cwiseAbs().maxCoeff());
    }
    WARN(o.describe() << ": max|dq|/max|q| = " << err << ", max|dv|/max|v| = " << verr / vden << "; "
                      << r.stats.describe());
    CHECK(err < kRelTol);
    CHECK(verr / vden < kVelTol);
  }
}

// Reference: the initial energy E0 = 1/2 v0^T M v0 + 1/2 q0^T K q0 (computed here); an undamped
// system conserves it. 1000 s (10^4 periods of the 0.1-s mode), CVODE Adams at rtol 1e-12.
// Tolerance: max_t |E(t) - E0| / E0 < 1e-6.
TEST_CASE("energy drift of the undamped system over 1000 s", "[integrator][energy]") {
  constexpr double kDriftTol = 1e-6;
  const ModalSystem s = make_system({5.0, 2.0, 0.8, 0.3, 0.1}, 2024u);
  VectorXd eta0(5), etad0(5);
  eta0 << 1.0, -0.7, 0.5, 0.3, 0.2;
  etad0 << 0.3, 0.5, -1.0, 2.0, -4.0;
  const VectorXd q0 = s.Phi * eta0, v0 = s.Phi * etad0;
  const double E0 = 0.5 * v0.dot(s.M * v0) + 0.5 * q0.dot(s.K * q0);
  LinearSystem sys;
  sys.M = s.M;
  sys.K = s.K;
  IntegratorSettings o;
  o.method = Method::CvodeAdams;
  o.rtol = 1e-12;
  o.atol = 1e-14;
  o.duration = 1000.0;
  o.sample_interval = 0.1;
  double drift = 0.0;
  EnergyBalance eb(s.M, s.K);
  double eb_drift = 0.0;
  const IntegrationResult r = integrate(
      sys, q0, v0, o,
      [&](const Sample& smp) {
        const double E = 0.5 * smp.qd.dot(s.M * smp.qd) + 0.5 * smp.q.dot(s.K * smp.q);
        drift = std::max(drift, std::abs(E - E0) / E0);
        eb.add(smp.t, smp.q, smp.qd);
        eb_drift = std::max(eb_drift, std::abs(eb.mechanical() - E0) / E0);
      },
      false);
  INFO(r.message << "\n" << r.stats.describe());
  REQUIRE(r.ok);
  CHECK(r.samples.empty());  // store_samples = false
  WARN("energy drift over 1000 s: " << drift << "; " << r.stats.describe());
  CHECK(drift < kDriftTol);
  CHECK(eb.initial() == Approx(E0).epsilon(1e-14));
  CHECK(eb_drift == Approx(drift).epsilon(1e-9));
}

// Reference: exact modal solution with Rayleigh damping C = a M + b K (zeta_k = (a/w_k + b w_k)/2)
// and a harmonic load F sin(Om t), Om = 2.7 rad/s (transient + steady state per mode).
// Tolerance: max|dq|/max|q| < 1e-6 (BDF, Adams + Newton, IDA; rtol 1e-10, 40 s). Energy balance
// T + V + D = E0 + W from the samples (dt 1 ms, trapezoid): relative residual < 1e-5.
TEST_CASE("Rayleigh-damped forced system matches the exact solution, energy balance closes", "[integrator]") {
  constexpr double kRelTol = 1e-6, kBalanceTol = 1e-5;
  const DampedForcedCase c;
  const ModalSystem& s = c.s;
  const double Om = c.Om;
  const VectorXd &q0 = c.q0, &v0 = c.v0, &F = c.F;
  const ModalReference ref = c.reference();
  const LinearSystem sys = damped_forced_system(c, [Om](double t) { return std::sin(Om * t); });
  IntegratorSettings o;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  o.duration = 40.0;
  o.sample_interval = 0.001;
  for (int variant = 0; variant < 3; ++variant) {
    const Method m = variant == 0 ? Method::CvodeBdf : variant == 1 ? Method::CvodeAdams : Method::Ida;
    o.method = m;
    o.adams_newton = true;  // the fixed-point Adams is exercised by the undamped tests
    EnergyBalance eb(sys.M, sys.K, sys.C);
    double worst = 0.0;
    const IntegrationResult r = integrate(sys, q0, v0, o, [&](const Sample& smp) {
      eb.add(smp.t, smp.q, smp.qd, smp.f_rad, smp.f_ext);
      worst = std::max(worst, std::abs(eb.relative_residual()));
    });
    INFO(o.describe() << "\n" << r.message << "\n" << r.stats.describe());
    REQUIRE(r.ok);
    const double err = history_error(r.samples, [&](double t) { return ref.q(t); });
    // q'' against the equation of motion with the exact q, q' (checks the sampled acceleration)
    double aerr = 0.0, aden = 0.0;
    const Eigen::LLT<MatrixXd> llt(s.M);
    for (std::size_t i = 0; i < r.samples.size(); i += 97) {
      const auto& smp = r.samples[i];
      const VectorXd acc = llt.solve(F * std::sin(Om * smp.t) - sys.C * ref.qd(smp.t) - s.K * ref.q(smp.t));
      aerr = std::max(aerr, (smp.qdd - acc).cwiseAbs().maxCoeff());
      aden = std::max(aden, acc.cwiseAbs().maxCoeff());
    }
    WARN(o.describe() << ": max|dq|/max|q| = " << err << ", max|dq''|/max|q''| = " << aerr / aden
                      << ", energy residual " << worst << " (D = " << eb.dissipated() << ", W = " << eb.work()
                      << ", E0 = " << eb.initial() << "); " << r.stats.describe());
    CHECK(err < kRelTol);
    CHECK(aerr / aden < (m == Method::Ida ? 1e-4 : 1e-6));  // IDA's q'' is the interpolant's derivative
    CHECK(worst < kBalanceTol);
    CHECK(eb.dissipated() > 0.0);
  }
}

// Reference: the analytic pair K(t) = sum a v v^T e^{-al t}(cos be t + al/be sin be t) and
// B(w) = sum 2 a al w0^2 v v^T / D (two modes, full 2x2). Tolerances: the kernel from the
// Filon transform of B on 0..30 rad/s (dw = 5e-3) within 1e-4 of max|K| (tail ~1e-5, grid
// ~2e-5); truncation ratios < 1e-3; interpolation between samples (kernel error + cubic
// interpolation error ~(w dt)^4 / 24 = 1e-7) within 5e-5; Kramers-Kronig
// A(w) - A(inf) within 2 % of max|A - A(inf)|, B(w) round trip within 1e-3 of max|B|.
TEST_CASE("retardation kernel of an analytic damped-mode pair, Kramers-Kronig round trip", "[kernel]") {
  constexpr double kKernelTol = 1e-4, kAddedMassTol = 0.02, kDampingTol = 1e-3, kInterpTol = 5e-5;
  const auto kp = analytic_kernel_from_damping();
  const RetardationKernel& k = *kp;
  REQUIRE(k.dim() == 2);
  REQUIRE(k.samples().size() == 2501);
  CHECK(k.truncation().ok());
  CHECK(k.truncation().r_omega < 1e-3);
  CHECK(k.truncation().r_t < 1e-3);
  CHECK(k.truncation().r_nyquist < 1e-3);  // pi / 0.02 s = 157 rad/s > w_max: nothing aliased
  double err = 0.0, kmax = 0.0;
  const auto t = k.times();
  for (std::size_t i = 0; i < t.size(); ++i) {
    err = std::max(err, (k.samples()[i] - K_exact(t[i])).cwiseAbs().maxCoeff());
    kmax = std::max(kmax, K_exact(t[i]).cwiseAbs().maxCoeff());
  }
  double ierr = 0.0;
  for (double tt = 0.013; tt < 49.0; tt += 0.37)
    ierr = std::max(ierr, (k.at(tt) - K_exact(tt)).cwiseAbs().maxCoeff());
  CHECK(k.at(50.5).isZero());
  double aerr = 0.0, amax = 0.0, berr = 0.0, bmax = 0.0;
  for (double w = 0.0; w <= 10.0; w += 0.05) {
    aerr = std::max(aerr, (k.added_mass(w) - A_exact(w)).cwiseAbs().maxCoeff());
    amax = std::max(amax, A_exact(w).cwiseAbs().maxCoeff());
    berr = std::max(berr, (k.damping(w) - B_exact(w)).cwiseAbs().maxCoeff());
    bmax = std::max(bmax, B_exact(w).cwiseAbs().maxCoeff());
  }
  WARN("kernel: max|dK|/max|K| = " << err / kmax << ", interpolation " << ierr / kmax
                                   << ", r_w = " << k.truncation().r_omega << ", r_t = " << k.truncation().r_t
                                   << "; KK: max|dA|/max|A| = " << aerr / amax
                                   << ", max|dB|/max|B| = " << berr / bmax);
  CHECK(err / kmax < kKernelTol);
  CHECK(ierr / kmax < kInterpTol);
  CHECK(aerr / amax < kAddedMassTol);
  CHECK(berr / bmax < kDampingTol);
}

// Reference: the truncation rules themselves (r_w, r_t >= 1e-3 must not pass silently).
TEST_CASE("kernel truncation checks refuse or warn", "[kernel]") {
  std::vector<double> w;
  std::vector<MatrixXd> B;
  for (int i = 0; i <= 300; ++i) {  // stops at 1.5 rad/s: B has not decayed
    w.push_back(0.005 * i);
    B.push_back(B_exact(w.back()));
  }
  KernelOptions o;
  o.dt = 0.05;
  o.t_trunc = 50.0;
  CHECK_THROWS_AS(RetardationKernel::from_damping(w, B, o), InputError);
  o.allow_truncation = true;
  const auto k = RetardationKernel::from_damping(w, B, o);
  CHECK(!k.truncation().ok());
  CHECK(k.truncation().r_omega > 1e-3);
  // Samples every 3 s (Nyquist 1.05 rad/s) cannot hold the 2.2-rad/s mode: warned, not refused.
  std::vector<double> wf;
  std::vector<MatrixXd> Bf;
  for (int i = 0; i <= 3000; ++i) {
    wf.push_back(0.01 * i);
    Bf.push_back(B_exact(wf.back()));
  }
  KernelOptions coarse;
  coarse.dt = 3.0;
  coarse.t_trunc = 60.0;
  const auto kc = RetardationKernel::from_damping(wf, Bf, coarse);
  CHECK(kc.truncation().r_nyquist > 1e-3);
  REQUIRE(kc.truncation().warnings.size() == 1);
  CHECK(kc.truncation().warnings[0].find("Nyquist") != std::string::npos);
  // A kernel cut at 5 s has not decayed: r_t
  std::vector<MatrixXd> samples;
  for (int i = 0; i <= 100; ++i) samples.push_back(K_exact(0.05 * i));
  CHECK_THROWS_AS(RetardationKernel::from_samples(0.05, samples), InputError);
  // Bad grids
  std::vector<double> wbad = {0.0, 1.0, 0.5};
  std::vector<MatrixXd> Bbad(3, MatrixXd::Identity(2, 2));
  CHECK_THROWS_AS(RetardationKernel::from_damping(wbad, Bbad, o), InputError);
}

// Reference: the exact order-4 realisation (poles -al +- i be of the two modes), B(w) > 0.
// Tolerances: order 4 found from the Hankel singular values; poles within 1e-3; every pole
// Re < 0 and min eig Re H(iw) >= -1e-6 max|B| on 0..20 rad/s (computed here from A, B, C);
// fit error < 1e-3 relative L2; an unstable kernel (growing e^{0.05 t}) is refused, not dropped.
TEST_CASE("state-space fit of the full 2x2 kernel: order, poles, stability, passivity", "[statespace]") {
  const auto kp = analytic_kernel_from_damping();
  const RadiationStateSpace ss = fit_state_space(*kp);
  std::string report;
  for (const auto& line : ss.report) report += line + "\n";
  INFO(report);
  WARN(ss.summary() << "; hankel sv: " << ss.hankel_sv[3] << ", " << ss.hankel_sv[4]);
  REQUIRE(ss.order == 4);
  CHECK(ss.stable);
  CHECK(ss.passive);
  CHECK(ss.fit_error < 1e-3);
  // independent pole check
  Eigen::EigenSolver<MatrixXd> es(ss.A);
  std::vector<std::complex<double>> expected;
  for (const auto& m : kernel_modes()) {
    expected.emplace_back(-m.al, m.be);
    expected.emplace_back(-m.al, -m.be);
  }
  for (const auto& p : expected) {
    double best = 1e9;
    for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i)
      best = std::min(best, std::abs(es.eigenvalues()(i) - p));
    CHECK(best < 1e-3);
  }
  CHECK(es.eigenvalues().real().maxCoeff() < 0.0);
  // independent passivity check
  double lo = 1e9, hi = 0.0;
  for (double w = 0.0; w <= 20.0; w += 0.01) {
    MatrixXd Re = (ss.C.cast<std::complex<double>>() *
                   (std::complex<double>(0.0, w) * Eigen::MatrixXcd::Identity(ss.order, ss.order) -
                    ss.A.cast<std::complex<double>>())
                       .inverse() *
                   ss.B.cast<std::complex<double>>())
                      .real();
    Re = 0.5 * (Re + Re.transpose()).eval();
    Eigen::SelfAdjointEigenSolver<MatrixXd> se(Re);
    lo = std::min(lo, se.eigenvalues().minCoeff());
    hi = std::max(hi, se.eigenvalues().cwiseAbs().maxCoeff());
  }
  CHECK(lo >= -1e-6 * hi);
  // transfer(): the block-by-block solve of the real modal form equals the dense C (iwI - A)^-1 B, and a
  // similar realisation that is not block diagonal (the dense fall-back) gives the same H(iw).
  RadiationStateSpace similar = ss;
  const MatrixXd T = MatrixXd::Identity(ss.order, ss.order) + 0.3 * MatrixXd::Ones(ss.order, ss.order);
  similar.A = T * ss.A * T.inverse();
  similar.B = T * ss.B;
  similar.C = ss.C * T.inverse();
  for (double w : {0.0, 0.7, 3.0}) {
    const Eigen::MatrixXcd dense =
        ss.C.cast<std::complex<double>>() *
        (std::complex<double>(0.0, w) * Eigen::MatrixXcd::Identity(ss.order, ss.order) -
         ss.A.cast<std::complex<double>>())
            .inverse() *
        ss.B.cast<std::complex<double>>();
    CHECK((ss.transfer(w) - dense).norm() < 1e-12 * dense.norm());
    CHECK((similar.transfer(w) - dense).norm() < 1e-10 * dense.norm());
  }
  // the impulse response and transfer matrix of the fit against the analytic ones
  CHECK((ss.impulse(1.3) - K_exact(1.3)).cwiseAbs().maxCoeff() < 1e-3);
  CHECK((ss.transfer(1.1).real() - B_exact(1.1)).cwiseAbs().maxCoeff() < 1e-2 * B_exact(1.0).norm());
  // A growing kernel: every realisation has a right-half-plane pole -> NumericalError with the report.
  std::vector<MatrixXd> grow;
  for (int i = 0; i <= 1000; ++i) {
    const double t = 0.02 * i;
    grow.push_back(MatrixXd::Constant(1, 1, std::exp(0.05 * t) * std::cos(t)));
  }
  KernelOptions ko;
  ko.allow_truncation = true;
  const auto gk = RetardationKernel::from_samples(0.02, grow, ko);
  try {
    fit_state_space(gk);
    FAIL("an unstable fit was accepted");
  } catch (const NumericalError& e) {
    INFO(e.what());
    CHECK(std::string(e.what()).find("right half-plane") != std::string::npos);
  }
}

// Reference: the exact response z(t) = e^{Zt} z0 of the 3-DOF system augmented with the EXACT
// realisation of the analytic kernel (matrix exponential, computed here). Tolerances:
// convolution and fitted state space each within 1 % of it and of each other (max|dq|/max|q|,
// 60 s free decay, BDF rtol 1e-8); IDA with either likewise; the convolution history holds
// exactly the accepted steps (steps + 1 points); the state-space first-order form has the
// eigenvalues of Z within 1e-3.
TEST_CASE("radiation: convolution and state space agree with the exact augmented system", "[radiation]") {
  constexpr double kRelTol = 0.01;
  const RadiatingCase c;
  const MatrixXd Z = exact_radiating_matrix(c);
  VectorXd z0 = VectorXd::Zero(Z.rows());
  z0.head(3) = c.q0;
  z0.segment(3, 3) = c.v0;
  const MatrixXd Phi = (Z * 0.05).exp();  // the sample interval
  std::vector<VectorXd> exact;
  VectorXd z = z0;
  for (int i = 0; i <= 1200; ++i) {
    exact.push_back(z.head(3));
    z = Phi * z;
  }
  auto ref = [&](double t) { return exact[static_cast<std::size_t>(std::lround(t / 0.05))]; };

  IntegratorSettings o;
  o.rtol = 1e-8;
  o.atol = 1e-10;
  o.duration = 60.0;
  o.sample_interval = 0.05;
  const LinearSystem conv = radiating_system(c, RadiationModel::Convolution);
  const LinearSystem sss = radiating_system(c, RadiationModel::StateSpace);
  const auto t0 = std::chrono::steady_clock::now();
  const IntegrationResult rc = integrate(conv, c.q0, c.v0, o);
  const auto t1 = std::chrono::steady_clock::now();
  const IntegrationResult rs = integrate(sss, c.q0, c.v0, o);
  const auto t2 = std::chrono::steady_clock::now();
  o.method = Method::Ida;
  const IntegrationResult ri = integrate(conv, c.q0, c.v0, o);
  const IntegrationResult ris = integrate(sss, c.q0, c.v0, o);
  INFO(rc.message << "\n" << rs.message << "\n" << ri.message << "\n" << ris.message);
  REQUIRE(rc.ok);
  REQUIRE(rs.ok);
  REQUIRE(ri.ok);
  REQUIRE(ris.ok);
  const double ec = history_error(rc.samples, ref), es = history_error(rs.samples, ref);
  const double ei = history_error(ri.samples, ref), d = history_difference(rc.samples, rs.samples);
  const double eis = history_error(ris.samples, ref);
  // how much radiation matters: the response without it
  LinearSystem none = conv;
  none.radiation = Radiation{};
  o.method = Method::CvodeBdf;
  const IntegrationResult rn = integrate(none, c.q0, c.v0, o);
  const double en = history_error(rn.samples, ref);
  WARN("radiation vs exact: convolution "
       << ec << " (" << std::chrono::duration<double>(t1 - t0).count() << " s; " << rc.stats.describe()
       << "), state space " << es << " (" << std::chrono::duration<double>(t2 - t1).count() << " s; "
       << rs.stats.describe() << "), IDA+convolution " << ei << " (" << ri.stats.describe()
       << "), conv vs ss " << d << ", IDA+state space " << eis << "; without radiation " << en);
  CHECK(ec < kRelTol);
  CHECK(es < kRelTol);
  CHECK(ei < kRelTol);
  CHECK(eis < kRelTol);
  CHECK(d < kRelTol);
  CHECK(en > 0.3);  // radiation is not negligible in this case
  CHECK(rc.stats.history_points == static_cast<std::size_t>(rc.stats.steps) + 1);
  CHECK(ri.stats.history_points == static_cast<std::size_t>(ri.stats.steps) + 1);

  // The first-order form of the state-space variant against Z's spectrum.
  const FirstOrderForm f = first_order_form(sss, c.q0, c.v0);
  REQUIRE(f.A.rows() == Z.rows());
  CHECK(f.x0.head(3) == c.q0);
  Eigen::EigenSolver<MatrixXd> ez(Z, false), ef(f.A, false);
  for (Eigen::Index i = 0; i < ez.eigenvalues().size(); ++i) {
    double best = 1e9;
    for (Eigen::Index j = 0; j < ef.eigenvalues().size(); ++j)
      best = std::min(best, std::abs(ez.eigenvalues()(i) - ef.eigenvalues()(j)));
    CHECK(best < 1e-3);
  }
  const MatrixXd Cout = f.output_matrix(MatrixXd::Identity(3, 3));
  CHECK((Cout * (f.A * 2.0).exp() * f.x0 - ref(2.0)).norm() < 1e-3 * c.q0.norm());
  CHECK_THROWS_AS(first_order_form(conv, c.q0, c.v0), InputError);
}

// Reference: passivity (B(w) >= 0) and the energy identity T + V + R = E0 with R the radiated work
// int q'^T P^T f_r dt (trapezoid over 2-ms samples). Tolerances: the mechanical energy never
// exceeds E0 (1e-9 relative) and |T + V + R - E0| / E0 < 1e-4 for convolution and state space.
TEST_CASE("radiation: energy never grows and kinetic + potential + radiated is conserved",
          "[radiation][energy]") {
  constexpr double kBalanceTol = 1e-4;
  const RadiatingCase c;
  IntegratorSettings o;
  o.rtol = 1e-9;
  o.atol = 1e-11;
  o.duration = 40.0;
  o.sample_interval = 0.002;
  for (RadiationModel model : {RadiationModel::Convolution, RadiationModel::StateSpace}) {
    const LinearSystem sys = radiating_system(c, model);
    EnergyBalance eb(sys.M, sys.K);
    double grow = -1.0, worst = 0.0, E0 = 0.0;
    const IntegrationResult r = integrate(
        sys, c.q0, c.v0, o,
        [&](const Sample& s) {
          eb.add(s.t, s.q, s.qd, s.f_rad, s.f_ext);
          if (s.t == 0.0) E0 = eb.initial();
          grow = std::max(grow, (eb.mechanical() - E0) / E0);
          worst = std::max(worst, std::abs(eb.residual()) / E0);
        },
        false);
    INFO(r.message);
    REQUIRE(r.ok);
    WARN((model == RadiationModel::Convolution ? "convolution" : "state space")
         << ": max (E - E0)/E0 = " << grow << ", max |T+V+R-E0|/E0 = " << worst << ", radiated "
         << eb.radiated() / E0 << " E0; " << r.stats.describe());
    CHECK(grow <= 1e-9);
    CHECK(worst < kBalanceTol);
    CHECK(eb.radiated() > 0.5 * E0);
  }
}

// Reference: the failure contract (ok = false, message, last good time, samples kept).
TEST_CASE("solver failures keep the samples so far", "[integrator][failure]") {
  const ModalSystem s = make_system({2.0, 0.5}, 5u);
  LinearSystem sys;
  sys.M = s.M;
  sys.K = s.K;
  const VectorXd q0 = VectorXd::Ones(2), v0 = VectorXd::Zero(2);
  IntegratorSettings o;
  o.duration = 10.0;
  o.sample_interval = 0.01;
  SECTION("max steps exceeded") {
    o.max_steps = 300;
    const IntegrationResult r = integrate(sys, q0, v0, o);
    INFO(r.message);
    CHECK_FALSE(r.ok);
    CHECK(r.message.find("max_steps") != std::string::npos);
    REQUIRE(!r.samples.empty());
    CHECK(r.last_good_time > 0.0);
    CHECK(r.last_good_time < 10.0);
    CHECK(r.samples.back().t <= r.last_good_time);
    CHECK(r.samples.back().t > r.last_good_time - o.sample_interval);
    CHECK(r.stats.steps == 300);
  }
  SECTION("a load that turns NaN: CVODE and IDA name the flag and the cause") {
    sys.F = VectorXd::Ones(2);
    sys.u = {[](double t) { return t < 1.0 ? std::sin(t) : std::numeric_limits<double>::quiet_NaN(); }};
    for (Method m : {Method::CvodeBdf, Method::CvodeAdams, Method::Ida}) {
      o.method = m;
      const IntegrationResult r = integrate(sys, q0, v0, o);
      INFO(r.message);
      CHECK_FALSE(r.ok);
      CHECK(r.message.find(m == Method::Ida ? "IDA_" : "CV_") != std::string::npos);
      CHECK(r.message.find("u[0]") != std::string::npos);
      REQUIRE(!r.samples.empty());
      CHECK(r.last_good_time <= 1.0);
      CHECK(r.last_good_time > 0.8);
      CHECK(r.samples.back().t <= r.last_good_time);
      CHECK(r.samples.back().t > r.last_good_time - o.sample_interval);
    }
  }
  SECTION("bad settings are InputErrors") {
    o.rtol = 0.0;
    CHECK_THROWS_AS(integrate(sys, q0, v0, o), InputError);
    o.rtol = 1e-8;
    LinearSystem bad = sys;
    bad.M(0, 0) = -1.0;
    CHECK_THROWS_AS(integrate(bad, q0, v0, o), InputError);
    bad = sys;
    bad.radiation.model = RadiationModel::Convolution;
    CHECK_THROWS_AS(integrate(bad, q0, v0, o), InputError);
    CHECK_THROWS_AS(integrate(sys, VectorXd::Ones(3), v0, o), InputError);
  }
}

// Reference: the convolution sum itself, with a constant velocity v from t = 0:
// f(t) = int_0^t K(s) ds v, integrated here by composite Simpson on the analytic kernel.
// Tolerance 1e-5 relative (trapezoid over 0.01-s steps + kernel interpolation); with
// truncate_history the held history stays bounded by t_trunc.
TEST_CASE("convolution of a constant velocity equals the integral of the kernel", "[radiation]") {
  const auto kp = analytic_kernel_from_damping();
  RadiationConvolution conv(kp, true);
  const Eigen::Vector2d v(0.7, -0.3);
  conv.reset(0.0, v);
  int done = 0;
  for (double t : {3.0, 20.0, 60.0}) {
    for (; 0.01 * (done + 1) <= t + 1e-9; ++done) conv.accept(0.01 * (done + 1), v);
    Eigen::Matrix2d I = Eigen::Matrix2d::Zero();
    const double T = std::min(t, 50.0);
    const int N = 20000;
    for (int j = 0; j <= N; ++j) {
      const double w = (j == 0 || j == N) ? 1.0 : (j % 2 ? 4.0 : 2.0);
      I += w * K_exact(T * j / N);
    }
    I *= T / N / 3.0;
    const Eigen::Vector2d expect = I * v;
    const VectorXd got = conv.force(t, v);
    CHECK((got - expect).norm() < 1e-5 * expect.norm() + 1e-6);
  }
  CHECK(conv.history_size() < 5100);
  CHECK(conv.accepted_count() == 6001);
}
