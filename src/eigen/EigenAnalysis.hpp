#pragma once
// Eigen-analysis stage: model -> geometry -> basis -> hydrodynamic constraints -> modal matrices ->
// the structural eigenperiods of (57) (each mode iterated on its own sigma^2 when M_B depends on it),
// the natural sloshing periods (63), the coupled structure-sloshing periods (58) and the heave periods (40).
#include <Eigen/Dense>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "basis/BeamBasis.hpp"
#include "eigen/SymmetricDefinite.hpp"
#include "geometry/TowerGeometry.hpp"
#include "hydro/ExternalWater.hpp"
#include "hydro/HeaveRadiation.hpp"
#include "hydro/HydroDatabase.hpp"
#include "hydro/InternalLiquid.hpp"
#include "model/Model.hpp"
#include "sloshing/SloshingModes.hpp"
#include "structure/StructuralMatrices.hpp"

namespace monotower {

struct AnalysisOptions {
  HydroLevel external = HydroLevel::Strip;
  HydroLevel internal = HydroLevel::Strip;
  int modes = 8;             // structural modes reported
  double tolerance = 1e-10;  // sigma^2 iteration: the period at the matrices of omega equals 2 pi / omega
  int max_iterations = 100;
  /// The sigma^2 iterations read A(sigma) and A33(sigma) from the database's interpolation panels instead
  /// of exact solves (sweeps and campaigns, whose samples' sigma^2 all differ; HydroDatabase.hpp).
  bool interpolated_hydro = false;
  /// The retardation kernel reads B(omega), B33(omega) from exact solves instead of the panels (slower;
  /// the tests compare the two time histories).
  bool exact_kernel = false;
};

struct Mode {
  double period = 0;                 // s
  double omega = 0;                  // rad/s
  Eigen::VectorXd weights;           // b (basis weights, m), scaled so that max |W| = 1 m with W(L) >= 0
  Eigen::VectorXd sloshing;          // beta (coupled modes only)
  double tip = 0, base = 0;          // W(L), W(0) of the scaled mode, m
  double base_tilt = 0;              // W'(0) L, m
  double sloshing_energy_share = 0;  // coupled modes: share of kinetic energy in the sloshing modes
  std::string kind;                  // "structural", "sloshing", "mixed"
  int iterations = 0;
};

/// Everything the eigen-analysis has built, kept for the later stages (state space, output).
class EigenAnalysis {
 public:
  /// hydro: the model's frequency-domain database (HydroProblem.hpp, or read from a file/cache whose key
  /// the caller checked); nullptr: a fresh one is made (panels on demand, not persisted).
  EigenAnalysis(const Model& model, AnalysisOptions options,
                std::shared_ptr<const HydroDatabase> hydro = nullptr);
  // geometry_ (and through it every stage built here) refers to model_: an EigenAnalysis stays where it
  // was built, so a copy or a move cannot leave it pointing at a moved-from model (issue 9, item 4).
  EigenAnalysis(const EigenAnalysis&) = delete;
  EigenAnalysis& operator=(const EigenAnalysis&) = delete;

  const Model& model() const { return model_; }
  const AnalysisOptions& options() const { return options_; }
  const TowerGeometry& geometry() const { return geometry_; }
  const BeamBasis& basis() const { return basis_; }
  const SloshingModes& sloshing() const { return sloshing_; }
  const StructuralMatrices& structure() const { return structure_; }
  const InternalLiquid& internal() const { return hydro_->internal(); }
  /// The database's A(omega), B(omega) (it is an ExternalWater).
  const ExternalWater& external() const { return *hydro_; }
  /// Every frequency-domain coefficient (A, B, A33, B33, limits, internal liquid): its one owner.
  const HydroDatabase& hydro() const { return *hydro_; }
  std::shared_ptr<const HydroDatabase> hydro_shared() const { return hydro_; }

  /// The database's coefficients at omega as the sigma^2 iterations read them (exact or interpolated,
  /// AnalysisOptions::interpolated_hydro).
  HydroSample hydro_at(double omega) const;
  /// The same for the heave A33, B33 (the heave iteration of (40)).
  HydroSample heave_at(double omega) const;
  /// The coefficients the retardation kernel reads at omega: the panels (or exact, exact_kernel).
  HydroSample kernel_at(double omega) const;
  /// M_B(sigma^2) = structural + internal + external added mass at omega.
  Eigen::MatrixXd mass_matrix(double omega) const;

  /// The eigenpairs of (57) / (58) at the matrices of one omega (ascending lambda = sigma^2, B-orthonormal
  /// vectors: basis weights b, then for (58) the sloshing coordinates beta).
  EigenPairs structural_pairs(double omega) const;
  EigenPairs coupled_pairs(double omega) const;
  /// The matrices of (58) at omega: [M_A 0; 0 E_A] and [M_B D^T; D E_B].
  void coupled_matrices(double omega, Eigen::MatrixXd& stiffness, Eigen::MatrixXd& mass) const;

  /// (57): structural modes, each at its own sigma^2.
  std::vector<Mode> structural_modes(int count) const;
  /// (58): coupled modes with Q_s sloshing modes, each at its own sigma^2.
  std::vector<Mode> coupled_modes(int count) const;

  /// Dry heave period T0 of (40), left side; NaN on rigid soil.
  double heave_dry_period() const;
  double heave_stiffness() const;  // k3 + quasi-static sea-water term (errata 12), N/m

  /// W(z) of a mode on the grid z (m).
  std::vector<double> deflection(const Eigen::VectorXd& weights, const std::vector<double>& z) const;

 private:
  Mode finish_mode(const Eigen::VectorXd& b, const Eigen::VectorXd& beta, double lambda,
                   int iterations) const;
  Model model_;
  AnalysisOptions options_;
  TowerGeometry geometry_;
  BeamBasis basis_;
  SloshingModes sloshing_;
  StructuralMatrices structure_;
  /// The basis at finish_mode's scaling grid z_i = L i / 2000 (2001 x Q), built on first use: every mode
  /// is scaled to max |W| = 1 on it, and evaluating the basis there once per mode was a third of a warm
  /// eigen-analysis.
  mutable std::once_flag scale_grid_once_;
  mutable Eigen::MatrixXd scale_grid_;
  std::shared_ptr<const HydroDatabase> hydro_;
};

}  // namespace monotower
