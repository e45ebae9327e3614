#pragma once
// The closed forms of tests/test_structure.cpp (its header comment derives them): a uniform tube tower as
// a model file, the power-series and trigonometric frequency determinants of (17)-(25) with the N term and
// the top body, bracketed roots, and the tolerances with their sources. Included by that file only (moved
// out to keep each test file under 700 lines, issue 18).
#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "core/Constants.hpp"
#include "eigen/EigenAnalysis.hpp"
#include "model/ModelFile.hpp"

using namespace monotower;

namespace {

// Tolerances and their sources.
constexpr double kClosedFormRelTol = 1e-6;  // issue 2: "relative error below 1e-6 with enough functions"
constexpr double kRootBracket = 1e-10;      // issue 2: closed-form roots "solved to 1e-10 in the test"
constexpr double kFeRelTol = 1e-4;          // issue 2 / brief: Legendre vs Hermite FE, first 4 periods
constexpr double kBreakpointRelTol = 1e-8;  // brief: moving h1, l2 where nothing jumps, periods to 1e-8

// ---------------------------------------------------------------------------------------------------
// A uniform tube tower written as a model file (every case below is one of these with a few changes).
struct UniformTower {
  double L = 100.0, Re = 3.0, Ri = 2.8, h1 = 10.0, l2 = 30.0;
  double density = 7850.0, E = 2.1e11, gravity = 0.0;
  bool rigid = true;
  double G = 5e8, nu = 0.3, r4 = 10.0;  // soil (3) when not rigid
  double Mp = 0.0, zc = 0.0, Ip = 0.0;  // top body (6)
  int n1 = 16, n2 = 4, n3 = 3;
  std::string extra;  // more TOML (e.g. a [physics] table)

  double EI() const { return E * kPi / 4 * (std::pow(Re, 4) - std::pow(Ri, 4)); }
  double m() const { return density * kPi * (Re * Re - Ri * Ri); }  // kg/m
  double k2() const { return 8 * G * r4 / (2 - nu); }               // (3)
  double k4() const { return 8 * G * r4 * r4 * r4 / (3 * (1 - nu)); }

  std::string toml() const {
    std::ostringstream s;
    s.precision(17);
    s << "name = \"uniform\"\n[environment]\ngravity = " << gravity << "\nsea_depth = 0.0\n"
      << "[tower]\nlength = " << L << "\ncaisson_height = " << l2 << "\nshaft_bottom = " << h1
      << "\ninner_liquid_level = " << h1 << "\nprofile = [[0.0, " << Re << ", " << Ri << "], [" << L << ", "
      << Re << ", " << Ri << "]]\n"
      << "[[tower.segment]]\nz_from = 0.0\nz_to = " << L << "\ndensity = " << density
      << "\nyoungs_modulus = " << E << "\n";
    if (rigid)
      s << "[soil]\nrigid = true\n";
    else
      s << "[soil]\nshear_modulus = " << G << "\npoisson_ratio = " << nu << "\nfoundation_radius = " << r4
        << "\n";
    s << "[top_body]\nmass = " << Mp << "\ncentre_of_gravity = " << zc << "\ninertia = " << Ip << "\n";
    s << "[discretisation]\nbeam_functions = [" << n1 << ", " << n2 << ", " << n3 << "]\n" << extra;
    return s.str();
  }
};

std::vector<double> model_periods(const Model& model, int count) {
  EigenAnalysis an(model, AnalysisOptions{});
  std::vector<double> t;
  for (const auto& mode : an.structural_modes(count)) t.push_back(mode.period);
  return t;
}

std::vector<double> model_periods(const std::string& toml, int count, const std::vector<Override>& o = {}) {
  return model_periods(load_model_text(toml, "test.toml", o), count);
}

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

// ---------------------------------------------------------------------------------------------------
// Closed forms for the uniform beam (see the header comment).
struct BeamCase {
  double p = 0, gamma = 0;  // N(L) L^2/EI, q L^3/EI
  bool clamped = true;
  double K2 = 0, K4 = 0;
  double aM = 0, aZ = 0, aI = 0, G = 0;
  double sign = -1;  // -1: compression softens (the decision); +1: the printed (43)/(56a)
};

// Value and first three xi-derivatives at xi = 1 of the series solution with c0..c3 given.
void series_at_top(const BeamCase& c, double omega2, const double init[4], double out[4]) {
  const double p = -c.sign * c.p, g = -c.sign * c.gamma;  // sign -1 -> (p, gamma) as derived
  std::vector<double> a(init, init + 4);
  double s[4] = {0, 0, 0, 0};
  double scale = 0;
  int small = 0;
  for (int k = 0; k < 2000; ++k) {
    if (k + 4 >= static_cast<int>(a.size())) {
      const double kk = k;
      a.push_back(
          (omega2 * a[k] + g * (kk + 1) * (kk + 1) * a[k + 1] - (p + g) * (kk + 1) * (kk + 2) * a[k + 2]) /
          ((kk + 1) * (kk + 2) * (kk + 3) * (kk + 4)));
    }
    const double ck = a[k], kk = k;
    const double t[4] = {ck, kk * ck, kk * (kk - 1) * ck, kk * (kk - 1) * (kk - 2) * ck};
    for (int i = 0; i < 4; ++i) s[i] += t[i];
    for (int i = 0; i < 4; ++i) scale = std::max(scale, std::abs(t[i]));
    const double mag = std::max({std::abs(t[0]), std::abs(t[3])});
    small = (k > 8 && mag <= 1e-19 * scale) ? small + 1 : 0;
    if (small > 8) break;
  }
  for (int i = 0; i < 4; ++i) out[i] = s[i];
}

// The frequency determinant in Omega^2 (series form: any N(L), q, clamped or sprung base, top body).
double series_determinant(const BeamCase& c, double omega2) {
  const double p0 = -c.sign * (c.p + c.gamma);  // N(0) L^2/EI with the sign convention
  double A[4], B[4];
  if (c.clamped) {
    const double a[4] = {0, 0, 1, 0}, b[4] = {0, 0, 0, 1};
    series_at_top(c, omega2, a, A);
    series_at_top(c, omega2, b, B);
  } else {
    // 2 c2 = K4 c1;  6 c3 = -p0 c1 - K2 c0 (sign as derived: N enters the shear condition as +N W').
    const double a[4] = {1, 0, 0, -c.K2 / 6}, b[4] = {0, 1, c.K4 / 2, -p0 / 6};
    series_at_top(c, omega2, a, A);
    series_at_top(c, omega2, b, B);
  }
  const double pt = -c.sign * c.p;
  auto r1 = [&](const double* w) { return w[2] - c.G * w[1] - omega2 * (c.aZ * w[0] + c.aI * w[1]); };
  auto r2 = [&](const double* w) { return w[3] + pt * w[1] + omega2 * (c.aM * w[0] + c.aZ * w[1]); };
  return r1(A) * r2(B) - r1(B) * r2(A);
}

// Classical closed form, clamped base and no axial force: W = A (cosh - cos) + B (sinh - sin), x = beta L.
double trig_determinant(const BeamCase& c, double x) {
  const double ch = std::cosh(x), sh = std::sinh(x), co = std::cos(x), si = std::sin(x);
  const double w1[4] = {ch - co, x * (sh + si), x * x * (ch + co), x * x * x * (sh - si)};
  const double w2[4] = {sh - si, x * (ch - co), x * x * (sh + si), x * x * x * (ch + co)};
  const double o2 = x * x * x * x;
  auto r1 = [&](const double* w) { return w[2] - c.G * w[1] - o2 * (c.aZ * w[0] + c.aI * w[1]); };
  auto r2 = [&](const double* w) { return w[3] + o2 * (c.aM * w[0] + c.aZ * w[1]); };
  return (r1(w1) * r2(w2) - r1(w2) * r2(w1)) / (ch * ch);
}

// First `count` roots x of f(x) = 0 on (lo, hi): geometric scan, then bisection to machine precision.
// Each root is checked to be bracketed within a relative 1e-10 (kRootBracket).
std::vector<double> roots(const std::function<double(double)>& f, double lo, double hi, int count,
                          double step = 1.002) {
  std::vector<double> out;
  double a = lo, fa = f(a);
  while (a < hi && static_cast<int>(out.size()) < count) {
    const double b = a * step, fb = f(b);
    if (fa == 0 || (fa < 0) != (fb < 0)) {
      double l = a, r = b, fl = fa;
      for (int it = 0; it < 200 && r - l > 1e-15 * r; ++it) {
        const double mid = 0.5 * (l + r), fm = f(mid);
        if ((fm < 0) == (fl < 0)) {
          l = mid, fl = fm;
        } else {
          r = mid;
        }
      }
      const double x = 0.5 * (l + r);
      const double fm = f(x * (1 - kRootBracket)), fp = f(x * (1 + kRootBracket));
      REQUIRE((fm < 0) != (fp < 0));  // the root is bracketed to 1e-10
      out.push_back(x);
    }
    a = b, fa = fb;
  }
  REQUIRE(static_cast<int>(out.size()) == count);
  return out;
}

// Periods from the series determinant; x = Omega^(1/2) is scanned from x_lo.
std::vector<double> series_periods(const BeamCase& c, double EI, double m, double L, int count,
                                   double x_lo = 1e-3, double x_hi = 40) {
  auto f = [&](double x) { return series_determinant(c, x * x * x * x); };
  std::vector<double> t;
  for (double x : roots(f, x_lo, x_hi, count)) {
    const double omega = x * x * std::sqrt(EI / (m * std::pow(L, 4)));
    t.push_back(2 * kPi / omega);
  }
  return t;
}

std::vector<double> trig_periods(const BeamCase& c, double EI, double m, double L, int count,
                                 double x_lo = 1e-2) {
  auto f = [&](double x) { return trig_determinant(c, x); };
  std::vector<double> t;
  for (double x : roots(f, x_lo, 40, count))
    t.push_back(2 * kPi / (x * x * std::sqrt(EI / (m * std::pow(L, 4)))));
  return t;
}

BeamCase beam_case(const UniformTower& u) {
  BeamCase c;
  const double EI = u.EI(), m = u.m(), L = u.L, g = u.gravity;
  c.p = u.Mp * g * L * L / EI;
  c.gamma = m * g * L * L * L / EI;
  c.clamped = u.rigid;
  if (!u.rigid) c.K2 = u.k2() * L * L * L / EI, c.K4 = u.k4() * L / EI;
  c.aM = u.Mp / (m * L), c.aZ = u.zc * u.Mp / (m * L * L), c.aI = u.Ip / (m * L * L * L);
  c.G = g * u.zc * u.Mp * L / EI;
  return c;
}

void print_row(const std::string& what, double computed, double reference) {
  std::cout << std::setprecision(12) << "  " << what << ": computed " << computed << ", reference "
            << reference << ", rel. error " << std::setprecision(3) << rel(computed, reference) << "\n";
}

}  // namespace
