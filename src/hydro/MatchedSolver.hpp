#pragma once
// Hydrodynamic-constraint stage: the two-subdomain ("matched") Trefftz solution of the external sea-water
// problems, horizontal (m = 1) and heave (m = 0), the default (README, "Decisions"). MatchedSolver.cpp
// opens with the method.
#include <Eigen/Dense>
#include <complex>
#include <functional>
#include <vector>

#include "geometry/TowerGeometry.hpp"
#include "hydro/TrefftzGalerkin.hpp"

namespace monotower {
namespace trefftz {

/// Solves A X = rhs (the matched systems) after row and column equilibration by column-pivoted QR;
/// condition = |R_00| / |R_nn| of the factorisation.
Eigen::MatrixXcd equilibrated_solve(const Eigen::MatrixXcd& A, const Eigen::MatrixXcd& rhs,
                                    double& condition);

/// Two-subdomain Trefftz solution ("matched"), for a caisson of constant radius r2 on 0 < z < l2 whose roof
/// (r1 < r < r2, z = l2 < d) carries a tower R_e(z) <= r2. Region I (r > r2, 0 < z < d): the exterior
/// functions of FunctionSet normalised at r2. Region II (R_e(z) < r < r2, l2 < z < d): the layer
/// eigenfunctions Y_l(z - l2) of depth h = d - l2 (Y_l' = 0 on the roof) times both radial kinds
/// (J_m, Y_m for the propagating layer mode, r/r2 and ra/r for the rigid lid, I_m/I_m(r2) and K_m/K_m(ra)
/// otherwise; ra = min R_e above l2), plus a particular solution that carries the roof data. Matching on
/// r = r2 (continuity projected on Y_l, radial flux on 0 < z < d projected on Z_j, with the caisson-wall data
/// below l2) and the tower-wall condition projected on Y_l R_e dz. Unlike the single-domain sum (66a), whose
/// expansion about the axis converges only for r > r2 (the roof edge is a 270-degree corner), this converges
/// like the eigenfunction-matching reference solvers, with well-conditioned systems.
class MatchedSolver {
 public:
  /// True when the geometry has the shape above (otherwise the single-domain method applies).
  static bool applicable(const TowerGeometry& geometry);
  /// q: region-I evanescent terms (q + 1 functions); region II gets max(8, round((q + 1) h / d)).
  /// `extra_breakpoints`: heights where appended wall data jump (ExtraFields.hpp), added to the wall rules.
  MatchedSolver(const TowerGeometry& geometry, int order, Surface surface, double omega, int q, int points,
                double max_piece, std::vector<double> extra_breakpoints = {});
  /// Fills out[i], i = 0..modes-1, with the wall data times stretch at height z (W_i(z) for the horizontal
  /// problem, -R_e'(z) for heave).
  using WallData = std::function<void(double z, double* out)>;
  struct Result {
    Eigen::MatrixXcd coefficients;         // [alpha (region I); beta; gamma (region II)] x modes
    Eigen::VectorXd roof_scale;            // s_i: roof data s_i q_m(r), q_1 = -r, q_0 = 1
    Eigen::MatrixXcd form;                 // F_ik = \int_Gamma phi_k g_i r dl
    Eigen::VectorXcd far_field_amplitude;  // a_k: phi_k -> a_k Z_0(z) H_m(K r)
    double residual = 0, condition = 0;
    Eigen::VectorXd boundary_error;  // walls (the roof is exact), as for the single-domain solution
  };
  Result solve(const WallData& wall, int modes, const Eigen::VectorXd& roof_scale) const;
  /// phi_k on the wetted wall at height z (r = R_e(z, side); region I below l2, region II above).
  std::complex<double> wall_potential(const Result& result, int mode, double z, Side side) const;
  int region1() const { return exterior_.size(); }
  int region2() const { return layer_.size(); }
  const FunctionSet& exterior() const { return exterior_; }
  /// The layer functions of region II (depth d - l2, z measured from the roof: Y_l(z - l2)).
  const FunctionSet& layer() const { return layer_; }
  /// The two radial kinds F_l, G_l of region II and their derivatives at r, l = 0..region2()-1.
  void layer_radial(double r, double* F, double* dF, double* G, double* dG) const;

 private:
  void particular(double r, double z, double& p, double& pr, double& pz) const;
  const TowerGeometry& geometry_;
  int m_, points_;
  Surface surface_;
  double omega_, K_ = 0, d_, l2_, h_, r1_, r2_, ra_, max_piece_;
  std::vector<double> extra_breaks_;
  FunctionSet exterior_, layer_;
  bool prop0_ = false;
  double nF0_ = 1, nG0_ = 1;
  std::vector<double> ie_ref_, ke_ref_;
};
}  // namespace trefftz

}  // namespace monotower
