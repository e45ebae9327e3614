#pragma once
// Basis stage: the functional basis (59)-(62) of section 4.3 for W(z) = sum_k b_k xi_k(z).
// Order: {1, z} (only on elastic soil), then n1 functions of set (59) on (l2, L),
// n2 of set (60) on (h1, l2) and n3 of set (61) on (0, h1), Legendre degree k = 0..n-1.
// Every function is C1 on (0, L), with second-derivative jumps at h1 and l2 only, and is scaled
// so that max |xi_k| = 1 on [0, L]: the weights b_k are in metres.
// Errata 3: (61) continues linearly with (z - h1) (first-derivative continuity at h1 needs it).
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "model/Model.hpp"

namespace monotower {

/// Legendre P_k(a), P_k'(a), P_k''(a) by the recurrences printed under (59).
void legendre(int k, double a, double& p, double& dp, double& ddp);

class BeamBasis {
 public:
  enum class Kind { Constant, Linear, Set59, Set60, Set61 };
  struct Function {
    Kind kind;
    int degree;    // Legendre degree k (sets 59-61)
    double scale;  // 1 / max |xi| on [0, L]
  };

  explicit BeamBasis(const Model& model);

  int size() const { return static_cast<int>(functions_.size()); }  // Q
  const Function& function(int i) const { return functions_[static_cast<std::size_t>(i)]; }
  /// xi_i(z), xi_i'(z), xi_i''(z) (right limit of xi'' at h1, l2).
  void evaluate(int i, double z, double& v, double& d1, double& d2) const;
  /// All Q values (and first, second derivatives) at z.
  void evaluate_all(double z, Eigen::VectorXd& v, Eigen::VectorXd& d1, Eigen::VectorXd& d2) const;
  /// The same into arrays of size Q (one Legendre recurrence per set: O(Q) per point).
  void evaluate_all(double z, double* v, double* d1, double* d2) const;
  /// W(z) = sum b_k xi_k(z).
  double deflection(const Eigen::VectorXd& b, double z) const;
  double slope(const Eigen::VectorXd& b, double z) const;
  /// "1", "z", "xi59_k", "xi60_k", "xi61_k".
  std::string label(int i) const;
  /// A one-paragraph description for output files.
  std::string description() const;

  double length() const { return L_; }
  double caisson_height() const { return l2_; }
  double shaft_bottom() const { return h1_; }

 private:
  void raw(const Function& f, double z, double& v, double& d1, double& d2) const;
  double L_, l2_, h1_;
  std::vector<Function> functions_;
};

}  // namespace monotower
