// Reference solver, see SteppedCylinder.hpp for the equations and conventions.
#include "reference/SteppedCylinder.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace monotower::reference {

namespace {
constexpr double kPi = 3.14159265358979323846;
using detail::VerticalMode;
using cd = std::complex<double>;

// Region-II radial pair F, G for one vertical mode on a < r < b: values, derivatives, \int_a^b r^2 (.) dr.
struct RadialPair {
  double Fa, Fb, dFa, dFb, Ga, Gb, dGa, dGb, intF, intG;
};

RadialPair region2_radial(const VerticalMode& m, double a, double b) {
  RadialPair p{};
  const double k = m.k;
  switch (m.kind) {
    case VerticalMode::Kind::kCosh: {
      auto J = [](double n, double x) { return std::cyl_bessel_j(n, x); };
      auto Y = [](double n, double x) { return std::cyl_neumann(n, x); };
      const double xa = k * a, xb = k * b;
      p.Fa = J(1, xa);
      p.Fb = J(1, xb);
      p.dFa = k * (J(0, xa) - J(1, xa) / xa);
      p.dFb = k * (J(0, xb) - J(1, xb) / xb);
      p.Ga = Y(1, xa);
      p.Gb = Y(1, xb);
      p.dGa = k * (Y(0, xa) - Y(1, xa) / xa);
      p.dGb = k * (Y(0, xb) - Y(1, xb) / xb);
      p.intF = (b * b * J(2, xb) - a * a * J(2, xa)) / k;
      p.intG = (b * b * Y(2, xb) - a * a * Y(2, xa)) / k;
      break;
    }
    case VerticalMode::Kind::kCos: {
      using detail::bessel_i_scaled;
      using detail::bessel_k_scaled;
      const double xa = k * a, xb = k * b;
      const double ea = std::exp(-k * (b - a));  // e^{k(a-b)}
      const double Is1b = bessel_i_scaled(1, xb), Ks1a = bessel_k_scaled(1, xa);
      // F = I_1(kr)/I_1(kb) = e^{k(r-b)} Is_1(kr)/Is_1(kb);  I_1'(x) = I_0 - I_1/x
      p.Fb = 1.0;
      p.Fa = ea * bessel_i_scaled(1, xa) / Is1b;
      p.dFb = k * (bessel_i_scaled(0, xb) - Is1b / xb) / Is1b;
      p.dFa = k * ea * (bessel_i_scaled(0, xa) - bessel_i_scaled(1, xa) / xa) / Is1b;
      // G = K_1(kr)/K_1(ka) = e^{-k(r-a)} Ks_1(kr)/Ks_1(ka);  K_1'(x) = -K_0 - K_1/x
      p.Ga = 1.0;
      p.Gb = ea * bessel_k_scaled(1, xb) / Ks1a;
      p.dGa = -k * (bessel_k_scaled(0, xa) + Ks1a / xa) / Ks1a;
      p.dGb = -k * ea * (bessel_k_scaled(0, xb) + bessel_k_scaled(1, xb) / xb) / Ks1a;
      p.intF = (b * b * bessel_i_scaled(2, xb) - a * a * ea * bessel_i_scaled(2, xa)) / (k * Is1b);
      p.intG = (a * a * bessel_k_scaled(2, xa) - b * b * ea * bessel_k_scaled(2, xb)) / (k * Ks1a);
      break;
    }
    case VerticalMode::Kind::kConstant:  // F = r/b, G = a/r
      p.Fa = a / b;
      p.Fb = 1.0;
      p.dFa = p.dFb = 1.0 / b;
      p.Ga = 1.0;
      p.Gb = a / b;
      p.dGa = -1.0 / a;
      p.dGb = -a / (b * b);
      p.intF = (std::pow(b, 4) - std::pow(a, 4)) / (4.0 * b);
      p.intG = a * (b * b - a * a) / 2.0;
      break;
  }
  return p;
}

// Region-I R_j'(b) with R_j(b) = 1.
cd region1_slope(const VerticalMode& m, double b) {
  const double k = m.k;
  switch (m.kind) {
    case VerticalMode::Kind::kCosh:
      return k * detail::hankel1_derivative(1.0, k * b) / detail::hankel1(1.0, k * b);
    case VerticalMode::Kind::kCos:
      return -k * detail::bessel_k_scaled(0, k * b) / detail::bessel_k_scaled(1, k * b) - 1.0 / b;
    case VerticalMode::Kind::kConstant:
      return -1.0 / b;
  }
  return 0.0;
}

// Particular solution of region II for W'(c) = 1 (scale by W_n'(c)).
struct Particular {
  SurfaceCondition condition;
  double K, a, b, c, d, h;
  double phi(double r, double z) const {
    switch (condition) {
      case SurfaceCondition::kWaves:
        return -r * (z - d + 1.0 / K);
      case SurfaceCondition::kRigidLid:
        return -(r * r * r - 4.0 * r * (z - d) * (z - d)) / (8.0 * h);
      case SurfaceCondition::kZeroPotential:
        return -r * (z - d);
    }
    return 0.0;
  }
  double dphi_dr(double r, double z) const {
    switch (condition) {
      case SurfaceCondition::kWaves:
        return -(z - d + 1.0 / K);
      case SurfaceCondition::kRigidLid:
        return -(3.0 * r * r - 4.0 * (z - d) * (z - d)) / (8.0 * h);
      case SurfaceCondition::kZeroPotential:
        return -(z - d);
    }
    return 0.0;
  }
  /// \int_a^b r^2 phi(r, c) dr
  double roof_integral() const {
    const double r4 = std::pow(b, 4) - std::pow(a, 4);
    switch (condition) {
      case SurfaceCondition::kWaves:
        return -(c - d + 1.0 / K) * r4 / 4.0;
      case SurfaceCondition::kRigidLid:
        return -((std::pow(b, 6) - std::pow(a, 6)) / 6.0 - h * h * r4) / (8.0 * h);
      case SurfaceCondition::kZeroPotential:
        return -(c - d) * r4 / 4.0;
    }
    return 0.0;
  }
};
}  // namespace

SteppedCylinder::SteppedCylinder(double a, double b, double c, double d, double rho, double g)
    : SteppedCylinder(a, b, c, d, rho, g, Options{}) {}

SteppedCylinder::SteppedCylinder(double a, double b, double c, double d, double rho, double g,
                                 Options options)
    : a_(a), b_(b), c_(c), d_(d), rho_(rho), g_(g), n1_(options.region1_modes), n2_(options.region2_modes) {
  if (!(a_ > 0.0) || !(b_ > a_))
    throw std::invalid_argument("SteppedCylinder: need 0 < column radius < caisson radius");
  if (!(c_ >= 0.0) || !(c_ < d_))
    throw std::invalid_argument("SteppedCylinder: need 0 <= roof level < depth");
  if (n1_ < 2) throw std::invalid_argument("SteppedCylinder: region1_modes must be >= 2");
  if (n2_ <= 0) n2_ = std::max(8, static_cast<int>(std::lround(n1_ * (d_ - c_) / d_)));
}

std::vector<ModeShape> SteppedCylinder::rigid_modes(double length) {
  return {ModeShape::surge(), ModeShape::pitch(length)};
}

RadiationCoefficients SteppedCylinder::coefficients(double omega, const std::vector<ModeShape>& modes) const {
  if (!(omega > 0.0) || std::isinf(omega)) throw std::invalid_argument("SteppedCylinder: omega must be > 0");
  return solve(SurfaceCondition::kWaves, omega, modes);
}
RadiationCoefficients SteppedCylinder::low_frequency_limit(const std::vector<ModeShape>& modes) const {
  return solve(SurfaceCondition::kRigidLid, 0.0, modes);
}
RadiationCoefficients SteppedCylinder::high_frequency_limit(const std::vector<ModeShape>& modes) const {
  return solve(SurfaceCondition::kZeroPotential, std::numeric_limits<double>::infinity(), modes);
}

RadiationCoefficients SteppedCylinder::solve(SurfaceCondition condition, double omega,
                                             const std::vector<ModeShape>& modes) const {
  const double h = d_ - c_;
  const double K = (condition == SurfaceCondition::kWaves) ? omega * omega / g_ : 0.0;
  const auto zI = detail::vertical_modes(condition, K, 0.0, d_, n1_);
  const auto yII = detail::vertical_modes(condition, K, c_, h, n2_);
  const int n1 = n1_, n2 = n2_, nm = static_cast<int>(modes.size());
  const bool waves = condition == SurfaceCondition::kWaves;
  const double top_rate = waves ? 2.0 * std::max(zI.front().k, yII.front().k) : 0.0;
  const auto q0 = detail::composite_gauss(0.0, c_, std::min(d_ / 8.0, 4.0 * kPi / zI.back().k), 0.0);
  const auto q1 =
      detail::composite_gauss(c_, d_, std::min(h / 8.0, 4.0 * kPi / (zI.back().k + yII.back().k)), top_rate);
  const int nq0 = static_cast<int>(q0.z.size()), nq1 = static_cast<int>(q1.z.size());
  const Particular part{condition, K, a_, b_, c_, d_, h};

  // Tabulate eigenfunctions times weights.
  Eigen::MatrixXd Z0w(n1, nq0), Z1w(n1, nq1), Y1w(n2, nq1);
  for (int p = 0; p < nq0; ++p)
    for (int j = 0; j < n1; ++j) Z0w(j, p) = zI[j](q0.z[p]) * q0.w[p];
  for (int p = 0; p < nq1; ++p) {
    for (int j = 0; j < n1; ++j) Z1w(j, p) = zI[j](q1.z[p]) * q1.w[p];
    for (int l = 0; l < n2; ++l) Y1w(l, p) = yII[l](q1.z[p]) * q1.w[p];
  }
  Eigen::MatrixXd Y1(n2, nq1);
  for (int p = 0; p < nq1; ++p)
    for (int l = 0; l < n2; ++l) Y1(l, p) = yII[l](q1.z[p]);
  const Eigen::MatrixXd L = Z1w * (Y1.transpose() / h);  // L_jl = (1/h) \int_c^d Z_j Y_l

  // Mode values on the nodes, projections.
  Eigen::MatrixXd W0(nq0, nm), W1(nq1, nm);
  Eigen::VectorXd slope(nm);
  for (int m = 0; m < nm; ++m) {
    for (int p = 0; p < nq0; ++p) W0(p, m) = modes[m].w(q0.z[p]);
    for (int p = 0; p < nq1; ++p) W1(p, m) = modes[m].w(q1.z[p]);
    slope(m) = modes[m].dw(c_);
  }
  const Eigen::MatrixXd P0 = Z0w * W0 / d_;  // (1/d) \int_0^c Z_j W_m
  const Eigen::MatrixXd P1 = Y1w * W1 / h;   // (1/h) \int_c^d Y_l W_m
  // Particular-solution projections for W'(c) = 1.
  Eigen::VectorXd phip_b(nq1), dphip_b(nq1), phip_a(nq1), dphip_a(nq1);
  for (int p = 0; p < nq1; ++p) {
    phip_b(p) = part.phi(b_, q1.z[p]);
    dphip_b(p) = part.dphi_dr(b_, q1.z[p]);
    phip_a(p) = part.phi(a_, q1.z[p]);
    dphip_a(p) = part.dphi_dr(a_, q1.z[p]);
  }
  const Eigen::VectorXd qp = Z1w * dphip_b / d_;
  const Eigen::VectorXd pp = Y1w * phip_b / h;
  const Eigen::VectorXd wap = Y1w * dphip_a / h;

  // Radial functions.
  std::vector<RadialPair> rad(n2);
  for (int l = 0; l < n2; ++l) rad[l] = region2_radial(yII[l], a_, b_);
  Eigen::VectorXcd slope1(n1);
  for (int j = 0; j < n1; ++j) slope1(j) = region1_slope(zI[j], b_);

  // Linear system, unknowns [alpha (n1), beta (n2), gamma (n2)].
  const int n = n1 + 2 * n2;
  Eigen::MatrixXcd M = Eigen::MatrixXcd::Zero(n, n);
  Eigen::MatrixXcd rhs = Eigen::MatrixXcd::Zero(n, nm);
  for (int i = 0; i < n1; ++i) {  // (iii)
    M(i, i) = slope1(i);
    for (int l = 0; l < n2; ++l) {
      M(i, n1 + l) = -(h / d_) * L(i, l) * rad[l].dFb;
      M(i, n1 + n2 + l) = -(h / d_) * L(i, l) * rad[l].dGb;
    }
    for (int m = 0; m < nm; ++m) rhs(i, m) = P0(i, m) + slope(m) * qp(i);
  }
  for (int l = 0; l < n2; ++l) {  // (ii) and (i)
    const int r2 = n1 + l, r1 = n1 + n2 + l;
    for (int j = 0; j < n1; ++j) M(r2, j) = L(j, l);
    M(r2, n1 + l) = -rad[l].Fb;
    M(r2, n1 + n2 + l) = -rad[l].Gb;
    M(r1, n1 + l) = rad[l].dFa;
    M(r1, n1 + n2 + l) = rad[l].dGa;
    for (int m = 0; m < nm; ++m) {
      rhs(r2, m) = slope(m) * pp(l);
      rhs(r1, m) = P1(l, m) - slope(m) * wap(l);
    }
  }
  // Column equilibration, LU.
  Eigen::VectorXd scale(n);
  for (int col = 0; col < n; ++col) {
    const double s = M.col(col).cwiseAbs().maxCoeff();
    scale(col) = (s > 0.0) ? 1.0 / s : 1.0;
    M.col(col) *= scale(col);
  }
  Eigen::MatrixXcd x = M.partialPivLu().solve(rhs);
  for (int col = 0; col < n; ++col) x.row(col) *= scale(col);

  // Generalised-force integrals I(m, n).
  Eigen::VectorXd phip_roof_c(n2);
  for (int l = 0; l < n2; ++l) phip_roof_c(l) = yII[l](c_);
  Eigen::VectorXd Fa(n2), Ga(n2), iF(n2), iG(n2);
  for (int l = 0; l < n2; ++l) {
    Fa(l) = rad[l].Fa;
    Ga(l) = rad[l].Ga;
    iF(l) = rad[l].intF * phip_roof_c(l);
    iG(l) = rad[l].intG * phip_roof_c(l);
  }
  const Eigen::VectorXd phipW =
      W1.transpose() * (phip_a.cwiseProduct(Eigen::Map<const Eigen::VectorXd>(q1.w.data(), nq1)));
  Eigen::MatrixXcd I(nm, nm);
  for (int nn = 0; nn < nm; ++nn) {
    const Eigen::VectorXcd alpha = x.col(nn).head(n1);
    const Eigen::VectorXcd beta = x.col(nn).segment(n1, n2);
    const Eigen::VectorXcd gamma = x.col(nn).tail(n2);
    const Eigen::VectorXcd wallII = beta.cwiseProduct(Fa.cast<cd>()) + gamma.cwiseProduct(Ga.cast<cd>());
    const cd roof = (beta.transpose() * iF.cast<cd>())(0) + (gamma.transpose() * iG.cast<cd>())(0) +
                    slope(nn) * part.roof_integral();
    for (int m = 0; m < nm; ++m) {
      const cd caisson = b_ * d_ * (alpha.transpose() * P0.col(m).cast<cd>())(0);
      const cd column = a_ * (h * (wallII.transpose() * P1.col(m).cast<cd>())(0) + slope(nn) * phipW(m));
      I(m, nn) = caisson + column - slope(m) * roof;
    }
  }

  RadiationCoefficients out;
  out.omega = omega;
  out.added_mass = -rho_ * kPi * I.real();
  out.damping = Eigen::MatrixXd::Zero(nm, nm);
  out.damping_far_field = Eigen::MatrixXd::Zero(nm, nm);
  out.far_field_amplitude = Eigen::VectorXcd::Zero(nm);
  if (waves) {
    const double k = zI.front().k;
    out.wavenumber = k;
    out.group_velocity = detail::group_velocity(omega, k, d_);
    out.z0_at_surface = zI.front().scale;
    out.damping = -rho_ * kPi * omega * I.imag();
    const cd hb = detail::hankel1(1.0, k * b_);
    for (int nn = 0; nn < nm; ++nn) out.far_field_amplitude(nn) = x(0, nn) / hb;
    const double factor =
        2.0 * rho_ * out.group_velocity * omega * omega * std::pow(out.z0_at_surface, 2) / (g_ * k);
    for (int m = 0; m < nm; ++m)
      for (int nn = 0; nn < nm; ++nn)
        out.damping_far_field(m, nn) =
            factor * std::real(out.far_field_amplitude(m) * std::conj(out.far_field_amplitude(nn)));
  }
  return out;
}

}  // namespace monotower::reference
