// discretisation.basis = "auto": which basis converges on the model at hand (Model.hpp, resolved_basis).
#include <cmath>
#include <string>

#include "core/ValueText.hpp"
#include "model/Model.hpp"

namespace monotower {
namespace {

bool at_set_boundary(const Model& m, double z) {
  const double tol = 1e-9 * m.tower.length;
  return std::abs(z - m.tower.shaft_bottom) <= tol || std::abs(z - m.tower.caisson_height) <= tol ||
         z <= tol || z >= m.tower.length - tol;
}

// Why the global sets (59)-(61) would converge only algebraically on this model ("" when they do not).
std::string elements_reason(const Model& m) {
  const auto& t = m.tower;
  if (t.sections.present) return "a section table ([tower.sections]) is linear or stepwise between stations";
  if (!t.point_masses.empty())
    return "[[tower.point_mass]] at z = " + number_text(t.point_masses.front().z) + " m makes a shear jump";
  for (std::size_t i = 1; i < t.profile.size(); ++i) {
    const auto &a = t.profile[i - 1], &b = t.profile[i];
    if (a.z == b.z && (a.outer_radius != b.outer_radius || a.inner_radius != b.inner_radius) &&
        !at_set_boundary(m, a.z))
      return "the profile steps at z = " + number_text(a.z) + " m";
  }
  for (std::size_t i = 1; i < t.segments.size(); ++i) {
    const auto &a = t.segments[i - 1], &b = t.segments[i];
    if ((a.density != b.density || a.youngs_modulus != b.youngs_modulus) && !at_set_boundary(m, b.z_from))
      return "tower.segment[" + std::to_string(i) +
             "] changes density or modulus at z = " + number_text(b.z_from) + " m";
  }
  return "";
}

}  // namespace

BasisKind resolved_basis(const Model& model) {
  const BasisKind asked = model.discretisation.basis;
  if (asked != BasisKind::Auto) return asked;
  return elements_reason(model).empty() ? BasisKind::Paper : BasisKind::Elements;
}

std::string basis_choice_note(const Model& model) {
  if (model.discretisation.basis != BasisKind::Auto) return "";
  const std::string why = elements_reason(model);
  if (why.empty())
    return "discretisation.basis = \"auto\": the paper's sets (59)-(61) (every property jump at h1 or l2)";
  return "discretisation.basis = \"auto\": elements, because " + why;
}

}  // namespace monotower
