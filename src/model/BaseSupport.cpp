#include "model/BaseSupport.hpp"

#include <toml++/toml.h>

#include <cmath>

#include "core/Errors.hpp"
#include "core/ValueText.hpp"

namespace monotower {
namespace {

const char* const kCompanions[] = {"soil.base_damping", "soil.base_added_mass",
                                   "soil.base_mass",    "soil.base_centre_of_mass",
                                   "soil.base_inertia", "soil.vertical_stiffness"};

// [[a11, a15], [a15, a55]]: symmetric, finite; positive definite (stiffness) or semi-definite.
BaseMatrix base_matrix(const TomlReader& r, const std::string& key, bool definite, const char* units) {
  const toml::array* a = r.array(key);
  const std::string need = std::string("must be [[a11, a15], [a15, a55]] (") + units + "), symmetric, " +
                           (definite ? "positive definite" : "positive semi-definite");
  double v[2][2];
  if (a->size() != 2) throw InputError(r.label(), key, r.show_key(key), need);
  for (std::size_t i = 0; i < 2; ++i) {
    const toml::array* row = (*a)[i].as_array();
    if (!row || row->size() != 2) throw InputError(r.label(), key, r.show_key(key), need);
    for (std::size_t j = 0; j < 2; ++j) {
      const auto x = (*row)[j].value<double>();
      if (!x || !std::isfinite(*x)) throw InputError(r.label(), key, r.show_key(key), need);
      v[i][j] = *x;
    }
  }
  const double scale = std::abs(v[0][1]) + std::abs(v[1][0]);
  if (std::abs(v[0][1] - v[1][0]) > 1e-12 * scale) throw InputError(r.label(), key, r.show_key(key), need);
  const double det = v[0][0] * v[1][1] - v[0][1] * v[0][1];
  const bool ok =
      definite ? (v[0][0] > 0 && v[1][1] > 0 && det > 0) : (v[0][0] >= 0 && v[1][1] >= 0 && det >= 0);
  if (!ok)
    throw InputError(r.label(), key, r.show_key(key), need + " (a11 a55 - a15^2 = " + number_text(det) + ")");
  return {v[0][0], v[0][1], v[1][1]};
}

}  // namespace

bool has_base_support_keys(const TomlReader& r) {
  for (const char* k : kCompanions)
    if (r.has(k)) return true;
  return false;
}

void read_base_support(const TomlReader& r, Soil& soil) {
  const std::string label = r.label();
  if (!r.has("soil.base_stiffness")) {
    for (const char* k : kCompanions)
      if (r.has(k))
        throw InputError(label, k, r.show_key(k), "needs soil.base_stiffness = [[K11, K15], [K15, K55]]");
    return;
  }
  for (const char* k : {"soil.shear_modulus", "soil.poisson_ratio", "soil.foundation_radius", "soil.density"})
    if (r.has(k))
      throw InputError(label, k, r.show_key(k),
                       "give either the half-space soil (shear_modulus, poisson_ratio, foundation_radius) or "
                       "soil.base_stiffness, not both");
  BaseSupport& b = soil.base;
  b.present = true;
  b.stiffness = base_matrix(r, "soil.base_stiffness", true, "N/m, N/rad; N/rad, N m/rad");
  if (r.has("soil.base_damping"))
    b.damping = base_matrix(r, "soil.base_damping", false, "N s/m, N s/rad; N s/rad, N m s/rad");
  if (r.has("soil.base_added_mass"))
    b.added_mass = base_matrix(r, "soil.base_added_mass", false, "kg, kg m; kg m, kg m^2");
  b.mass = r.number_or("soil.base_mass", 0.0, Rule::NonNegative);
  b.centre_of_mass = r.number_or("soil.base_centre_of_mass", 0.0, Rule::Finite);
  b.inertia = r.number_or("soil.base_inertia", 0.0, Rule::NonNegative);
  b.vertical_stiffness = r.number_or("soil.vertical_stiffness", 0.0, Rule::NonNegative);
}

}  // namespace monotower
