#pragma once
// HydroDatabase: the one owner of a model's frequency-domain hydrodynamics (issue 10). It holds
//   A(omega), B(omega) (Q x Q), A(0), A(inf), the heave A33(omega), B33(omega), A33(inf), and the
// internal-liquid matrices (A^int, D), and is what every consumer reads: the sigma^2 iterations of
// (57), (58), (40), the retardation kernel and its state-space fit, `hydro`, `hydro-profile`, the outputs.
// It is an ExternalWater, so the eigen and state-space stages use it in place of the solver.
//
// Two ways to read it, each deterministic whatever was asked before (so threads, shards and a warm cache
// give the same numbers bit for bit):
//   sample(omega)        the exact coefficients at omega: a fresh solve, kept (a later query of the same
//                        omega, e.g. a warm run of the same model, reads it back). The eigen-analysis of
//                        one model uses this: its cold cost is that of the solves it needs, no more
//                        (horizontal(omega) and heave(omega) solve only their own part).
//   interpolated(omega)  from interpolation panels built on demand. Consumers that need many frequencies
//                        (the retardation kernel, `hydro`, sweeps and campaigns, whose sigma^2 differ per
//                        sample) use this.
// Panels: omega in [omega_min, omega_min 2^octaves] is cut into octaves [w0 2^o, w0 2^(o+1)]; an octave is
// built the first time a query falls in it, at the Chebyshev extreme points x_j = cos(pi j / (n - 1)) of
// nested sets n = 9, 17, 33 (each set reuses the solves of the previous one, the new nodes solved on two
// threads), with barycentric interpolation between them (Berrut & Trefethen 2004, "Barycentric Lagrange
// interpolation", SIAM Review 46(3), eq. 5.2). A set is accepted when its Chebyshev coefficients have
// decayed (Trefethen, "Approximation Theory and Approximation Practice", 2013, ch. 8: for an analytic
// function the last coefficients bound the interpolation error): the last two, in Frobenius norm, are
// below the tolerance times the panel's scale,
//   A, A33:  |c_{n-1}| + |c_{n-2}| <= tol_added_mass max_nodes |A|_F                      (1e-9)
//   B, B33:  |c_{n-1}| + |c_{n-2}| <= tol_damping max(max_nodes |B|_F, floor max_nodes omega |A|_F)
//                                                                                     (1e-7, floor 1e-3)
// (the damping floor: where B << omega A, at high frequencies, B decays like exp(-2 K d) and carries only
// rounding noise). An octave whose 33 points do not pass is halved (at most max_splits times).
// tests/test_hydro_database.cpp checks the interpolant against fresh solves between the nodes.
// Thread safe: an octave is built once (other threads wait for it); different octaves in parallel.
#include <Eigen/Dense>
#include <functional>
#include <future>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "hydro/ExternalWater.hpp"
#include "hydro/InternalLiquid.hpp"

namespace monotower {

/// The coefficients at one frequency (an exact sample may hold only one part: A, B empty when its
/// horizontal part was not solved, a33, b33 NaN when its heave part was not).
struct HydroSample {
  double omega = 0;   // rad/s
  Eigen::MatrixXd A;  // Q x Q, kg
  Eigen::MatrixXd B;  // Q x Q, kg/s
  double a33 = 0;     // kg
  double b33 = 0;     // kg/s
};

/// One interpolation panel: samples at the Chebyshev extreme points of [lo, hi] in omega order lo..hi
/// (node j at omega = (lo + hi)/2 - (hi - lo)/2 cos(pi j / (n - 1)), n = nodes.size()).
struct HydroPanel {
  double lo = 0, hi = 0;
  std::vector<HydroSample> nodes;
};

struct HydroDatabaseOptions {
  int first_nodes = 9, max_nodes = 33;  // nested Chebyshev sets 9, 17, 33
  double omega_min = 1.0 / 64;          // rad/s
  int octaves = 14;                     // omega_max = omega_min 2^octaves = 256 rad/s
  double tol_added_mass = 1e-9, tol_damping = 1e-7, floor_damping = 1e-3;
  int max_splits = 3;
  double omega_max() const;
};

/// The fixed (frequency-independent) part, computed once. The three limits are solved when first asked
/// for (an eigen-analysis needs none of them): empty / NaN until then.
struct HydroLimits {
  HydroLevel level = HydroLevel::None;  // external level
  int q = 0;                            // basis size Q
  Eigen::MatrixXd added_mass_zero;      // A(0), kg
  Eigen::MatrixXd added_mass_infinity;  // A(inf), kg
  bool heave = false;                   // heave coefficients present (Trefftz, sea, elastic soil)
  double heave_added_mass_infinity = std::numeric_limits<double>::quiet_NaN();  // A33(inf), kg
  bool frequency_dependent = true;  // false: A constant, B = 0 (strip, no sea): no solves
  InternalLiquid internal;
};

class HydroDatabase final : public ExternalWater {
 public:
  /// Fresh solves at one omega > 0 (the producer; called from several threads): the horizontal A, B
  /// (a33, b33 ignored) and the heave A33, B33 (nullptr without heave); `limits` fills A(0), A(inf),
  /// A33(inf) of a HydroLimits.
  struct Solver {
    std::function<HydroSample(double)> horizontal;
    std::function<std::pair<double, double>(double)> heave;
    std::function<void(HydroLimits&)> limits;
  };
  /// make_solver is called once, at the first fresh solve (a database loaded from a file that holds
  /// every query never builds one).
  HydroDatabase(std::string inputs, HydroLimits limits, std::function<Solver()> make_solver,
                HydroDatabaseOptions options = {});

  // ExternalWater: the exact coefficients (sample).
  HydroLevel level() const override { return limits_.level; }
  Eigen::MatrixXd added_mass(double omega) const override { return sample(omega).A; }
  Eigen::MatrixXd damping(double omega) const override { return sample(omega).B; }
  Eigen::MatrixXd added_mass_zero() const override { return complete_limits().added_mass_zero; }
  Eigen::MatrixXd added_mass_infinity() const override { return complete_limits().added_mass_infinity; }

  /// Exact A, B, A33, B33 at omega > 0 (kept); omega = +inf gives A(inf), A33(inf), B = 0.
  HydroSample sample(double omega) const { return exact(omega, true, true); }
  /// Exact A, B only / A33, B33 only (the other part may be missing from the result).
  HydroSample horizontal(double omega) const { return exact(omega, true, false); }
  HydroSample heave(double omega) const { return exact(omega, false, true); }
  /// The same from the interpolation panels (outside [omega_min, omega_max]: sample).
  HydroSample interpolated(double omega) const;
  bool has_heave() const { return limits_.heave; }
  const InternalLiquid& internal() const { return limits_.internal; }
  /// The limits as computed so far (the file writer stores what is there).
  const HydroLimits& limits() const { return limits_; }
  /// The limits with A(0), A(inf), A33(inf) solved if they were not yet.
  const HydroLimits& complete_limits() const;
  const HydroDatabaseOptions& options() const { return options_; }
  /// The canonical hydro inputs (HydroInputs.hpp) and their content key.
  const std::string& inputs() const { return inputs_; }
  std::string key() const;

  /// Builds every octave meeting [lo, hi] (the hydro command; a campaign before its runs).
  void fill(double lo, double hi) const;
  /// Built panels, in omega order, and the exact samples kept.
  std::vector<HydroPanel> panels() const;
  std::vector<HydroSample> exact_samples() const;
  /// Panels and samples read from a file: octave o holds the panels within [w0 2^o, w0 2^(o+1)].
  void add(const std::vector<HydroPanel>& panels, const std::vector<HydroSample>& samples);
  /// Fresh solves made by this object (0 for a warm run).
  long fresh_solves() const;

 private:
  int octave_of(double omega) const;
  const std::vector<HydroPanel>& octave(int o) const;
  std::vector<HydroPanel> build_panel(double lo, double hi, int splits) const;
  const Solver& solver() const;
  HydroSample solve(double omega, bool horizontal, bool heave) const;
  HydroSample exact(double omega, bool horizontal, bool heave) const;
  bool fixed_sample(double omega, HydroSample& out) const;

  std::string inputs_;
  mutable HydroLimits limits_;
  mutable std::once_flag limits_once_;
  std::function<Solver()> make_solver_;
  HydroDatabaseOptions options_;
  mutable std::mutex mutex_;
  mutable std::once_flag solver_once_;
  mutable Solver solver_;
  mutable std::map<int, std::shared_future<std::vector<HydroPanel>>> octaves_;
  mutable std::map<double, HydroSample> exact_;
  mutable long fresh_ = 0;
};

/// Barycentric Chebyshev interpolation of a panel at omega in [lo, hi].
HydroSample interpolate(const HydroPanel& panel, double omega);

/// The panel's Chebyshev coefficients' tail |c_{n-1}| + |c_{n-2}| (Frobenius) of A, B, A33, B33, and
/// whether it passes the tolerances of the header.
bool chebyshev_tail_converged(const HydroPanel& panel, const HydroDatabaseOptions& options);

}  // namespace monotower
