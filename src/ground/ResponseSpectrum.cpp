// Response spectra by the exact piecewise-linear recursion; see ResponseSpectrum.hpp.
#include "ground/ResponseSpectrum.hpp"

#include <Eigen/Core>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "core/Constants.hpp"

namespace monotower {
namespace ground {

RecursionCoefficients recursion_coefficients(double period, double damping, double dt) {
  const double w = 2 * kPi / period;
  // State [u, u', p_i, (p_{i+1} - p_i) / dt]: the input's generator is part of the state, so one
  // exponential gives the homogeneous and the forced parts exactly (long double, as ExactPropagator).
  Eigen::Matrix<long double, 4, 4> m = Eigen::Matrix<long double, 4, 4>::Zero();
  m(0, 1) = 1;
  m(1, 0) = -static_cast<long double>(w) * w;
  m(1, 1) = -2 * static_cast<long double>(damping) * w;
  m(1, 2) = 1;
  m(2, 3) = 1;
  const Eigen::Matrix<long double, 4, 4> e = (m * static_cast<long double>(dt)).exp();
  RecursionCoefficients c;
  for (int r = 0; r < 2; ++r) {
    auto& row = r == 0 ? c.u : c.v;
    // x_{i+1} = e00 u_i + e01 u'_i + e02 p_i + e03 (p_{i+1} - p_i) / dt
    row[0] = static_cast<double>(e(r, 0));
    row[1] = static_cast<double>(e(r, 1));
    row[2] = static_cast<double>(e(r, 2) - e(r, 3) / dt);
    row[3] = static_cast<double>(e(r, 3) / dt);
  }
  return c;
}

namespace {
int substeps(double period, double dt) {
  return period >= 10 * dt ? 1 : static_cast<int>(std::ceil(10 * dt / period));
}

/// Runs the recursion over p; calls visit(i, u, v) at every sample i.
template <class Visit>
void run(const std::vector<double>& p, double dt, double period, double damping, Visit visit) {
  const int n = substeps(period, dt);
  const RecursionCoefficients c = recursion_coefficients(period, damping, dt / n);
  double u = 0, v = 0;
  visit(std::size_t{0}, u, v);
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    for (int k = 0; k < n; ++k) {
      // The same linear input on each substep: p at its ends by interpolation.
      const double p0 = p[i] + (p[i + 1] - p[i]) * k / n;
      const double p1 = p[i] + (p[i + 1] - p[i]) * (k + 1) / n;
      const double un = c.u[0] * u + c.u[1] * v + c.u[2] * p0 + c.u[3] * p1;
      v = c.v[0] * u + c.v[1] * v + c.v[2] * p0 + c.v[3] * p1;
      u = un;
      if (k + 1 < n) visit(i, u, v, true);
    }
    visit(i + 1, u, v);
  }
}
}  // namespace

OscillatorHistory oscillator_response(const std::vector<double>& p, double dt, double period,
                                      double damping) {
  OscillatorHistory h;
  h.u.resize(p.size());
  h.v.resize(p.size());
  struct Store {
    OscillatorHistory& h;
    void operator()(std::size_t i, double u, double v, bool inside = false) const {
      if (inside) return;
      h.u[i] = u;
      h.v[i] = v;
    }
  };
  run(p, dt, period, damping, Store{h});
  return h;
}

std::vector<SpectrumRow> response_spectrum(const std::vector<double>& ground_acceleration, double dt,
                                           const std::vector<double>& periods,
                                           const std::vector<double>& dampings) {
  std::vector<double> p(ground_acceleration.size());
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = -ground_acceleration[i];
  std::vector<SpectrumRow> rows;
  rows.reserve(periods.size() * dampings.size());
  for (double zeta : dampings)
    for (double T : periods) {
      double peak = 0, when = 0;
      const int n = substeps(T, dt);
      int sub = 0;
      struct Peak {
        double& peak;
        double& when;
        int& sub;
        int n;
        double dt;
        void operator()(std::size_t i, double u, double, bool inside = false) {
          // Time of a substep state: sample i plus the substeps done inside step i.
          sub = inside ? sub + 1 : 0;
          if (std::abs(u) > peak) peak = std::abs(u), when = (static_cast<double>(i) + double(sub) / n) * dt;
        }
      };
      run(p, dt, T, zeta, Peak{peak, when, sub, n, dt});
      const double w = 2 * kPi / T;
      rows.push_back({T, zeta, w * w * peak, w * peak, peak, when});
    }
  return rows;
}

std::vector<double> log_spaced_periods(double first, double last, int count) {
  std::vector<double> t(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i)
    t[static_cast<std::size_t>(i)] =
        count == 1 ? first : first * std::pow(last / first, static_cast<double>(i) / (count - 1));
  return t;
}

}  // namespace ground
}  // namespace monotower
