#include "statespace/ModalExcitation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/Constants.hpp"
#include "core/Errors.hpp"
#include "scenario/ScenarioLimits.hpp"
#include "statespace/FoundationDamping.hpp"

namespace monotower {

void assemble_loads(const Scenario& sc, const std::function<Eigen::RowVectorXd(double)>& column,
                    TimeDomainModel& td) {
  const Eigen::Index n = td.system.M.rows();
  // A horizontal force at z does work F W(z) = F xi(z) . b; a vertical one drives heave.
  for (const auto& l : sc.loads) {
    Eigen::VectorXd col = Eigen::VectorXd::Zero(n);
    if (l.direction == LoadDirection::Horizontal) {
      col = column(l.z).transpose();
    } else {
      if (!td.heave)
        throw InputError(
            sc.source_file, "load.direction", "\"vertical\"",
            "this soil has no heave freedom (rigid, or soil.base_stiffness without vertical_stiffness)");
      col[td.modes] = 1.0;
    }
    const Eigen::Index p = td.system.F.cols();
    td.system.F.conservativeResize(n, p + 1);
    td.system.F.col(p) = col;
    td.load_heights.push_back(
        l.direction == LoadDirection::Horizontal ? l.z : std::numeric_limits<double>::quiet_NaN());
    // Exact pieces, so that the exact propagator integrates the pulse without error (LoadSignal.hpp).
    td.system.u.push_back(l.kind == PulseShape::Rectangular
                              ? LoadSignal::rectangular(l.start, l.duration, l.peak)
                              : LoadSignal::half_sine(l.start, l.duration, l.peak));
  }
  if (td.system.F.size() == 0) td.system.F = Eigen::MatrixXd::Zero(n, 0);
  // A pulse must not be stepped over (from rest the solver's step grows without bound).
  td.max_step = effective_max_step(sc);
}

void assemble_initial_state(const Scenario& sc, const Eigen::MatrixXd& frozen_M, int sloshing_offset,
                            TimeDomainModel& td) {
  const Eigen::Index n = td.system.M.rows();
  const int keep = td.modes;
  const int qs = static_cast<int>(frozen_M.rows()) - sloshing_offset;
  td.q0 = Eigen::VectorXd::Zero(n);
  td.v0 = Eigen::VectorXd::Zero(n);
  const auto& init = sc.initial;
  const Eigen::MatrixXd Kr = td.system.K.topLeftCorner(keep, keep);
  if (init.kind == InitialKind::TipForce || init.kind == InitialKind::TipDisplacement) {
    // Static deflection under a horizontal tip force (Galerkin on the retained modes).
    const Eigen::VectorXd f = td.tip_displacement.head(keep).transpose();
    Eigen::VectorXd eta = Kr.ldlt().solve(f);
    if (init.kind == InitialKind::TipForce) {
      eta *= init.value;
    } else {
      const double tip = td.tip_displacement.head(keep).dot(eta);
      eta *= init.value / tip;
    }
    td.q0.head(keep) = eta;
  } else if (init.kind == InitialKind::Mode) {
    if (init.mode > keep)
      throw InputError(sc.source_file, "initial.mode", std::to_string(init.mode),
                       "must be at most the number of retained modes (" + std::to_string(keep) + ")");
    const double tip = td.tip_displacement[init.mode - 1];
    if (std::abs(tip) < 1e-300)
      throw InputError(sc.source_file, "initial.mode", std::to_string(init.mode),
                       "this mode does not move the tip");
    td.q0[init.mode - 1] = init.value / tip;
  } else if (init.kind == InitialKind::Sloshing) {
    if (qs == 0)
      throw InputError(sc.source_file, "initial.kind", "\"sloshing\"", "the model has no contained liquid");
    Eigen::VectorXd full = Eigen::VectorXd::Zero(frozen_M.rows());
    full[sloshing_offset + init.mode - 1] = init.value;
    // Project on the retained modes (M-orthogonal): eta = (Phi^T M Phi)^-1 Phi^T M_frozen q.
    const Eigen::MatrixXd Mr = td.Phi.transpose() * frozen_M * td.Phi;
    td.q0.head(keep) = Mr.ldlt().solve(td.Phi.transpose() * frozen_M * full);
  } else if (init.kind == InitialKind::Heave) {
    if (!td.heave)
      throw InputError(
          sc.source_file, "initial.kind", "\"heave\"",
          "this soil has no heave freedom (rigid, or soil.base_stiffness without vertical_stiffness)");
    td.q0[keep] = init.value;
  }
}

void assemble_soil_dashpots(const Scenario& sc, TimeDomainModel& td) {
  if (!sc.damping.soil_dashpots) return;
  // Radiation damping of the foundation (README, "Soil dashpots and foundation impedances"): dashpots on
  // the rows w0 of W(0), r0 of dW/dz(0) and heave, C += c_x w0^T w0 + c_r r0^T r0 (+ c_z on heave), and
  // for soil_model = "veletsos-verbic" the internal masses of the analog as states of the radiation form.
  const Eigen::Index n = td.system.M.rows();
  const int keep = td.modes;
  const Eigen::MatrixXd K = td.system.K, M = td.system.M;
  td.foundation_rows = {td.base_displacement, td.base_rotation,
                        td.heave ? td.heave_displacement : Eigen::RowVectorXd()};
  const double omega_h = td.heave ? std::sqrt(K(keep, keep) / M(keep, keep)) : td.frozen_omega;
  td.foundation = std::make_shared<FoundationDamping>(
      foundation_damping(sc.model.soil, sc.damping.soil_model, td.foundation_rows, td.frozen_omega, omega_h));
  td.dashpots = td.foundation->dashpots;
  if (td.system.C.size() == 0) td.system.C = Eigen::MatrixXd::Zero(n, n);
  td.system.C += td.foundation->C;
  td.system.M += td.foundation->M;
  attach_foundation_memory(td.system.radiation, *td.foundation);
  td.soil_damping_ratios = modal_damping_ratios(sc.model.soil, td.foundation_rows, K, M, keep);
}

}  // namespace monotower
