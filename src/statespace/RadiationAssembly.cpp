#include "statespace/RadiationAssembly.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/Constants.hpp"
#include "core/Errors.hpp"
#include "core/IndependentJobs.hpp"
#include "core/SymmetricPart.hpp"
#include "scenario/ScenarioLimits.hpp"
#include "timedomain/FitStore.hpp"

namespace monotower {
namespace {

/// B(omega) (symmetrised) for every omega of `grid` not yet in `cache`, on two threads (run_independent):
/// the ~200 solves of a kernel are most of a run's set-up time.
void fill_damping_cache(std::map<double, Eigen::MatrixXd>& cache, const std::vector<double>& grid,
                        const std::function<Eigen::MatrixXd(double)>& damping) {
  std::vector<double> todo;
  for (double w : grid)
    if (!cache.count(w)) todo.push_back(w);
  std::vector<Eigen::MatrixXd> out(todo.size());
  run_independent(static_cast<int>(todo.size()), [&](int i) { out[i] = damping(todo[i]); });
  for (std::size_t i = 0; i < todo.size(); ++i) cache.emplace(todo[i], symmetric_part(out[i]));
}

/// The block-diagonal kernel of all blocks (on the finest dt, to the longest t_trunc; a block is
/// zero beyond its own t_trunc, where it has decayed below the limit).
RetardationKernel merge_blocks(const std::vector<BlockKernel>& blocks, int n) {
  double dt = blocks.front().kernel->dt(), T = 0;
  for (const auto& b : blocks) dt = std::min(dt, b.kernel->dt()), T = std::max(T, b.kernel->t_trunc());
  const long ns = std::lround(T / dt);
  std::vector<Eigen::MatrixXd> samples(static_cast<std::size_t>(ns + 1), Eigen::MatrixXd::Zero(n, n));
  for (long k = 0; k <= ns; ++k) {
    int at = 0;
    for (const auto& b : blocks) {
      const auto m = b.kernel->dim();
      if (b.kernel->dt() != dt)
        samples[static_cast<std::size_t>(k)].block(at, at, m, m) = b.kernel->at(dt * static_cast<double>(k));
      else if (static_cast<std::size_t>(k) < b.kernel->samples().size())
        samples[static_cast<std::size_t>(k)].block(at, at, m, m) =
            b.kernel->samples()[static_cast<std::size_t>(k)];
      at += static_cast<int>(m);
    }
  }
  KernelOptions ko;
  ko.allow_truncation = true;  // each block was checked on its own
  return RetardationKernel::from_samples(dt, std::move(samples), ko);
}

/// The block-diagonal union of per-block fits (orders add; the figures are the worst block's).
RadiationStateSpace block_union(const std::vector<RadiationStateSpace>& fits,
                                const std::vector<BlockKernel>& blocks) {
  if (fits.size() == 1) return fits.front();
  RadiationStateSpace u;
  Eigen::Index no = 0, nm = 0;
  for (const auto& f : fits) no += f.A.rows(), nm += f.B.cols();
  u.A = Eigen::MatrixXd::Zero(no, no);
  u.B = Eigen::MatrixXd::Zero(no, nm);
  u.C = Eigen::MatrixXd::Zero(nm, no);
  u.stable = u.passive = true;
  u.max_pole_real = -std::numeric_limits<double>::infinity();
  u.min_damping_eig = std::numeric_limits<double>::infinity();
  Eigen::Index o = 0, m = 0;
  for (std::size_t i = 0; i < fits.size(); ++i) {
    const auto& f = fits[i];
    u.A.block(o, o, f.A.rows(), f.A.cols()) = f.A;
    u.B.block(o, m, f.B.rows(), f.B.cols()) = f.B;
    u.C.block(m, o, f.C.rows(), f.C.cols()) = f.C;
    u.order += f.order;
    u.era_dt = std::max(u.era_dt, f.era_dt);
    u.fit_error = std::max(u.fit_error, f.fit_error);
    u.max_pole_real = std::max(u.max_pole_real, f.max_pole_real);
    u.min_damping_eig = std::min(u.min_damping_eig, f.min_damping_eig);
    u.max_damping_norm = std::max(u.max_damping_norm, f.max_damping_norm);
    u.stable = u.stable && f.stable;
    u.passive = u.passive && f.passive;
    for (const auto& r : f.report) u.report.push_back(blocks[i].check.block + " block: " + r);
    o += f.A.rows();
    m += f.B.cols();
  }
  return u;
}

}  // namespace

/// K_r of one block from B(omega) on a uniform grid omega_max * i / N. Automatic settings (scenario
/// value 0): omega_max starts at 12 rad/s and doubles while r_omega >= 1e-3; t_trunc starts at 30 s
/// and doubles while r_t >= 1e-3; the spacing is tied to the duration, d omega = pi / t_trunc (the
/// cosine transform of a kernel supported on [0, t_trunc] is fixed by its samples at that spacing; the
/// piecewise-linear transform's first image of K lies at 2 pi / d omega = 2 t_trunc). B is
/// evaluated once per frequency (the grids are nested). A check that still fails is an InputError
/// unless simulation.allow_kernel_truncation (then a warning in the output file).
BlockKernel block_kernel(const std::string& name, const std::function<Eigen::MatrixXd(double)>& damping,
                         const Scenario& sc) {
  const auto& sim = sc.simulation;
  const bool auto_w = !(sim.kernel_omega_max > 0), auto_t = !(sim.kernel_duration > 0);
  double wmax = auto_w ? RunLimits::auto_omega_max : sim.kernel_omega_max;
  double T = auto_t ? RunLimits::auto_kernel_duration : sim.kernel_duration;
  std::map<double, Eigen::MatrixXd> cache;
  for (;;) {
    const int N = kernel_frequency_count(sim, wmax, T);
    BlockKernel b;
    std::vector<Eigen::MatrixXd> B;
    std::vector<double> grid;
    for (int i = 1; i <= N; ++i) grid.push_back(wmax * i / N);
    fill_damping_cache(cache, grid, damping);
    auto at = [&](double w) -> const Eigen::MatrixXd& { return cache.at(w); };
    const Eigen::Index mb = at(wmax / N).rows();
    for (int i = 0; i <= N; ++i) {
      const double w = wmax * i / N;
      b.omega.push_back(w);
      B.push_back(i == 0 ? Eigen::MatrixXd::Zero(mb, mb) : at(w));  // B(0) = 0 (no waves at omega = 0)
    }
    KernelOptions ko;
    ko.t_trunc = T;
    ko.dt = std::min(0.05, kPi / wmax / 4);
    ko.allow_truncation = true;  // checked here, per block
    b.kernel = std::make_shared<RetardationKernel>(RetardationKernel::from_damping(b.omega, B, ko));
    const TruncationReport& r = b.kernel->truncation();
    KernelCheck& c = b.check;
    c.block = name;
    c.omega_max = wmax;
    c.frequencies = N;
    c.domega = wmax / N;
    c.t_trunc = b.kernel->t_trunc();
    c.dt = b.kernel->dt();
    c.r_omega = r.r_omega;
    c.r_t = r.r_t;
    c.r_nyquist = r.r_nyquist;
    c.limit = ko.max_ratio;
    const bool w_ok = r.r_omega < ko.max_ratio, t_ok = r.r_t < ko.max_ratio;
    // The automatic search doubles only while the next grid stays within RunLimits (issue 9).
    const bool w_room = kernel_frequency_count(sim, 2 * wmax, T) <= RunLimits::max_kernel_frequencies;
    const bool t_room = kernel_frequency_count(sim, wmax, 2 * T) <= RunLimits::max_kernel_frequencies &&
                        2 * T / ko.dt <= RunLimits::max_kernel_samples;
    if (!w_ok && auto_w && wmax < 96.0 && w_room) {
      wmax *= 2;  // nested grid: the spacing stays
      continue;
    }
    if (!t_ok && auto_t && T < 960.0 && t_room) {
      T *= 2;
      continue;
    }
    c.passed = w_ok && t_ok;
    if (!c.passed) {
      const std::string what = fmt::format(
          "retardation kernel ({} block) check failed: r_omega = |B(omega_max)|/max|B| = {:.3g} at omega_max "
          "= "
          "{} rad/s, r_t = |K(t_trunc)|/max|K| = {:.3g} at t_trunc = {} s (both must stay below {})",
          name, c.r_omega, c.omega_max, c.r_t, c.t_trunc, c.limit);
      if (!sim.allow_kernel_truncation)
        throw InputError(sc.source_file, w_ok ? "simulation.kernel_duration" : "simulation.kernel_omega_max",
                         fmt::format("{}", w_ok ? sim.kernel_duration : sim.kernel_omega_max),
                         what +
                             "; raise it, set it to 0 (automatic), or set simulation.allow_kernel_truncation "
                             "= true to accept the truncation with a warning");
      c.warnings.push_back("warning: " + what);
    }
    for (const auto& w : r.warnings)
      if (w.find("Nyquist") != std::string::npos) c.warnings.push_back(w);
    return b;
  }
}

void assemble_radiation(std::vector<BlockKernel> blocks, RadiationKind kind, int n, TimeDomainModel& td,
                        const FitStore* store) {
  for (const auto& b : blocks) td.kernel_checks.push_back(b.check);
  td.kernel = blocks.size() == 1 ? blocks.front().kernel  // shared, not copied
                                 : std::make_shared<RetardationKernel>(merge_blocks(blocks, n));
  if (kind == RadiationKind::Convolution) {
    td.system.radiation.model = RadiationModel::Convolution;
    td.system.radiation.kernel = td.kernel;
    return;
  }
  // One ERA fit per block (the heave entry is ~1e8 times the modal ones), block-diagonal union.
  // Stability is required of the ERA candidates; passivity is enforced afterwards: a block whose
  // fitted damping Re H(iw) dips below 0 on the check grid (by ~1e-4 of max |B| near w = 0, where
  // B vanishes: the fit error of the kernel, itself truncated at 1e-3) gets the constant shift
  // d = -min eig Re H added as a frequency-independent dashpot d P^T P in C (reported).
  std::vector<RadiationStateSpace> fits;
  FitOptions fo;
  fo.require_passive = false;
  Eigen::Index at = 0;
  if (td.system.C.size() == 0) td.system.C = Eigen::MatrixXd::Zero(n, n);
  for (const auto& b : blocks) {
    fo.check_omega.clear();  // passivity grid: [0, 2 omega_max of the block's B(omega)]
    for (int i = 0; i <= 4000; ++i) fo.check_omega.push_back(2 * b.check.omega_max * i / 4000);
    fits.push_back(fit_state_space(*b.kernel, fo, store));
    const double shift = std::max(0.0, -fits.back().min_damping_eig);
    const Eigen::Index mb = b.kernel->dim();
    const Eigen::MatrixXd Pb = td.system.radiation.P.middleRows(at, mb);
    td.system.C += shift * Pb.transpose() * Pb;
    td.passivity_shift.push_back(shift);
    at += mb;
  }
  td.fit = std::make_shared<RadiationStateSpace>(block_union(fits, blocks));
  td.system.radiation.model = RadiationModel::StateSpace;
  td.system.radiation.state_space = td.fit;
}

}  // namespace monotower
