// The hydrodynamic rows of the section test fields (SectionHydro.hpp).
#include "hydro/SectionHydro.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/Errors.hpp"
#include "hydro/InternalTrefftz.hpp"
#include "hydro/TrefftzExcitation.hpp"

namespace monotower {
namespace {
using cd = std::complex<double>;
}  // namespace

ExtraFields section_test_fields(const std::vector<double>& heights) {
  ExtraFields f;
  f.count = 2 * static_cast<int>(heights.size());
  // zeta > z strictly: a face exactly at z (roof, shaft bottom) belongs to the part below.
  f.value = [heights](double zeta, double* out) {
    for (std::size_t h = 0; h < heights.size(); ++h) {
      const bool above = zeta > heights[h];
      out[2 * h] = above ? 1.0 : 0.0;                    // T_V
      out[2 * h + 1] = above ? zeta - heights[h] : 0.0;  // T_M
    }
  };
  f.slope = [heights](double zeta, double* out) {
    for (std::size_t h = 0; h < heights.size(); ++h) {
      out[2 * h] = 0.0;
      out[2 * h + 1] = zeta > heights[h] ? 1.0 : 0.0;
    }
  };
  f.breakpoints = heights;
  std::sort(f.breakpoints.begin(), f.breakpoints.end());
  f.breakpoints.erase(std::unique(f.breakpoints.begin(), f.breakpoints.end()), f.breakpoints.end());
  return f;
}

SectionHydro::SectionHydro(const TowerGeometry& geometry, const BeamBasis& basis,
                           const TrefftzOptions& options, const SloshingModes& modes,
                           HydroLevel internal_level, std::vector<double> heights)
    : heights_(std::move(heights)), fields_(section_test_fields(heights_)), Q_(basis.size()) {
  const Model& m = geometry.model();
  const int H = static_cast<int>(heights_.size()), Qs = modes.count();
  rho_ = m.environment.water_density;
  g_ = m.environment.gravity;
  d_ = m.environment.sea_depth;
  if (m.has_sea()) external_ = std::make_unique<TrefftzExternal>(geometry, basis, options);
  shear_internal_ = moment_internal_ = Eigen::MatrixXd::Zero(H, Q_);
  shear_coupling_ = moment_coupling_ = Eigen::MatrixXd::Zero(H, Qs);
  if (!m.has_liquid()) return;
  const double zf = m.tower.inner_liquid_level;
  const bool liquid_above = std::any_of(heights_.begin(), heights_.end(), [zf](double z) { return z < zf; });
  if (!liquid_above) return;
  const auto& d = m.discretisation;
  // The same level, q1 and quadrature as the basis solve (HydroFactory), the test fields appended.
  InternalLiquid in;
  if (internal_level == HydroLevel::Trefftz)
    in = internal_trefftz(geometry, basis, modes, d.internal_trefftz, d.quadrature_points, nullptr, &fields_);
  else if (internal_level == HydroLevel::Strip)
    in = internal_strip(geometry, basis, modes, &fields_);
  else
    throw InputError("--internal", "internal", name_of(internal_level, kHydroLevelNames),
                     "section loads below the inner liquid level need \"strip\" or \"trefftz\"");
  for (int h = 0; h < H; ++h) {
    shear_internal_.row(h) = in.added_mass.row(Q_ + 2 * h).head(Q_);
    moment_internal_.row(h) = in.added_mass.row(Q_ + 2 * h + 1).head(Q_);
    if (Qs > 0) {
      shear_coupling_.row(h) = in.coupling.col(Q_ + 2 * h).transpose();
      moment_coupling_.row(h) = in.coupling.col(Q_ + 2 * h + 1).transpose();
    }
  }
}

SectionHydroRows SectionHydro::rows(double omega) const {
  const int H = static_cast<int>(heights_.size());
  SectionHydroRows out;
  out.omega = omega;
  out.shear_impedance = out.moment_impedance = Eigen::MatrixXcd::Zero(H, Q_);
  out.shear_excitation = out.moment_excitation = Eigen::VectorXcd::Zero(H);
  if (!external_ || H == 0) return out;
  if (!(omega > 0.0) || !std::isfinite(omega))
    throw NumericalError("SectionHydro: rows need 0 < omega < inf, got " + std::to_string(omega));
  const RadiationResult r = external_->radiation(omega, fields_);
  const Eigen::VectorXcd X = haskind_horizontal(r, rho_, g_, d_);  // basis and fields, one far field
  const cd iw(0.0, 1.0 / omega);
  for (int h = 0; h < H; ++h) {
    const int v = Q_ + 2 * h, mo = v + 1;
    out.shear_impedance.row(h) =
        r.added_mass.row(v).head(Q_).cast<cd>() + iw * r.damping.row(v).head(Q_).cast<cd>();
    out.moment_impedance.row(h) =
        r.added_mass.row(mo).head(Q_).cast<cd>() + iw * r.damping.row(mo).head(Q_).cast<cd>();
    out.shear_excitation(h) = X(v);
    out.moment_excitation(h) = X(mo);
  }
  return out;
}

}  // namespace monotower
