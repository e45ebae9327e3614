// Section loads of a time-domain run: the structural, gravity and point-load rows; see SectionLoadHistory.hpp.
#include "statespace/SectionLoadHistory.hpp"

#include <cmath>
#include <complex>

#include "loads/SectionLoads.hpp"

namespace monotower {

SectionLoadRows section_load_rows(const TimeDomainModel& td, const TowerGeometry& geometry,
                                  const BeamBasis& basis, const std::vector<double>& heights) {
  SectionLoadRows r;
  r.heights = heights;
  const Eigen::Index H = static_cast<Eigen::Index>(heights.size()), Q = td.structural_block.rows();
  const Eigen::Index p = td.system.F.cols();
  const double L = geometry.model().tower.length;
  Eigen::MatrixXd inertia_v(H, Q), inertia_m(H, Q), static_m(H, Q);
  Eigen::VectorXcd e = Eigen::VectorXcd::Zero(Q);
  // wet_section_load_above with zero hydrodynamic rows: the structural and gravity part at any 0 <= z <= L
  // (the hydrodynamic part of a wet section is added by statespace/WetSectionHistory).
  WetSectionRows dry;
  dry.shear_impedance = dry.moment_impedance = Eigen::RowVectorXcd::Zero(Q);
  const Eigen::VectorXcd no_sloshing;
  for (Eigen::Index i = 0; i < H; ++i) {
    const double z = heights[static_cast<std::size_t>(i)];
    for (Eigen::Index k = 0; k < Q; ++k) {
      e.setZero();
      e[k] = 1.0;
      const SectionLoad at0 =
          wet_section_load_above(geometry, basis, e, no_sloshing, 0.0, z, dry);  // -G[T_M]
      const SectionLoad at1 = wet_section_load_above(geometry, basis, e, no_sloshing, 1.0, z, dry);  // + M[T]
      inertia_v(i, k) = at1.shear.real();
      inertia_m(i, k) = (at1.moment - at0.moment).real();
      static_m(i, k) = at0.moment.real();
    }
  }
  // b = S q: w'' = xi . S q''.
  r.shear_qdd = -inertia_v * td.structural_block;
  r.moment_qdd = -inertia_m * td.structural_block;
  r.moment_q = static_m * td.structural_block;
  r.shear_u = Eigen::MatrixXd::Zero(H, p);
  r.moment_u = Eigen::MatrixXd::Zero(H, p);
  for (Eigen::Index k = 0; k < p; ++k) {
    const double zk = k < static_cast<Eigen::Index>(td.load_heights.size())
                          ? td.load_heights[static_cast<std::size_t>(k)]
                          : std::nan("");
    if (!std::isfinite(zk)) continue;
    for (Eigen::Index i = 0; i < H; ++i) {
      const double z = heights[static_cast<std::size_t>(i)];
      if (!(zk > z && zk <= L)) continue;  // a load exactly at z acts on the part below (SectionLoads.hpp)
      r.shear_u(i, k) = 1.0;
      r.moment_u(i, k) = zk - z;
    }
  }
  return r;
}

SectionLoadRecord record_section_loads(const SectionLoadRows& rows, const LinearSystem& system,
                                       const IntegrationResult& result) {
  SectionLoadRecord out;
  const Eigen::Index S = static_cast<Eigen::Index>(result.samples.size());
  const Eigen::Index H = static_cast<Eigen::Index>(rows.heights.size());
  out.shear.resize(S, H);
  out.moment.resize(S, H);
  if (H == 0) return out;
  // Only the point loads above some section are evaluated (not the wave channels).
  std::vector<std::size_t> above;
  for (Eigen::Index k = 0; k < rows.shear_u.cols(); ++k)
    if ((rows.shear_u.col(k).array() != 0).any()) above.push_back(static_cast<std::size_t>(k));
  Eigen::VectorXd u = Eigen::VectorXd::Zero(rows.shear_u.cols());
  for (Eigen::Index j = 0; j < S; ++j) {
    const Sample& s = result.samples[static_cast<std::size_t>(j)];
    for (std::size_t k : above) u[static_cast<Eigen::Index>(k)] = system.u[k](s.t);
    out.shear.row(j) = (rows.shear_qdd * s.qdd + rows.shear_u * u).transpose();
    out.moment.row(j) = (rows.moment_qdd * s.qdd + rows.moment_q * s.q + rows.moment_u * u).transpose();
  }
  return out;
}

}  // namespace monotower
