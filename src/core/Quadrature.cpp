#include "core/Quadrature.hpp"

#include <cmath>
#include <map>
#include <mutex>
#include <utility>

namespace monotower {

double QuadratureRule::integrate(const std::function<double(double)>& f) const {
  double s = 0;
  for (std::size_t i = 0; i < nodes.size(); ++i) s += weights[i] * f(nodes[i]);
  return s;
}

namespace {
void solve_gauss_legendre(int n, std::vector<double>& x, std::vector<double>& w) {
  x.assign(static_cast<std::size_t>(n), 0.0);
  w.assign(static_cast<std::size_t>(n), 0.0);
  const double pi = 3.14159265358979323846;
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double z = std::cos(pi * (i + 0.75) / (n + 0.5)), dp = 1;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      if (n == 1) p0 = 1;
      dp = n * (z * p1 - p0) / (z * z - 1);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) break;
    }
    // recompute derivative at the converged root
    double p0 = 1, p1 = z;
    for (int k = 2; k <= n; ++k) {
      const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
      p0 = p1;
      p1 = p2;
    }
    dp = n * (z * p1 - p0) / (z * z - 1);
    x[static_cast<std::size_t>(i)] = -z;
    x[static_cast<std::size_t>(n - 1 - i)] = z;
    w[static_cast<std::size_t>(i)] = w[static_cast<std::size_t>(n - 1 - i)] = 2 / ((1 - z * z) * dp * dp);
  }
}
}  // namespace

void gauss_legendre(int n, std::vector<double>& x, std::vector<double>& w) {
  // Solved once per n in a process (the Newton iterations were a fifth of a warm eigen-analysis, which
  // builds its composite rules again for every model); the same numbers, read back.
  static std::mutex mutex;
  static std::map<int, std::pair<std::vector<double>, std::vector<double>>> solved;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = solved.find(n);
  if (it == solved.end()) {
    std::pair<std::vector<double>, std::vector<double>> r;
    solve_gauss_legendre(n, r.first, r.second);
    it = solved.emplace(n, std::move(r)).first;
  }
  x = it->second.first;
  w = it->second.second;
}

QuadratureRule composite_gauss(double a, double b, const std::vector<double>& breakpoints,
                               int points_per_piece, double max_piece) {
  QuadratureRule q;
  if (!(b > a)) return q;
  std::vector<double> cuts{a};
  for (double z : breakpoints)
    if (z > a + 1e-12 && z < b - 1e-12) cuts.push_back(z);
  cuts.push_back(b);
  std::vector<double> x, w;
  gauss_legendre(points_per_piece, x, w);
  q.nodes.reserve(x.size() * (cuts.size() - 1));
  q.weights.reserve(x.size() * (cuts.size() - 1));
  for (std::size_t i = 1; i < cuts.size(); ++i) {
    const double len = cuts[i] - cuts[i - 1];
    const int sub = std::max(1, static_cast<int>(std::ceil(len / max_piece - 1e-9)));
    for (int s = 0; s < sub; ++s) {
      const double za = cuts[i - 1] + len * s / sub, zb = cuts[i - 1] + len * (s + 1) / sub;
      const double c = 0.5 * (za + zb), h = 0.5 * (zb - za);
      for (std::size_t k = 0; k < x.size(); ++k) {
        q.nodes.push_back(c + h * x[k]);
        q.weights.push_back(h * w[k]);
      }
    }
  }
  return q;
}

}  // namespace monotower
