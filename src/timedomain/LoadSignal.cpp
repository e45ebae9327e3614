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
  s.pieces_ = std::make_shared<const std::vector<LoadPiece>>(std::move(pieces));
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

LoadSignal LoadSignal::uniform_samples(double t0, double dt, std::vector<double> u) {
  if (!(std::isfinite(t0) && std::isfinite(dt) && dt > 0) || u.size() < 2)
    throw InputError(
        fmt::format("load signal: uniform samples from t0 = {} s every dt = {} s, {} values; need "
                    "finite t0, dt > 0 and >= 2 values",
                    t0, dt, u.size()));
  for (std::size_t i = 0; i < u.size(); ++i)
    if (!std::isfinite(u[i])) throw InputError(fmt::format("load signal: sample {} is {}", i, u[i]));
  LoadSignal s;
  s.exact_ = true;
  s.grid_ = {t0, dt, u.size()};
  s.samples_ = std::make_shared<const std::vector<double>>(std::move(u));
  return s;
}

bool LoadSignal::piece_at(double t, LoadPiece& out) const {
  if (samples_) {
    const std::vector<double>& u = *samples_;
    const double x = (t - grid_.t0) / grid_.dt;
    if (!(x >= 0) || !(x < static_cast<double>(u.size() - 1))) return false;
    std::size_t i = static_cast<std::size_t>(x);
    // Rounding of x must not put t outside its interval [t_i, t_i+1).
    if (i > 0 && t < grid_.t0 + static_cast<double>(i) * grid_.dt) --i;
    if (i + 2 < u.size() && t >= grid_.t0 + static_cast<double>(i + 1) * grid_.dt) ++i;
    out.t0 = grid_.t0 + static_cast<double>(i) * grid_.dt;
    out.t1 = grid_.t0 + static_cast<double>(i + 1) * grid_.dt;
    out.a = u[i];
    out.b = (u[i + 1] - u[i]) / grid_.dt;
    out.c = out.d = 0;
    return true;
  }
  if (!pieces_) return false;
  // First piece with t1 > t; it holds t when t0 <= t.
  auto it = std::upper_bound(pieces_->begin(), pieces_->end(), t,
                             [](double x, const LoadPiece& p) { return x < p.t1; });
  if (it == pieces_->end() || !(it->t0 <= t)) return false;
  out = *it;
  return true;
}

void LoadSignal::append_breaks(std::vector<double>& out) const {
  if (!pieces_) return;
  for (const LoadPiece& p : *pieces_) {
    out.push_back(p.t0);
    out.push_back(p.t1);
  }
}

double LoadSignal::peak() const {
  if (!exact_) return general_bound_ >= 0 ? general_bound_ : std::abs(general_(0.0));
  double peak = 0;
  if (samples_)
    for (double v : *samples_) peak = std::max(peak, std::abs(v));
  if (pieces_)
    for (const LoadPiece& p : *pieces_)
      peak = std::max(peak, std::abs(p.a) + std::abs(p.b) * (p.t1 - p.t0) + std::abs(p.c) + std::abs(p.d));
  return peak;
}

double LoadSignal::operator()(double t) const {
  if (!exact_) return general_(t);
  LoadPiece p;
  if (!piece_at(t, p)) return 0.0;
  const double s = t - p.t0;
  double u = p.a + p.b * s;
  if (p.c != 0 || p.d != 0) u += p.c * std::sin(omega_ * s) + p.d * std::cos(omega_ * s);
  return u;
}

}  // namespace monotower
