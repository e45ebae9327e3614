#include "statespace/TimeDomainModel.hpp"

#include <cmath>
#include <limits>

#include "eigen/SymmetricDefinite.hpp"
#include "hydro/HeaveHydro.hpp"
#include "model/InputError.hpp"

namespace monotower {
namespace {
constexpr double kPi = 3.14159265358979323846;

// The full (b, beta) matrices at one external added mass, beta scaled by S = diag(1, 1/kappa).
struct FullMatrices {
  Eigen::MatrixXd M, K;
};

FullMatrices full_matrices(const EigenAnalysis& an, const Eigen::MatrixXd& external, bool with_external) {
  const int q = an.basis().size(), qs = an.sloshing().count(), n = q + qs;
  FullMatrices f;
  f.M = Eigen::MatrixXd::Zero(n, n);
  f.K = Eigen::MatrixXd::Zero(n, n);
  f.M.topLeftCorner(q, q) = an.structure().mass + an.internal().added_mass;
  if (with_external && an.model().has_sea()) f.M.topLeftCorner(q, q) += external;
  f.K.topLeftCorner(q, q) = an.structure().stiffness;
  if (qs > 0) {
    // beta_k = e_k / kappa_k: e_k is the wall elevation of mode k (f_k(r0) = 1, zeta = kappa beta).
    Eigen::VectorXd inv(qs);
    for (int k = 0; k < qs; ++k) inv[k] = 1.0 / an.sloshing().kappa(k);
    f.M.bottomRightCorner(qs, qs) =
        (an.sloshing().mass_diagonal().array() * inv.array().square()).matrix().asDiagonal();
    f.K.bottomRightCorner(qs, qs) =
        (an.sloshing().stiffness_diagonal().array() * inv.array().square()).matrix().asDiagonal();
    const Eigen::MatrixXd D = inv.asDiagonal() * an.internal().coupling;
    f.M.bottomLeftCorner(qs, q) = D;
    f.M.topRightCorner(q, qs) = D.transpose();
  }
  return f;
}

std::vector<double> periods_of(const Eigen::VectorXd& lambda) {
  std::vector<double> t;
  for (Eigen::Index i = 0; i < lambda.size(); ++i)
    t.push_back(lambda[i] > 0 ? 2 * kPi / std::sqrt(lambda[i]) : 0.0);
  return t;
}
}  // namespace

TimeDomainModel build_time_domain(const EigenAnalysis& an, const Scenario& sc) {
  const auto& sim = sc.simulation;
  const auto& model = an.model();
  const int q = an.basis().size(), qs = an.sloshing().count(), nfull = q + qs;
  TimeDomainModel td;
  td.radiation = sim.radiation;
  if (sc.damping.soil_dashpots)
    throw InputError(sc.source_file, "damping.soil_dashpots", "true",
                     "soil dashpots are not implemented yet: use damping.structural_ratio or false");

  // omega_0: the first coupled eigenfrequency unless given.
  td.frozen_omega = sim.frozen_omega > 0 ? sim.frozen_omega : an.coupled_modes(1).front().omega;
  const FullMatrices frozen = full_matrices(an, an.external().added_mass(td.frozen_omega), true);
  EigenPairs modes = solve_symmetric_definite(frozen.K, frozen.M);
  const auto all_periods = periods_of(modes.values);
  int keep = 0;
  if (sim.mode_count > 0)
    keep = std::min(sim.mode_count, nfull);
  else
    while (keep < nfull && all_periods[static_cast<std::size_t>(keep)] > sim.mode_cutoff_period) ++keep;
  if (keep == 0)
    throw InputError(sc.source_file, "simulation.mode_cutoff_period", std::to_string(sim.mode_cutoff_period),
                     "keeps no mode: the longest period is " + std::to_string(all_periods.front()) + " s");
  td.modes = keep;
  td.Phi = modes.vectors.leftCols(keep);
  td.retained_periods.assign(all_periods.begin(), all_periods.begin() + keep);
  for (int i = keep; i < std::min(nfull, keep + 3); ++i)
    td.dropped_periods.push_back(all_periods[static_cast<std::size_t>(i)]);

  td.heave = !model.soil.rigid;
  const int n = keep + (td.heave ? 1 : 0);
  const Eigen::MatrixXd Phib = td.Phi.topRows(q);

  // Mass and stiffness actually integrated.
  Eigen::MatrixXd M(n, n), K(n, n);
  M.setZero();
  K.setZero();
  Eigen::MatrixXd Mh;
  if (sim.radiation == "frozen") {
    Mh = frozen.M;
  } else if (sim.radiation == "none") {
    Mh = full_matrices(an, Eigen::MatrixXd(), false).M;
  } else {
    Mh = full_matrices(an, an.external().added_mass_infinity(), true).M;
  }
  M.topLeftCorner(keep, keep) = td.Phi.transpose() * Mh * td.Phi;
  K.topLeftCorner(keep, keep) = td.Phi.transpose() * frozen.K * td.Phi;
  M = 0.5 * (M + M.transpose());
  K = 0.5 * (K + K.transpose());
  const double heave_mass = model.top_body.mass + an.geometry().beam_mass() + an.geometry().liquid_mass();
  if (td.heave) {
    double a33 = 0;
    if (sim.radiation == "frozen") {
      const HeavePeriod hp = heave_eigen(an);
      a33 = std::isfinite(hp.added_mass) ? hp.added_mass : 0.0;  // A33 at T_c0
    } else if (sim.radiation != "none") {
      a33 = heave_coefficients(an, std::numeric_limits<double>::infinity()).added_mass;
    }
    M(keep, keep) = heave_mass + a33;
    K(keep, keep) = an.heave_stiffness();
  }
  td.system.M = M;
  td.system.K = K;

  // Modal structural damping 2 zeta omega_i m_i on the frozen modes (off by default).
  if (sc.damping.structural_ratio > 0) {
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < keep; ++i) C(i, i) = 2 * sc.damping.structural_ratio * std::sqrt(K(i, i) * M(i, i));
    td.system.C = C;
  }

  // Radiation kernel K_r(t) = (2/pi) int B(omega) cos(omega t) d omega, projected on the retained modes.
  if ((sim.radiation == "convolution" || sim.radiation == "state-space") && model.has_sea() &&
      an.external().level() != "strip") {
    const double wmax = sim.kernel_omega_max > 0 ? sim.kernel_omega_max : 12.0;
    const int nw = sim.kernel_frequencies;
    std::vector<Eigen::MatrixXd> B;
    for (int i = 0; i <= nw; ++i) {
      const double w = wmax * i / nw;
      td.kernel_omega.push_back(w);
      Eigen::MatrixXd Br = Eigen::MatrixXd::Zero(n, n);
      if (i > 0) Br.topLeftCorner(keep, keep) = Phib.transpose() * an.external().damping(w) * Phib;
      if (td.heave && i > 0) Br(keep, keep) = heave_coefficients(an, w).damping;
      B.push_back(0.5 * (Br + Br.transpose()));
    }
    KernelOptions ko;
    ko.t_trunc = sim.kernel_duration > 0 ? sim.kernel_duration : 60.0;
    ko.dt = std::min(0.05, kPi / wmax / 4);
    ko.allow_truncation = sim.allow_kernel_truncation;
    td.kernel = std::make_shared<RetardationKernel>(RetardationKernel::from_damping(td.kernel_omega, B, ko));
    td.system.radiation.P = Eigen::MatrixXd::Identity(n, n);
    if (sim.radiation == "convolution") {
      td.system.radiation.model = RadiationModel::Convolution;
      td.system.radiation.kernel = td.kernel;
    } else {
      td.fit = std::make_shared<RadiationStateSpace>(fit_state_space(*td.kernel));
      td.system.radiation.model = RadiationModel::StateSpace;
      td.system.radiation.state_space = td.fit;
    }
  }

  // Output rows.
  Eigen::VectorXd v, d1, d2;
  auto row_at = [&](double z, bool slope) {
    an.basis().evaluate_all(z, v, d1, d2);
    Eigen::RowVectorXd r = Eigen::RowVectorXd::Zero(n);
    r.head(keep) = (slope ? d1 : v).transpose() * Phib;
    return r;
  };
  const double L = model.tower.length;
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

  // Loads: a horizontal force at z does work F W(z) = F xi(z) . b; a vertical one drives heave.
  for (const auto& l : sc.loads) {
    Eigen::VectorXd col = Eigen::VectorXd::Zero(n);
    if (l.direction == "horizontal") {
      col = row_at(l.z, false).transpose();
    } else {
      if (!td.heave)
        throw InputError(sc.source_file, "load.direction", "\"vertical\"", "a rigid soil has no heave");
      col[keep] = 1.0;
    }
    const Eigen::Index p = td.system.F.cols();
    td.system.F.conservativeResize(n, p + 1);
    td.system.F.col(p) = col;
    const Load ld = l;
    td.system.u.push_back([ld](double t) {
      const double s = t - ld.start;
      if (s < 0 || s > ld.duration) return 0.0;
      return ld.kind == "rectangular" ? ld.peak : ld.peak * std::sin(kPi * s / ld.duration);
    });
  }
  if (td.system.F.size() == 0) td.system.F = Eigen::MatrixXd::Zero(n, 0);

  // Initial state.
  td.q0 = Eigen::VectorXd::Zero(n);
  td.v0 = Eigen::VectorXd::Zero(n);
  const auto& init = sc.initial;
  const Eigen::MatrixXd Kr = K.topLeftCorner(keep, keep);
  if (init.kind == "tip_force" || init.kind == "tip_displacement") {
    // Static deflection under a horizontal tip force (Galerkin on the retained modes).
    const Eigen::VectorXd f = td.tip_displacement.head(keep).transpose();
    Eigen::VectorXd eta = Kr.ldlt().solve(f);
    if (init.kind == "tip_force") {
      eta *= init.value;
    } else {
      const double tip = td.tip_displacement.head(keep).dot(eta);
      eta *= init.value / tip;
    }
    td.q0.head(keep) = eta;
  } else if (init.kind == "mode") {
    if (init.mode > keep)
      throw InputError(sc.source_file, "initial.mode", std::to_string(init.mode),
                       "must be at most the number of retained modes (" + std::to_string(keep) + ")");
    const double tip = td.tip_displacement[init.mode - 1];
    if (std::abs(tip) < 1e-300)
      throw InputError(sc.source_file, "initial.mode", std::to_string(init.mode),
                       "this mode does not move the tip");
    td.q0[init.mode - 1] = init.value / tip;
  } else if (init.kind == "sloshing") {
    if (qs == 0)
      throw InputError(sc.source_file, "initial.kind", "\"sloshing\"", "the model has no contained liquid");
    Eigen::VectorXd full = Eigen::VectorXd::Zero(nfull);
    full[q + init.mode - 1] = init.value;
    // Project on the retained modes (M-orthonormal): eta = Phi^T M_frozen q.
    td.q0.head(keep) = td.Phi.transpose() * frozen.M * full;
  } else if (init.kind == "heave") {
    if (!td.heave) throw InputError(sc.source_file, "initial.kind", "\"heave\"", "a rigid soil has no heave");
    td.q0[keep] = init.value;
  }

  // Eigen-periods of the matrices actually integrated.
  EigenPairs integrated = solve_symmetric_definite(K, M);
  td.frozen_periods = periods_of(integrated.values);
  return td;
}

}  // namespace monotower
