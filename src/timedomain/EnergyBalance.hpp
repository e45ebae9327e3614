#pragma once
// EnergyBalance: the energy bookkeeping of M q'' + C q' + K q + f_rad = f,
//   kinetic T = 1/2 q'^T M q',  potential V = 1/2 q^T K q,
//   dissipated D(t) = int_0^t q'^T C q' dt,  radiated R(t) = int_0^t q'^T f_rad dt,
//   work of the loads W(t) = int_0^t q'^T f dt,
// so that T + V + D + R = T(0) + V(0) + W  (residual() -> 0 up to the quadrature error).
//
// Takes:  M, K, C (C may be empty); then, in increasing time, points (t, q, q', f_rad, f), e.g.
//         from each output sample or each accepted step (f_rad, f: generalised, n entries; empty
//         means zero).
// Gives:  the current T, V, D, R, W, the initial energy and the balance residual. The integrals
//         use the trapezoid rule between consecutive points (error O(h^2 omega^2) per unit time).
#include <Eigen/Core>

namespace monotower {

double kinetic_energy(const Eigen::MatrixXd& M, const Eigen::VectorXd& qd);
double potential_energy(const Eigen::MatrixXd& K, const Eigen::VectorXd& q);

class EnergyBalance {
 public:
  EnergyBalance(Eigen::MatrixXd M, Eigen::MatrixXd K, Eigen::MatrixXd C = {});
  /// The first call sets the initial energy; later calls must come in increasing time.
  void add(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& f_rad = {},
           const Eigen::VectorXd& f_ext = {});

  double time() const { return t_; }
  double kinetic() const { return kinetic_; }
  double potential() const { return potential_; }
  double mechanical() const { return kinetic_ + potential_; }
  double dissipated() const { return dissipated_; }  ///< by C
  double radiated() const { return radiated_; }      ///< by f_rad
  double work() const { return work_; }              ///< done by f
  double initial() const { return initial_; }
  /// T + V + D + R - (E0 + W); relative_residual divides by max(E0 + |W|, tiny).
  double residual() const;
  double relative_residual() const;

 private:
  Eigen::MatrixXd M_, K_, C_;
  bool started_ = false;
  double t_ = 0.0, kinetic_ = 0.0, potential_ = 0.0, dissipated_ = 0.0, radiated_ = 0.0, work_ = 0.0;
  double initial_ = 0.0, abs_work_ = 0.0;
  double p_diss_ = 0.0, p_rad_ = 0.0, p_ext_ = 0.0;  // powers at the last point
};

}  // namespace monotower
