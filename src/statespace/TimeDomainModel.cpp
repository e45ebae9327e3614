// build_time_domain: the stages of the modal ODE in order (README, "Time domain"), each in its own file:
// the retained frozen modes (FrozenModes), the integrated mass and stiffness, the radiation memory
// (RadiationAssembly), the output rows, the soil dashpots, the loads and the initial state
// (ModalExcitation), and the eigenperiods of what is integrated.
#include "statespace/TimeDomainModel.hpp"

#include <cmath>
#include <limits>

#include "core/Constants.hpp"
#include "core/Errors.hpp"
#include "core/SymmetricPart.hpp"
#include "eigen/HeaveEigen.hpp"
#include "eigen/SymmetricDefinite.hpp"
#include "statespace/FrozenModes.hpp"
#include "statespace/ModalExcitation.hpp"
#include "statespace/RadiationAssembly.hpp"

namespace monotower {
namespace {

/// Heave (32) is decoupled from the horizontal system: integrated only when excited.
bool heave_excited(const Scenario& sc, const Model& model) {
  const bool heave_start = sc.initial.kind == InitialKind::Heave;
  bool excited = heave_start;
  for (const auto& l : sc.loads) excited = excited || l.direction == LoadDirection::Vertical;
  if (excited && !model.soil.heaves())
    throw InputError(
        sc.source_file, heave_start ? "initial.kind" : "load.direction",
        heave_start ? "\"heave\"" : "\"vertical\"",
        "this soil lets the tower not heave (rigid, or soil.base_stiffness without vertical_stiffness)");
  return excited;
}

/// Mass and stiffness actually integrated: M at A(omega_0) (frozen), without sea water (none) or at
/// A(infinity) (with the radiation memory); heave last with A33 at T_c0 (frozen) or A33(infinity).
void integrated_matrices(const EigenAnalysis& an, const Scenario& sc, const RetainedModes& rm,
                         TimeDomainModel& td) {
  const RadiationKind radiation = sc.simulation.radiation;
  const int keep = td.modes, n = keep + (td.heave ? 1 : 0);
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n), K = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd Mh;
  if (radiation == RadiationKind::Frozen)
    Mh = rm.frozen.M;
  else if (radiation == RadiationKind::None)
    Mh = full_matrices(an, Eigen::MatrixXd(), false).M;
  else
    Mh = full_matrices(an, an.external().added_mass_infinity(), true).M;
  M.topLeftCorner(keep, keep) = symmetric_part(td.Phi.transpose() * Mh * td.Phi);
  K.topLeftCorner(keep, keep) = symmetric_part(td.Phi.transpose() * rm.frozen.K * td.Phi);
  if (td.heave) {
    double a33 = 0;
    if (radiation == RadiationKind::Frozen) {
      const HeavePeriod hp = heave_eigen(an);
      a33 = std::isfinite(hp.added_mass) ? hp.added_mass : 0.0;  // A33 at T_c0
    } else if (radiation != RadiationKind::None) {
      a33 = heave_coefficients(an, std::numeric_limits<double>::infinity()).added_mass;
    }
    M(keep, keep) = an.geometry().heave_mass() + a33;
    K(keep, keep) = an.heave_stiffness();
  }
  td.system.M = M;
  td.system.K = K;
  // Modal structural damping 2 zeta omega_i m_i on the frozen modes and on heave (off by default; heave's
  // radiation damping at its 0.47-s period is ~1e-8 critical for Draugen, so without it noise accumulates).
  if (sc.damping.structural_ratio > 0) {
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i) C(i, i) = 2 * sc.damping.structural_ratio * std::sqrt(K(i, i) * M(i, i));
    td.system.C = C;
  }
}

/// Radiation kernel K_r(t) = (2/pi) int B(omega) cos(omega t) d omega projected on the retained modes
/// (horizontal block) and heave, each block with its own frequency grid and checks.
void radiation_memory(const EigenAnalysis& an, const Scenario& sc, TimeDomainModel& td,
                      const FitStore* fits) {
  const RadiationKind radiation = sc.simulation.radiation;
  const bool with_kernel =
      (radiation == RadiationKind::Convolution || radiation == RadiationKind::StateSpace) &&
      an.model().has_sea() && an.external().level() != HydroLevel::Strip;
  if (!with_kernel) return;
  const int q = an.basis().size(), keep = td.modes, n = keep + (td.heave ? 1 : 0);
  // The kernel is built on the mass-normalised modes (balanced entries for the checks and the fit);
  // P maps the metre-scaled velocities onto them: v_r = P eta', P = diag(1 / s_i) (1 for heave).
  const Eigen::MatrixXd Phin = td.Phi.topRows(q) * td.mode_scale.asDiagonal();
  std::vector<BlockKernel> blocks;
  blocks.push_back(block_kernel(
      "horizontal",
      // The kernel reads B on many frequencies: the database's interpolation panels (kernel_at).
      [&](double w) -> Eigen::MatrixXd { return Phin.transpose() * an.kernel_at(w).B * Phin; }, sc));
  td.kernel_omega = blocks.back().omega;
  if (td.heave)
    blocks.push_back(block_kernel(
        "heave",
        [&](double w) -> Eigen::MatrixXd {
          return Eigen::MatrixXd::Constant(1, 1, heave_coefficients(an, w).damping);
        },
        sc));
  td.system.radiation.P = Eigen::MatrixXd::Identity(n, n);
  td.system.radiation.P.topLeftCorner(keep, keep) = td.mode_scale.cwiseInverse().asDiagonal();
  assemble_radiation(std::move(blocks), radiation, n, td, fits);
}

/// The output rows over the DOFs: y = row . q.
void output_rows(const EigenAnalysis& an, TimeDomainModel& td) {
  const int q = an.basis().size(), qs = an.sloshing().count(), keep = td.modes;
  const Eigen::Index n = td.system.M.rows();
  const Eigen::MatrixXd Phib = td.Phi.topRows(q);
  Eigen::VectorXd v, d1, d2;
  auto row_at = [&](double z, bool slope) {
    an.basis().evaluate_all(z, v, d1, d2);
    Eigen::RowVectorXd r = Eigen::RowVectorXd::Zero(n);
    r.head(keep) = (slope ? d1 : v).transpose() * Phib;
    return r;
  };
  const double L = an.model().tower.length;
  td.tip_displacement = row_at(L, false);
  td.tip_rotation = row_at(L, true);
  td.base_displacement = row_at(0.0, false);
  td.base_rotation = row_at(0.0, true);
  td.wall_elevation = Eigen::RowVectorXd::Zero(n);
  td.structural_block = Eigen::MatrixXd::Zero(q, n);
  td.structural_block.leftCols(keep) = Phib;
  td.sloshing_block = Eigen::MatrixXd::Zero(qs, n);
  if (qs > 0) {
    td.sloshing_block.leftCols(keep) = td.Phi.bottomRows(qs);
    td.wall_elevation.head(keep) = td.Phi.bottomRows(qs).colwise().sum();
  }
  td.heave_displacement = Eigen::RowVectorXd::Zero(n);
  if (td.heave) td.heave_displacement[keep] = 1.0;
}

}  // namespace

TimeDomainModel build_time_domain(const EigenAnalysis& an, const Scenario& sc, const FitStore* fits) {
  const auto& sim = sc.simulation;
  const auto& model = an.model();
  TimeDomainModel td;
  td.radiation = sim.radiation;
  if (sc.damping.soil_dashpots && model.soil.rigid)
    throw InputError(sc.source_file, "damping.soil_dashpots", "true",
                     "the model's soil is rigid (soil.rigid = true): there is no foundation to damp");
  if (sc.damping.soil_dashpots && model.soil.base.present)
    throw InputError(sc.source_file, "damping.soil_dashpots", "true",
                     "the Veletsos-Verbic dashpots need the half-space soil; a soil.base_stiffness model "
                     "takes its damping from soil.base_damping (always applied)");

  // omega_0: the first coupled eigenfrequency unless given.
  td.frozen_omega = sim.frozen_omega > 0 ? sim.frozen_omega : an.coupled_modes(1).front().omega;
  const RetainedModes rm = retained_modes(an, sc, td.frozen_omega);
  td.modes = static_cast<int>(rm.Phi.cols());
  td.Phi = rm.Phi;
  td.mode_scale = rm.scale;
  td.retained_periods = rm.periods;
  td.dropped_periods = rm.dropped_periods;
  // Waves push in heave too (X_3): integrate it with them on elastic soil.
  td.heave = model.soil.heaves() && (heave_excited(sc, model) || sc.waves.kind != WaveKind::None);

  integrated_matrices(an, sc, rm, td);
  radiation_memory(an, sc, td, fits);
  output_rows(an, td);
  assemble_soil_dashpots(sc, td);
  const BaseMatrix& cb = model.soil.base.damping;  // [soil] base_damping: constant, always applied
  if (model.soil.base.present && (cb.a11 != 0 || cb.a15 != 0 || cb.a55 != 0)) {
    const Eigen::Index n = td.system.M.rows();
    if (td.system.C.size() == 0) td.system.C = Eigen::MatrixXd::Zero(n, n);
    const Eigen::MatrixXd w = td.base_displacement.transpose(), r = td.base_rotation.transpose();
    td.system.C += cb.a11 * w * w.transpose() + cb.a55 * r * r.transpose() +
                   cb.a15 * (w * r.transpose() + r * w.transpose());
  }
  const int q = an.basis().size();
  const Eigen::MatrixXd Phib = td.Phi.topRows(q);
  Eigen::VectorXd v, d1, d2;
  assemble_loads(
      sc,
      [&](double z) {
        an.basis().evaluate_all(z, v, d1, d2);
        Eigen::RowVectorXd r = Eigen::RowVectorXd::Zero(td.system.M.rows());
        r.head(td.modes) = v.transpose() * Phib;
        return r;
      },
      td);
  assemble_initial_state(sc, rm.frozen.M, q, td);

  // Eigen-periods of the matrices actually integrated, and the atol factors: 1 on displacements (m),
  // omega_i on the velocity of mode i.
  const Eigen::Index n = td.system.M.rows();
  EigenPairs integrated = solve_symmetric_definite(td.system.K, td.system.M);
  td.frozen_periods = periods_of(integrated.values);
  td.atol_scale = Eigen::VectorXd::Ones(2 * n);
  for (int i = 0; i < td.modes; ++i)
    td.atol_scale[n + i] = 2 * kPi / td.retained_periods[static_cast<std::size_t>(i)];
  if (td.heave)
    td.atol_scale[n + td.modes] =
        std::sqrt(td.system.K(td.modes, td.modes) / td.system.M(td.modes, td.modes));
  return td;
}

}  // namespace monotower
