// Two-subdomain ("matched") Trefftz solution of the external sea-water problems, horizontal (m = 1) and
// heave (m = 0); Faltinsen & Timokha (2016) eqs. (33)-(39), (46)-(47), (56b) solved by subdomain matching.
//
// ============================================================================================================
// WHY. The single-domain sums (66a), (35a) expand the potential about the tower axis; that expansion
// converges only for r > r2, but the wetted surface reaches in to r1 above the caisson roof, whose edge
// (r = r2, z = l2) is a 270-degree corner. The horizontal caisson entry A_11 of Draugen is then 2 % low and
// moves with q2, heave A33 15 % low (README, "Decisions"). Splitting the fluid at r = r2 removes the corner
// from both expansions.
//
// REGIONS. Region I: r > r2, 0 < z < d. phi_I = sum_j alpha_j R_j(r) Z_j(z) with the exterior functions of
// FunctionSet normalised at r2 (R_j(r2) = 1): Z_0 H_m(K r) (outgoing, Sommerfeld), Z_j K_m(K_j r) (36a,b).
// Region II: the layer R_e(z) < r < r2, l2 < z < d of depth h = d - l2 above the roof.
// phi_II = s p(r, z) + sum_l Y_l(z - l2) [beta_l F_l(r) + gamma_l G_l(r)], with the layer eigenfunctions Y_l
// (Y_l' = 0 on the roof; the same free-surface condition on z = d as region I: waves, rigid lid or zero
// potential), both radial kinds F_l, G_l (J_m, Y_m of the propagating layer mode normalised by |H_m|;
// r/r2 and ra/r for the rigid lid; I_m/I_m(r2), K_m/K_m(ra) otherwise; ra = min R_e above l2) and a
// particular solution p with dp/dz = q_m(r) on the roof (q_1 = -r, q_0 = 1), scaled by the roof data s
// (the roof moves with W(l2) xi'(l2) horizontally, 1 in heave), so the roof condition is exact.
//
// EQUATIONS (unknowns alpha, beta, gamma per mode, solved for all modes at once):
//   continuity of phi on r = r2, l2 < z < d, projected on Y_l;
//   radial flux on r = r2, 0 < z < d, projected on Z_j: region I's d phi/dr equals region II's above l2
//   and the caisson-wall data below l2 (the caisson wall is r = r2, so its data enter here);
//   the tower-wall condition d phi/dn = g(z) on r = R_e(z), l2 < z < d, projected on Y_l R_e dz.
// The wall data g are W_i(z) (horizontal, times the slope stretch) or -R_e'(z) (heave); the system is
// solved by a column-scaled QR; `residual` and `condition` are reported, `boundary_error` is the rms
// misfit of d phi/dn on the walls (the roof is exact by construction).
//
// FORCES. F_ik = \int_Gamma phi_k g_i r dl over the walls and the roof, as for the single-domain solution,
// so A_ik + (i/omega) B_ik = -pi rho_w F_ik (56b) (heave: -2 pi rho_w, (41)); the far-field amplitude a_k of
// phi_k -> a_k Z_0(z) H_m(K r) gives B from the energy flux as a check. A(0) and A(inf) use the rigid-lid
// and zero-potential surfaces. Applicable (applicable()) to a caisson of constant radius r2 on 0 < z < l2
// whose roof carries a tower with R_e(z) < r2 above it; otherwise the single-domain sum is used.
// Convergence: 0.3 % from the heave eigenfunction-matching reference at q3 = 30, A_11 within 5e-4 from
// q2 = 40 to 80 (tests/test_external_trefftz.cpp).
// ============================================================================================================
#include "hydro/MatchedSolver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/Constants.hpp"
#include "core/Errors.hpp"
#include "core/Quadrature.hpp"
#include "hydro/ScaledBessel.hpp"
#include "hydro/WaveDispersion.hpp"

namespace monotower {
namespace trefftz {
using cd = std::complex<double>;

// Conventions (ExternalTrefftz.cpp): data = g * stretch,
// F_ik = \int_Gamma phi_k g_i r dl, phi = psi - i psibar.
bool MatchedSolver::applicable(const TowerGeometry& g) {
  const Model& m = g.model();
  const double d = m.environment.sea_depth, l2 = m.tower.caisson_height;
  if (!(l2 > 0.0 && l2 < d)) return false;
  const double r1 = g.r1(), r2 = g.r2();
  if (!(r1 < r2 * (1.0 - 1e-9))) return false;
  // the caisson wall is the cylinder r = r2 on 0 < z < l2, the tower stays inside r2 above it
  for (int k = 0; k <= 64; ++k) {
    const double z = l2 * k / 64.0;
    if (std::abs(g.outer_radius(z, Side::Below) - r2) > 1e-9 * r2) return false;
    if (std::abs(g.outer_slope(z, Side::Below)) > 1e-12) return false;
  }
  for (int k = 0; k <= 256; ++k) {
    const double z = l2 + (d - l2) * k / 256.0;
    if (g.outer_radius(z, Side::Above) >= r2) return false;
  }
  return true;
}

MatchedSolver::MatchedSolver(const TowerGeometry& geometry, int order, Surface surface, double omega, int q,
                             int points, double max_piece, std::vector<double> extra_breakpoints)
    : geometry_(geometry),
      m_(order),
      points_(points),
      surface_(surface),
      omega_(omega),
      d_(geometry.model().environment.sea_depth),
      l2_(geometry.model().tower.caisson_height),
      h_(d_ - l2_),
      r1_(geometry.r1()),
      r2_(geometry.r2()),
      ra_(0),
      max_piece_(max_piece),
      extra_breaks_(std::move(extra_breakpoints)),
      // region I: full depth, normalised at r2 (R_j(r2) = 1)
      exterior_(order, surface, omega, geometry.model().environment.gravity, d_, q, r2_),
      // region II: the layer of depth h above the roof (only its vertical functions are used)
      layer_(order, surface, omega, geometry.model().environment.gravity, d_ - l2_,
             std::max(8, static_cast<int>(std::lround((q + 1) * (d_ - l2_) / d_))) - 1, r2_) {
  if (!applicable(geometry)) throw NumericalError("MatchedSolver: the geometry has no caisson roof");
  K_ = exterior_.wave_number();
  ra_ = r2_;
  for (int k = 0; k <= 2048; ++k)
    ra_ = std::min(ra_, geometry.outer_radius(l2_ + h_ * k / 2048.0, Side::Above));
  prop0_ = surface == Surface::Waves || surface == Surface::RigidLid;
  if (surface == Surface::Waves) {
    cd hb, hdb, ha, hda;
    const double kap = layer_.wave_number();
    waves::hankel_pair(m_, kap * r2_, hb, hdb);
    waves::hankel_pair(m_, kap * ra_, ha, hda);
    nF0_ = std::abs(hb);  // F_0 = J_m(kappa r) / |H_m(kappa r2)|
    nG0_ = std::abs(ha);  // G_0 = Y_m(kappa r) / |H_m(kappa ra)|
  }
  for (double k : layer_.wave_numbers()) {
    double i0, i1, k0, k1;
    waves::bessel_i01_scaled(k * r2_, i0, i1);
    waves::bessel_k01_scaled(k * ra_, k0, k1);
    ie_ref_.push_back(m_ == 0 ? i0 : i1);
    ke_ref_.push_back(m_ == 0 ? k0 : k1);
  }
}

void MatchedSolver::layer_radial(double r, double* F, double* dF, double* G, double* dG) const {
  int l = 0;
  if (surface_ == Surface::Waves) {
    const double kap = layer_.wave_number();
    cd h, hd;
    waves::hankel_pair(m_, kap * r, h, hd);
    F[0] = h.real() / nF0_;
    dF[0] = kap * hd.real() / nF0_;
    G[0] = h.imag() / nG0_;
    dG[0] = kap * hd.imag() / nG0_;
    l = 1;
  } else if (surface_ == Surface::RigidLid) {  // m = 1
    F[0] = r / r2_;
    dF[0] = 1.0 / r2_;
    G[0] = ra_ / r;
    dG[0] = -ra_ / (r * r);
    l = 1;
  }
  const auto& kk = layer_.wave_numbers();
  for (std::size_t i = 0; i < kk.size(); ++i, ++l) {
    const double k = kk[i], x = k * r;
    double i0, i1, k0, k1;
    waves::bessel_i01_scaled(x, i0, i1);
    waves::bessel_k01_scaled(x, k0, k1);
    const double ei = std::exp(k * (r - r2_)) / ie_ref_[i], ek = std::exp(-k * (r - ra_)) / ke_ref_[i];
    if (m_ == 0) {  // I_0' = I_1, K_0' = -K_1
      F[l] = i0 * ei;
      dF[l] = k * i1 * ei;
      G[l] = k0 * ek;
      dG[l] = -k * k1 * ek;
    } else {  // I_1' = I_0 - I_1/x, K_1' = -K_0 - K_1/x
      F[l] = i1 * ei;
      dF[l] = k * (i0 - i1 / x) * ei;
      G[l] = k1 * ek;
      dG[l] = -k * (k0 + k1 / x) * ek;
    }
  }
}

void MatchedSolver::particular(double r, double z, double& p, double& pr, double& pz) const {
  // Laplace for the order-m harmonic, d p/dz = q_m(r) on the roof z = l2 (q_1 = -r, q_0 = 1), the surface
  // condition on z = d (Waves: p_z = K p; RigidLid: p_z = 0; ZeroPotential: p = 0), per unit roof scale.
  // (Waves: the surface condition is p_z = (omega^2 / g) p, with omega^2 / g, not the wave number K.)
  const double u = z - d_;
  const double c =
      surface_ == Surface::Waves ? geometry_.model().environment.gravity / (omega_ * omega_) : 0.0;
  if (m_ == 0) {
    p = u + c;
    pr = 0.0;
    pz = 1.0;
  } else if (surface_ == Surface::RigidLid) {
    p = -(r * r * r - 4.0 * r * u * u) / (8.0 * h_);
    pr = -(3.0 * r * r - 4.0 * u * u) / (8.0 * h_);
    pz = r * u / h_;
  } else {
    p = -r * (u + c);
    pr = -(u + c);
    pz = -r;
  }
}

namespace {
// Real times complex matrix product as two real products (Eigen would otherwise promote A to complex).
Eigen::MatrixXcd rc_mul(const Eigen::MatrixXd& A, const Eigen::MatrixXcd& X) {
  Eigen::MatrixXcd out(A.rows(), X.cols());
  out.real() = A * X.real();
  out.imag() = A * X.imag();
  return out;
}
}  // namespace

Eigen::MatrixXcd equilibrated_solve(const Eigen::MatrixXcd& A, const Eigen::MatrixXcd& rhs,
                                    double& condition) {
  // Row and column equilibration (largest entry 1), column-pivoted QR.
  const int n = static_cast<int>(A.rows());
  Eigen::VectorXd rs(n), cs(n);
  for (int i = 0; i < n; ++i) {
    const double mx = A.row(i).cwiseAbs().maxCoeff();
    rs(i) = mx > 0.0 ? 1.0 / mx : 1.0;
  }
  const Eigen::MatrixXcd Ar = rs.asDiagonal() * A;
  for (int j = 0; j < n; ++j) {
    const double mx = Ar.col(j).cwiseAbs().maxCoeff();
    cs(j) = mx > 0.0 ? 1.0 / mx : 1.0;
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXcd> qr(Ar * cs.asDiagonal());
  const auto Rm = qr.matrixR();
  condition = std::abs(Rm(0, 0)) / std::max(std::abs(Rm(n - 1, n - 1)), 1e-300);
  return cs.asDiagonal() * qr.solve(rs.asDiagonal() * rhs);
}

MatchedSolver::Result MatchedSolver::solve(const WallData& wall, int modes,
                                           const Eigen::VectorXd& roof_scale) const {
  using Mat = Eigen::MatrixXd;
  using Vec = Eigen::VectorXd;
  const int NI = exterior_.size(), NII = layer_.size(), n = NI + 2 * NII;
  const double kmax = std::max(exterior_.max_rate(), layer_.max_rate());
  const double hmax = std::min(max_piece_, points_ / (2.0 * std::max(kmax, 1e-12)));
  // graded towards the surface for Z_0, Y_0 ~ e^{K (z - d)}
  std::vector<double> grade;
  if (K_ > 0.0)
    for (double s = 1.0 / K_; s < h_; s *= 2.0) grade.push_back(d_ - s);
  std::sort(grade.begin(), grade.end());  // composite_gauss needs ascending breakpoints
  std::vector<double> tw_breaks = geometry_.breakpoints();
  tw_breaks.insert(tw_breaks.end(), grade.begin(), grade.end());
  tw_breaks.insert(tw_breaks.end(), extra_breaks_.begin(), extra_breaks_.end());  // jumps of appended data
  std::sort(tw_breaks.begin(), tw_breaks.end());
  std::vector<double> cw_breaks = geometry_.breakpoints();
  if (!extra_breaks_.empty()) {
    cw_breaks.insert(cw_breaks.end(), extra_breaks_.begin(), extra_breaks_.end());
    std::sort(cw_breaks.begin(), cw_breaks.end());
  }
  const QuadratureRule cw = composite_gauss(0.0, l2_, cw_breaks, points_, hmax);
  const QuadratureRule itf = composite_gauss(l2_, d_, grade, points_, hmax);
  const QuadratureRule tw = composite_gauss(l2_, d_, tw_breaks, points_, hmax);
  double hface = hmax;
  if (K_ > 0.0 && K_ * h_ < 40.0) hface = std::min(hface, points_ / (2.0 * K_));
  const QuadratureRule roof = composite_gauss(r1_, r2_, {}, points_, hface);
  const int Ncw = static_cast<int>(cw.nodes.size()), Ni = static_cast<int>(itf.nodes.size());
  const int Ntw = static_cast<int>(tw.nodes.size()), Nr = static_cast<int>(roof.nodes.size());

  // Region I radial factors at r2 (R_j(r2) = 1; dR_0 complex), region II radial factors at r2.
  std::vector<cd> R(static_cast<std::size_t>(NI)), dR(R);
  exterior_.radial(r2_, R.data(), dR.data());
  Eigen::VectorXcd dRv(NI);
  for (int j = 0; j < NI; ++j) dRv(j) = dR[static_cast<std::size_t>(j)];
  Vec F2(NII), dF2(NII), G2(NII), dG2(NII);
  layer_radial(r2_, F2.data(), dF2.data(), G2.data(), dG2.data());

  // Node tables (rows: nodes). Z: region-I vertical functions, Y: layer functions; g: wall data.
  Mat Zc(Ncw, NI), Zi(Ni, NI), Yi(Ni, NII), gc(Ncw, modes), gt(Ntw, modes);
  Vec wc(Ncw), wi(Ni), pi_(Ni), pri(Ni);
  std::vector<double> dZ(static_cast<std::size_t>(NI)), dY(static_cast<std::size_t>(NII));
  for (int p = 0; p < Ncw; ++p) {
    const double z = cw.nodes[static_cast<std::size_t>(p)];
    wc(p) = cw.weights[static_cast<std::size_t>(p)];
    Eigen::RowVectorXd zrow(NI);
    exterior_.vertical(z, zrow.data(), dZ.data());
    Zc.row(p) = zrow;
    Eigen::RowVectorXd grow(modes);
    wall(z, grow.data());
    gc.row(p) = grow;
  }
  for (int p = 0; p < Ni; ++p) {
    const double z = itf.nodes[static_cast<std::size_t>(p)];
    wi(p) = itf.weights[static_cast<std::size_t>(p)];
    Eigen::RowVectorXd zrow(NI), yrow(NII);
    exterior_.vertical(z, zrow.data(), dZ.data());
    layer_.vertical(z - l2_, yrow.data(), dY.data());
    Zi.row(p) = zrow;
    Yi.row(p) = yrow;
    double pz;
    particular(r2_, z, pi_(p), pri(p), pz);
  }
  // Tower wall: potential (V) and normal derivative times stretch (D) of the F and G families.
  Mat VtF(Ntw, NII), VtG(Ntw, NII), DtF(Ntw, NII), DtG(Ntw, NII), Yt(Ntw, NII);
  Vec wt(Ntw), st(Ntw), ptw(Ntw), pntw(Ntw);
  {
    Vec Y(NII), F(NII), dF(NII), G(NII), dG(NII), dYv(NII);
    double last_Re = std::numeric_limits<double>::quiet_NaN();
    for (int p = 0; p < Ntw; ++p) {
      const double z = tw.nodes[static_cast<std::size_t>(p)], Re = geometry_.outer_radius(z);
      const double Rp = geometry_.outer_slope(z);
      wt(p) = tw.weights[static_cast<std::size_t>(p)] * Re;
      st(p) = std::sqrt(1.0 + Rp * Rp);
      layer_.vertical(z - l2_, Y.data(), dYv.data());
      // The radial factors depend on r only: a cylindrical stretch of the wall reuses them (Bessel
      // functions are most of a solve's cost).
      if (Re != last_Re) layer_radial(Re, F.data(), dF.data(), G.data(), dG.data());
      last_Re = Re;
      Yt.row(p) = Y.transpose();
      VtF.row(p) = Y.cwiseProduct(F).transpose();
      VtG.row(p) = Y.cwiseProduct(G).transpose();
      DtF.row(p) = (dF.cwiseProduct(Y) - Rp * F.cwiseProduct(dYv)).transpose();
      DtG.row(p) = (dG.cwiseProduct(Y) - Rp * G.cwiseProduct(dYv)).transpose();
      double pp, ppr, ppz;
      particular(Re, z, pp, ppr, ppz);
      ptw(p) = pp;
      pntw(p) = ppr - Rp * ppz;
      Eigen::RowVectorXd grow(modes);
      wall(z, grow.data());
      gt.row(p) = grow;
    }
  }

  // The matching system (rows: flux on r = r2 tested with Z_j; continuity tested with Y_l; tower wall
  // tested with Y_l R_e dz). Unknowns [alpha; beta; gamma].
  Eigen::MatrixXcd A = Eigen::MatrixXcd::Zero(n, n), rhs = Eigen::MatrixXcd::Zero(n, modes);
  const Mat ZZ =
      Zc.transpose() * wc.asDiagonal() * Zc + Zi.transpose() * wi.asDiagonal() * Zi;  // \int_0^d Z_j Z_k
  const Mat ZY = Zi.transpose() * wi.asDiagonal() * Yi;                               // \int Z_j Y_l
  const Mat YY = Yi.transpose() * wi.asDiagonal() * Yi;                               // \int Y_l Y_k
  A.topLeftCorner(NI, NI) = ZZ.cast<cd>() * dRv.asDiagonal();
  A.block(0, NI, NI, NII) = -(ZY * dF2.asDiagonal()).cast<cd>();
  A.block(0, NI + NII, NI, NII) = -(ZY * dG2.asDiagonal()).cast<cd>();
  rhs.topRows(NI) = (Zc.transpose() * wc.asDiagonal() * gc +
                     (Zi.transpose() * wi.cwiseProduct(pri)) * roof_scale.transpose())
                        .cast<cd>();
  A.block(NI, 0, NII, NI) = ZY.transpose().cast<cd>();  // R_k(r2) = 1
  A.block(NI, NI, NII, NII) = -(YY * F2.asDiagonal()).cast<cd>();
  A.block(NI, NI + NII, NII, NII) = -(YY * G2.asDiagonal()).cast<cd>();
  rhs.middleRows(NI, NII) = ((Yi.transpose() * wi.cwiseProduct(pi_)) * roof_scale.transpose()).cast<cd>();
  const Mat WY = wt.asDiagonal() * Yt;
  A.block(NI + NII, NI, NII, NII) = (WY.transpose() * DtF).cast<cd>();
  A.block(NI + NII, NI + NII, NII, NII) = (WY.transpose() * DtG).cast<cd>();
  rhs.bottomRows(NII) = (WY.transpose() * (gt - pntw * roof_scale.transpose())).cast<cd>();

  Result out;
  out.roof_scale = roof_scale;
  out.coefficients = equilibrated_solve(A, rhs, out.condition);
  out.residual = (A * out.coefficients - rhs).norm() / std::max(rhs.norm(), 1e-300);
  if (!out.coefficients.allFinite() || !(out.residual <= 1e-6))
    throw NumericalError("matched Trefftz system: residual " + std::to_string(out.residual));
  const Eigen::MatrixXcd& X = out.coefficients;
  const Eigen::MatrixXcd Xa = X.topRows(NI), Xb = X.middleRows(NI, NII), Xg = X.bottomRows(NII);

  // Generalised forces F_ik = \int_Gamma phi_k g_i r dl: caisson wall (region I at r2), tower wall and
  // roof (region II with the particular part s_k p).
  const Eigen::MatrixXcd phic = rc_mul(Zc, Xa);  // R_j(r2) = 1
  const Eigen::MatrixXcd phit = rc_mul(VtF, Xb) + rc_mul(VtG, Xg) + (ptw * roof_scale.transpose()).cast<cd>();
  out.form =
      rc_mul(gc.transpose() * (r2_ * wc).asDiagonal(), phic) + rc_mul(gt.transpose() * wt.asDiagonal(), phit);
  Vec Yr(NII), dYr(NII);
  layer_.vertical(0.0, Yr.data(), dYr.data());  // Y_l on the roof
  Mat VrF(Nr, NII), VrG(Nr, NII);
  Vec wr(Nr), pr_(Nr), qr_(Nr);
  {
    Vec F(NII), dF(NII), G(NII), dG(NII);
    for (int p = 0; p < Nr; ++p) {
      const double r = roof.nodes[static_cast<std::size_t>(p)];
      wr(p) = roof.weights[static_cast<std::size_t>(p)] * r;
      layer_radial(r, F.data(), dF.data(), G.data(), dG.data());
      VrF.row(p) = Yr.cwiseProduct(F).transpose();
      VrG.row(p) = Yr.cwiseProduct(G).transpose();
      double ppr, ppz;
      particular(r, l2_, pr_(p), ppr, ppz);
      qr_(p) = m_ == 0 ? 1.0 : -r;  // roof data per unit roof scale
    }
  }
  const Eigen::MatrixXcd phir = rc_mul(VrF, Xb) + rc_mul(VrG, Xg) + (pr_ * roof_scale.transpose()).cast<cd>();
  out.form += rc_mul(roof_scale * (wr.cwiseProduct(qr_)).transpose(), phir);

  // Body-condition error on the walls (the roof condition holds exactly), relative to the data.
  const Eigen::MatrixXcd ec = rc_mul(Zc, dRv.asDiagonal() * Xa) - gc.cast<cd>();
  const Eigen::MatrixXcd et =
      rc_mul(DtF, Xb) + rc_mul(DtG, Xg) + (pntw * roof_scale.transpose() - gt).cast<cd>();
  out.boundary_error = Vec(modes);
  const Vec wts = wt.cwiseQuotient(st);
  for (int i = 0; i < modes; ++i) {
    const double err =
        (r2_ * wc.array() * ec.col(i).array().abs2()).sum() + (wts.array() * et.col(i).array().abs2()).sum();
    const double nrm = (r2_ * wc.array() * gc.col(i).array().square()).sum() +
                       (wts.array() * gt.col(i).array().square()).sum() +
                       roof_scale(i) * roof_scale(i) * (wr.array() * qr_.array().square()).sum();
    out.boundary_error(i) = nrm > 0.0 ? std::sqrt(err / nrm) : 0.0;
  }
  out.far_field_amplitude = Eigen::VectorXcd::Zero(modes);
  if (surface_ == Surface::Waves) out.far_field_amplitude = X.row(0).transpose() / exterior_.hankel_ref();
  return out;
}

std::complex<double> MatchedSolver::wall_potential(const Result& res, int mode, double z, Side side) const {
  const int NI = exterior_.size(), NII = layer_.size();
  if (z < l2_ || (z == l2_ && side == Side::Below)) {
    std::vector<double> Z(static_cast<std::size_t>(NI)), dZ(Z);
    exterior_.vertical(z, Z.data(), dZ.data());
    cd phi = 0.0;
    for (int k = 0; k < NI; ++k) phi += res.coefficients(k, mode) * Z[k];  // R_k(r2) = 1
    return phi;
  }
  const double Re = geometry_.outer_radius(z, Side::Above);
  std::vector<double> Y(static_cast<std::size_t>(NII)), dY(Y), F(Y), dF(Y), G(Y), dG(Y);
  layer_.vertical(z - l2_, Y.data(), dY.data());
  layer_radial(Re, F.data(), dF.data(), G.data(), dG.data());
  double pp, ppr, ppz;
  particular(Re, z, pp, ppr, ppz);
  cd phi = res.roof_scale(mode) * pp;
  for (int k = 0; k < NII; ++k)
    phi += Y[k] * (res.coefficients(NI + k, mode) * F[k] + res.coefficients(NI + NII + k, mode) * G[k]);
  return phi;
}

}  // namespace trefftz

}  // namespace monotower
