// Strip-theory hydrodynamics: external (68)/(70) and internal (71).
#include <cmath>

#include "basis/BeamBasis.hpp"
#include "core/Constants.hpp"
#include "core/Quadrature.hpp"
#include "geometry/TowerGeometry.hpp"
#include "hydro/ExternalWater.hpp"
#include "hydro/ExtraFields.hpp"
#include "hydro/InternalLiquid.hpp"
#include "sloshing/SloshingModes.hpp"

namespace monotower {
namespace {

// rho pi int_a^b R(z)^2 xi_i xi_j dz over the basis (and the appended fields, ExtraFields.hpp).
Eigen::MatrixXd sectional_mass(const TowerGeometry& g, const BeamBasis& basis, double a, double b, double rho,
                               bool outer, const ExtraFields* extra = nullptr) {
  const int nb = basis.size(), ne = extra ? extra->count : 0, q = nb + ne;
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(q, q);
  if (!(b > a)) return m;
  const auto& d = g.model().discretisation;
  auto rule = composite_gauss(a, b, with_breakpoints(g.breakpoints(), extra), d.quadrature_points,
                              d.quadrature_max_piece);
  Eigen::VectorXd v, d1, d2, x(q);
  for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
    const double z = rule.nodes[k];
    const double r = outer ? g.outer_radius(z) : g.inner_radius(z);
    basis.evaluate_all(z, v, d1, d2);
    x.head(nb) = v;
    if (ne > 0) extra->value(z, x.data() + nb);
    m.noalias() += (rule.weights[k] * rho * kPi * r * r) * x * x.transpose();
  }
  return m;
}

class StripExternal final : public ExternalWater {
 public:
  explicit StripExternal(Eigen::MatrixXd a) : a_(std::move(a)) {}
  HydroLevel level() const override { return HydroLevel::Strip; }
  Eigen::MatrixXd added_mass(double) const override { return a_; }
  Eigen::MatrixXd damping(double) const override { return Eigen::MatrixXd::Zero(a_.rows(), a_.cols()); }
  Eigen::MatrixXd added_mass_zero() const override { return a_; }
  Eigen::MatrixXd added_mass_infinity() const override { return a_; }

 private:
  Eigen::MatrixXd a_;
};
}  // namespace

std::unique_ptr<ExternalWater> make_strip_external(const TowerGeometry& geometry, const BeamBasis& basis) {
  const auto& m = geometry.model();
  // eq. (68): f = rho_w pi sigma^2 R_e^2 W on 0 < z < d.
  return std::make_unique<StripExternal>(
      sectional_mass(geometry, basis, 0.0, m.environment.sea_depth, m.environment.water_density, true));
}

InternalLiquid internal_strip(const TowerGeometry& geometry, const BeamBasis& basis,
                              const SloshingModes& modes, const ExtraFields* extra) {
  const auto& m = geometry.model();
  InternalLiquid out;
  out.level = HydroLevel::Strip;
  // eq. (71): f = rho_l pi sigma^2 R_i^2 W on h1 < z < h1 + h (no shaft-bottom moment).
  out.added_mass = sectional_mass(geometry, basis, m.tower.shaft_bottom, m.tower.inner_liquid_level,
                                  m.tower.liquid_density, false, extra);
  // D of (54) with the strip potential Omega_xi = r xi(h1 + h) on the free surface:
  // D_kj = rho_l pi kappa_k xi_j(zf) int_0^r0 r^2 f_k dr, int_0^r0 r^2 J1(K r) dr = r0^2 J2(alpha)/K.
  const int qs = modes.count();
  const int nb = basis.size(), ne = extra ? extra->count : 0;
  out.coupling = Eigen::MatrixXd::Zero(qs, nb + ne);
  if (qs > 0) {
    Eigen::VectorXd v(nb + ne), b, d1, d2;
    basis.evaluate_all(modes.surface(), b, d1, d2);
    v.head(nb) = b;
    if (ne > 0) extra->value(modes.surface(), v.data() + nb);
    for (int k = 0; k < qs; ++k) {
      const double a = modes.alpha(k), r0 = modes.radius();
      const double moment = r0 * r0 * r0 * std::cyl_bessel_j(2.0, a) / (a * std::cyl_bessel_j(1.0, a));
      out.coupling.row(k) = (m.tower.liquid_density * kPi * modes.kappa(k) * moment) * v.transpose();
    }
  }
  return out;
}

}  // namespace monotower
