#pragma once
// Closed-form references for the time-domain tests (test_timedomain, test_exact_propagator): a random SPD
// system with prescribed periods and the exact modal solution of its damped, sinusoidally loaded motion.
// Nothing from src/ (only Eigen).
#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <random>
#include <vector>

namespace monotower::testing {

using Eigen::MatrixXd;
using Eigen::VectorXd;
constexpr double kRefPi = 3.14159265358979323846;

// ---- A random SPD system with prescribed periods ------------------------------------------------
// Phi: random mode shapes (fixed seed); M = Phi^-T Phi^-1, K = Phi^-T diag(w^2) Phi^-1, so that
// Phi^T M Phi = I and Phi^T K Phi = diag(w^2) exactly by construction.
struct ModalSystem {
  MatrixXd M, K, Phi;
  VectorXd w;
};

ModalSystem make_system(const std::vector<double>& periods, unsigned seed) {
  const auto n = static_cast<Eigen::Index>(periods.size());
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  ModalSystem s;
  s.Phi = MatrixXd::Identity(n, n) * 1.5;
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) s.Phi(i, j) += U(gen);
  s.w.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) s.w(k) = 2.0 * kRefPi / periods[static_cast<std::size_t>(k)];
  const MatrixXd X = s.Phi.inverse();
  s.M = X.transpose() * X;
  s.K = X.transpose() * s.w.array().square().matrix().asDiagonal() * X;
  s.M = 0.5 * (s.M + s.M.transpose()).eval();
  s.K = 0.5 * (s.K + s.K.transpose()).eval();
  return s;
}

/// Exact modal solution of M q'' + (aM + bK) q' + K q = F sin(Om t) (set F empty for no load).
struct ModalReference {
  const ModalSystem& s;
  double ra = 0.0, rb = 0.0;  // Rayleigh
  VectorXd g;                 // Phi^T F
  double Om = 0.0;
  VectorXd eta0, etad0;
  ModalReference(const ModalSystem& sys, const VectorXd& q0, const VectorXd& v0, double a = 0.0,
                 double b = 0.0, const VectorXd& F = {}, double Om_ = 0.0)
      : s(sys), ra(a), rb(b), Om(Om_) {
    const MatrixXd X = s.Phi.inverse();
    eta0 = X * q0;
    etad0 = X * v0;
    g = F.size() ? VectorXd(s.Phi.transpose() * F) : VectorXd::Zero(q0.size());
  }
  // eta_k and its derivative.
  void mode(Eigen::Index k, double t, double& e, double& ed) const {
    const double w = s.w(k), z = 0.5 * (ra / w + rb * w);
    // Particular solution of eta'' + 2 z w eta' + w^2 eta = g sin(Om t): Im(G e^{i Om t}).
    const std::complex<double> G = g(k) / std::complex<double>(w * w - Om * Om, 2.0 * z * w * Om);
    const std::complex<double> E = G * std::exp(std::complex<double>(0.0, Om * t));
    const double ep = E.imag(), epd = (std::complex<double>(0.0, Om) * E).imag();
    const double ep0 = G.imag(), epd0 = (std::complex<double>(0.0, Om) * G).imag();
    const double x0 = eta0(k) - ep0, xd0 = etad0(k) - epd0;
    const double wd = w * std::sqrt(1.0 - z * z), dec = std::exp(-z * w * t);
    const double c = std::cos(wd * t), sn = std::sin(wd * t);
    const double A = x0, B = (xd0 + z * w * x0) / wd;
    e = dec * (A * c + B * sn) + ep;
    ed = dec * (-z * w * (A * c + B * sn) + wd * (-A * sn + B * c)) + epd;
  }
  VectorXd q(double t) const { return physical(t, false); }
  VectorXd qd(double t) const { return physical(t, true); }
  /// Phi eta(t), or Phi eta'(t).
  VectorXd physical(double t, bool derivative) const {
    VectorXd eta(s.w.size());
    double e, ed;
    for (Eigen::Index k = 0; k < eta.size(); ++k) {
      mode(k, t, e, ed);
      eta(k) = derivative ? ed : e;
    }
    return s.Phi * eta;
  }
};

/// The Rayleigh-damped, harmonically forced 4-DOF case the integrator tests share: periods 4, 1.7, 0.6,
/// 0.25 s (seed 99), C = ra M + rb K, load F sin(Om t), and its initial state.
struct DampedForcedCase {
  ModalSystem s = make_system({4.0, 1.7, 0.6, 0.25}, 99u);
  double ra = 0.05, rb = 0.002, Om = 2.7;
  VectorXd q0 = (VectorXd(4) << 0.3, -0.1, 0.2, 0.05).finished();
  VectorXd v0 = (VectorXd(4) << -0.5, 0.2, 0.1, 1.0).finished();
  VectorXd F = (VectorXd(4) << 1.0, 0.5, -0.8, 0.3).finished();
  ModalReference reference() const { return ModalReference(s, q0, v0, ra, rb, F, Om); }
};

}  // namespace monotower::testing
