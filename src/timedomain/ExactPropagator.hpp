#pragma once
// ExactPropagator: the exact solution of a linear time-invariant system x' = A x + B u(t) between two
// times, for loads u_k given exactly as pieces a + b s + c sin(omega s) + d cos(omega s) (LoadSignal).
// Over a step of length h inside which every load stays on one piece,
//   x(t + h) = e^{A h} x(t) + Gamma(h) z(t),
// where z = [a + b s, b, c sin(omega s) + d cos(omega s), c cos(omega s) - d sin(omega s)] per load is the
// state of the exogenous generator z' = S z (u_k = z_1 + z_3) and [[e^{A h}, Gamma(h)], [0, e^{S h}]] =
// exp([[A, B E], [0, S]] h): the augmented-matrix method (Van Loan 1978, "Computing integrals involving
// the matrix exponential", IEEE TAC 23(3); toolchain.md), with Eigen's scaling-and-squaring Pade exp()
// (unsupported/Eigen/MatrixFunctions). Steps are broken at every piece boundary, so a jump in the load
// costs nothing in accuracy. The pair (e^{A h}, Gamma(h)) is computed once per distinct h (lengths equal
// to 1e-12 of the time are one) and reused.
#include <Eigen/Core>
#include <map>
#include <vector>

#include "timedomain/LoadSignal.hpp"

namespace monotower {

class ExactPropagator {
 public:
  /// A: N x N, B: N x p, loads: p exact signals (InputError if one is a general callable).
  ExactPropagator(Eigen::MatrixXd A, Eigen::MatrixXd B, std::vector<LoadSignal> loads);
  /// x(t_from + h) from x = x(t_from), h > 0, broken at the loads' piece boundaries inside. Pass the
  /// same h for every step of a uniform grid (not differences of rounded sample times): the state then
  /// sits at exactly k h after k steps and one exponential serves the whole run.
  void advance(Eigen::VectorXd& x, double t_from, double h);
  /// Distinct step lengths exponentiated so far.
  long exponentials() const { return static_cast<long>(cache_.size()); }
  long steps() const { return steps_; }

 private:
  struct StepMatrices {
    Eigen::MatrixXd Phi, Gamma;
  };
  const StepMatrices& matrices(double h, double tol);
  void step(Eigen::VectorXd& x, double t, double h, double tol);
  /// The first boundary t0 + i dt > t of a grid (i < count), else infinity.
  static double next_grid_point(const LoadSignal::Grid& g, double t);
  Eigen::MatrixXd A_, B_;
  std::vector<LoadSignal> loads_;
  std::vector<double> breaks_;           // sorted piece boundaries of the piecewise loads
  std::vector<LoadSignal::Grid> grids_;  // the distinct grids of the uniform_samples loads
  std::vector<Eigen::Index> offset_;     // load k's generator states start at offset_[k] of z
  Eigen::Index width_ = 0;               // generator states: 2 per load, 4 with a sine/cosine part
  std::map<double, StepMatrices> cache_;
  Eigen::VectorXd z_, tmp_;
  long steps_ = 0;
};

}  // namespace monotower
