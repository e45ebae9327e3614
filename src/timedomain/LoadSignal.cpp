#include "timedomain/LoadSignal.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/Constants.hpp"
#include "core/Errors.hpp"

namespace monotower {

LoadSignal LoadSignal::pieces(std::vector<LoadPiece> pieces, double omega) {
  if (!std::isfinite(omega) || omega < 0)
    throw InputError(fmt::format("load signal: omega = {} rad/s; must be finite and >= 0", omega));
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const LoadPiece& p = pieces[i];
    if (!(std::isfinite(p.t0) && std::isfinite(p.t1) && p.t0 < p.t1))
      throw InputError(
          fmt::format("load signal: piece {} spans [{}, {}) s; need finite t0 < t1", i, p.t0, p.t1));
    if (!(std::isfinite(p.a) && std::isfinite(p.b) && std::isfinite(p.c) && std::isfinite(p.d)))
      throw InputError(fmt::format("load signal: piece {} has non-finite coefficients", i));
    if (i > 0 && p.t0 < pieces[i - 1].t1)
      throw InputError(fmt::format(
          "load signal: piece {} starts at {} s before piece {} ends ({} s); pieces must be sorted "
          "and must not overlap",
          i, p.t0, i - 1, pieces[i - 1].t1));
  }
  LoadSignal s;
  s.exact_ = true;
  s.omega_ = omega;
  s.pieces_ = std::move(pieces);
  return s;
}

LoadSignal LoadSignal::rectangular(double start, double duration, double peak) {
  return pieces({{start, start + duration, peak, 0, 0, 0}});
}

LoadSignal LoadSignal::half_sine(double start, double duration, double peak) {
  return pieces({{start, start + duration, 0, 0, peak, 0}}, kPi / duration);
}

LoadSignal LoadSignal::piecewise_linear(const std::vector<double>& t, const std::vector<double>& u) {
  if (t.size() != u.size() || t.size() < 2)
    throw InputError(
        fmt::format("load signal: {} times and {} values; need equal sizes >= 2", t.size(), u.size()));
  std::vector<LoadPiece> p;
  p.reserve(t.size() - 1);
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    const double h = t[i + 1] - t[i];
    if (!(h > 0))
      throw InputError(fmt::format("load signal: time {} s at index {} does not increase", t[i + 1], i + 1));
    p.push_back({t[i], t[i + 1], u[i], (u[i + 1] - u[i]) / h, 0, 0});
  }
  return pieces(std::move(p));
}

const LoadPiece* LoadSignal::piece_at(double t) const {
  // First piece with t1 > t; it holds t when t0 <= t.
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), t,
                             [](double x, const LoadPiece& p) { return x < p.t1; });
  return it != pieces_.end() && it->t0 <= t ? &*it : nullptr;
}

double LoadSignal::operator()(double t) const {
  if (!exact_) return general_(t);
  const LoadPiece* p = piece_at(t);
  if (!p) return 0.0;
  const double s = t - p->t0;
  double u = p->a + p->b * s;
  if (p->c != 0 || p->d != 0) u += p->c * std::sin(omega_ * s) + p->d * std::cos(omega_ * s);
  return u;
}

}  // namespace monotower
