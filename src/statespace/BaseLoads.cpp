// Base shear and overturning moment of a time-domain run; see BaseLoads.hpp.
#include "statespace/BaseLoads.hpp"

namespace monotower {

BaseLoadRows base_load_rows(const TimeDomainModel& td, const SoilSprings& soil) {
  BaseLoadRows r;
  if (soil.rigid || td.base_displacement.size() == 0) return r;
  r.available = true;
  // eq. (3): k2 W(0), k4 W'(0), dashpots c_x, c_r; a base matrix adds K15 and its constant damping C.
  const BaseMatrix& c = soil.damping;
  r.shear_q = soil.horizontal * td.base_displacement + soil.coupling * td.base_rotation;
  r.moment_q = soil.coupling * td.base_displacement + soil.rocking * td.base_rotation;
  r.shear_v = (td.dashpots[0] + c.a11) * td.base_displacement + c.a15 * td.base_rotation;
  r.moment_v = c.a15 * td.base_displacement + (td.dashpots[1] + c.a55) * td.base_rotation;
  r.note =
      "soil reactions k2 W(0) + c_x W'(0)_t and k4 W'(0) + c_r W'(0)_t (constant dashpots of "
      "[damping] soil_dashpots, if any)";
  if (soil.matrix) r.note += "; with the base matrix K15 couples them and soil.base_damping adds its C";
  if (td.foundation && td.foundation->P.rows() > 0)
    r.note += "; the internal-mass memory force of soil_model = \"veletsos-verbic\" is not included";
  return r;
}

BaseLoadRecorder::BaseLoadRecorder(const BaseLoadRows& rows, std::size_t expected) : rows_(rows) {
  if (!rows.available) return;
  out_.shear.reserve(expected);
  out_.moment.reserve(expected);
}

void BaseLoadRecorder::add(const Sample& s) {
  if (!rows_.available) return;
  out_.shear.push_back(rows_.shear_q.dot(s.q) + rows_.shear_v.dot(s.qd));
  out_.moment.push_back(rows_.moment_q.dot(s.q) + rows_.moment_v.dot(s.qd));
}

void base_load_transfer(const BaseLoadRows& rows, const Eigen::VectorXd& omega, const Eigen::MatrixXcd& q,
                        Eigen::VectorXcd& shear, Eigen::VectorXcd& moment) {
  using cd = std::complex<double>;
  shear = Eigen::VectorXcd::Zero(omega.size());
  moment = Eigen::VectorXcd::Zero(omega.size());
  if (!rows.available) return;
  for (Eigen::Index j = 0; j < omega.size(); ++j) {
    const cd iw(0.0, omega(j));  // d/dt -> -i omega
    shear(j) = (rows.shear_q.cast<cd>() - iw * rows.shear_v.cast<cd>()) * q.col(j);
    moment(j) = (rows.moment_q.cast<cd>() - iw * rows.moment_v.cast<cd>()) * q.col(j);
  }
}

}  // namespace monotower
