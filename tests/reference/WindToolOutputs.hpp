#pragma once
// @file WindToolOutputs.hpp
// @brief Test support (includes nothing from src/): the numbers the wind tools print, read from their own
//        output files kept under tests/data/ (README there gives source, commit and licence).
//   BModes .out: blocks "-------- Mode No.   k  (freq = 0.24429E+00 Hz)", a header, then rows span_loc,
//     s-s disp, s-s slope, f-a disp, f-a slope, twist; a mode is side-side, fore-aft or twist by which of
//     max|s-s disp|, max|f-a disp| and max|twist| (rad, times `twist_scale` metres) is largest (1 m: a twist mode turns
//     the sections by more radians than it moves them in metres; BModes' bending modes carry little twist).
//   OpenFAST .lin: "A: n x n" followed by n rows of the state matrix; the natural frequencies are
//     |lambda| / (2 pi) of its eigenvalues (an undamped-like measure, 1 % structural damping moves it by
//     5e-5), each pair assigned to the state whose displacement entry dominates its eigenvector.
#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace reference {

struct BmodesMode {
  double frequency = 0;  // Hz
  char kind = '?';       // 's' side-side, 'f' fore-aft, 't' twist
};

inline std::vector<BmodesMode> bmodes_out_modes(const std::string& path, double twist_scale) {
  std::ifstream in(path);
  std::vector<BmodesMode> modes;
  std::string line;
  double ss = 0, fa = 0, tw = 0;
  const auto close = [&] {
    if (modes.empty()) return;
    modes.back().kind = (tw * twist_scale > std::max(ss, fa)) ? 't' : (ss > fa ? 's' : 'f');
  };
  while (std::getline(in, line)) {
    const auto at = line.find("(freq = ");
    if (at != std::string::npos) {
      close();
      BmodesMode m;
      m.frequency = std::stod(line.substr(at + 8));
      modes.push_back(m);
      ss = fa = tw = 0;
      continue;
    }
    std::istringstream s(line);
    double c[6];
    if (!modes.empty() && (s >> c[0] >> c[1] >> c[2] >> c[3] >> c[4] >> c[5])) {
      ss = std::max(ss, std::abs(c[1])), fa = std::max(fa, std::abs(c[3])), tw = std::max(tw, std::abs(c[5]));
    }
  }
  close();
  return modes;
}

/// The first `count` frequencies of one kind, ascending as the file lists them.
inline std::vector<double> bmodes_frequencies(const std::vector<BmodesMode>& modes, char kind, int count) {
  std::vector<double> f;
  for (const auto& m : modes)
    if (m.kind == kind && static_cast<int>(f.size()) < count) f.push_back(m.frequency);
  return f;
}

/// The state matrix A of an OpenFAST .lin file.
inline Eigen::MatrixXd lin_state_matrix(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("A:", 0) == 0) break;
  std::istringstream h(line.substr(2));
  int n = 0, m = 0;
  std::string x;
  h >> n >> x >> m;
  Eigen::MatrixXd A(n, m);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) in >> A(i, j);
  return A;
}

/// |lambda| / (2 pi) of the eigenpair of A whose eigenvector's displacement part (the first n/2 states)
/// is dominated by `state` (0-based), the largest such share over all pairs.
inline double lin_frequency_of_state(const Eigen::MatrixXd& A, int state) {
  // Eigenvalues only (Eigen's eigenvector path trips GCC 12's -Wuse-after-free in its own headers), then
  // each eigenvector by one inverse-iteration solve of (A - lambda 1) x = b, lambda moved off by 1e-10.
  const Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
  const Eigen::Index n = A.rows() / 2;
  const Eigen::MatrixXcd Ac = A.cast<std::complex<double>>();
  const Eigen::VectorXcd b = Eigen::VectorXcd::Ones(A.rows());
  double best = -1, f = 0;
  for (Eigen::Index k = 0; k < A.rows(); ++k) {
    const std::complex<double> lambda = es.eigenvalues()(k);
    if (lambda.imag() <= 0) continue;
    const std::complex<double> shift = lambda * (1.0 + 1e-10);
    Eigen::MatrixXcd S = Ac;
    S.diagonal().array() -= shift;
    const Eigen::VectorXcd v = S.partialPivLu().solve(b).head(n);
    const double share = std::abs(v(state)) / v.norm();
    if (share > best) best = share, f = std::abs(lambda) / (2 * M_PI);
  }
  return f;
}

}  // namespace reference
