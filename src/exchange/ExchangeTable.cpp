#include "exchange/ExchangeTable.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "basis/BeamBasis.hpp"
#include "core/Constants.hpp"
#include "core/Errors.hpp"
#include "core/Quadrature.hpp"
#include "eigen/HeaveEigen.hpp"
#include "geometry/TowerGeometry.hpp"
#include "hydro/WaveDispersion.hpp"
#include "timedomain/RetardationKernel.hpp"

namespace monotower {
namespace {

constexpr int kSurge = 0, kSway = 1, kHeave = 2, kRoll = 3, kPitch = 4;

bool flexible(const BeamBasis& basis, int k) {
  double v = 0, d1 = 0, d2 = 0;
  basis.evaluate(k, 0.0, v, d1, d2);
  return std::abs(v) <= 1e-12 && std::abs(d1) * basis.length() <= 1e-12;
}

/// The x-plane matrix P ([u, th, flexible]) and heave entry spread over the N exchange DOFs.
Eigen::MatrixXd spread(const Eigen::MatrixXd& P, double heave, int n) {
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  std::vector<int> x{kSurge, kPitch};
  for (int k = 6; k < n; ++k) x.push_back(k);
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = 0; j < x.size(); ++j)
      M(x[i], x[j]) = P(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
  // y-plane: sway = surge, roll = -pitch (dy = -phi (z - z_ref)).
  M(kSway, kSway) = P(0, 0);
  M(kRoll, kRoll) = P(1, 1);
  M(kSway, kRoll) = -P(0, 1);
  M(kRoll, kSway) = -P(1, 0);
  M(kHeave, kHeave) = heave;
  return M;
}

Eigen::VectorXcd spread(const Eigen::VectorXcd& p, std::complex<double> heave, int n) {
  Eigen::VectorXcd v = Eigen::VectorXcd::Zero(n);
  v(kSurge) = p(0);
  v(kPitch) = p(1);
  for (int k = 6; k < n; ++k) v(k) = p(k - 4);
  v(kHeave) = heave;
  return v;
}

}  // namespace

const std::vector<std::string>& rigid_dof_names() {
  static const std::vector<std::string> names{"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"};
  return names;
}

Eigen::MatrixXd rigid_coefficients(const Model& model, double& residual) {
  const BeamBasis basis(model);
  const int q = basis.size();
  const double L = basis.length();
  const int n = std::max(8 * q, 400);
  Eigen::MatrixXd V(n, q), f(n, 2);
  Eigen::VectorXd v, d1, d2;
  for (int i = 0; i < n; ++i) {
    const double z = L * i / (n - 1);
    basis.evaluate_all(z, v, d1, d2);
    V.row(i) = v.transpose();
    f(i, 0) = 1.0;
    f(i, 1) = z;
  }
  const Eigen::MatrixXd c = V.colPivHouseholderQr().solve(f);
  const Eigen::MatrixXd r = V * c - f;
  residual = std::max(r.col(0).cwiseAbs().maxCoeff(), r.col(1).cwiseAbs().maxCoeff() / L);
  return c;
}

double WamitScale::added_mass(const ExchangeDof& i, const ExchangeDof& j) const {
  return rho * std::pow(ulen, 3 + int(i.rotation) + int(j.rotation));
}
double WamitScale::damping(const ExchangeDof& i, const ExchangeDof& j, double omega) const {
  return added_mass(i, j) * omega;
}
double WamitScale::stiffness(const ExchangeDof& i, const ExchangeDof& j) const {
  return rho * g * std::pow(ulen, 2 + int(i.rotation) + int(j.rotation));
}
double WamitScale::force(const ExchangeDof& i) const { return rho * g * std::pow(ulen, 2 + int(i.rotation)); }

ExchangeTable exchange_table(const Model& model, const HydroDatabase& db, const ExchangeRequest& rq) {
  const std::string& file = model.source_file;
  if (model.soil.rigid)
    throw InputError(file, "soil", "rigid",
                     "export needs the tower's rigid translation and rotation, which a clamped base does not "
                     "have: give the soil (shear_modulus, poisson_ratio, foundation_radius)");
  db.require_excitation(file, "export (the excitation X of the .3 file)");
  for (std::size_t k = 0; k < rq.omega.size(); ++k)
    if (!(rq.omega[k] > 0) || !std::isfinite(rq.omega[k]) || (k > 0 && !(rq.omega[k] > rq.omega[k - 1])))
      throw InputError(file, "export frequencies", fmt::format("{}", rq.omega[k]),
                       "must be finite, > 0 and strictly ascending");
  const BeamBasis basis(model);
  const int q = basis.size();
  if (q != db.limits().q)
    throw InputError(file, "hydro database", fmt::format("Q = {}", db.limits().q),
                     fmt::format("the model's basis has Q = {}", q));
  double residual = 0;
  const Eigen::MatrixXd c = rigid_coefficients(model, residual);
  if (residual > 1e-8)
    throw NumericalError(fmt::format(
        "export: the basis represents the rigid translation and rotation only to {:.3g} (need 1e-8)",
        residual));
  std::vector<int> flex;
  for (int k = 0; k < q; ++k)
    if (flexible(basis, k)) flex.push_back(k);
  if (static_cast<int>(flex.size()) != q - 2)
    throw NumericalError(fmt::format(
        "export: {} of the {} basis functions are clamped at the base; need Q - 2", flex.size(), q));

  ExchangeTable t;
  t.rho = model.environment.water_density;
  t.g = model.environment.gravity;
  t.depth = model.environment.sea_depth;
  t.reference_z = rq.reference_z;
  const double zref_seabed = t.depth + rq.reference_z;
  const int F = rq.modes == ExchangeModeSet::All ? static_cast<int>(flex.size()) : 0;
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(q, 2 + F);
  T.col(0) = c.col(0);
  T.col(1) = c.col(1) - zref_seabed * c.col(0);
  for (int j = 0; j < F; ++j) T(flex[static_cast<std::size_t>(j)], 2 + j) = 1.0;
  t.transformation = T;

  const int n = 6 + F;
  for (int k = 0; k < 6; ++k) {
    ExchangeDof d;
    d.name = rigid_dof_names()[static_cast<std::size_t>(k)];
    d.wamit = k + 1;
    d.rotation = k >= 3;
    static const char* shapes[6] = {
        "rigid translation along x (the wave direction)",
        "rigid translation along y (surge turned by 90 degrees)",
        "rigid translation along z (the heave problem)",
        "rigid rotation about the x axis through the reference point",
        "rigid rotation about the y axis through the reference point",
        "rotation about the axis (no potential-flow load on an axisymmetric body)"};
    d.shape = shapes[k];
    t.dofs.push_back(d);
  }
  for (int j = 0; j < F; ++j) {
    ExchangeDof d;
    d.wamit = 7 + j;
    d.name = fmt::format("mode_{}", d.wamit);
    d.shape = "basis function " + basis.label(flex[static_cast<std::size_t>(j)]) +
              " along x (max |xi| = 1, xi(0) = xi'(0) = 0), horizontal faces with -x xi'(z)";
    t.dofs.push_back(d);
  }

  const HydroLimits& L = db.complete_limits();
  const bool heave = L.heave;
  t.added_mass_infinity =
      spread(T.transpose() * L.added_mass_infinity * T, heave ? L.heave_added_mass_infinity : 0.0, n);
  t.added_mass_zero = spread(T.transpose() * L.added_mass_zero * T,
                             heave ? std::numeric_limits<double>::quiet_NaN() : 0.0, n);
  t.heave_note = heave ? "heave from the heave problem; A33(0) not defined (not written)"
                       : "no heave problem at this hydro level: heave coefficients 0";
  for (double w : rq.omega) {
    const HydroSample s = db.sample(w);
    t.omega.push_back(w);
    t.wavenumber.push_back(waves::wave_number(w, t.g, t.depth));
    t.added_mass.push_back(spread(T.transpose() * s.A * T, heave ? s.a33 : 0.0, n));
    t.damping.push_back(spread(T.transpose() * s.B * T, heave ? s.b33 : 0.0, n));
    const Eigen::VectorXcd x = T.transpose().cast<std::complex<double>>() * s.X;
    t.excitation.push_back(spread(x, heave ? s.x3 : 0.0, n));
  }

  // Hydrostatics: the heave term of (16) (HeaveEigen owns its sign); the wetted volume and its centre.
  const TowerGeometry geometry(model);
  const HeavePeriod hp = heave_period(geometry, [&](double w) {
    const HydroSample s = db.heave(w);
    return std::make_pair(s.a33, s.b33);
  });
  t.hydrostatic = Eigen::MatrixXd::Zero(n, n);
  t.hydrostatic(kHeave, kHeave) = hp.hydrostatic_stiffness;
  const QuadratureRule rule = composite_gauss(0.0, t.depth, geometry.breakpoints(), 8, 5.0);
  t.displaced_volume = rule.integrate([&](double z) { return geometry.outer_area(z); });
  t.buoyancy_centre_z =
      rule.integrate([&](double z) { return geometry.outer_area(z) * z; }) / t.displaced_volume - t.depth;

  if (rq.kernel) {
    const double wmax = std::max(rq.kernel_omega_max, rq.omega.empty() ? 0.0 : rq.omega.back());
    db.fill(wmax / rq.kernel_frequencies, wmax);
    std::vector<Eigen::MatrixXd> B;
    for (int j = 1; j <= rq.kernel_frequencies; ++j) {
      const double w = wmax * j / rq.kernel_frequencies;
      const HydroSample s = db.interpolated(w);
      t.kernel_omega.push_back(w);
      B.push_back(spread(T.transpose() * s.B * T, heave ? s.b33 : 0.0, n));
    }
    KernelOptions o;
    o.dt = rq.kernel_dt;
    o.t_trunc = rq.kernel_duration;
    o.allow_truncation = true;  // said in the run's output and the file, not an error
    const RetardationKernel K = RetardationKernel::from_damping(t.kernel_omega, B, o);
    t.kernel_time = K.times();
    t.kernel = K.samples();
    t.kernel_warnings = K.truncation().warnings;
  }
  return t;
}

}  // namespace monotower
