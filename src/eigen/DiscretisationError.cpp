#include "eigen/DiscretisationError.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

#include "core/Constants.hpp"
#include "eigen/HeaveEigen.hpp"

namespace monotower {
namespace {

int more(int n, int at_least, int limit) { return std::min(limit, n + std::max(at_least, (n + 1) / 2)); }

double relative(double t, double t_rich) {
  if (!std::isfinite(t) || !std::isfinite(t_rich) || t_rich <= 0)
    return std::numeric_limits<double>::quiet_NaN();
  return std::abs(t - t_rich) / t_rich;
}

// The base mode's coordinates in the richer space: basis functions by label (the richer basis holds
// every base function, identically scaled), sloshing modes by index (the richer set extends the base one).
Eigen::VectorXd embed(const EigenAnalysis& base, const EigenAnalysis& rich, const Mode& m, bool coupled,
                      const std::unordered_map<std::string, int>& rich_index) {
  const int qr = rich.basis().size(), qsr = coupled ? rich.sloshing().count() : 0;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(qr + qsr);
  for (int i = 0; i < base.basis().size(); ++i) {
    const auto it = rich_index.find(base.basis().label(i));
    if (it == rich_index.end()) return Eigen::VectorXd();  // not nested: fall back to the nearest period
    x[it->second] = m.weights[i];
  }
  for (Eigen::Index n = 0; coupled && n < m.sloshing.size() && n < qsr; ++n) x[qr + n] = m.sloshing[n];
  return x;
}

// The richer period of the mode that best matches base mode m: the richer eigenpairs at the base mode's
// sigma, the one with the largest mass-weighted modal assurance criterion
// (x^T B p)^2 / ((x^T B x)(p^T B p)) against the embedded base vector x.
double matched_period(const EigenAnalysis& base, const EigenAnalysis& rich, const Mode& m, bool coupled,
                      const std::unordered_map<std::string, int>& rich_index,
                      std::map<double, std::pair<EigenPairs, Eigen::MatrixXd>>& solved) {
  auto found = solved.find(m.omega);
  if (found == solved.end()) {
    Eigen::MatrixXd A, B;
    if (coupled) {
      rich.coupled_matrices(m.omega, A, B);
    } else {
      B = rich.mass_matrix(m.omega);
      A = rich.structure().stiffness;
    }
    found = solved.emplace(m.omega, std::make_pair(solve_symmetric_definite(A, B), B)).first;
  }
  const EigenPairs& p = found->second.first;
  const Eigen::MatrixXd& B = found->second.second;
  const Eigen::VectorXd x = embed(base, rich, m, coupled, rich_index);
  Eigen::Index best = 0;
  if (x.size() == p.vectors.rows()) {
    // The richer vectors are B-orthonormal (SymmetricDefinite.hpp), so p^T B p = 1 and the MACs of all of
    // them are the squares of one product V^T (B x), over the common factor x^T B x.
    const Eigen::VectorXd c = p.vectors.transpose() * (B * x);
    c.cwiseAbs2().maxCoeff(&best);
  } else {
    double best_gap = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < p.values.size(); ++j) {
      const double gap = std::abs(p.values[j] - m.omega * m.omega);
      if (gap < best_gap) best_gap = gap, best = j;
    }
  }
  const double lambda = p.values[best];
  return lambda > 0 ? 2 * kPi / std::sqrt(lambda) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

Model richer_discretisation(const Model& model) {
  Model r = model;
  auto& d = r.discretisation;
  d.basis = resolved_basis(model);
  if (d.basis == BasisKind::Paper) {
    for (int& n : d.beam_functions) n = more(n, 2, 60);
  } else {
    d.element_degree = std::min(30, d.element_degree + 2);
  }
  // The Trefftz sets converge exponentially (README, "Convergence"): a quarter more members shows their
  // error, and keeps the estimate within the cost of the analysis itself (the richer solves dominate it).
  d.internal_trefftz = std::min(200, (5 * d.internal_trefftz + 3) / 4);
  d.external_trefftz = std::min(200, (5 * d.external_trefftz + 3) / 4);
  d.heave_trefftz = std::min(200, (5 * d.heave_trefftz + 3) / 4);
  if (d.sloshing_modes > 0) d.sloshing_modes = more(d.sloshing_modes, 2, 50);
  d.quadrature_points = std::min(64, d.quadrature_points + 8);
  return r;
}

std::string richer_description(const Model& base, const Model& richer) {
  const auto &a = base.discretisation, &b = richer.discretisation;
  std::string s = resolved_basis(richer) == BasisKind::Paper
                      ? "beam_functions [" + std::to_string(b.beam_functions[0]) + ", " +
                            std::to_string(b.beam_functions[1]) + ", " + std::to_string(b.beam_functions[2]) +
                            "]"
                      : "element_degree " + std::to_string(b.element_degree);
  s += ", internal/external/heave Trefftz " + std::to_string(b.internal_trefftz) + "/" +
       std::to_string(b.external_trefftz) + "/" + std::to_string(b.heave_trefftz);
  if (a.sloshing_modes > 0) s += ", sloshing_modes " + std::to_string(b.sloshing_modes);
  s += ", quadrature_points " + std::to_string(b.quadrature_points);
  return s;
}

PeriodErrors estimate_period_errors(const EigenAnalysis& base, const std::vector<Mode>& structural,
                                    const std::vector<Mode>& coupled, double heave_period,
                                    const EigenAnalysis& rich) {
  PeriodErrors e;
  e.present = true;
  e.richer = richer_description(base.model(), rich.model());
  std::unordered_map<std::string, int> index;
  for (int i = 0; i < rich.basis().size(); ++i) index.emplace(rich.basis().label(i), i);
  std::map<double, std::pair<EigenPairs, Eigen::MatrixXd>> solved_s, solved_c;
  for (const Mode& m : structural)
    e.structural.push_back(relative(m.period, matched_period(base, rich, m, false, index, solved_s)));
  const bool sloshing = base.sloshing().count() > 0;
  for (const Mode& m : coupled)
    e.coupled.push_back(relative(m.period, matched_period(base, rich, m, sloshing, index, solved_c)));
  for (int k = 0; k < base.sloshing().count() && k < rich.sloshing().count(); ++k)
    e.sloshing.push_back(relative(base.sloshing().period(k), rich.sloshing().period(k)));
  if (std::isfinite(heave_period)) e.heave = relative(heave_period, heave_eigen(rich).period);
  return e;
}

}  // namespace monotower
