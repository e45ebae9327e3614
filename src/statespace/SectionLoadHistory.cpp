// Section loads of a time-domain run: the structural, gravity and point-load rows; see SectionLoadHistory.hpp.
#include "statespace/SectionLoadHistory.hpp"

#include <algorithm>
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

SectionLoadRecorder::SectionLoadRecorder(const SectionLoadRows& rows, const LinearSystem& system,
                                         std::size_t expected)
    : rows_(rows), system_(system) {
  const Eigen::Index H = static_cast<Eigen::Index>(rows.heights.size());
  const Eigen::Index S = H > 0 ? static_cast<Eigen::Index>(expected) : 0;
  out_.shear.resize(S, H);
  out_.moment.resize(S, H);
  for (Eigen::Index k = 0; k < rows.shear_u.cols(); ++k)
    if ((rows.shear_u.col(k).array() != 0).any()) above_.push_back(static_cast<std::size_t>(k));
  u_ = Eigen::VectorXd::Zero(rows.shear_u.cols());
}

void SectionLoadRecorder::add(const Sample& s) {
  const Eigen::Index j = count_++;
  if (rows_.heights.empty()) return;
  if (j >= out_.shear.rows()) {  // more samples than expected: grow by half
    const Eigen::Index n = std::max<Eigen::Index>(j + 1, out_.shear.rows() * 3 / 2);
    out_.shear.conservativeResize(n, Eigen::NoChange);
    out_.moment.conservativeResize(n, Eigen::NoChange);
  }
  for (std::size_t k : above_) u_[static_cast<Eigen::Index>(k)] = system_.u[k](s.t);
  out_.shear.row(j) = (rows_.shear_qdd * s.qdd + rows_.shear_u * u_).transpose();
  out_.moment.row(j) = (rows_.moment_qdd * s.qdd + rows_.moment_q * s.q + rows_.moment_u * u_).transpose();
}

SectionLoadRecord SectionLoadRecorder::finish() {
  const Eigen::Index H = static_cast<Eigen::Index>(rows_.heights.size());
  if (out_.shear.rows() != count_) {
    out_.shear.conservativeResize(count_, H);
    out_.moment.conservativeResize(count_, H);
  }
  return std::move(out_);
}

}  // namespace monotower
