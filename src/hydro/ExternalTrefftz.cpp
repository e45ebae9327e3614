// External sea water by the Trefftz method, Faltinsen & Timokha (2016) section 4.4.
//
// ============================================================================================================
// PROBLEM (eqs. 42c, 46, 47). Horizontal motion in Oyz, v2 = cos(sigma t) W(z) = Re{W e^{-i omega t}}
// (omega = sigma). With the time factor e^{-i omega t} and the velocity amplitude U = -i omega (per unit
// displacement), the sea-water potential is phi_e = Re{ U phi_W(r, z) sin(theta) e^{-i omega t} } with
//   r^2 (phi_rr + phi_zz) + r phi_r - phi = 0 in D_e                                            (46a)
//   g phi_z = omega^2 phi on S0 (z = d),  phi_z = 0 on S4 (z = 0)                               (46b)
//   d phi/dn = W / sqrt(1 + R_e'^2) on S1, S3 (the wall r = R_e(z));
//   d phi/dn = d phi/dz = -r W'(l2) on S2 (the caisson roof, r1 < r < r2, z = l2)             (46c)
//   outgoing waves (Sommerfeld) as r -> infinity (errata 6: the paper prints r -> 0)             (47)
// with n the normal out of the structure into the water. Comparing with (42c),
//   phi_W = psi_W - i psibar_W:
// psi is the added-mass component and psibar the damping component; the paper's Sommerfeld form (47)
// d psi/dr - K psibar -> 0 is the real part of d phi/dr - i K phi -> 0.
//
// FORCES (eqs. 13, 15, 28, 31, 56b). The virtual work of the pressure -rho phi_t on the wall and on the roof
// gives, for the Q basis functions xi_i with data g_i = d phi_i/dn,
//   A_ik + (i/omega) B_ik = -pi rho_w \int_Gamma phi_k g_i r dl
//                         = pi rho_w [ -\int_0^d R_e phi_k xi_i dz + xi_i'(l2) \int_{r1}^{r2} r^2 phi_k dr ],
// whose real part is the sea-water term of (56b) with psi_k and whose imaginary part is
// B_ik = pi rho_w omega \int_Gamma psibar_k g_i r dl (the cos(sigma t) part of (42c)). One complex solution
// gives A and B, and they are then the real and imaginary parts of one function of omega analytic in the
// upper half plane (a causal pair). Signs checked against (43): the wall term enters with -R_e psi and
// the roof term with +r^2 psi W'(l2); the roof data -r W'(l2) of (46c) is the vertical velocity of a roof
// point rotating with the section, and its virtual work is (31).
//
// TREFFTZ REPRESENTATION (66a), complex outgoing form (errata 7):
//   phi_W = sum_{j=0}^{q2} C_j phi_j,  phi_0 = Z_0(z) H1(K r)/H1(K r3),  phi_j = Z_j(z) K_1(K_j r)/K_1(K_j
//   r3), Z_0 = cosh(Kz)/cosh(Kd), K tanh(Kd) = omega^2/g (36a);  Z_j = cos(K_j z), -K_j tan(K_j d) =
//   omega^2/g (36b).
// Each function satisfies (46a), (46b), (47) exactly; the coefficients come from the projective (Galerkin)
// system on the wetted surface Gamma (wall 0 < z < d with R_e(z) varying, and the roof annulus):
//   sum_k C_k m_nk = p_n,  m_nk = \int_0^d R_e [d phi_k/dr - R_e' d phi_k/dz]_{r=R_e} phi_n dz
//                                 + \int_{r1}^{r2} r (d phi_k/dz)(r, l2) phi_n(r, l2) dr          (67a)
//                          p_n = \int_0^d R_e W phi_n dz - W'(l2) \int_{r1}^{r2} r^2 phi_n(r, l2) dr (67b)
// tested with phi_n itself, not its conjugate: by Green's second identity m_nk = m_kn (two outgoing
// functions have no flux between them at infinity), and A + (i/omega) B = -pi rho P^T M^{-1} P is
// complex symmetric, as reciprocity requires.
//
// THE PAPER'S VARIANT (variant = "paper"): (66a) with the real standing function
//   phi_0^P = Z_0 (J1'(Kr3) J1(Kr) + Y1'(Kr3) Y1(Kr)) / (J1'(Kr3)^2 + Y1'(Kr3)^2) = Z_0 Re[H1(Kr)/H1'(Kr3)],
// the real system (67) for psi = c0 phi_0^P + sum c_j phi_j, then (66b)
//   psibar = c0 phibar_0 + sum cbar_j phi_j,  phibar_0 = Z_0 (Y1'J1 - J1'Y1)/(...) = -Z_0
//   Im[H1(Kr)/H1'(Kr3)],
// with the same real c0 and cbar from (39): sum_k cbar_k m_nk = -c0 \int phi_n d phibar_0/dn r dl, n >= 1.
// In complex form this is phi = c0 H1(Kr)/H1'(Kr3) Z_0 + sum (c_j - i cbar_j) phi_j: the propagating
// coefficient is forced to be real relative to H1/H1'(Kr3). That is exact for a uniform cylinder (the
// Z_j are then orthogonal on the wall) and an approximation otherwise.
//
// DAMPING TWO WAYS. Near field: B = omega Im(A + (i/omega) B) from the pressure integral above. Far field:
// phi_k -> a_k Z_0(z) H1(K r) with a_k = C_0k / H1(K r3), and the mean energy flux through a large cylinder,
// P = \int <p u_r> dS = (1/2) rho omega K |U|^2 \int |phi|^2 sin^2(theta) R dtheta dz with
// |H1(KR)|^2 -> 2/(pi K R), equals (1/2) U^T B U for
//   B_ik = 2 rho omega N0 Re(a_i conj(a_k)),  N0 = \int_0^d Z_0^2 dz = d/(2 cosh^2 Kd) + tanh(Kd)/(2K).
// The two agree for the exact solution (Green's identity between phi_k and conj(phi_i)); their difference
// measures how well the truncated sum meets the body condition.
//
// LIMITS. omega -> 0 (rigid lid, d psi/dz = 0 on z = d): (66a) degenerates (K -> 0, the propagating term
// tends to the two-dimensional dipole), so A(0) uses its own Trefftz family r3/r and
// cos(j pi z/d) K_1(j pi r/d); omega -> infinity (psi = 0 on z = d): cos((j - 1/2) pi z/d) K_1(...).
// Both are real; -M is then the Gram matrix of the Dirichlet form over the fluid (Green's first identity:
// \int_Gamma phi_n d phi_k/dn r dl = -\int_fluid grad phi_n . grad phi_k dV / pi), so -M is positive definite
// and A = pi rho P^T (-M)^{-1} P is positive semi-definite.
//
// CONDITIONING. The functions are divided by their value at r3 (as the paper does) with exponentially
// scaled K_1 (K_1(x) = e^{-x} K1e(x)), so no term under- or overflows for any K_j r; the system is scaled
// symmetrically to unit diagonal and solved by column-pivoted QR (LDLT for the limits); the residual is
// checked and returned, with a condition estimate and the body-condition error. Each basis function is
// a separate right-hand side, so the caisson functions (whose A entries are ~1e5 times those of the
// tower functions) cannot pollute the small entries.
// ============================================================================================================
#include "hydro/ExternalTrefftz.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/Constants.hpp"
#include "core/Errors.hpp"
#include "core/Quadrature.hpp"

namespace monotower {
namespace {
using cd = std::complex<double>;
}  // namespace

TrefftzOptions TrefftzOptions::from_model(const Model& model) {
  TrefftzOptions o;
  o.q2 = model.discretisation.external_trefftz;
  o.quadrature_points = model.discretisation.quadrature_points;
  o.max_piece = model.discretisation.quadrature_max_piece;
  return o;
}

struct TrefftzExternal::Solved {
  trefftz::Surface surface;
  double omega;
  trefftz::FunctionSet functions;
  trefftz::GalerkinSolution solution;
  RadiationResult result;
};

TrefftzExternal::TrefftzExternal(const TowerGeometry& geometry, const BeamBasis& basis,
                                 const TrefftzOptions& options)
    : model_(geometry.model()), geometry_(model_), basis_(basis), options_(options) {
  if (options_.variant != "outgoing" && options_.variant != "paper" && options_.variant != "matched")
    throw InputError("TrefftzOptions", "variant", options_.variant,
                     "must be \"outgoing\", \"paper\" or \"matched\"");
  if (options_.q2 < 1) throw InputError("TrefftzOptions", "q2", std::to_string(options_.q2), "must be >= 1");
  if (options_.quadrature_points < 2)
    throw InputError("TrefftzOptions", "quadrature_points", std::to_string(options_.quadrature_points),
                     "must be >= 2");
  if (!model_.has_sea()) throw InputError("TrefftzExternal", "environment.sea_depth", "0", "needs sea water");
  rho_ = model_.environment.water_density;
  g_ = model_.environment.gravity;
  d_ = model_.environment.sea_depth;
  r3_ = geometry_.r3();
  a_zero_ = radiation(0.0).added_mass;
  a_inf_ = radiation(std::numeric_limits<double>::infinity()).added_mass;
}

Eigen::MatrixXd TrefftzExternal::mode_data(const std::vector<trefftz::Node>& nodes,
                                           const ExtraFields* extra) const {
  // (46c) times stretch: W on the wall, -face_sign r W'(l2) on the roof; appended fields alike (T, T').
  const int Q = basis_.size(), E = extra ? extra->count : 0, N = static_cast<int>(nodes.size());
  Eigen::MatrixXd data(N, Q + E);
  Eigen::VectorXd v, d1, d2, s1, t(E);
  basis_.evaluate_all(model_.tower.caisson_height, v, s1, d2);  // xi'(l2) (C1: no side needed)
  for (int i = 0; i < N; ++i) {
    const auto& p = nodes[static_cast<std::size_t>(i)];
    if (p.face) {
      data.row(i).head(Q) = (-p.n_z * p.r) * s1.transpose();
      if (E > 0) {
        extra->slope(p.z, t.data());
        data.row(i).tail(E) = (-p.n_z * p.r) * t.transpose();
      }
    } else {
      basis_.evaluate_all(p.z, v, d1, d2);
      data.row(i).head(Q) = v.transpose();
      if (E > 0) {
        extra->value(p.z, t.data());
        data.row(i).tail(E) = t.transpose();
      }
    }
  }
  return data;
}

TrefftzExternal::Solved TrefftzExternal::solve(double omega, const ExtraFields* extra) const {
  using trefftz::Surface;
  if (!(omega >= 0.0)) throw NumericalError("TrefftzExternal: omega must be >= 0");
  const Surface surface = omega == 0.0        ? Surface::RigidLid
                          : std::isinf(omega) ? Surface::ZeroPotential
                                              : Surface::Waves;
  trefftz::FunctionSet f(1, surface, omega, g_, d_, options_.q2, r3_);
  const double K = f.wave_number();
  const auto nodes = trefftz::wetted_surface(geometry_, options_.quadrature_points, options_.max_piece,
                                             f.max_rate(), K, extra);
  const Eigen::MatrixXd data = mode_data(nodes, extra);
  const trefftz::Assembly a = trefftz::assemble(f, nodes);
  trefftz::GalerkinSolution sol = (options_.variant == "paper")
                                      ? trefftz::solve_galerkin_paper(a, f, data, options_.regularisation)
                                      : trefftz::solve_galerkin(a, data, options_.regularisation);
  RadiationResult r;
  r.omega = omega;
  r.wave_number = K;
  r.functions = f.size();
  r.nodes = static_cast<int>(nodes.size());
  r.residual = sol.residual;
  r.backward_error = sol.backward_error;
  r.filtered = sol.filtered;
  r.condition = sol.condition;
  // A + (i/omega) B = -pi rho F   (56b)
  const Eigen::MatrixXcd F = trefftz::boundary_form(sol);
  const Eigen::MatrixXcd Z = -kPi * rho_ * 0.5 * (F + F.transpose());
  r.added_mass = Z.real();
  const int Q = static_cast<int>(data.cols());
  r.damping = Eigen::MatrixXd::Zero(Q, Q);
  r.damping_far_field = Eigen::MatrixXd::Zero(Q, Q);
  r.far_field_amplitude = Eigen::VectorXcd::Zero(Q);
  if (surface == Surface::Waves) {
    r.damping = omega * Z.imag();
    // far field: phi_i -> a_i Z_0 H1(K r), a_i = C_0i / H1(K r3); B_ik = 2 rho omega N0 Re(a_i conj a_k)
    r.far_field_amplitude = sol.coefficients.row(0).transpose() / f.hankel_ref();
    const double N0 = waves::propagating_norm(K, d_);
    r.damping_far_field =
        (2.0 * rho_ * omega * N0) * (r.far_field_amplitude * r.far_field_amplitude.adjoint()).real();
  }
  r.boundary_error = trefftz::boundary_error(a, data, sol.coefficients);
  return Solved{surface, omega, std::move(f), std::move(sol), std::move(r)};
}

bool TrefftzExternal::matched() const {
  return options_.variant == "matched" && trefftz::MatchedSolver::applicable(geometry_);
}

RadiationResult TrefftzExternal::radiation(double omega) const { return radiation_of(omega, nullptr); }

RadiationResult TrefftzExternal::radiation(double omega, const ExtraFields& extra) const {
  return radiation_of(omega, &extra);
}

RadiationResult TrefftzExternal::radiation_of(double omega, const ExtraFields* extra) const {
  if (!matched()) return solve(omega, extra).result;
  Eigen::VectorXd roof;
  const auto [solver, res] = solve_matched(omega, roof, extra);
  const int Q = static_cast<int>(roof.size());
  RadiationResult r;
  r.omega = omega;
  r.wave_number = solver->exterior().wave_number();
  r.functions = solver->region1() + 2 * solver->region2();
  r.residual = res.residual;
  r.condition = res.condition;
  const Eigen::MatrixXcd Z = -kPi * rho_ * 0.5 * (res.form + res.form.transpose());  // (56b)
  r.added_mass = Z.real();
  r.damping = Eigen::MatrixXd::Zero(Q, Q);
  r.damping_far_field = Eigen::MatrixXd::Zero(Q, Q);
  r.far_field_amplitude = res.far_field_amplitude;
  if (solver->exterior().surface() == trefftz::Surface::Waves) {
    r.damping = omega * Z.imag();
    const double N0 = waves::propagating_norm(r.wave_number, d_);
    r.damping_far_field =
        (2.0 * rho_ * omega * N0) * (r.far_field_amplitude * r.far_field_amplitude.adjoint()).real();
  }
  r.boundary_error = res.boundary_error;
  return r;
}

std::pair<std::unique_ptr<trefftz::MatchedSolver>, trefftz::MatchedSolver::Result>
TrefftzExternal::solve_matched(double omega, Eigen::VectorXd& roof, const ExtraFields* extra) const {
  using trefftz::Surface;
  if (!(omega >= 0.0)) throw NumericalError("TrefftzExternal: omega must be >= 0");
  const Surface surface = omega == 0.0        ? Surface::RigidLid
                          : std::isinf(omega) ? Surface::ZeroPotential
                                              : Surface::Waves;
  auto solver = std::make_unique<trefftz::MatchedSolver>(geometry_, 1, surface, omega, options_.q2,
                                                         options_.quadrature_points, options_.max_piece,
                                                         extra ? extra->breakpoints : std::vector<double>{});
  const int Q = basis_.size(), E = extra ? extra->count : 0;
  Eigen::VectorXd v, d1, d2, s1;
  const double l2 = model_.tower.caisson_height;
  basis_.evaluate_all(l2, v, s1, d2);  // roof data -r xi_i'(l2): scale xi_i'(l2)
  roof.resize(Q + E);
  roof.head(Q) = s1;
  if (E > 0) extra->slope(l2, roof.data() + Q);  // and T_e'(l2) of the appended fields
  const auto wall = [this, Q, extra, a = Eigen::VectorXd(), b = Eigen::VectorXd(), c = Eigen::VectorXd()](
                        double z, double* out) mutable {
    basis_.evaluate_all(z, a, b, c);
    for (int i = 0; i < Q; ++i) out[i] = a(i);  // (46c) times stretch: W on the walls
    if (extra && extra->count > 0) extra->value(z, out + Q);
  };
  auto res = solver->solve(wall, Q + E, roof);
  return {std::move(solver), std::move(res)};
}

Eigen::MatrixXd TrefftzExternal::added_mass(double omega) const { return radiation(omega).added_mass; }
Eigen::MatrixXd TrefftzExternal::damping(double omega) const { return radiation(omega).damping; }
Eigen::MatrixXd TrefftzExternal::added_mass_zero() const { return a_zero_; }
Eigen::MatrixXd TrefftzExternal::added_mass_infinity() const { return a_inf_; }

HydroProfile TrefftzExternal::hydro_profile(int function, double omega, int points) const {
  if (function < 0 || function >= basis_.size())
    throw InputError("hydro-profile", "function", std::to_string(function),
                     "must be a basis index in 0.." + std::to_string(basis_.size() - 1));
  if (points < 2) points = 2;
  const double l2 = model_.tower.caisson_height;
  HydroProfile out;
  std::vector<std::pair<double, Side>> grid;
  bool l2_done = !(l2 > 0.0 && l2 < d_);
  for (int k = 0; k < points; ++k) {
    const double z = d_ * (k + 0.5) / points;
    if (!l2_done && z >= l2) {
      grid.emplace_back(l2, Side::Below);
      grid.emplace_back(l2, Side::Above);
      l2_done = true;
    }
    if (z != l2) grid.emplace_back(z, Side::Above);
  }
  std::function<cd(double, Side)> potential;
  std::unique_ptr<trefftz::MatchedSolver> msolver;
  trefftz::MatchedSolver::Result mres;
  std::unique_ptr<Solved> ssolved;
  if (matched()) {
    Eigen::VectorXd roof;
    auto [sv, rs] = solve_matched(omega, roof);
    msolver = std::move(sv);
    mres = std::move(rs);
    potential = [&](double z, Side side) { return msolver->wall_potential(mres, function, z, side); };
  } else {
    ssolved = std::make_unique<Solved>(solve(omega));
    potential = [&](double z, Side side) {
      const int n = ssolved->functions.size();
      std::vector<cd> v(static_cast<std::size_t>(n)), vr(v), vz(v);
      ssolved->functions.evaluate(geometry_.outer_radius(z, side), z, v.data(), vr.data(), vz.data());
      cd phi = 0.0;
      for (int j = 0; j < n; ++j)
        phi += ssolved->solution.coefficients(j, function) * v[static_cast<std::size_t>(j)];
      return phi;
    };
  }
  double xi, d1, d2;
  for (const auto& [z, side] : grid) {
    const double R = geometry_.outer_radius(z, side);
    const cd phi = potential(z, side);
    basis_.evaluate(function, z, xi, d1, d2);
    out.z.push_back(z);
    out.radius.push_back(R);
    out.trefftz.push_back(-phi.real());           // -psi   (eq. 69/70 left side)
    out.damping_component.push_back(phi.imag());  // -psibar (phi = psi - i psibar)
    out.strip.push_back(R * xi);                  // R_e xi (eq. 70 right side)
  }
  return out;
}

std::unique_ptr<ExternalWater> make_trefftz_external(const TowerGeometry& geometry, const BeamBasis& basis,
                                                     const TrefftzOptions& options) {
  if (!geometry.model().has_sea()) return make_strip_external(geometry, basis);  // zero matrices
  return std::make_unique<TrefftzExternal>(geometry, basis, options);
}

}  // namespace monotower
