#include "eigen/EigenAnalysis.hpp"

#include <cmath>
#include <limits>

#include "core/Constants.hpp"
#include "core/Errors.hpp"
#include "core/IndependentJobs.hpp"
#include "eigen/SymmetricDefinite.hpp"
#include "hydro/HydroFactory.hpp"
#include "hydro/HydroProblem.hpp"

namespace monotower {
namespace {

// Mode k of a generalised eigenproblem whose matrices depend on omega, iterated on its own sigma^2 until
// the period at the matrices of omega equals 2 pi / omega to `tolerance` relative (eqs. 57, 58 are
// nonlinear in sigma^2 through the external added mass). `solve(omega)` gives the eigenpairs at the
// matrices of that omega. The fixed point omega = g(omega) = sqrt(lambda_k(omega)) is found by the secant
// method on f = g - omega (superlinear; the plain iteration omega <- g(omega) converges linearly with the
// small factor |g'|), falling back to the plain step when the secant step is not finite or moves further
// than ten plain steps. Each step costs one A(omega): 3-4 per mode instead of 5-6 (tools/bench_eigen.sh).
template <class Solve>
int iterate_mode(int k, bool dependent, const AnalysisOptions& o, const char* what, const Solve& solve,
                 double& lam, Eigen::VectorXd& x) {
  if (!dependent) return 0;
  double w_prev = 0, f_prev = 0;
  double w = std::sqrt(std::max(lam, 1e-12));
  for (int it = 1; it <= o.max_iterations; ++it) {
    EigenPairs p = solve(w);
    lam = p.values[k];
    x = p.vectors.col(k);
    const double g = std::sqrt(std::max(lam, 1e-12));
    // periods 2 pi / w (input) and 2 pi / g (output) agree to the tolerance
    if (std::abs(g - w) <= o.tolerance * w) return it;
    const double f = g - w;
    double next = g;  // the plain step
    if (it > 1 && f != f_prev) {
      const double secant = w - f * (w - w_prev) / (f - f_prev);
      if (std::isfinite(secant) && secant > 0 && std::abs(secant - w) <= 10 * std::abs(f)) next = secant;
    }
    w_prev = w, f_prev = f;
    w = next;
  }
  throw NumericalError(std::string(what) + " mode " + std::to_string(k + 1) +
                       ": the sigma^2 iteration did not converge in " + std::to_string(o.max_iterations) +
                       " iterations");
}
// A period that is not a finite positive number is a numerical failure, never a result (issue 18): sigma^2
// <= 0 or NaN means the stiffness is singular or indefinite (a buckled tower: the axial compression N(z)
// or the top body's weight beats the bending stiffness) or the matrices hold a non-finite entry.
void check_eigenvalue(const Model& m, const char* what, int k, double lambda) {
  if (std::isfinite(lambda) && lambda > 0) return;
  throw NumericalError(m.source_file + ": " + what + " mode " + std::to_string(k + 1) +
                       ": sigma^2 = " + std::to_string(lambda) +
                       (std::isfinite(lambda)
                            ? " <= 0: the stiffness matrix is singular or indefinite (gravity, top_body mass "
                              "and centre_of_gravity against the bending stiffness: the tower buckles)"
                            : ": a non-finite entry in the modal matrices (check the model's numbers)"));
}

}  // namespace

EigenAnalysis::EigenAnalysis(const Model& model, AnalysisOptions options,
                             std::shared_ptr<const HydroDatabase> hydro)
    : model_(model),
      options_(std::move(options)),
      geometry_(model_),
      basis_(model_),
      sloshing_(geometry_, model_.has_liquid() ? model_.discretisation.sloshing_modes : 0),
      structure_(assemble_structure(geometry_, basis_)) {
  hydro_ = hydro ? std::move(hydro) : make_hydro_database(model_, options_.external, options_.internal);
}

HydroSample EigenAnalysis::hydro_at(double omega) const {
  return options_.interpolated_hydro ? hydro_->interpolated(omega) : hydro_->horizontal(omega);
}

HydroSample EigenAnalysis::kernel_at(double omega) const {
  return options_.exact_kernel ? hydro_->sample(omega) : hydro_->interpolated(omega);
}

HydroSample EigenAnalysis::heave_at(double omega) const {
  return options_.interpolated_hydro ? hydro_->interpolated(omega) : hydro_->heave(omega);
}

Eigen::MatrixXd EigenAnalysis::mass_matrix(double omega) const {
  Eigen::MatrixXd m = structure_.mass + hydro_->internal().added_mass;
  if (model_.has_sea()) m += hydro_at(omega).A;
  return m;
}

Mode EigenAnalysis::finish_mode(const Eigen::VectorXd& b, const Eigen::VectorXd& beta, double lambda,
                                int iterations) const {
  Mode m;
  m.omega = std::sqrt(std::max(lambda, 0.0));
  m.period = lambda > 0 ? 2 * kPi / m.omega : std::numeric_limits<double>::infinity();
  m.iterations = iterations;
  // Scale: max |W| = 1 m on a fine grid, W(L) >= 0.
  const double L = model_.tower.length;
  constexpr int kGrid = 2000;
  std::call_once(scale_grid_once_, [&] {
    scale_grid_.resize(kGrid + 1, basis_.size());
    Eigen::VectorXd v, d1, d2;
    for (int i = 0; i <= kGrid; ++i) {
      basis_.evaluate_all(L * i / kGrid, v, d1, d2);
      scale_grid_.row(i) = v.transpose();
    }
  });
  const Eigen::VectorXd W = scale_grid_ * b;
  double wmax = 0, wsign = 1;
  for (int i = 0; i <= kGrid; ++i) {
    const double w = W(i);
    if (std::abs(w) > wmax) wmax = std::abs(w), wsign = w;
  }
  double scale = wmax > 0 ? 1.0 / wmax : 1.0;
  const double tip = basis_.deflection(b, L);
  if ((tip != 0 ? tip : wsign) < 0) scale = -scale;
  m.weights = b * scale;
  m.sloshing = beta * scale;
  m.tip = basis_.deflection(m.weights, L);
  m.base = basis_.deflection(m.weights, 0.0);
  m.base_tilt = basis_.slope(m.weights, 0.0) * L;
  m.kind = "structural";
  return m;
}

EigenPairs EigenAnalysis::structural_pairs(double omega) const {
  return solve_symmetric_definite(structure_.stiffness, mass_matrix(omega));
}

void EigenAnalysis::coupled_matrices(double omega, Eigen::MatrixXd& A, Eigen::MatrixXd& B) const {
  const int q = basis_.size(), qs = sloshing_.count(), n = q + qs;
  // eq. (58): [M_A 0; 0 E_A] - sigma^2 [M_B D^T; D E_B]
  A = Eigen::MatrixXd::Zero(n, n);
  B = Eigen::MatrixXd::Zero(n, n);
  A.topLeftCorner(q, q) = structure_.stiffness;
  B.topLeftCorner(q, q) = mass_matrix(omega);
  if (qs == 0) return;
  A.bottomRightCorner(qs, qs) = sloshing_.stiffness_diagonal().asDiagonal();
  B.bottomLeftCorner(qs, q) = hydro_->internal().coupling;
  B.topRightCorner(q, qs) = hydro_->internal().coupling.transpose();
  B.bottomRightCorner(qs, qs) = sloshing_.mass_diagonal().asDiagonal();
}

EigenPairs EigenAnalysis::coupled_pairs(double omega) const {
  Eigen::MatrixXd A, B;
  coupled_matrices(omega, A, B);
  return solve_symmetric_definite(A, B);
}

std::vector<Mode> EigenAnalysis::structural_modes(int count) const {
  const int q = basis_.size();
  count = std::min(count, q);
  std::vector<Mode> modes;
  // Start every mode from the matrices at the first mode's strip estimate; then iterate mode k on its
  // own sigma^2 (eq. 57 is nonlinear in sigma^2 through the external added mass).
  const bool dependent = model_.has_sea() && hydro_->level() != HydroLevel::Strip;
  EigenPairs first = structural_pairs(1.0);
  modes.resize(static_cast<std::size_t>(std::max(count, 0)));
  run_independent(count, [&](int k) {
    double lam = first.values[k];
    Eigen::VectorXd b = first.vectors.col(k);
    const int it = iterate_mode(
        k, dependent, options_, "structural (57)", [&](double w) { return structural_pairs(w); }, lam, b);
    check_eigenvalue(model_, "structural (57)", k, lam);
    modes[static_cast<std::size_t>(k)] = finish_mode(b, Eigen::VectorXd(), lam, it);
  });
  return modes;
}

std::vector<Mode> EigenAnalysis::coupled_modes(int count) const {
  const int q = basis_.size(), qs = sloshing_.count();
  if (qs == 0) return structural_modes(count);
  const int n = q + qs;
  count = std::min(count, n);
  const bool dependent = model_.has_sea() && hydro_->level() != HydroLevel::Strip;
  EigenPairs first = coupled_pairs(1.0);
  std::vector<Mode> modes(static_cast<std::size_t>(std::max(count, 0)));
  run_independent(count, [&](int k) {
    Eigen::MatrixXd A, B;  // each mode (thread) its own matrices
    double lam = first.values[k];
    Eigen::VectorXd x = first.vectors.col(k);
    const int it = iterate_mode(
        k, dependent, options_, "coupled (58)",
        [&](double w) {
          coupled_matrices(w, A, B);
          return solve_symmetric_definite(A, B);
        },
        lam, x);
    check_eigenvalue(model_, "coupled (58)", k, lam);
    coupled_matrices(std::sqrt(std::max(lam, 1e-12)), A, B);
    Mode m = finish_mode(x.head(q), x.tail(qs), lam, it);
    // Kinetic-energy share of the sloshing block: x^T B x split into structure, sloshing and coupling;
    // the coupling term is shared equally (README: classification rule).
    const Eigen::VectorXd b = x.head(q), beta = x.tail(qs);
    const double es = b.dot(B.topLeftCorner(q, q) * b), el = beta.dot(B.bottomRightCorner(qs, qs) * beta);
    const double ec = 2 * beta.dot(B.bottomLeftCorner(qs, q) * b);
    const double total = es + el + ec;
    m.sloshing_energy_share = total != 0 ? (el + 0.5 * ec) / total : 0;
    m.kind = m.sloshing_energy_share >= 0.9 ? "sloshing"
                                            : (m.sloshing_energy_share <= 0.1 ? "structural" : "mixed");
    modes[static_cast<std::size_t>(k)] = m;
  });
  return modes;
}

double EigenAnalysis::heave_stiffness() const {
  if (!model_.soil.heaves()) return std::numeric_limits<double>::infinity();
  double k = structure_.soil.vertical;
  if (model_.has_sea()) {
    // Errata 12: lifting the bottom-standing tower lowers the pressure on its upward-facing area
    // pi (r2^2 - r3^2), a destabilising force; "paper" keeps the printed restoring sign of (16).
    const double r2 = geometry_.r2(), r3 = geometry_.r3();
    const double hs =
        kPi * model_.environment.water_density * model_.environment.gravity * (r2 * r2 - r3 * r3);
    k += model_.physics.heave_hydrostatic == HeaveHydrostatic::Paper ? hs : -hs;
  }
  return k;
}

double EigenAnalysis::heave_dry_period() const {
  if (!model_.soil.heaves()) return std::numeric_limits<double>::quiet_NaN();
  const double mass = geometry_.heave_mass();
  return 2 * kPi / std::sqrt(heave_stiffness() / mass);  // eq. (40), left side
}

std::vector<double> EigenAnalysis::deflection(const Eigen::VectorXd& weights,
                                              const std::vector<double>& z) const {
  std::vector<double> w;
  w.reserve(z.size());
  for (double s : z) w.push_back(basis_.deflection(weights, s));
  return w;
}

}  // namespace monotower
