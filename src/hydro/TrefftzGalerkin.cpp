// The single-domain Trefftz sum and its Galerkin system; see TrefftzGalerkin.hpp and the banner of
// ExternalTrefftz.cpp for the conventions.
#include "hydro/TrefftzGalerkin.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/Constants.hpp"
#include "core/Errors.hpp"
#include "core/Quadrature.hpp"
#include "core/SymmetricPart.hpp"
#include "hydro/ScaledBessel.hpp"
#include "hydro/WaveDispersion.hpp"

namespace monotower {
namespace {
using cd = std::complex<double>;

// Z_0 = cosh(Kz)/cosh(Kd) and its derivative, without overflow for large Kd.
void z0_eval(double K, double d, double z, double& v, double& dv) {
  const double e = std::exp(K * (z - d)), a = std::exp(-2.0 * K * z), b = std::exp(-2.0 * K * d);
  v = e * (1.0 + a) / (1.0 + b);
  dv = K * e * (1.0 - a) / (1.0 + b);
}

}  // namespace

namespace trefftz {

std::vector<Node> wetted_surface(const TowerGeometry& geometry, int points, double max_piece, double k_osc,
                                 double K_surface, const ExtraFields* extra) {
  const Model& m = geometry.model();
  const double d = m.environment.sea_depth, l2 = m.tower.caisson_height;
  double hmax = max_piece;
  if (k_osc > 0.0) hmax = std::min(hmax, points / (2.0 * k_osc));
  std::vector<double> breaks;
  for (double z : geometry.breakpoints())
    if (z > 0.0 && z < d) breaks.push_back(z);
  if (l2 > 0.0 && l2 < d) breaks.push_back(l2);
  if (K_surface > 0.0) {
    // Graded towards the free surface for Z_0 ~ e^{K (z - d)}.
    for (double s = 1.0 / K_surface; s < d; s *= 2.0) breaks.push_back(d - s);
  }
  if (extra)  // the jumps of appended fields (a section height's T_V)
    for (double z : extra->breakpoints)
      if (z > 0.0 && z < d) breaks.push_back(z);
  std::sort(breaks.begin(), breaks.end());
  std::vector<Node> nodes;
  const QuadratureRule wall = composite_gauss(0.0, d, breaks, points, hmax);
  nodes.reserve(wall.nodes.size() + 64);
  for (std::size_t i = 0; i < wall.nodes.size(); ++i) {
    const double z = wall.nodes[i];
    const double R = geometry.outer_radius(z), Rp = geometry.outer_slope(z);
    Node n;
    n.r = R;
    n.z = z;
    n.weight = wall.weights[i] * R;
    n.n_r = 1.0;
    n.n_z = -Rp;
    n.stretch = std::sqrt(1.0 + Rp * Rp);
    nodes.push_back(n);
  }
  // The horizontal face at l2: the caisson roof S2 when r1 < r2.
  if (l2 > 0.0 && l2 < d) {
    const double r1 = geometry.r1(), r2 = geometry.r2();
    if (std::abs(r2 - r1) > 1e-12 * std::max(r1, r2)) {
      double hface = hmax;
      if (K_surface > 0.0 && K_surface * (d - l2) < 40.0) hface = std::min(hface, points / (2.0 * K_surface));
      const double ra = std::min(r1, r2), rb = std::max(r1, r2);
      const QuadratureRule face = composite_gauss(ra, rb, {}, points, hface);
      for (std::size_t i = 0; i < face.nodes.size(); ++i) {
        Node n;
        n.r = face.nodes[i];
        n.z = l2;
        n.weight = face.weights[i] * n.r;
        n.n_r = 0.0;
        n.n_z = r2 > r1 ? 1.0 : -1.0;
        n.stretch = 1.0;
        n.face = true;
        nodes.push_back(n);
      }
    }
  }
  return nodes;
}

FunctionSet::FunctionSet(int order, Surface surface, double omega, double g, double d, int q, double r_ref)
    : m_(order), q_(q), surface_(surface), omega_(omega), d_(d), r_ref_(r_ref) {
  if (order != 0 && order != 1) throw NumericalError("FunctionSet: order must be 0 or 1");
  if (q < 1) throw NumericalError("FunctionSet: q must be >= 1");
  switch (surface) {
    case Surface::Waves:
      K_ = waves::wave_number(omega, g, d);                 // (36a)
      k_ = waves::evanescent_wave_numbers(omega, g, d, q);  // (36b)
      waves::hankel_pair(m_, K_ * r_ref_, h_ref_, hd_ref_);
      break;
    case Surface::RigidLid:
      if (order == 0) throw NumericalError("FunctionSet: no rigid-lid limit for the axisymmetric problem");
      k_ = waves::evanescent_wave_numbers(0.0, g, d, q);  // j pi / d
      break;
    case Surface::ZeroPotential:
      k_ = waves::evanescent_wave_numbers(std::numeric_limits<double>::infinity(), g, d, q + 1);
      break;
  }
  for (double k : k_) {
    double ke, kd;
    waves::bessel_k_scaled_pair(m_, k * r_ref_, ke, kd);
    ke_ref_.push_back(ke);
  }
}

void FunctionSet::radial(double r, cd* R, cd* dR) const {
  int j = 0;
  if (surface_ == Surface::Waves) {
    // H_m(K r) / H_m(K r3)   (66a, complex outgoing form; (35a) for m = 0)
    cd h, hd;
    waves::hankel_pair(m_, K_ * r, h, hd);
    R[0] = h / h_ref_;
    dR[0] = K_ * hd / h_ref_;
    j = 1;
  } else if (surface_ == Surface::RigidLid) {
    // the j = 0 term of the rigid-lid family: the two-dimensional dipole r3 / r
    R[0] = r_ref_ / r;
    dR[0] = -r_ref_ / (r * r);
    j = 1;
  }
  // K_m(k_j r) / K_m(k_j r3) = e^{-k_j (r - r3)} K_me(k_j r) / K_me(k_j r3)   (66a)
  for (std::size_t i = 0; i < k_.size(); ++i, ++j) {
    const double k = k_[i];
    double ke, kd;
    waves::bessel_k_scaled_pair(m_, k * r, ke, kd);
    const double e = std::exp(-k * (r - r_ref_)) / ke_ref_[i];
    R[j] = ke * e;
    dR[j] = k * kd * e;
  }
}

void FunctionSet::vertical(double z, double* Z, double* dZ) const {
  int j = 0;
  if (surface_ == Surface::Waves) {
    z0_eval(K_, d_, z, Z[0], dZ[0]);  // Z_0 = cosh(Kz)/cosh(Kd)   (36a)
    j = 1;
  } else if (surface_ == Surface::RigidLid) {
    Z[0] = 1.0;
    dZ[0] = 0.0;
    j = 1;
  }
  for (std::size_t i = 0; i < k_.size(); ++i, ++j) {  // Z_j = cos(K_j z)   (36b)
    const double k = k_[i];
    Z[j] = std::cos(k * z);
    dZ[j] = -k * std::sin(k * z);
  }
}

void FunctionSet::evaluate(double r, double z, cd* phi, cd* phi_r, cd* phi_z) const {
  const int n = size();
  std::vector<cd> R(static_cast<std::size_t>(n)), dR(R);
  std::vector<double> Z(static_cast<std::size_t>(n)), dZ(Z);
  radial(r, R.data(), dR.data());
  vertical(z, Z.data(), dZ.data());
  for (std::size_t j = 0; j < static_cast<std::size_t>(n); ++j) {
    phi[j] = Z[j] * R[j];
    phi_r[j] = Z[j] * dR[j];
    phi_z[j] = dZ[j] * R[j];
  }
}

Assembly assemble(const FunctionSet& functions, const std::vector<Node>& nodes) {
  const int n = functions.size(), N = static_cast<int>(nodes.size());
  Assembly a;
  a.phi.resize(N, n);
  a.dphi_dn.resize(N, n);
  a.phi0_im = Eigen::VectorXd::Zero(N);
  a.dphi0_im = Eigen::VectorXd::Zero(N);
  a.weight.resize(N);
  a.stretch.resize(N);
  a.complex0 = functions.surface() == Surface::Waves;
  std::vector<cd> R(static_cast<std::size_t>(n)), dR(R);
  std::vector<double> Z(static_cast<std::size_t>(n)), dZ(Z);
  double last_r = -1.0, last_z = -1.0;
  for (int i = 0; i < N; ++i) {
    const Node& p = nodes[static_cast<std::size_t>(i)];
    // consecutive nodes share r on a wall of constant radius and z on the roof: evaluate once
    if (p.r != last_r) functions.radial(p.r, R.data(), dR.data());
    if (p.z != last_z) functions.vertical(p.z, Z.data(), dZ.data());
    last_r = p.r;
    last_z = p.z;
    for (int j = 0; j < n; ++j) {
      const std::size_t u = static_cast<std::size_t>(j);
      const cd v = Z[u] * R[u], dn = p.n_r * Z[u] * dR[u] + p.n_z * dZ[u] * R[u];
      a.phi(i, j) = v.real();
      a.dphi_dn(i, j) = dn.real();
      if (j == 0) {
        a.phi0_im(i) = v.imag();
        a.dphi0_im(i) = dn.imag();
      }
    }
    a.weight(i) = p.weight;
    a.stretch(i) = p.stretch;
  }
  return a;
}

Eigen::MatrixXcd project(const Assembly& a, const Eigen::MatrixXd& g) {
  // \int_Gamma phi_n g_i r dl for all n, i; only row 0 has an imaginary part.
  const Eigen::MatrixXd re = (a.weight.asDiagonal() * a.phi).transpose() * g;
  Eigen::MatrixXcd out = re.cast<cd>();
  if (a.complex0) {
    const Eigen::RowVectorXd im = (a.weight.cwiseProduct(a.phi0_im)).transpose() * g;
    out.row(0) += cd(0, 1) * im.cast<cd>();
  }
  return out;
}

namespace {
// Solve M X = P with symmetric diagonal scaling; real (LDLT of -M when definite) or complex (QR).
// Solve M X = P after the symmetric diagonal scaling Ms = S M S (unit diagonal) by the singular value
// decomposition with a Tikhonov filter: X = S V diag(s_k / (s_k^2 + lambda^2)) U^H S P, lambda = tau s_max.
// The Trefftz functions become nearly dependent on the wetted surface as q grows (condition 1e8 at q2 = 40
// for Draugen, 1e16 at q2 = 80): a plain solve then returns coefficients whose huge cancelling components
// make A(omega) jitter from one omega to the next by up to 1e-4, which the sigma^2 iteration of (57) cannot
// tolerate. The filter leaves every component with s_k >> lambda unchanged (relative change (lambda/s_k)^2,
// below 1e-14 for a well-conditioned system), damps the directions that round-off dominates, and is a smooth
// function of omega. For a complex symmetric M the filtered inverse stays symmetric (Takagi factorisation),
// so A + (i/omega) B = -pi rho P^T X keeps its reciprocity.
template <class Matrix>
Matrix scaled_solve(const Matrix& M, const Matrix& P, double tau, double& residual, double& condition,
                    double& backward, int& filtered) {
  const int n = static_cast<int>(M.rows());
  Eigen::VectorXd s(n);
  for (int k = 0; k < n; ++k) {
    const double a = std::abs(M(k, k));
    s(k) = a > 0.0 ? 1.0 / std::sqrt(a) : 1.0;
  }
  const Matrix Ms = s.asDiagonal() * M * s.asDiagonal();
  const Matrix Ps = s.asDiagonal() * P;
  Eigen::BDCSVD<Matrix> svd(Ms, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd sv = svd.singularValues();
  const double smax = sv.size() ? sv(0) : 0.0, lambda = tau * smax;
  Eigen::VectorXd filter(sv.size());
  filtered = 0;
  for (int k = 0; k < sv.size(); ++k) {
    filter(k) = sv(k) / (sv(k) * sv(k) + lambda * lambda);
    if (sv(k) < 10.0 * lambda) ++filtered;
  }
  condition = smax / std::max(sv.size() ? sv(sv.size() - 1) : 0.0, 1e-300);
  const Matrix Y = svd.matrixV() * (filter.asDiagonal() * (svd.matrixU().adjoint() * Ps));
  const Matrix X = s.asDiagonal() * Y;
  const double rn = (M * X - P).norm();
  residual = rn / std::max(P.norm(), 1e-300);
  backward = rn / std::max(M.norm() * X.norm() + P.norm(), 1e-300);
  return X;
}

// The filtered solve leaves a residual only in the damped directions; a residual of the order of the data
// means the system carries no information (or the numbers are not finite).
void check_solution(const GalerkinSolution& s, const std::string& what) {
  if (!(s.residual <= 1e-3) || !s.coefficients.allFinite()) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "Trefftz Galerkin system %s: backward error %.3g, residual %.3g, condition %.3g",
                  what.c_str(), s.backward_error, s.residual, s.condition);
    throw NumericalError(buf);
  }
}
}  // namespace

GalerkinSolution solve_galerkin(const Assembly& a, const Eigen::MatrixXd& data, double tau) {
  // (67a), (67b): M = Phi^T diag(w) dPhi/dn, P = Phi^T diag(w) data (test functions not conjugated).
  // Real products; the complex j = 0 column enters as a rank-one correction of row and column 0.
  const Eigen::MatrixXd wphi = a.weight.asDiagonal() * a.phi;
  const Eigen::MatrixXd Mre = wphi.transpose() * a.dphi_dn;
  GalerkinSolution out;
  out.rhs = project(a, data);
  if (!a.complex0) {
    const Eigen::MatrixXd Mr = symmetric_part(Mre);  // symmetric by Green's identity
    const Eigen::MatrixXd X = scaled_solve<Eigen::MatrixXd>(Mr, out.rhs.real(), tau, out.residual,
                                                            out.condition, out.backward_error, out.filtered);
    out.coefficients = X.cast<cd>();
  } else {
    Eigen::MatrixXcd M = Mre.cast<cd>();
    const Eigen::VectorXd wim = a.weight.cwiseProduct(a.phi0_im);
    const Eigen::RowVectorXd row = wim.transpose() * a.dphi_dn;  // Im phi_0 against Re dphi_k/dn
    const Eigen::VectorXd col = wphi.transpose() * a.dphi0_im;   // Re phi_n against Im dphi_0/dn
    M.row(0) += cd(0, 1) * row.cast<cd>();
    M.col(0) += cd(0, 1) * col.cast<cd>();
    M(0, 0) -= wim.dot(a.dphi0_im);
    out.coefficients = scaled_solve<Eigen::MatrixXcd>(M, out.rhs, tau, out.residual, out.condition,
                                                      out.backward_error, out.filtered);
  }
  check_solution(out, "(67)");
  return out;
}

GalerkinSolution solve_galerkin_paper(const Assembly& a, const FunctionSet& f, const Eigen::MatrixXd& data,
                                      double tau) {
  if (f.surface() != Surface::Waves) return solve_galerkin(a, data, tau);
  const int n = static_cast<int>(a.phi.cols());
  const int modes = static_cast<int>(data.cols());
  const cd beta = f.hankel_ref() / f.hankel_derivative_ref();  // H_m(K r3) / H_m'(K r3)
  // Real functions: column 0 = Re(beta phi_0) (the printed (66a) function), columns j >= 1 real already;
  // phibar_0 = -Im(beta phi_0) (66b).
  Eigen::MatrixXd phi = a.phi, dn = a.dphi_dn;
  phi.col(0) = beta.real() * a.phi.col(0) - beta.imag() * a.phi0_im;
  dn.col(0) = beta.real() * a.dphi_dn.col(0) - beta.imag() * a.dphi0_im;
  const Eigen::VectorXd bar = -(beta.imag() * a.phi.col(0) + beta.real() * a.phi0_im);
  const Eigen::VectorXd bar_dn = -(beta.imag() * a.dphi_dn.col(0) + beta.real() * a.dphi0_im);
  (void)bar;
  const Eigen::MatrixXd wphi = a.weight.asDiagonal() * phi;
  const Eigen::MatrixXd M = wphi.transpose() * dn;    // (67a)
  const Eigen::MatrixXd P = wphi.transpose() * data;  // (67b)
  GalerkinSolution out;
  double res1, cond1, res2, cond2, be1, be2;
  int f1, f2;
  const Eigen::MatrixXd c = scaled_solve<Eigen::MatrixXd>(M, P, tau, res1, cond1, be1, f1);
  // (39): sum_{k>=1} cbar_k m_nk = -c0 \int phi_n d phibar_0/dn r dl, n = 1..q.
  const Eigen::MatrixXd Mbar = M.bottomRightCorner(n - 1, n - 1);
  const Eigen::VectorXd pbar_unit = -(wphi.rightCols(n - 1).transpose() * bar_dn);
  const Eigen::MatrixXd pbar = pbar_unit * c.row(0);
  const Eigen::MatrixXd cbar = scaled_solve<Eigen::MatrixXd>(Mbar, pbar, tau, res2, cond2, be2, f2);
  out.coefficients.resize(n, modes);
  for (int i = 0; i < modes; ++i) {
    out.coefficients(0, i) = c(0, i) * beta;  // c0 Z_0 H(Kr)/H'(Kr3) = c0 beta phi_0
    for (int j = 1; j < n; ++j) out.coefficients(j, i) = cd(c(j, i), -cbar(j - 1, i));
  }
  out.rhs = project(a, data);
  out.residual = std::max(res1, res2);
  out.condition = std::max(cond1, cond2);
  out.backward_error = std::max(be1, be2);
  out.filtered = std::max(f1, f2);
  check_solution(out, "(67)/(39), paper variant");
  return out;
}

Eigen::MatrixXcd boundary_form(const GalerkinSolution& s) {
  // F_ik = \int_Gamma phi_k g_i r dl = sum_n P_ni C_nk
  return s.rhs.transpose() * s.coefficients;
}

Eigen::VectorXd boundary_error(const Assembly& a, const Eigen::MatrixXd& data, const Eigen::MatrixXcd& C) {
  // d phi/dn * stretch at the nodes: Re/Im of (dPhi_re + i dPhi0_im e_0^T) C
  Eigen::MatrixXd er = a.dphi_dn * C.real() - data, ei = a.dphi_dn * C.imag();
  if (a.complex0) {
    er -= a.dphi0_im * C.row(0).imag();
    ei += a.dphi0_im * C.row(0).real();
  }
  const Eigen::VectorXd w = a.weight.cwiseQuotient(a.stretch);  // r dl / stretch^2
  Eigen::VectorXd out(data.cols());
  for (int i = 0; i < data.cols(); ++i) {
    const double num = (w.array() * (er.col(i).array().square() + ei.col(i).array().square())).sum();
    const double den = (w.array() * data.col(i).array().square()).sum();
    out(i) = den > 0.0 ? std::sqrt(num / den) : std::sqrt(num);
  }
  return out;
}

}  // namespace trefftz

}  // namespace monotower
