// Reference solver, see AxisymmetricFem.hpp for the equations, the mesh and the conventions. Nothing here
// comes from src/ or from the other reference solvers (own dispersion roots, quadrature, Bessel ratios).
#include "reference/AxisymmetricFem.hpp"

#include <Eigen/Cholesky>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <map>
#include <stdexcept>

namespace monotower::reference {

namespace {
constexpr double kPi = 3.14159265358979323846;
using cd = std::complex<double>;

// Legendre P_n(x) and P_n'(x) by the three-term recurrence.
void legendre_pair(int n, double x, double& p, double& dp) {
  double p0 = 1.0, p1 = x;
  if (n == 0) {
    p = 1.0;
    dp = 0.0;
    return;
  }
  for (int k = 2; k <= n; ++k) {
    const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
    p0 = p1;
    p1 = p2;
  }
  p = p1;
  dp = (std::abs(x) < 1.0) ? n * (x * p1 - p0) / (x * x - 1.0) : 0.5 * n * (n + 1) * std::pow(x, n + 1);
}

// Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_n from the Tricomi guesses).
void gauss_legendre(int n, std::vector<double>& x, std::vector<double>& w) {
  x.assign(n, 0.0);
  w.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    double t = std::cos(kPi * (i + 0.75) / (n + 0.5)), p = 0.0, dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      legendre_pair(n, t, p, dp);
      const double dt = p / dp;
      t -= dt;
      if (std::abs(dt) < 1e-16) break;
    }
    legendre_pair(n, t, p, dp);
    x[n - 1 - i] = t;
    w[n - 1 - i] = 2.0 / ((1.0 - t * t) * dp * dp);
  }
}

const std::pair<std::vector<double>, std::vector<double>>& gauss_cached(int n) {
  static std::map<int, std::pair<std::vector<double>, std::vector<double>>> cache;
  auto it = cache.find(n);
  if (it == cache.end()) {
    std::pair<std::vector<double>, std::vector<double>> r;
    gauss_legendre(n, r.first, r.second);
    it = cache.emplace(n, std::move(r)).first;
  }
  return it->second;
}

// Gauss-Lobatto-Legendre nodes: -1, the roots of P_p', 1 (Newton on P_p' from Chebyshev-Lobatto guesses).
std::vector<double> gauss_lobatto(int p) {
  std::vector<double> x(p + 1);
  x[0] = -1.0;
  x[p] = 1.0;
  for (int i = 1; i < p; ++i) {
    double t = -std::cos(kPi * i / p);
    for (int it = 0; it < 100; ++it) {
      // P_p'(t) and P_p''(t) from (1 - t^2) P'' = 2 t P' - p (p + 1) P
      double P, dP;
      legendre_pair(p, t, P, dP);
      const double ddP = (2.0 * t * dP - p * (p + 1.0) * P) / (1.0 - t * t);
      const double dt = dP / ddP;
      t -= dt;
      if (std::abs(dt) < 1e-16) break;
    }
    x[i] = t;
  }
  return x;
}

// Lagrange polynomials on the nodes xn and their derivatives at t.
void lagrange(const std::vector<double>& xn, double t, double* l, double* dl) {
  const int n = static_cast<int>(xn.size());
  for (int i = 0; i < n; ++i) {
    double v = 1.0, dv = 0.0;
    for (int j = 0; j < n; ++j) {
      if (j == i) continue;
      const double f = 1.0 / (xn[i] - xn[j]);
      dv = dv * (t - xn[j]) * f + v * f;
      v *= (t - xn[j]) * f;
    }
    l[i] = v;
    dl[i] = dv;
  }
}

// ------------------------------------------------------------------ depth modes of the outer region
// y = k d with y tanh y = K d (propagating), y_j tan y_j = -K d in ((j - 1/2) pi, j pi) (evanescent), by
// bisection (monotone functions; 200 halvings reach the double resolution).
double propagating_y(double Kd) {
  double lo = 0.0, hi = std::max(Kd, std::sqrt(Kd)) + 1.0;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (mid * std::tanh(mid) < Kd ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}
double evanescent_y(double Kd, int j) {
  double lo = (j - 0.5) * kPi, hi = j * kPi;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (mid * std::tan(mid) + Kd < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// K_0(x) / K_1(x): the library functions below x = 600, the asymptotic series of both above.
double k0_over_k1(double x) {
  if (x < 600.0) return std::cyl_bessel_k(0.0, x) / std::cyl_bessel_k(1.0, x);
  auto series = [x](double nu) {
    const double mu = 4.0 * nu * nu;
    double term = 1.0, sum = 1.0;
    for (int k = 1; k < 20; ++k) {
      term *= (mu - (2.0 * k - 1.0) * (2.0 * k - 1.0)) / (k * 8.0 * x);
      sum += term;
    }
    return sum;
  };
  return series(0.0) / series(1.0);
}

struct DepthMode {
  enum class Kind { kCosh, kCos, kConstant } kind;
  double k;      // wavenumber
  double scale;  // normalisation
  double value(double z, double d) const {
    switch (kind) {
      case Kind::kCosh:  // cosh(kz) / N0 with N0 e^{-kd} formed without overflow
        return 0.5 * (std::exp(k * (z - d)) + std::exp(-k * (z + d))) / scale;
      case Kind::kCos:
        return std::cos(k * z) / scale;
      case Kind::kConstant:
        return 1.0;
    }
    return 0.0;
  }
};
}  // namespace

AxisymmetricBody AxisymmetricBody::stepped(double a, double b, double c, double d) {
  AxisymmetricBody body;
  body.caisson_radius = b;
  body.roof_level = c;
  body.depth = d;
  body.radius = [a](double) { return a; };
  body.slope = [](double) { return 0.0; };
  return body;
}

AxisymmetricFem::AxisymmetricFem(AxisymmetricBody body, double rho, double g, Options options)
    : body_(std::move(body)), rho_(rho), g_(g), opt_(options) {
  b_ = body_.caisson_radius;
  c_ = body_.roof_level;
  d_ = body_.depth;
  if (!(d_ > 0.0) || !(c_ >= 0.0) || !(c_ < d_) || !(b_ > 0.0))
    throw std::invalid_argument("AxisymmetricFem: need 0 <= roof level < depth, radius > 0");
  for (int k = 0; k <= 400; ++k) {
    const double z = c_ + (d_ - c_) * k / 400.0, re = body_.radius(z);
    if (!(re > 0.0) || !(re < b_))
      throw std::invalid_argument("AxisymmetricFem: the column must satisfy 0 < R_e(z) < caisson radius");
  }
  if (opt_.degree < 2) throw std::invalid_argument("AxisymmetricFem: degree must be >= 2");
  if (opt_.max_element <= 0.0) opt_.max_element = d_ / 10.0;
  if (opt_.outer_gap <= 0.0) opt_.outer_gap = std::min(d_, std::max(20.0, 0.5 * b_));
  R_ = b_ + opt_.outer_gap;
  ndtn_ = opt_.dtn_modes > 0 ? opt_.dtn_modes
                             : static_cast<int>(std::ceil(36.0 * d_ / (kPi * opt_.outer_gap))) + 1;
  gll_ = gauss_lobatto(opt_.degree);
  gauss_legendre(opt_.degree + 4, gauss_x_, gauss_w_);
  build_mesh();
  number_nodes();
}

AxisymmetricFem::Mapping AxisymmetricFem::map(double x, double z) const {
  if (x >= 0.0) return {b_ + x, 1.0, 0.0};
  const double re = body_.radius(z), s = body_.slope(z);
  return {re + (1.0 + x) * (b_ - re), b_ - re, -x * s};
}

namespace {
// Element edges on [x0, x1]: geometric layers (sizes h0 r^k, k = 1..layers, inside a first element of size
// h0) toward each graded end, the rest no larger than the sizing function size(y) of the distance y from
// x1 (marched from x1 down, then stretched to fit).
template <class Size>
std::vector<double> graded_interval(double x0, double x1, int layers0, int layers1, double h0, double ratio,
                                    Size size) {
  const double L = x1 - x0;
  const int ends = (layers0 > 0) + (layers1 > 0);
  h0 = std::min(h0, L / (ends + 1.0));
  const double a = layers0 > 0 ? x0 + h0 : x0, b = layers1 > 0 ? x1 - h0 : x1;
  std::vector<double> pts{x0};
  for (int k = layers0; k >= 1; --k) pts.push_back(x0 + h0 * std::pow(ratio, k));
  // middle [a, b]: march from b downward with the sizing function, then stretch to fit exactly
  std::vector<double> t{0.0};
  while (t.back() < b - a) t.push_back(t.back() + size(x1 - b + t.back()));
  const int n = static_cast<int>(t.size()) - 1;
  const double stretch = (b - a) / t[static_cast<std::size_t>(n)];
  const double last = (n >= 2 && (t[n] - (b - a)) > 0.5 * (t[n] - t[n - 1])) ? 1 : 0;  // merge a sliver
  const double scale = last ? (b - a) / t[static_cast<std::size_t>(n - 1)] : stretch;
  for (int i = (last ? n - 1 : n); i >= 0; --i) pts.push_back(b - t[static_cast<std::size_t>(i)] * scale);
  for (int k = 1; k <= layers1; ++k) pts.push_back(x1 - h0 * std::pow(ratio, k));
  pts.push_back(x1);
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end(), [](double u, double v) { return std::abs(u - v) < 1e-12; }),
            pts.end());
  return pts;
}
}  // namespace

void AxisymmetricFem::build_mesh() {
  const int nl = opt_.grading_layers, nb = std::max(1, nl / 4);
  const double ratio = opt_.grading_ratio, hmax = opt_.max_element;
  // wavelength at the highest frequency resolved
  const double Kd = opt_.max_omega * opt_.max_omega / g_ * d_;
  const double lambda = 2.0 * kPi * d_ / propagating_y(Kd);
  // the column's near field varies on the scale of its radius: elements near the surface (and across the
  // fluid in x) no larger than 3/4 of the smallest R_e, nor than a fraction of the wavelength
  double rmin = b_;
  for (int k = 0; k <= 400; ++k) rmin = std::min(rmin, body_.radius(c_ + (d_ - c_) * k / 400.0));
  const double hs = std::min({hmax, opt_.wavelength_fraction * lambda, 0.75 * rmin});
  const double zone = std::min(lambda, 3.0 * rmin);  // depth of the surface zone of size hs
  const double h0 = opt_.corner_size > 0.0 ? opt_.corner_size : std::min(hs, d_ / 12.0);
  const bool roof = c_ > 0.0;
  // x: block C on [-1, 0] (logical; physical width b - R_e(z) <= wc), blocks A, B on [0, R - b]
  double wc = 0.0;
  for (int k = 0; k <= 400; ++k) wc = std::max(wc, b_ - body_.radius(c_ + (d_ - c_) * k / 400.0));
  auto xs = [&](double) { return hs / wc; };
  std::vector<double> xc = graded_interval(-1.0, 0.0, nl, roof ? nl : 0, h0 / wc, ratio, xs);
  std::vector<double> xo =
      graded_interval(0.0, opt_.outer_gap, roof ? nl : 0, 0, h0, ratio, [&](double) { return hs; });
  xb_ = xc;
  xb_.insert(xb_.end(), xo.begin() + 1, xo.end());
  ic_ = static_cast<int>(xc.size()) - 1;
  // z: surface zone of size hs for one wavelength, then growing; layers toward c (roof edge), d
  // (waterline), the seabed foot and the breakpoints of R_e
  auto zsize = [&](double depth_below) { return std::min(hmax, std::max(hs, 0.6 * (depth_below - zone))); };
  std::vector<double> special{0.0};
  if (roof) special.push_back(c_);
  for (double z : body_.breakpoints)
    if (z > c_ + 1e-9 && z < d_ - 1e-9) special.push_back(z);
  special.push_back(d_);
  std::sort(special.begin(), special.end());
  zb_.assign(1, 0.0);
  for (std::size_t i = 0; i + 1 < special.size(); ++i) {
    const double z0 = special[i], z1 = special[i + 1];
    auto layers_at = [&](double z) { return (z == c_ && roof) || z == d_ ? nl : nb; };
    const double top_gap = d_ - z1;
    auto sz = [&](double y) { return zsize(top_gap + y); };
    const std::vector<double> piece = graded_interval(z0, z1, layers_at(z0), layers_at(z1), h0, ratio, sz);
    zb_.insert(zb_.end(), piece.begin() + 1, piece.end());
  }
  jc_ = 0;
  if (roof)
    while (zb_[static_cast<std::size_t>(jc_)] < c_ - 1e-12) ++jc_;
}

void AxisymmetricFem::number_nodes() {
  const int p = opt_.degree, nx = static_cast<int>(xb_.size()) - 1, nz = static_cast<int>(zb_.size()) - 1;
  nxn_ = nx * p + 1;
  nzn_ = nz * p + 1;
  id_.assign(static_cast<std::size_t>(nxn_) * nzn_, -1);
  // Only the element-boundary (skeleton) nodes are unknowns: element interiors are condensed statically
  // (they carry no free-surface, DtN or body term).
  unknowns_ = 0;
  for (int J = 0; J < nzn_; ++J)
    for (int I = 0; I < nxn_; ++I) {
      if (J < jc_ * p && I < ic_ * p) continue;
      if (I % p != 0 && J % p != 0) continue;
      id_[static_cast<std::size_t>(J) * nxn_ + I] = unknowns_++;
    }
}

Eigen::SparseMatrix<double> AxisymmetricFem::volume_matrix(int m) const {
  // Per element: the full (p+1)^2 stiffness of \int (phi_r v_r + phi_z v_z + m^2 phi v / r^2) r dr dz, its
  // interior block condensed (Schur complement onto the 4p boundary nodes).
  const int p = opt_.degree, n1 = p + 1, nloc = n1 * n1, nq = static_cast<int>(gauss_x_.size());
  const int nx = static_cast<int>(xb_.size()) - 1, nz = static_cast<int>(zb_.size()) - 1;
  Eigen::MatrixXd L(n1, nq), dL(n1, nq);
  for (int q = 0; q < nq; ++q) lagrange(gll_, gauss_x_[q], L.col(q).data(), dL.col(q).data());
  std::vector<int> bnd, inr;
  for (int bz = 0; bz < n1; ++bz)
    for (int ax = 0; ax < n1; ++ax)
      ((ax == 0 || ax == p || bz == 0 || bz == p) ? bnd : inr).push_back(ax + n1 * bz);
  const int nbd = static_cast<int>(bnd.size()), nin = static_cast<int>(inr.size());
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(static_cast<std::size_t>(nx) * nz * nbd * nbd);
  Eigen::MatrixXd Dr(nloc, nq * nq), Dz(nloc, nq * nq), Nw(nloc, nq * nq);
  for (int ez = 0; ez < nz; ++ez)
    for (int ex = 0; ex < nx; ++ex) {
      if (!exists(ex, ez)) continue;
      const double x0 = xb_[ex], hx = xb_[ex + 1] - x0, z0 = zb_[ez], hz = zb_[ez + 1] - z0;
      for (int qz = 0; qz < nq; ++qz)
        for (int qx = 0; qx < nq; ++qx) {
          const int q = qx + nq * qz;
          const double x = x0 + 0.5 * (gauss_x_[qx] + 1.0) * hx, z = z0 + 0.5 * (gauss_x_[qz] + 1.0) * hz;
          const Mapping mp = map(x, z);
          const double a = mp.rx * 0.5 * hx, bb = mp.rz * 0.5 * hz, cz = 0.5 * hz;  // J = [[a, bb], [0, cz]]
          const double wq = gauss_w_[qx] * gauss_w_[qz] * a * cz * mp.r, sw = std::sqrt(wq);
          for (int bz = 0; bz < n1; ++bz)
            for (int ax = 0; ax < n1; ++ax) {
              const int i = ax + n1 * bz;
              const double ux = dL(ax, qx) * L(bz, qz), uz = L(ax, qx) * dL(bz, qz),
                           u = L(ax, qx) * L(bz, qz);
              const double ur = ux / a;
              Dr(i, q) = sw * ur;
              Dz(i, q) = sw * (uz - bb * ur) / cz;
              Nw(i, q) = sw * u * m / mp.r;
            }
        }
      const Eigen::MatrixXd Ke = Dr * Dr.transpose() + Dz * Dz.transpose() + Nw * Nw.transpose();
      Eigen::MatrixXd Kbb(nbd, nbd), Kbi(nbd, nin), Kii(nin, nin);
      for (int i = 0; i < nbd; ++i) {
        for (int j = 0; j < nbd; ++j) Kbb(i, j) = Ke(bnd[i], bnd[j]);
        for (int j = 0; j < nin; ++j) Kbi(i, j) = Ke(bnd[i], inr[j]);
      }
      for (int i = 0; i < nin; ++i)
        for (int j = 0; j < nin; ++j) Kii(i, j) = Ke(inr[i], inr[j]);
      if (nin > 0) Kbb -= Kbi * Kii.llt().solve(Kbi.transpose());
      std::vector<int> g(static_cast<std::size_t>(nbd));
      for (int i = 0; i < nbd; ++i) {
        const int ax = bnd[i] % n1, bz = bnd[i] / n1;
        g[i] = node(ex * p + ax, ez * p + bz);
      }
      for (int i = 0; i < nbd; ++i)
        for (int j = 0; j < nbd; ++j) trip.emplace_back(g[i], g[j], Kbb(i, j));
    }
  Eigen::SparseMatrix<double> S(unknowns_, unknowns_);
  S.setFromTriplets(trip.begin(), trip.end());
  return S;
}

Eigen::MatrixXd AxisymmetricFem::body_data(int m, const std::vector<ModeShape>* modes) const {
  // F_i = \int_body g N_i r ds on the three wetted parts (banner), Gauss with p + 8 points per edge.
  const int p = opt_.degree, n1 = p + 1, nm = m == 1 ? static_cast<int>(modes->size()) : 1;
  const int nz = static_cast<int>(zb_.size()) - 1;
  const auto& gq = gauss_cached(p + 8);
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(unknowns_, nm);
  std::vector<double> l(n1), dl(n1);
  auto edge_z = [&](int ex_node, int ez, double radius_fixed, bool column) {
    const double z0 = zb_[ez], hz = zb_[ez + 1] - z0;
    for (std::size_t q = 0; q < gq.first.size(); ++q) {
      const double z = z0 + 0.5 * (gq.first[q] + 1.0) * hz, w = gq.second[q] * 0.5 * hz;
      lagrange(gll_, gq.first[q], l.data(), dl.data());
      const double re = column ? body_.radius(z) : radius_fixed;
      for (int k = 0; k < nm; ++k) {
        const double gr = m == 1 ? re * (*modes)[k].w(z) : (column ? -re * body_.slope(z) : 0.0);
        for (int bz = 0; bz < n1; ++bz) F(node(ex_node, ez * p + bz), k) += w * gr * l[bz];
      }
    }
  };
  for (int ez = jc_; ez < nz; ++ez) edge_z(0, ez, 0.0, true);       // column wall, x = -1
  for (int ez = 0; ez < jc_; ++ez) edge_z(ic_ * p, ez, b_, false);  // caisson wall r = b
  if (c_ > 0.0)                                                     // roof z = c, block C
    for (int ex = 0; ex < ic_; ++ex) {
      const double x0 = xb_[ex], hx = xb_[ex + 1] - x0, width = b_ - body_.radius(c_);
      for (std::size_t q = 0; q < gq.first.size(); ++q) {
        const double x = x0 + 0.5 * (gq.first[q] + 1.0) * hx, w = gq.second[q] * 0.5 * hx * width;
        const double r = body_.radius(c_) + (1.0 + x) * width;
        lagrange(gll_, gq.first[q], l.data(), dl.data());
        for (int k = 0; k < nm; ++k) {
          const double gr = m == 1 ? -r * r * (*modes)[k].dw(c_) : r;
          for (int ax = 0; ax < n1; ++ax) F(node(ex * p + ax, jc_ * p), k) += w * gr * l[ax];
        }
      }
    }
  return F;
}

RadiationCoefficients AxisymmetricFem::solve(int m, Surface surface, double omega,
                                             const Eigen::MatrixXd& F) const {
  const int p = opt_.degree, n1 = p + 1;
  const int nx = static_cast<int>(xb_.size()) - 1, nz = static_cast<int>(zb_.size()) - 1;
  if (!volume_[m]) volume_[m] = std::make_shared<Eigen::SparseMatrix<double>>(volume_matrix(m));
  const double K = surface == Surface::kWaves ? omega * omega / g_ : 0.0;
  std::vector<Eigen::Triplet<cd>> trip;
  // free surface: -K \int phi v r dr on z = d (GLL-node basis along the top edges)
  if (K > 0.0) {
    const auto& gq = gauss_cached(p + 4);
    std::vector<double> l(n1), dl(n1);
    for (int ex = 0; ex < nx; ++ex) {
      const double x0 = xb_[ex], hx = xb_[ex + 1] - x0;
      Eigen::MatrixXd Me = Eigen::MatrixXd::Zero(n1, n1);
      for (std::size_t q = 0; q < gq.first.size(); ++q) {
        const Mapping mp = map(x0 + 0.5 * (gq.first[q] + 1.0) * hx, d_);
        lagrange(gll_, gq.first[q], l.data(), dl.data());
        const double w = gq.second[q] * 0.5 * hx * mp.rx * mp.r;
        for (int i = 0; i < n1; ++i)
          for (int j = 0; j < n1; ++j) Me(i, j) += w * l[i] * l[j];
      }
      for (int i = 0; i < n1; ++i)
        for (int j = 0; j < n1; ++j)
          trip.emplace_back(node(ex * p + i, nzn_ - 1), node(ex * p + j, nzn_ - 1), -K * Me(i, j));
    }
  }
  // depth modes and DtN factors kappa_j at r = R
  std::vector<DepthMode> modes;
  std::vector<cd> kappa;
  cd H0 = 0.0;
  const double R = R_;
  for (int j = 0; j < ndtn_; ++j) {
    DepthMode dm{DepthMode::Kind::kCos, 0.0, 1.0};
    if (j == 0 && surface == Surface::kWaves) {
      const double k = propagating_y(K * d_) / d_, e2 = std::exp(-2.0 * k * d_);
      dm = {DepthMode::Kind::kCosh, k, std::sqrt(0.5 * (e2 + (1.0 - e2 * e2) / (4.0 * k * d_)))};
      const double x = k * R;
      const cd Hm(std::cyl_bessel_j(m, x), std::cyl_neumann(m, x));
      const cd Hm1(std::cyl_bessel_j(1 - m, x), std::cyl_neumann(1 - m, x));  // H_0 (m = 1) or H_1 (m = 0)
      const cd dH = m == 1 ? Hm1 - Hm / x : -Hm1;
      kappa.push_back(k * dH / Hm);
      H0 = Hm;
    } else if (j == 0 && surface == Surface::kRigidLid) {
      if (m == 0) throw std::invalid_argument("AxisymmetricFem: heave has no rigid-lid limit");
      dm = {DepthMode::Kind::kConstant, 0.0, 1.0};
      kappa.push_back(-1.0 / R);  // R_0 = 1 / r
    } else {
      const double y = surface == Surface::kWaves      ? evanescent_y(K * d_, j)
                       : surface == Surface::kRigidLid ? j * kPi
                                                       : (j + 0.5) * kPi;
      const double k = y / d_;
      dm = {DepthMode::Kind::kCos, k, std::sqrt(0.5 * (1.0 + std::sin(2.0 * y) / (2.0 * y)))};
      const double x = k * R, q = k0_over_k1(x);
      kappa.push_back(m == 1 ? k * (-q - 1.0 / x) : -k / q);
    }
    modes.push_back(dm);
  }
  // b_jJ = \int N_J(z) Z_j(z) dz on the outer column (enough points per element for the shortest mode)
  const int I = nxn_ - 1;
  Eigen::MatrixXd Bm = Eigen::MatrixXd::Zero(nzn_, ndtn_);
  const double kmax = (ndtn_ + 1) * kPi / d_ + K;
  {
    std::vector<double> l(n1), dl(n1);
    for (int ez = 0; ez < nz; ++ez) {
      const double z0 = zb_[ez], hz = zb_[ez + 1] - z0;
      const int nqe = std::min(400, p + 6 + static_cast<int>(std::ceil(kmax * hz)));
      const auto& gq = gauss_cached(nqe);
      for (int q = 0; q < nqe; ++q) {
        const double z = z0 + 0.5 * (gq.first[q] + 1.0) * hz, w = gq.second[q] * 0.5 * hz;
        lagrange(gll_, gq.first[q], l.data(), dl.data());
        for (int j = 0; j < ndtn_; ++j) {
          const double zj = modes[j].value(z, d_) * w;
          for (int bz = 0; bz < n1; ++bz) Bm(ez * p + bz, j) += zj * l[bz];
        }
      }
    }
  }
  {  // -(R/d) sum_j kappa_j b_j b_j^T
    const Eigen::MatrixXcd D =
        -(R / d_) * (Bm.cast<cd>() * Eigen::Map<Eigen::VectorXcd>(kappa.data(), ndtn_).asDiagonal() *
                     Bm.transpose().cast<cd>());
    for (int J1 = 0; J1 < nzn_; ++J1)
      for (int J2 = 0; J2 < nzn_; ++J2) {
        const int g1 = node(I, J1), g2 = node(I, J2);
        if (g1 >= 0 && g2 >= 0) trip.emplace_back(g1, g2, D(J1, J2));
      }
  }
  Eigen::SparseMatrix<cd> S(unknowns_, unknowns_);
  S.setFromTriplets(trip.begin(), trip.end());
  S += volume_[m]->cast<cd>();
  Eigen::MatrixXcd rhs = -F.cast<cd>();
  std::vector<char> fixed(static_cast<std::size_t>(unknowns_), 0);
  if (surface == Surface::kZeroPotential) {  // phi = 0 on z = d: rows and columns replaced by identity
    for (int Ix = 0; Ix < nxn_; ++Ix)
      if (node(Ix, nzn_ - 1) >= 0) fixed[static_cast<std::size_t>(node(Ix, nzn_ - 1))] = 1;
    S.prune([&](int r, int c, const cd&) { return !fixed[r] && !fixed[c]; });
    std::vector<Eigen::Triplet<cd>> diag;
    for (int i = 0; i < unknowns_; ++i)
      if (fixed[i]) {
        diag.emplace_back(i, i, 1.0);
        rhs.row(i).setZero();
      }
    Eigen::SparseMatrix<cd> Id(unknowns_, unknowns_);
    Id.setFromTriplets(diag.begin(), diag.end());
    S += Id;
  }
  S.makeCompressed();
  Eigen::SparseLU<Eigen::SparseMatrix<cd>> lu;
  lu.analyzePattern(S);
  lu.factorize(S);
  if (lu.info() != Eigen::Success) throw std::runtime_error("AxisymmetricFem: the sparse LU failed");
  const Eigen::MatrixXcd u = lu.solve(rhs);
  Eigen::MatrixXcd Fz = F.cast<cd>();  // the data of nodes held at phi = 0 do no work
  for (int i = 0; i < unknowns_; ++i)
    if (fixed[static_cast<std::size_t>(i)]) Fz.row(i).setZero();
  const Eigen::MatrixXcd Imn = Fz.transpose() * u;  // I(m, n) = F_m^T u_n
  const double cm = m == 1 ? kPi : 2.0 * kPi;
  RadiationCoefficients out;
  out.omega = omega;
  out.added_mass = -rho_ * cm * Imn.real();
  const int nm = static_cast<int>(F.cols());
  out.damping = Eigen::MatrixXd::Zero(nm, nm);
  out.damping_far_field = Eigen::MatrixXd::Zero(nm, nm);
  out.far_field_amplitude = Eigen::VectorXcd::Zero(nm);
  if (surface == Surface::kWaves) {
    out.damping = -rho_ * cm * omega * Imn.imag();
    out.wavenumber = modes[0].k;
    Eigen::VectorXcd trace(nzn_);
    for (int n = 0; n < nm; ++n) {
      for (int J = 0; J < nzn_; ++J) trace(J) = u(node(I, J), n);
      out.far_field_amplitude(n) = (Bm.col(0).cast<cd>().dot(trace)) / d_ / H0;  // a_0 / H_m(kR)
    }
    for (int a = 0; a < nm; ++a)
      for (int b = 0; b < nm; ++b)
        out.damping_far_field(a, b) =
            (m == 1 ? 2.0 : 4.0) * rho_ * omega * d_ *
            std::real(out.far_field_amplitude(a) * std::conj(out.far_field_amplitude(b)));
  }
  return out;
}

RadiationCoefficients AxisymmetricFem::coefficients(double omega, const std::vector<ModeShape>& modes) const {
  if (!(omega > 0.0) || std::isinf(omega)) throw std::invalid_argument("AxisymmetricFem: omega must be > 0");
  return solve(1, Surface::kWaves, omega, body_data(1, &modes));
}
RadiationCoefficients AxisymmetricFem::low_frequency_limit(const std::vector<ModeShape>& modes) const {
  return solve(1, Surface::kRigidLid, 0.0, body_data(1, &modes));
}
RadiationCoefficients AxisymmetricFem::high_frequency_limit(const std::vector<ModeShape>& modes) const {
  return solve(1, Surface::kZeroPotential, std::numeric_limits<double>::infinity(), body_data(1, &modes));
}
RadiationCoefficients AxisymmetricFem::heave(double omega) const {
  if (!(omega > 0.0)) throw std::invalid_argument("AxisymmetricFem: omega must be > 0");
  return solve(0, std::isinf(omega) ? Surface::kZeroPotential : Surface::kWaves, omega,
               body_data(0, nullptr));
}

}  // namespace monotower::reference
