#include "output/SimulationOutput.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/Constants.hpp"
#include "core/Errors.hpp"
#include "eigen/HeaveEigen.hpp"
#include "output/Hdf5File.hpp"
#include "output/TextFile.hpp"

namespace monotower {

SampleRecorder::SampleRecorder(const TimeDomainModel& td, std::size_t expected) : td_(td) {
  const auto ns = static_cast<Eigen::Index>(expected);
  r_.modal_structural.resize(ns, td.modes);
  r_.modal_sloshing.resize(ns, td.sloshing_block.rows());
  work_.resize(td.system.M.rows());
  for (auto* v : {&r_.time, &r_.tip, &r_.tip_rotation, &r_.tip_acceleration, &r_.base, &r_.base_rotation,
                  &r_.wall, &r_.heave, &r_.kinetic, &r_.potential, &r_.radiated})
    v->reserve(expected);
}

void SampleRecorder::add(const Sample& s) {
  const TimeDomainModel& td = td_;
  SimulationRecord& r = r_;
  const Eigen::Index i = count_++;
  if (i >= r.modal_structural.rows()) {  // more samples than expected: grow by half
    const Eigen::Index n = std::max<Eigen::Index>(i + 1, r.modal_structural.rows() * 3 / 2);
    r.modal_structural.conservativeResize(n, Eigen::NoChange);
    r.modal_sloshing.conservativeResize(n, Eigen::NoChange);
  }
  r.time.push_back(s.t);
  r.tip.push_back(td.tip_displacement.dot(s.q));
  r.tip_rotation.push_back(td.tip_rotation.dot(s.q));
  r.tip_acceleration.push_back(td.tip_displacement.dot(s.qdd));
  r.base.push_back(td.base_displacement.dot(s.q));
  r.base_rotation.push_back(td.base_rotation.dot(s.q));
  r.wall.push_back(td.wall_elevation.dot(s.q));
  r.heave.push_back(td.heave_displacement.dot(s.q));
  work_.noalias() = td.system.M * s.qd;
  r.kinetic.push_back(0.5 * s.qd.dot(work_));
  work_.noalias() = td.system.K * s.q;
  r.potential.push_back(0.5 * s.q.dot(work_));
  // Radiated (and dissipated) work: int q'^T (f_rad + C q') dt, trapezoid over the samples.
  double power = s.f_rad.size() ? s.qd.dot(s.f_rad) : 0.0;
  if (td.system.C.size()) {
    work_.noalias() = td.system.C * s.qd;
    power += s.qd.dot(work_);
  }
  if (i > 0) radiated_ += 0.5 * (power + prev_power_) * (s.t - prev_t_);
  prev_power_ = power, prev_t_ = s.t;
  r.radiated.push_back(radiated_);
  r.modal_structural.row(i) = s.q.head(td.modes).transpose();
  if (r.modal_sloshing.cols() > 0)
    r.modal_sloshing.row(i).noalias() = s.q.transpose() * td.sloshing_block.transpose();
}

SimulationRecord SampleRecorder::finish() {
  if (r_.modal_structural.rows() != count_) {
    r_.modal_structural.conservativeResize(count_, Eigen::NoChange);
    r_.modal_sloshing.conservativeResize(count_, Eigen::NoChange);
  }
  return std::move(r_);
}

void write_simulation(const std::string& path, const Scenario& sc, const EigenAnalysis& an,
                      const TimeDomainModel& td, const IntegrationResult& res, const SimulationRecord& r,
                      const std::vector<Mode>& coupled, const HeavePeriod& hp,
                      const std::string& integrator_name, const IntegratorSettings& settings,
                      const GlobalError& ge, const std::function<void(Hdf5File&)>& extra) {
  Hdf5File f(path);
  f.attribute("/", "model", an.model().source_text);
  f.attribute("/", "scenario", sc.source_text);
  f.attribute("/", "software_version", std::string(MONOTOWER_VERSION));
  f.attribute("/", "integrator", integrator_name);
  f.attribute("/", "rtol", sc.simulation.rtol);
  f.attribute("/", "atol", sc.simulation.atol);  // 0: derived per coordinate (atol_effective)
  f.attribute("/", "atol_effective", settings.atol);
  // The settings the integrator actually ran with (issue 9, item 6): the effective max_step (the
  // scenario's, capped at a quarter of the shortest pulse; 0: none) and the absolute tolerance of each
  // state component, atol x atol_scale (m on displacements, m/s on velocities: omega_i x atol).
  f.attribute("/", "max_step", settings.max_step);
  f.attribute("/", "sample_interval", settings.sample_interval);
  f.attribute("/", "duration", settings.duration);
  f.attribute("/", "max_steps", double(settings.max_steps));
  {
    const Eigen::Index n2 = settings.atol_scale.size();
    std::vector<double> atol(static_cast<std::size_t>(n2));
    for (Eigen::Index i = 0; i < n2; ++i)
      atol[static_cast<std::size_t>(i)] = settings.atol * settings.atol_scale[i];
    f.write("/solver/absolute_tolerance", atol,
            "m (first half: displacements), m/s (second half: velocities)",
            "per state component: atol x atol_scale (the velocity of mode i gets atol omega_i)");
    f.attribute("/solver/absolute_tolerance", "atol", settings.atol);
    f.attribute("/solver/absolute_tolerance", "rtol", settings.rtol);
    f.attribute("/solver/absolute_tolerance", "max_step", settings.max_step);
  }
  f.attribute("/", "radiation", name_of(sc.simulation.radiation, kRadiationNames));
  f.attribute("/", "hydro_external", name_of(an.external().level(), kHydroLevelNames));
  f.attribute("/", "hydro_internal", name_of(an.internal().level, kHydroLevelNames));
  f.attribute("/", "completed", res.ok ? "true" : "false");
  f.attribute("/", "message", res.message);
  f.attribute("/", "last_good_time", res.last_good_time);
  f.write("/time", r.time, "s", "sample times");
  f.write("/tip/displacement", r.tip, "m", "tower-top displacement W(L, t), +y");
  f.write("/tip/rotation", r.tip_rotation, "rad", "tower-top rotation dW/dz(L, t)");
  f.write("/tip/acceleration", r.tip_acceleration, "m/s^2", "tower-top acceleration");
  f.write("/base/displacement", r.base, "m", "W(0, t)");
  f.write("/base/rotation", r.base_rotation, "rad", "dW/dz(0, t)");
  f.write("/sloshing/wall_elevation", r.wall, "m",
          "total free-surface elevation at the shaft wall, theta = pi/2");
  f.write("/modal/structural", r.modal_structural, "m",
          "samples x retained coupled modes: modal coordinates eta");
  f.write("/modal/sloshing", r.modal_sloshing, "m", "samples x Q_s: wall elevation of each sloshing mode");
  f.write("/heave/displacement", r.heave, "m", "vertical displacement v3(t)");
  f.write("/energy/kinetic", r.kinetic, "J", "1/2 q'^T M q'");
  f.write("/energy/potential", r.potential, "J", "1/2 q^T K q");
  f.write("/energy/radiated", r.radiated, "J", "int q'^T (f_rad + C q') dt: radiated and dissipated work");
  if (td.kernel) {
    f.write("/radiation/kernel_time", td.kernel->times(), "s", "time grid of the retardation kernel");
    // Physical units (issue 9, item 6): the kernel is built on mass-normalised modes (balanced for the
    // checks and the fit); on the integrated coordinates (eta in m, /modal/scale, then heave v3 in m) it
    // is P^T K_r(t) P with v_r = P q', i.e. the generalised force per velocity and time, kg/s^2 in
    // every block.
    {
      const Eigen::MatrixXd& P = td.system.radiation.P;
      const auto& samples = td.kernel->samples();
      const std::size_t n = static_cast<std::size_t>(P.cols());
      std::vector<double> physical;  // C order, samples x n x n (one copy of the kernel, not two)
      physical.reserve(samples.size() * n * n);
      Eigen::MatrixXd k;
      for (const auto& s : samples) {
        k.noalias() = P.transpose() * s * P;
        for (Eigen::Index i = 0; i < k.rows(); ++i)
          for (Eigen::Index j = 0; j < k.cols(); ++j) physical.push_back(k(i, j));
      }
      f.write_array(
          "/radiation/kernel", {samples.size(), n, n}, physical, "kg/s^2",
          "samples x n x n: K_r(t) on the integrated coordinates (retained modes eta, m, then heave v3, "
          "m): f_rad = int K_r(t - tau) q'(tau) d tau");
      f.attribute("/radiation/kernel", "coordinates", "eta_1..eta_m (m, /modal/scale), then v3 (m) if heave");
    }
    f.write("/radiation/omega", td.kernel_omega, "rad/s", "frequency grid of B(omega)");
    // The two truncation checks of each block (issue 4: both below 1e-3, or an error).
    for (const auto& c : td.kernel_checks) {
      const std::string p = "/radiation/checks/" + c.block;
      f.write(p + "/r_omega", std::vector<double>{c.r_omega}, "1", "|B(omega_max)|_F / max |B(omega)|_F");
      f.write(p + "/r_t", std::vector<double>{c.r_t}, "1", "|K_r(t_trunc)|_F / max |K_r(t)|_F");
      f.write(p + "/r_nyquist", std::vector<double>{c.r_nyquist}, "1",
              "share of int |B| d omega above pi / dt (aliased by the samples)");
      f.write(p + "/omega_max", std::vector<double>{c.omega_max}, "rad/s", "highest frequency of B(omega)");
      f.write(p + "/domega", std::vector<double>{c.domega}, "rad/s", "spacing of the B(omega) grid");
      f.write(p + "/t_trunc", std::vector<double>{c.t_trunc}, "s", "truncation time of the kernel");
      f.write(p + "/dt", std::vector<double>{c.dt}, "s", "kernel sample step");
      f.attribute(p + "/r_t", "limit", c.limit);
      f.attribute(p + "/r_t", "passed", c.passed ? "true" : "false");
      std::string w;
      for (const auto& x : c.warnings) w += x + "\n";
      f.attribute(p + "/r_t", "warnings", w);
    }
    if (td.fit) {
      const auto& ft = *td.fit;
      f.write("/radiation/state_space/order", std::vector<double>{double(ft.order)}, "1",
              "order of the ERA fit");
      f.write("/radiation/state_space/fit_error", std::vector<double>{ft.fit_error}, "1",
              "relative L2 error of C exp(At) B against the kernel samples");
      f.write("/radiation/state_space/max_pole_real", std::vector<double>{ft.max_pole_real}, "1/s",
              "largest real part of a pole (< 0: stable)");
      f.write("/radiation/state_space/min_damping_eigenvalue", std::vector<double>{ft.min_damping_eig},
              "kg/s", "smallest eigenvalue of Re H(i omega) over the check grid (>= 0: passive)");
      f.write("/radiation/state_space/max_damping_norm", std::vector<double>{ft.max_damping_norm}, "kg/s",
              "largest |Re H(i omega)|_2 over the check grid");
      f.write("/radiation/state_space/passivity_shift", td.passivity_shift, "kg/s",
              "per kernel block: constant damping d added so that min eig Re H(i omega) + d >= 0 (in C)");
      std::string rep;
      for (const auto& x : ft.report) rep += x + "\n";
      f.attribute("/radiation/state_space/order", "report", rep);
      f.attribute("/radiation/state_space/order", "stable", ft.stable ? "true" : "false");
      f.attribute("/radiation/state_space/order", "passive", ft.passive ? "true" : "false");
    }
  }
  f.write("/modal/scale",
          std::vector<double>(td.mode_scale.data(), td.mode_scale.data() + td.mode_scale.size()), "m",
          "eta_i = scale_i x mass-normalised coordinate (largest tip/base/wall displacement of mode i)");
  if (sc.damping.soil_dashpots) {
    const char* soil_model = sc.damping.soil_model == SoilModel::Richart          ? "richart"
                             : sc.damping.soil_model == SoilModel::VeletsosVerbic ? "veletsos-verbic"
                                                                                  : "matched";
    f.write("/damping/soil_dashpots", std::vector<double>{td.dashpots[0], td.dashpots[1], td.dashpots[2]},
            "N s/m, N m s/rad, N s/m",
            "c_x, c_r, c_z on the foundation (veletsos-verbic: c4 + c1 of the analog; "
            "docs/theory/time-domain.md, \"Soil dashpots and foundation impedances\")");
    f.attribute("/damping/soil_dashpots", "soil_model", soil_model);
    f.write(
        "/damping/soil_damping_ratio_estimate", td.soil_damping_ratios, "1",
        "energy estimate of the foundation's damping ratio of each retained frozen mode (Veletsos & Verbic "
        "at the mode's a0)");
    if (td.foundation) {
      f.write("/damping/soil_a0", std::vector<double>{td.foundation->a0}, "1", "omega_0 r4 / V_s");
      std::string rep;
      for (const auto& r : td.foundation->memory.report) rep += r + "\n";
      if (!rep.empty()) f.attribute("/damping/soil_dashpots", "memory", rep);
    }
  }
  std::vector<double> tc;
  std::vector<std::string> kinds;
  for (const auto& m : coupled) tc.push_back(m.period), kinds.push_back(m.kind);
  f.write("/eigen/coupled_periods", tc, "s", "roots of (58), each mode at its own sigma^2");
  f.write_strings("/eigen/coupled_kinds", kinds, "structural | sloshing | mixed");
  f.write("/eigen/frozen_periods", td.frozen_periods, "s",
          "eigenperiods of the matrices actually integrated");
  f.write("/eigen/retained_periods", td.retained_periods, "s", "frozen periods of the retained modes");
  f.write("/eigen/heave_period", std::vector<double>{hp.period}, "s", "heave period T_c0 of (40)");
  f.attribute("/eigen/frozen_periods", "frozen_omega", td.frozen_omega);
  // Labels of the frozen periods: Tc1, Tc2, ... in order, Tc0 for the (decoupled) heave DOF, whose
  // eigenvalue is K_hh / M_hh exactly; `verify` pairs them with /eigen/coupled_kinds.
  std::vector<std::string> frozen_labels;
  std::size_t heave_index = td.frozen_periods.size();
  if (td.heave) {
    const double th = 2 * kPi * std::sqrt(td.system.M(td.modes, td.modes) / td.system.K(td.modes, td.modes));
    for (std::size_t i = 0; i < td.frozen_periods.size(); ++i)
      if (heave_index == td.frozen_periods.size() ||
          std::abs(td.frozen_periods[i] - th) < std::abs(td.frozen_periods[heave_index] - th))
        heave_index = i;
  }
  for (std::size_t i = 0, n = 1; i < td.frozen_periods.size(); ++i)
    frozen_labels.push_back(i == heave_index ? "Tc0" : "Tc" + std::to_string(n++));
  f.write_strings("/eigen/frozen_labels", frozen_labels, "mode of each frozen period: Tc0 heave, Tc1, ...");
  // What `verify` checks (the scenario's [verify] table).
  f.write_strings("/verification/expected_modes", sc.expect, "modes the run must show ([verify] expect)");
  f.attribute("/verification/expected_modes", "channel", sc.verify_channel);
  f.attribute("/verification/expected_modes", "tolerance", sc.verify_tolerance);
  // The pure-ODE state space x' = A x + B u, tip = C x (convolution radiation is not a pure ODE).
  if (td.system.radiation.model != RadiationModel::Convolution) {
    FirstOrderForm ff = first_order_form(td.system, td.q0, td.v0);
    f.write("/statespace/A", ff.A, "1/s", "x' = A x + B u, x = (eta, eta', x_rad)");
    f.write("/statespace/B", ff.B, "m/(N s^2)", "input matrix for the load vector u (N)");
    f.write("/statespace/C", ff.output_matrix(td.tip_displacement), "1", "tip displacement = C x");
    f.write("/statespace/x0", std::vector<double>(ff.x0.data(), ff.x0.data() + ff.x0.size()), "m, m/s",
            "initial state");
  }
  // Every counter of the run as a named, labelled scalar (issue 9, item 6).
  const auto& st = res.stats;
  const std::string g = "/solver/statistics/";
  auto counter = [&](const std::string& name, double v, const std::string& units, const std::string& what) {
    f.write(g + name, std::vector<double>{v}, units, what);
  };
  counter("steps", double(st.steps), "1", "internal steps taken");
  counter("rhs_evaluations", double(st.rhs_evals), "1",
          "right-hand-side (CVODE) or residual (IDA) evaluations");
  counter("error_test_failures", double(st.err_test_fails), "1", "local error-test failures");
  counter("nonlinear_iterations", double(st.nonlin_iters), "1", "nonlinear solver iterations");
  counter("nonlinear_convergence_failures", double(st.nonlin_conv_fails), "1",
          "nonlinear solver convergence failures");
  counter("linear_setups", double(st.lin_setups), "1", "linear solver setups");
  counter("jacobian_evaluations", double(st.jac_evals), "1", "Jacobian evaluations");
  counter("history_points", double(st.history_points), "1", "convolution history points ever stored");
  counter("last_step", st.last_step, "s", "size of the last internal step");
  counter("wall_seconds", st.wall_seconds, "s", "wall time of the integration alone");
  counter("matrix_exponentials", double(st.matrix_exponentials), "1",
          "matrix exponentials computed (exact propagator)");
  if (ge.available) {
    f.write("/solver/global_error", ge.error, "m",
            "|tip displacement - exact propagator| at /solver/global_error_time (LTI runs)");
    f.write("/solver/global_error_time", ge.times, "s", "sample times of /solver/global_error");
    f.attribute("/solver/global_error", "peak", ge.peak);
    f.attribute("/solver/global_error", "max_relative_to_peak", ge.max_relative);
  }
  if (extra) extra(f);  // e.g. /wave/... (output/WaveOutput)
  f.commit();
}

void write_simulation_csv(const std::string& path, const SimulationRecord& r) {
  {
    std::ostringstream o;
    o << "time_s,tip_displacement_m,tip_rotation_rad,tip_acceleration_m_s2,base_displacement_m,base_rotation_"
         "rad,"
         "wall_elevation_m,heave_m,kinetic_J,potential_J,radiated_J\n";
    for (std::size_t i = 0; i < r.time.size(); ++i)
      o << fmt::format("{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n",
                       r.time[i], r.tip[i], r.tip_rotation[i], r.tip_acceleration[i], r.base[i],
                       r.base_rotation[i], r.wall[i], r.heave[i], r.kinetic[i], r.potential[i],
                       r.radiated[i]);
    write_text_atomically(path, o.str(), "--csv");
  }
}

void require_simulate_output(const Hdf5Reader& f, const std::string& path, const std::string& command) {
  if (f.exists("/time") && f.exists("/tip/displacement")) return;
  // What wrote it, from the datasets each writer alone makes (EigenOutput, rao, hydro, sweep, campaign).
  const char* kind = f.exists("/eigen/structural_modes") ? "an eigen file (eigen -o)"
                     : f.exists("/rao/omega")            ? "a rao file"
                     : f.exists("/database")             ? "a hydro database file"
                     : f.exists("/parameter")            ? "a sweep file"
                     : f.exists("/inputs")               ? "a campaign file"
                                                         : "no time history (/time, /tip/displacement)";
  throw InputError(path, "(file)", path,
                   std::string("not a simulate file: ") + kind + "; " + command +
                       " reads the output of `monotower simulate`");
}

}  // namespace monotower
