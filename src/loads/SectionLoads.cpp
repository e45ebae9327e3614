// Base reactions and the structural bending moment (SectionLoads.hpp).
#include "loads/SectionLoads.hpp"

#include <string>

#include "core/Errors.hpp"
#include "core/Quadrature.hpp"

namespace monotower {
namespace {
using cd = std::complex<double>;

// The structural and gravity loads on the part above z (section_load_above, without the dry check).
SectionLoad structural_load_above(const TowerGeometry& geometry, const BeamBasis& basis,
                                  const Eigen::VectorXcd& b, double omega, double z, cd tip_force);
}  // namespace

BaseReaction base_reaction(const BeamBasis& basis, const SoilSprings& soil, const Eigen::Vector3d& dashpots,
                           const Eigen::VectorXcd& weights, double omega) {
  Eigen::VectorXd v, d1, d2;
  basis.evaluate_all(0.0, v, d1, d2);
  const cd w0 = v.cast<cd>().dot(weights);   // W(0) (v real: dot's conjugation has no effect)
  const cd t0 = d1.cast<cd>().dot(weights);  // W'(0)
  const cd iw(0.0, omega);
  BaseReaction r;
  // eq. (3), k2 and k4 with c_x, c_r d/dt; a base matrix adds K15 and its constant damping C.
  const BaseMatrix& c = soil.damping;
  const cd coupling = soil.coupling - iw * c.a15;
  r.shear = (soil.horizontal - iw * (dashpots[0] + c.a11)) * w0 + coupling * t0;
  r.moment = coupling * w0 + (soil.rocking - iw * (dashpots[1] + c.a55)) * t0;
  return r;
}

double lowest_dry_section(const TowerGeometry& geometry) { return geometry.model().lowest_dry_height(); }

SectionLoad section_load_above(const TowerGeometry& geometry, const BeamBasis& basis,
                               const Eigen::VectorXcd& b, double omega, double z, cd tip_force) {
  const Model& m = geometry.model();
  const double L = m.tower.length, dry = lowest_dry_section(geometry);
  if (!(z >= dry && z <= L))
    throw InputError(m.source_file, "section height", std::to_string(z),
                     "equilibrium section loads need dry sections, " + std::to_string(dry) +
                         " <= z <= L = " + std::to_string(L) +
                         " m (wet sections need the hydrodynamic rows: wet_section_load_above)");
  return structural_load_above(geometry, basis, b, omega, z, tip_force);
}

SectionLoad wet_section_load_above(const TowerGeometry& geometry, const BeamBasis& basis,
                                   const Eigen::VectorXcd& b, const Eigen::VectorXcd& beta, double omega,
                                   double z, const WetSectionRows& rows, cd tip_force) {
  const Model& m = geometry.model();
  const double L = m.tower.length;
  if (!(z >= 0.0 && z <= L))
    throw InputError(m.source_file, "section height", std::to_string(z),
                     "must lie on the tower, 0 <= z <= L = " + std::to_string(L) + " m");
  SectionLoad out = structural_load_above(geometry, basis, b, omega, z, tip_force);
  const double w2 = omega * omega;
  // the rows of (58) for the test fields: excitation, added mass and radiation damping, sloshing
  out.shear += w2 * (rows.shear_impedance * b).value() + rows.shear_excitation;
  out.moment += w2 * (rows.moment_impedance * b).value() + rows.moment_excitation;
  if (beta.size() > 0) {
    out.shear += w2 * (rows.shear_coupling.cast<cd>() * beta).value();
    out.moment += w2 * (rows.moment_coupling.cast<cd>() * beta).value();
  }
  return out;
}

namespace {
SectionLoad structural_load_above(const TowerGeometry& geometry, const BeamBasis& basis,
                                  const Eigen::VectorXcd& b, double omega, double z, cd tip_force) {
  const Model& m = geometry.model();
  const double L = m.tower.length;
  const double w2 = omega * omega, g = m.environment.gravity;
  const double sign = m.physics.axial_sign == AxialSign::Paper ? 1.0 : -1.0;  // errata 1, as (56a)
  const auto& d = m.discretisation;
  // The rule of assemble_structure on [z, L] (at z = 0 the same nodes): the integrals over the part above.
  const QuadratureRule rule =
      composite_gauss(z, L, geometry.breakpoints(), d.quadrature_points, d.quadrature_max_piece);
  Eigen::VectorXd v, d1, d2;
  cd inertia_v = 0.0, inertia_m = 0.0, gravity_m = 0.0;
  for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
    const double zeta = rule.nodes[k], wk = rule.weights[k];
    basis.evaluate_all(zeta, v, d1, d2);
    const cd w = v.cast<cd>().dot(b), wp = d1.cast<cd>().dot(b);
    const double mass = geometry.mass_per_length(zeta);
    inertia_v += wk * mass * w;                                                          // M[T_V, w]
    inertia_m += wk * mass * (zeta - z) * w;                                             // M[T_M, w]
    if (m.physics.rotary_inertia) inertia_m += wk * geometry.rotary_inertia(zeta) * wp;  // T_M' = 1
    gravity_m += wk * sign * geometry.axial_force(zeta) * wp;                            // G[T_M, w], N term
  }
  for (const auto& p : m.tower.point_masses) {
    if (!(p.z > z)) continue;  // the part above z holds the point masses at z_p > z
    basis.evaluate_all(p.z, v, d1, d2);
    const cd w = v.cast<cd>().dot(b), wp = d1.cast<cd>().dot(b);
    inertia_v += p.mass * w;
    inertia_m += p.mass * (p.z - z) * w + p.inertia * wp;
  }
  const auto& tb = m.top_body;
  basis.evaluate_all(L, v, d1, d2);
  const cd wL = v.cast<cd>().dot(b), wpL = d1.cast<cd>().dot(b);
  // (56b) top-body terms with T(L) = 1, T'(L) = 0 (T_V) and T(L) = L - z, T'(L) = 1 (T_M)
  inertia_v += tb.mass * (wL + tb.centre_of_gravity * wpL);
  inertia_m +=
      tb.mass * (L - z) * wL + tb.mass * tb.centre_of_gravity * (wL + (L - z) * wpL) + tb.inertia * wpL;
  gravity_m -= tb.centre_of_gravity * tb.mass * g * wpL;  // -z_Cp M_p g T'(L) w'(L)   (56a)
  SectionLoad out;
  out.shear = w2 * inertia_v + tip_force;
  out.moment = w2 * inertia_m - gravity_m + tip_force * (L - z);
  return out;
}
}  // namespace

cd bending_moment(const TowerGeometry& geometry, const BeamBasis& basis, const Eigen::VectorXcd& weights,
                  double z) {
  Eigen::VectorXd v, d1, d2;
  basis.evaluate_all(z, v, d1, d2);
  return geometry.youngs_modulus(z) * geometry.second_moment(z) * d2.cast<cd>().dot(weights);
}

}  // namespace monotower
