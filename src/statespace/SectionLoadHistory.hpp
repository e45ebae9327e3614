#pragma once
// State-space stage: the shear force and bending moment at the scenario's [section_loads] heights in a
// time-domain run, by equilibrium of the part of the tower above each section (loads/SectionLoads,
// section_load_above, whose frequency-domain form is V = omega^2 M[T_V, w] + P, M = omega^2 M[T_M, w]
// - G[T_M, w] + P (L - z)). With the time factor e^{-i omega t}, omega^2 w is -w'', so in the time domain
//   V(z, t) = -M[T_V, w''] + sum_k F_k(t) [z_k > z],
//   M(z, t) = -M[T_M, w''] - G[T_M, w] + sum_k F_k(t) (z_k - z) [z_k > z],
// with w = xi . S q of the integrated DOFs, q'' the run's accelerations and F_k the horizontal point loads
// (pulses) of the scenario. The rows M[T, xi_k], G[T, xi_k] are read off wet_section_load_above (with zero
// hydrodynamic rows, so valid at any height) with unit
// weights at omega = 1 and omega = 0 (the loads are linear in the weights and of that form in omega).
// These rows hold the structural, gravity and point loads at any 0 <= z <= L; at a wet section
// (z < Model::lowest_dry_height) statespace/WetSectionHistory adds the hydrodynamic loads on the part above.
#include <Eigen/Dense>
#include <vector>

#include "basis/BeamBasis.hpp"
#include "geometry/TowerGeometry.hpp"
#include "statespace/TimeDomainModel.hpp"
#include "timedomain/LinearIntegrator.hpp"

namespace monotower {

struct SectionLoadRows {
  std::vector<double> heights;            // m
  Eigen::MatrixXd shear_qdd, moment_qdd;  // heights x n: on q''
  Eigen::MatrixXd moment_q;               // heights x n: on q (gravity, the N and z_Cp M_p g terms of (56a))
  Eigen::MatrixXd shear_u, moment_u;      // heights x loads: on u_k(t) (1 and z_k - z above the section)
};

SectionLoadRows section_load_rows(const TimeDomainModel& td, const TowerGeometry& geometry,
                                  const BeamBasis& basis, const std::vector<double>& heights);

struct SectionLoadRecord {
  Eigen::MatrixXd shear, moment;  // samples x heights, N and N m
};

/// The record one sample at a time (the integrator's callback: a run need not keep its samples); the rows
/// are sized for expected_samples and trimmed (or grown) to what was added.
class SectionLoadRecorder {
 public:
  SectionLoadRecorder(const SectionLoadRows& rows, const LinearSystem& system, std::size_t expected_samples);
  void add(const Sample& s);
  SectionLoadRecord finish();

 private:
  const SectionLoadRows& rows_;
  const LinearSystem& system_;
  std::vector<std::size_t> above_;  // the point-load channels above some section (not the wave channels)
  Eigen::VectorXd u_;
  SectionLoadRecord out_;
  Eigen::Index count_ = 0;
};

}  // namespace monotower
