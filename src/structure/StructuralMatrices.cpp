#include "structure/StructuralMatrices.hpp"

#include "basis/BeamBasis.hpp"
#include "core/Quadrature.hpp"
#include "geometry/TowerGeometry.hpp"
#include "model/Model.hpp"

namespace monotower {

StructuralMatrices assemble_structure(const TowerGeometry& geometry, const BeamBasis& basis) {
  const auto& m = geometry.model();
  const int q = basis.size();
  StructuralMatrices out;
  out.soil = soil_springs(m.soil);
  Eigen::MatrixXd bend = Eigen::MatrixXd::Zero(q, q), geo = Eigen::MatrixXd::Zero(q, q);
  Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(q, q);
  const auto& d = m.discretisation;
  auto rule = composite_gauss(0.0, m.tower.length, geometry.breakpoints(), d.quadrature_points,
                              d.quadrature_max_piece);
  const double sign = m.physics.axial_sign == AxialSign::Paper ? 1.0 : -1.0;  // errata 1
  Eigen::VectorXd v, d1, d2;
  for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
    const double z = rule.nodes[k], w = rule.weights[k];
    basis.evaluate_all(z, v, d1, d2);
    bend.noalias() += (w * geometry.bending_stiffness(z)) * d2 * d2.transpose();
    geo.noalias() += (w * sign * geometry.axial_force(z)) * d1 * d1.transpose();  // eq. (56a), N term
    mass.noalias() += (w * geometry.mass_per_length(z)) * v * v.transpose();      // (56b)
    // Rayleigh beam: the kinetic energy of the sections' rotation, 1/2 int rho I W_t'^2 dz.
    if (m.physics.rotary_inertia) mass.noalias() += (w * geometry.rotary_inertia(z)) * d1 * d1.transpose();
  }
  // Point masses on the axis: M W(z_p)^2 / 2 + J W'(z_p)^2 / 2 of kinetic energy; their weight is in N(z).
  for (const auto& p : m.tower.point_masses) {
    basis.evaluate_all(p.z, v, d1, d2);
    mass.noalias() += p.mass * v * v.transpose();
    mass.noalias() += p.inertia * d1 * d1.transpose();
  }
  const auto& tb = m.top_body;
  const double g = m.environment.gravity, L = m.tower.length;
  basis.evaluate_all(L, v, d1, d2);
  geo.noalias() -= (tb.centre_of_gravity * tb.mass * g) * d1 * d1.transpose();  // -z_Cp M_p g xi'(L) zeta'(L)
  mass.noalias() += tb.mass * v * v.transpose();
  mass.noalias() += tb.mass * tb.centre_of_gravity * (d1 * v.transpose() + v * d1.transpose());
  mass.noalias() += tb.inertia * d1 * d1.transpose();
  Eigen::MatrixXd soil = Eigen::MatrixXd::Zero(q, q);
  if (!out.soil.rigid) {
    basis.evaluate_all(0.0, v, d1, d2);
    // k2 W(0)^2 / 2 + K15 W(0) W'(0) + k4 W'(0)^2 / 2 of strain energy (eq. (3), or [soil] base_stiffness)
    const auto base_form = [&](const BaseMatrix& a, Eigen::MatrixXd& into) {
      into.noalias() += a.a11 * v * v.transpose() + a.a55 * d1 * d1.transpose();
      into.noalias() += a.a15 * (v * d1.transpose() + d1 * v.transpose());
    };
    base_form({out.soil.horizontal, out.soil.coupling, out.soil.rocking}, soil);
    // The support's mass (its centre at z_c moves by W(0) + z_c W'(0)), its inertia and its constant added
    // mass; its weight tilts with the base like the top body's, -z_c M_s g W'(0)^2 of potential energy.
    const BaseSupport& b = m.soil.base;
    if (b.present) {
      const double zc = b.centre_of_mass;
      base_form({b.mass, b.mass * zc, b.inertia + b.mass * zc * zc}, mass);
      base_form(b.added_mass, mass);
      geo.noalias() -= (zc * b.mass * g) * d1 * d1.transpose();
    }
  }
  out.stiffness = bend + geo + soil;
  out.geometric = geo;
  out.mass = mass;
  return out;
}

}  // namespace monotower
