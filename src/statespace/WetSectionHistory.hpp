#pragma once
// State-space stage: the hydrodynamic loads on the part of the tower above a wet section z in a
// time-domain run (issue 11, wet [section_loads] heights), post hoc from the run's samples (the run itself
// is unchanged). For each test field T in {T_V, T_M} of a section (hydro/SectionHydro.hpp) the frequency
// domain loads of wet_section_load_above, omega^2 (A_T + (i/omega) B_T + A_int[T]) b + omega^2 D[., T] beta
// + X_T, become with the time factor e^{-i omega t} (Cummins)
//   F_T(t) = -A_T(inf) b''(t) - int_0^t K_T(t - tau) b'(tau) d tau + X_T-force(t) - A_int[T] b'' - D[., T] beta'',
// with b = S q, beta = S_s q of the samples (TimeDomainModel::structural_block, sloshing_block) and
//   K_T(t) = (2/pi) int_0^inf B_T(omega) cos(omega t) d omega   on the run's kernel grid (same omega_max,
//            d omega, dt, t_trunc; timedomain/RetardationKernel's Filon transform of the 2H x Q rows),
//   A_T(inf) = A_T(omega_1) + (1/omega_1) int_0^inf K_T(t) sin(omega_1 t) dt   (Kramers-Kronig, no
//            infinite-frequency solve; omega_1 the grid frequency nearest the frozen omega_0),
//   X_T-force: SectionHydro's Haskind X of the test fields synthesised with the run's WavePlan.
// The convolution is one zero-padded FFT product per (row, column) pair on the sample grid with the
// trapezoid rule (error O(h^2 max|d^2/dtau^2 (K_T b')|) t, h the sample interval). radiation = "frozen":
// A_T(omega_0) and no memory, as the run; "none": no external sea-water terms, as the run.
#include <string>
#include <vector>

#include "eigen/EigenAnalysis.hpp"
#include "scenario/Scenario.hpp"
#include "statespace/SectionLoadHistory.hpp"
#include "statespace/TimeDomainModel.hpp"
#include "waves/WaveHistory.hpp"

namespace monotower {

/// Whether any of the heights lies below Model::lowest_dry_height (their loads need the run's samples).
bool has_wet_sections(const Model& model, const std::vector<double>& heights);

/// Adds the hydrodynamic loads of the heights below Model::lowest_dry_height to `record` (columns as
/// rows.heights). `plan` null or of kind none: no wave force. Cost: one SectionHydro radiation solve per
/// kernel frequency and per excitation-table frequency (not cached). Notes go to `notes`.
void add_wet_section_loads(const EigenAnalysis& analysis, const Scenario& scenario, const TimeDomainModel& td,
                           const waves::WavePlan* plan, const IntegrationResult& result,
                           SectionLoadRecord& record, std::vector<std::string>& notes);

/// Trapezoid rule on a uniform grid of step h: c_i = h [sum_{j=0}^{i} k_{i-j} v_j - (k_i v_0 + k_0 v_i) / 2]
/// for i = 0..v.size()-1, by a zero-padded FFT (k shorter than v is zero beyond its end).
Eigen::VectorXd causal_convolution(const Eigen::VectorXd& k, const Eigen::VectorXd& v, double h);

}  // namespace monotower
