// RadiationStateSpace: ERA fit of the retardation kernel with stability and passivity checks.
// See the header for the algorithm.
#include "timedomain/RadiationStateSpace.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "core/Constants.hpp"
#include "core/Errors.hpp"

namespace monotower {
namespace {

/// exp(A t) for the real modal form (1x1 and 2x2 [[s, w], [-w, s]] blocks); general A otherwise.
Eigen::MatrixXd modal_exp(const Eigen::MatrixXd& A, double t) {
  const Eigen::Index n = A.rows();
  bool modal = true;
  for (Eigen::Index i = 0; i < n && modal; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      if (std::abs(i - j) > 1 && A(i, j) != 0.0) {
        modal = false;
        break;
      }
  if (!modal) return (A * t).exp();
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index i = 0; i < n;) {
    if (i + 1 < n && A(i + 1, i) != 0.0) {
      const double s = A(i, i), w = A(i, i + 1), e = std::exp(s * t);
      E(i, i) = E(i + 1, i + 1) = e * std::cos(w * t);
      E(i, i + 1) = e * std::sin(w * t);
      E(i + 1, i) = -e * std::sin(w * t);
      i += 2;
    } else {
      E(i, i) = std::exp(A(i, i) * t);
      i += 1;
    }
  }
  return E;
}

struct Candidate {
  RadiationStateSpace ss;
  std::string rejection;  // empty: acceptable
};

/// Realises order n from the thin SVD of H0 and the shifted Hankel matrix H1.
Candidate realise(int n, Eigen::Index m, double T, const Eigen::MatrixXd& U, const Eigen::VectorXd& S,
                  const Eigen::MatrixXd& V, const Eigen::MatrixXd& H1) {
  Candidate c;
  const Eigen::VectorXd sq = S.head(n).cwiseSqrt(), isq = sq.cwiseInverse();
  const Eigen::MatrixXd Ad =
      isq.asDiagonal() * (U.leftCols(n).transpose() * H1 * V.leftCols(n)) * isq.asDiagonal();
  const Eigen::MatrixXd Bd = sq.asDiagonal() * V.leftCols(n).topRows(m).transpose();
  const Eigen::MatrixXd Cd = U.leftCols(n).topRows(m) * sq.asDiagonal();

  Eigen::EigenSolver<Eigen::MatrixXd> es(Ad);
  if (es.info() != Eigen::Success) {
    c.rejection = "eigen-decomposition of the discrete system matrix failed";
    return c;
  }
  const Eigen::VectorXcd lam = es.eigenvalues();
  const Eigen::MatrixXcd vec = es.eigenvectors();
  Eigen::MatrixXd Tm(n, n);
  Eigen::MatrixXd Ac = Eigen::MatrixXd::Zero(n, n);
  std::vector<std::string> bad;
  double max_re = -std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < n;) {
    std::complex<double> l = lam(i);
    const bool pair = std::abs(l.imag()) > 1e-12 * std::max(std::abs(l), 1e-300) && i + 1 < n;
    if (pair && l.imag() < 0.0 && std::abs(lam(i + 1) - std::conj(l)) < 1e-8 * std::abs(l)) l = lam(i + 1);
    const std::complex<double> mu = std::log(l) / T;  // continuous pole
    max_re = std::max(max_re, mu.real());
    if (std::abs(l) >= 1.0)
      bad.push_back(fmt::format("pole {:.5g}{:+.5g}i in the right half-plane (|eig Ad| = {:.8f})", mu.real(),
                                mu.imag(), std::abs(l)));
    if (pair) {
      const Eigen::Index src = (l == lam(i)) ? i : i + 1;
      Tm.col(i) = vec.col(src).real();
      Tm.col(i + 1) = vec.col(src).imag();
      Ac(i, i) = Ac(i + 1, i + 1) = mu.real();
      Ac(i, i + 1) = mu.imag();
      Ac(i + 1, i) = -mu.imag();
      i += 2;
    } else {
      if (l.real() <= 0.0)
        bad.push_back(
            fmt::format("real discrete pole {:.5g} <= 0 (no continuous-time equivalent; noise at the "
                        "Nyquist frequency of T = {} s)",
                        l.real(), T));
      Tm.col(i) = vec.col(i).real();
      Ac(i, i) = std::log(std::abs(l.real())) / T;
      i += 1;
    }
  }
  c.ss.max_pole_real = max_re;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(Tm);
  const double rc = lu.rcond();
  if (!(rc > 1e-12)) bad.push_back(fmt::format("modal basis nearly defective (rcond {:.2g})", rc));
  c.ss.A = Ac;
  c.ss.B = lu.solve(Bd);
  c.ss.C = Cd * Tm;
  c.ss.order = n;
  c.ss.era_dt = T;
  c.ss.stable = max_re < 0.0;
  for (const auto& b : bad) c.rejection += (c.rejection.empty() ? "" : "; ") + b;
  return c;
}

void assess(RadiationStateSpace& ss, const RetardationKernel& kernel, const FitOptions& o) {
  // Fit error over every kernel sample.
  const auto& K = kernel.samples();
  const Eigen::MatrixXd Phi = modal_exp(ss.A, kernel.dt());
  Eigen::MatrixXd X = ss.B;
  double num = 0.0, den = 0.0;
  for (const auto& Kk : K) {
    num += (ss.C * X - Kk).squaredNorm();
    den += Kk.squaredNorm();
    X = Phi * X;
  }
  ss.fit_error = std::sqrt(num / std::max(den, std::numeric_limits<double>::min()));
  // Passivity on the grid and at the pole frequencies.
  std::vector<double> grid = o.check_omega;
  if (grid.empty()) {
    const double wn = kPi / ss.era_dt;
    for (int i = 0; i < 2000; ++i) grid.push_back(wn * i / 1999.0);
  }
  for (const auto& p : ss.poles())
    if (p.imag() >= 0.0) grid.push_back(p.imag());
  const DampingEigenvalues d = damping_eigenvalues(ss, grid);
  ss.min_damping_eig = d.min_eig;
  ss.min_damping_omega = d.omega_at_min;
  ss.max_damping_norm = d.max_norm;
  ss.passive = ss.min_damping_eig >= -o.passivity_tol * ss.max_damping_norm;
}

}  // namespace

DampingEigenvalues damping_eigenvalues(const RadiationStateSpace& ss, const std::vector<double>& grid,
                                       const Eigen::MatrixXd& dashpot) {
  DampingEigenvalues d;
  d.min_eig = std::numeric_limits<double>::infinity();
  for (double w : grid) {
    const Eigen::MatrixXcd H = ss.transfer(w);
    Eigen::MatrixXcd Hh = 0.5 * (H + H.adjoint());
    if (dashpot.size() > 0) Hh += dashpot.cast<std::complex<double>>();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> se(Hh, Eigen::EigenvaluesOnly);
    const double lo = se.eigenvalues().minCoeff(), hi = se.eigenvalues().cwiseAbs().maxCoeff();
    if (lo < d.min_eig) {
      d.min_eig = lo;
      d.omega_at_min = w;
    }
    d.max_norm = std::max(d.max_norm, hi);
  }
  return d;
}

Eigen::MatrixXcd RadiationStateSpace::transfer(double omega) const {
  using cd = std::complex<double>;
  const Eigen::Index n = A.rows();
  // The real modal form (1x1 and 2x2 diagonal blocks) is solved block by block: O(n m) per frequency
  // instead of a dense LU, which matters for the thousands of component frequencies of an irregular sea.
  std::vector<Eigen::Index> start;
  bool blocks = true;
  for (Eigen::Index i = 0; i < n && blocks;) {
    const Eigen::Index w = i + 1 < n && A(i + 1, i) != 0.0 ? 2 : 1;
    start.push_back(i);
    for (Eigen::Index r = 0; r < n && blocks; ++r)
      for (Eigen::Index c = i; c < i + w; ++c)
        if ((r < i || r >= i + w) && A(r, c) != 0.0) blocks = false;
    i += w;
  }
  if (!blocks) {
    Eigen::MatrixXcd R = -A.cast<cd>();
    R.diagonal().array() += cd(0.0, omega);
    return C.cast<cd>() * R.partialPivLu().solve(B.cast<cd>());
  }
  Eigen::MatrixXcd X(n, B.cols());
  const cd iw(0.0, omega);
  for (std::size_t b = 0; b < start.size(); ++b) {
    const Eigen::Index i = start[b], w = (b + 1 < start.size() ? start[b + 1] : n) - i;
    if (w == 1) {
      X.row(i) = B.row(i).cast<cd>() / (iw - A(i, i));
      continue;
    }
    // [[iw - a, -b], [-c, iw - d]]^-1 by Cramer's rule (2x2).
    const cd p = iw - A(i, i), q = -A(i, i + 1), r = -A(i + 1, i), t = iw - A(i + 1, i + 1);
    const cd det = p * t - q * r;
    X.row(i) = (t * B.row(i).cast<cd>() - q * B.row(i + 1).cast<cd>()) / det;
    X.row(i + 1) = (p * B.row(i + 1).cast<cd>() - r * B.row(i).cast<cd>()) / det;
  }
  return C.cast<cd>() * X;
}

Eigen::MatrixXd RadiationStateSpace::impulse(double t) const { return C * modal_exp(A, t) * B; }

std::vector<std::complex<double>> RadiationStateSpace::poles() const {
  std::vector<std::complex<double>> p;
  if (A.rows() == 0) return p;
  Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) p.push_back(es.eigenvalues()(i));
  return p;
}

std::string RadiationStateSpace::summary() const {
  return fmt::format(
      "radiation state space: order {}, fit error {:.3g} (relative L2), max Re(pole) {:.4g} 1/s ({}), min "
      "damping eigenvalue {:.3g} at {:.4g} rad/s vs max |B| {:.3g} ({}), ERA step {} s",
      order, fit_error, max_pole_real, stable ? "stable" : "UNSTABLE", min_damping_eig, min_damping_omega,
      max_damping_norm, passive ? "passive" : "NOT passive", era_dt);
}

RadiationStateSpace fit_state_space(const RetardationKernel& kernel, const FitOptions& o) {
  const Eigen::Index m = kernel.dim();
  const long ns = static_cast<long>(kernel.samples().size());
  if (o.order < 0 || o.max_order < 1 || !(o.sv_threshold > 0.0 && o.sv_threshold < 1.0) ||
      o.hankel_blocks < 0 || o.era_dt < 0.0 || !(o.passivity_tol >= 0.0))
    throw InputError(fmt::format(
        "state-space fit: order = {}, max_order = {}, sv_threshold = {}, hankel_blocks = {}, era_dt = {}, "
        "passivity_tol = {}; need order >= 0, max_order >= 1, 0 < sv_threshold < 1, hankel_blocks >= 0, "
        "era_dt >= 0, passivity_tol >= 0",
        o.order, o.max_order, o.sv_threshold, o.hankel_blocks, o.era_dt, o.passivity_tol));
  // Decimation d and block count nb with (2 nb - 1) d <= ns - 1.
  long nb = o.hankel_blocks > 0 ? o.hankel_blocks : std::max(20L, 400L / static_cast<long>(m));
  long d = 1;
  if (o.era_dt > 0.0) {
    d = std::max(1L, std::lround(o.era_dt / kernel.dt()));
    if (o.hankel_blocks == 0) nb = std::min(nb, ((ns - 1) / d + 1) / 2);
  } else {
    d = std::max(1L, (ns - 1) / (2 * nb - 1));
  }
  nb = std::min(nb, ((ns - 1) / d + 1) / 2);
  if (nb < 2)
    throw InputError(
        fmt::format("state-space fit: {} kernel samples at an ERA step of {} samples leave {} Hankel "
                    "blocks; need at least 2",
                    ns, d, nb));
  const double T = static_cast<double>(d) * kernel.dt();
  const Eigen::Index rows = m * nb;
  Eigen::MatrixXd H0(rows, rows), H1(rows, rows);
  const auto& Y = kernel.samples();
  for (long i = 0; i < nb; ++i)
    for (long j = 0; j < nb; ++j) {
      H0.block(i * m, j * m, m, m) = Y[static_cast<std::size_t>((i + j) * d)];
      H1.block(i * m, j * m, m, m) = Y[static_cast<std::size_t>((i + j + 1) * d)];
    }
  Eigen::BDCSVD<Eigen::MatrixXd> svd(H0, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd S = svd.singularValues();
  if (!(S(0) > 0.0))
    throw NumericalError("state-space fit: the kernel is zero (first Hankel singular value 0)");

  RadiationStateSpace best;
  for (Eigen::Index i = 0; i < S.size(); ++i) best.hankel_sv.push_back(S(i) / S(0));
  int n0 = o.order;
  if (n0 == 0) {
    n0 = 0;
    while (n0 < S.size() && S(n0) >= o.sv_threshold * S(0)) ++n0;
    n0 = std::min(n0, o.max_order);
  }
  n0 = std::min<int>(n0, static_cast<int>(rows) - 1);
  std::vector<std::string> report;
  report.push_back(fmt::format("ERA: {} Hankel blocks of {}x{}, step T = {} s, starting order {} ({})", nb, m,
                               m, T, n0,
                               o.order > 0 ? "given" : fmt::format("s_n/s_1 >= {}", o.sv_threshold)));
  for (int n = n0; n >= 1; --n) {
    Candidate c = realise(n, m, T, svd.matrixU(), S, svd.matrixV(), H1);
    if (c.rejection.empty()) {
      assess(c.ss, kernel, o);
      if (o.require_passive && !c.ss.passive)
        c.rejection =
            fmt::format("not passive: damping eigenvalue {:.3g} at {:.4g} rad/s < -{} * {:.3g}",
                        c.ss.min_damping_eig, c.ss.min_damping_omega, o.passivity_tol, c.ss.max_damping_norm);
    }
    if (!c.rejection.empty()) {
      report.push_back(fmt::format("order {}: REJECTED: {}", n, c.rejection));
      continue;
    }
    report.push_back(fmt::format("order {}: accepted: {}", n, c.ss.summary()));
    c.ss.hankel_sv = best.hankel_sv;
    c.ss.report = std::move(report);
    return c.ss;
  }
  std::string msg = "state-space fit of the radiation kernel failed; no order is stable";
  msg += o.require_passive ? " and passive:" : ":";
  for (const auto& r : report) msg += "\n  " + r;
  throw NumericalError(msg);
}

}  // namespace monotower
