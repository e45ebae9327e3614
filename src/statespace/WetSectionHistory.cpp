// Hydrodynamic loads above wet sections in a time-domain run; see WetSectionHistory.hpp.
#include "statespace/WetSectionHistory.hpp"

#include <fftw3.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>

#include "core/Errors.hpp"
#include "hydro/SectionHydro.hpp"
#include "timedomain/RetardationKernel.hpp"

namespace monotower {
namespace {
using cd = std::complex<double>;

struct FftwFree {
  void operator()(void* p) const { fftw_free(p); }
};
struct PlanDestroy {
  void operator()(fftw_plan_s* p) const { fftw_destroy_plan(p); }
};

/// Real <-> half-complex transforms of one padded length P (FFTW_ESTIMATE: one run, no planning cost).
class RealFft {
 public:
  explicit RealFft(Eigen::Index P)
      : P_(P),
        real_(static_cast<double*>(fftw_malloc(sizeof(double) * static_cast<std::size_t>(P)))),
        spec_(static_cast<fftw_complex*>(
            fftw_malloc(sizeof(fftw_complex) * static_cast<std::size_t>(P / 2 + 1)))) {
    forward_.reset(fftw_plan_dft_r2c_1d(static_cast<int>(P), real_.get(), spec_.get(), FFTW_ESTIMATE));
    backward_.reset(fftw_plan_dft_c2r_1d(static_cast<int>(P), spec_.get(), real_.get(), FFTW_ESTIMATE));
  }
  /// Spectrum of x zero-padded to P.
  Eigen::VectorXcd forward(const Eigen::VectorXd& x) {
    std::fill(real_.get(), real_.get() + P_, 0.0);
    std::copy(x.data(), x.data() + std::min<Eigen::Index>(x.size(), P_), real_.get());
    fftw_execute(forward_.get());
    Eigen::VectorXcd s(P_ / 2 + 1);
    for (Eigen::Index i = 0; i < s.size(); ++i) s[i] = cd(spec_.get()[i][0], spec_.get()[i][1]);
    return s;
  }
  /// The first n values of the inverse of s (divided by P: FFTW's transforms are unnormalised).
  Eigen::VectorXd backward(const Eigen::VectorXcd& s, Eigen::Index n) {
    for (Eigen::Index i = 0; i < s.size(); ++i) {
      spec_.get()[i][0] = s[i].real();
      spec_.get()[i][1] = s[i].imag();
    }
    fftw_execute(backward_.get());
    return Eigen::Map<const Eigen::VectorXd>(real_.get(), n) / static_cast<double>(P_);
  }

 private:
  Eigen::Index P_;
  std::unique_ptr<double, FftwFree> real_;
  std::unique_ptr<fftw_complex, FftwFree> spec_;
  std::unique_ptr<fftw_plan_s, PlanDestroy> forward_, backward_;
};

Eigen::Index padded_length(Eigen::Index n) {
  Eigen::Index P = 1;
  while (P < n) P *= 2;
  return P;
}

/// out(i, r) = trapezoid convolution of sum_c k[r][c] with v.col(c) (samples x columns) on step h.
Eigen::MatrixXd convolve_rows(const std::vector<std::vector<Eigen::VectorXd>>& k, const Eigen::MatrixXd& v,
                              double h) {
  const Eigen::Index S = v.rows(), C = v.cols(), R = static_cast<Eigen::Index>(k.size());
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(S, R);
  if (S == 0 || R == 0) return out;
  const Eigen::Index Mk = k[0].empty() ? 0 : k[0][0].size();
  RealFft fft(padded_length(S + Mk));  // no wrap-around: linear convolution up to S + Mk - 1
  std::vector<Eigen::VectorXcd> vs(static_cast<std::size_t>(C));
  for (Eigen::Index c = 0; c < C; ++c) vs[static_cast<std::size_t>(c)] = fft.forward(v.col(c));
  for (Eigen::Index r = 0; r < R; ++r) {
    Eigen::VectorXcd acc = Eigen::VectorXcd::Zero(vs.empty() ? 0 : vs[0].size());
    for (Eigen::Index c = 0; c < C; ++c) {
      const Eigen::VectorXd& kc = k[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
      acc += fft.forward(kc).cwiseProduct(vs[static_cast<std::size_t>(c)]);
    }
    Eigen::VectorXd y = fft.backward(acc, S);
    // trapezoid end corrections: -(k_i v_0 + k_0 v_i) / 2
    for (Eigen::Index c = 0; c < C; ++c) {
      const Eigen::VectorXd& kc = k[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
      for (Eigen::Index i = 0; i < S; ++i)
        y[i] -= 0.5 * ((i < kc.size() ? kc[i] : 0.0) * v(0, c) + kc[0] * v(i, c));
    }
    out.col(r) = h * y;
  }
  return out;
}

}  // namespace

Eigen::VectorXd causal_convolution(const Eigen::VectorXd& k, const Eigen::VectorXd& v, double h) {
  if (k.size() == 0) return Eigen::VectorXd::Zero(v.size());
  return convolve_rows({{k}}, v, h).col(0);
}

bool has_wet_sections(const Model& model, const std::vector<double>& heights) {
  for (double z : heights)
    if (z < model.lowest_dry_height()) return true;
  return false;
}

void add_wet_section_loads(const EigenAnalysis& an, const Scenario& sc, const TimeDomainModel& td,
                           const waves::WavePlan* plan, const IntegrationResult& res,
                           SectionLoadRecord& record, std::vector<std::string>& notes) {
  const Model& model = an.model();
  const std::vector<double>& heights = sc.section_heights;
  std::vector<double> wet;
  std::vector<Eigen::Index> column;
  for (std::size_t h = 0; h < heights.size(); ++h)
    if (heights[h] < model.lowest_dry_height()) {
      wet.push_back(heights[h]);
      column.push_back(static_cast<Eigen::Index>(h));
    }
  const Eigen::Index S = static_cast<Eigen::Index>(res.samples.size());
  if (wet.empty() || S == 0) return;
  const Eigen::Index H = static_cast<Eigen::Index>(wet.size()), R = 2 * H;  // rows 2h: T_V, 2h + 1: T_M
  const Eigen::Index Q = td.structural_block.rows(), Qs = td.sloshing_block.rows();
  const SectionHydro hydro(an.geometry(), an.basis(), TrefftzOptions::from_model(model), an.sloshing(),
                           an.internal().level, wet);
  auto stacked = [&](const SectionHydroRows& r) {  // 2H x Q complex impedance A + (i/omega) B
    Eigen::MatrixXcd z(R, Q);
    for (Eigen::Index h = 0; h < H; ++h) {
      z.row(2 * h) = r.shear_impedance.row(h);
      z.row(2 * h + 1) = r.moment_impedance.row(h);
    }
    return z;
  };
  Eigen::MatrixXd A_internal(R, Q), D(R, Qs);
  for (Eigen::Index h = 0; h < H; ++h) {
    A_internal.row(2 * h) = hydro.shear_internal().row(h);
    A_internal.row(2 * h + 1) = hydro.moment_internal().row(h);
    D.row(2 * h) = hydro.shear_coupling().row(h);
    D.row(2 * h + 1) = hydro.moment_coupling().row(h);
  }
  // The run's sloshing DOFs are the wall elevations e_k = kappa_k beta_k (statespace/FrozenModes).
  for (Eigen::Index k = 0; k < Qs; ++k) D.col(k) /= an.sloshing().kappa(static_cast<int>(k));

  // The samples: b'', b', e'' (samples x columns) on a uniform grid from t_0.
  const double t0 = res.samples.front().t;
  const double h = S > 1 ? res.samples[1].t - t0 : 1.0;
  Eigen::MatrixXd bdd(S, Q), bd(S, Q), betadd(S, Qs);
  Eigen::Index uniform = 0;  // samples 0..uniform-1 lie on t0 + j h
  for (Eigen::Index j = 0; j < S; ++j) {
    const Sample& s = res.samples[static_cast<std::size_t>(j)];
    // The last sample may sit at t = duration off the grid (timedomain sample_times): it gets a direct sum.
    const bool on_grid = std::abs(s.t - t0 - h * static_cast<double>(j)) <= 1e-6 * h;
    if (!on_grid && j + 1 < S)
      throw NumericalError(fmt::format(
          "wet section loads: sample {} at t = {} s is off the uniform grid of step {} s the convolution needs",
          j, s.t, h));
    if (on_grid) uniform = j + 1;
    bdd.row(j) = (td.structural_block * s.qdd).transpose();
    bd.row(j) = (td.structural_block * s.qd).transpose();
    if (Qs > 0) betadd.row(j) = (td.sloshing_block * s.qdd).transpose();
  }

  // External sea water: A_T on b'' and the memory (convolution, state-space), A_T(omega_0) (frozen).
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(R, Q);
  Eigen::MatrixXd memory = Eigen::MatrixXd::Zero(S, R);
  const RadiationKind kind = sc.simulation.radiation;
  const bool sea = model.has_sea();
  std::vector<double> table_omega;                 // frequencies already solved (X_T reused for the waves)
  std::vector<Eigen::VectorXcd> table_excitation;  // 2H each
  auto excitation_of = [&](const SectionHydroRows& r) {
    Eigen::VectorXcd x(R);
    for (Eigen::Index k = 0; k < H; ++k)
      x[2 * k] = r.shear_excitation[k], x[2 * k + 1] = r.moment_excitation[k];
    return x;
  };
  if (sea && kind == RadiationKind::Frozen) {
    A = stacked(hydro.rows(td.frozen_omega)).real();
  } else if (sea && (kind == RadiationKind::Convolution || kind == RadiationKind::StateSpace)) {
    const KernelCheck* check = nullptr;
    for (const auto& c : td.kernel_checks)
      if (c.block == "horizontal") check = &c;
    if (!check || td.kernel_omega.size() < 2)
      throw NumericalError("wet section loads: the run has no horizontal retardation-kernel grid");
    const std::vector<double>& grid = td.kernel_omega;  // omega_max i / N, i = 0..N
    std::vector<Eigen::MatrixXd> B(grid.size(), Eigen::MatrixXd::Zero(R, Q));
    std::vector<Eigen::MatrixXd> Aw(grid.size(), Eigen::MatrixXd::Zero(R, Q));
    for (std::size_t i = 1; i < grid.size(); ++i) {
      const SectionHydroRows rows = hydro.rows(grid[i]);
      const Eigen::MatrixXcd z = stacked(rows);
      Aw[i] = z.real();
      B[i] = grid[i] * z.imag();  // Im(A + (i/omega) B) = B / omega
      table_omega.push_back(grid[i]);
      table_excitation.push_back(excitation_of(rows));
    }
    KernelOptions ko;
    ko.dt = check->dt;
    ko.t_trunc = check->t_trunc;
    ko.allow_truncation = true;  // the run's own checks decided the grid; the test fields' are reported
    const RetardationKernel kernel = RetardationKernel::from_damping(grid, B, ko);
    for (const auto& w : kernel.truncation().warnings) notes.push_back("wet section loads: " + w);
    // Kramers-Kronig at the grid frequency nearest omega_0: A(inf) = A(omega_1) - [A(omega_1) - A(inf)].
    std::size_t i1 = 1;
    for (std::size_t i = 1; i < grid.size(); ++i)
      if (std::abs(grid[i] - td.frozen_omega) < std::abs(grid[i1] - td.frozen_omega)) i1 = i;
    A = Aw[i1] - kernel.added_mass(grid[i1]);
    // K_T on the sample grid (cubic interpolation of the kernel samples), zero beyond t_trunc.
    const Eigen::Index Mk = std::min<Eigen::Index>(S, static_cast<Eigen::Index>(kernel.t_trunc() / h) + 1);
    std::vector<std::vector<Eigen::VectorXd>> k(static_cast<std::size_t>(R),
                                                std::vector<Eigen::VectorXd>(static_cast<std::size_t>(Q)));
    for (auto& row : k)
      for (auto& c : row) c.resize(Mk);
    for (Eigen::Index m = 0; m < Mk; ++m) {
      const Eigen::MatrixXd Km = kernel.at(h * static_cast<double>(m));
      for (Eigen::Index r = 0; r < R; ++r)
        for (Eigen::Index c = 0; c < Q; ++c)
          k[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)][m] = Km(r, c);
    }
    memory.topRows(uniform) = convolve_rows(k, bd.topRows(uniform), h);
    // An off-grid last sample t_S: trapezoid over the grid and the short last panel [t_{S-2}, t_S].
    for (Eigen::Index i = uniform; i < S; ++i) {
      const double ti = res.samples[static_cast<std::size_t>(i)].t;
      Eigen::VectorXd acc = Eigen::VectorXd::Zero(R);
      for (Eigen::Index j = 0; j <= i; ++j) {
        const double tj = res.samples[static_cast<std::size_t>(j)].t;
        const double left = j > 0 ? tj - res.samples[static_cast<std::size_t>(j - 1)].t : 0.0;
        const double right = j < i ? res.samples[static_cast<std::size_t>(j + 1)].t - tj : 0.0;
        acc += 0.5 * (left + right) * (kernel.at(ti - tj) * bd.row(j).transpose());
      }
      memory.row(i) = acc.transpose();
    }
    notes.push_back(fmt::format(
        "wet section loads: {} SectionHydro solves on the kernel grid (omega_max {:.4g} rad/s, {} "
        "frequencies), A_T(inf) by Kramers-Kronig at omega_1 = {:.4g} rad/s, convolution on the {:.4g}-s "
        "samples",
        grid.size() - 1, grid.back(), grid.size() - 1, grid[i1], h));
  }

  // Wave force on the test fields: X_T synthesised with the run's plan (at most 64 more table solves).
  Eigen::MatrixXd wave = Eigen::MatrixXd::Zero(S, R);
  if (sea && plan && plan->settings.kind != WaveKind::None) {
    Eigen::VectorXd g = waves::excitation_table_grid(*plan);
    if (g.size() > 64) g = Eigen::VectorXd::LinSpaced(64, g[0], g[g.size() - 1]);
    for (Eigen::Index i = 0; i < g.size(); ++i) {
      table_omega.push_back(g[i]);
      table_excitation.push_back(excitation_of(hydro.rows(g[i])));
    }
    std::vector<std::size_t> order(table_omega.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return table_omega[a] < table_omega[b]; });
    ExcitationCoefficients x;
    std::vector<std::size_t> keep;
    for (std::size_t i : order)
      if (keep.empty() || table_omega[i] > table_omega[keep.back()]) keep.push_back(i);
    x.omega.resize(static_cast<Eigen::Index>(keep.size()));
    x.horizontal.resize(static_cast<Eigen::Index>(keep.size()), R);
    x.heave = Eigen::VectorXcd::Zero(static_cast<Eigen::Index>(keep.size()));
    for (std::size_t i = 0; i < keep.size(); ++i) {
      x.omega[static_cast<Eigen::Index>(i)] = table_omega[keep[i]];
      x.horizontal.row(static_cast<Eigen::Index>(i)) = table_excitation[keep[i]].transpose();
    }
    const waves::WaveHistory history = waves::synthesise(*plan, x);
    for (Eigen::Index j = 0; j < S; ++j)
      for (Eigen::Index r = 0; r < R; ++r)
        wave(j, r) = history.at(r, res.samples[static_cast<std::size_t>(j)].t);
  }

  // F_T = -(A_T + A_int[T]) b'' - K_T * b' + X_T - D[., T] beta''
  Eigen::MatrixXd F = -bdd * (A + A_internal).transpose() - memory + wave;
  if (Qs > 0) F -= betadd * D.transpose();
  for (Eigen::Index k = 0; k < H; ++k) {
    record.shear.col(column[static_cast<std::size_t>(k)]) += F.col(2 * k);
    record.moment.col(column[static_cast<std::size_t>(k)]) += F.col(2 * k + 1);
  }
}

}  // namespace monotower
