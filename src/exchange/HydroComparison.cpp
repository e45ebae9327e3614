#include "exchange/HydroComparison.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/Errors.hpp"

namespace monotower {

int ForeignHydro::flexible_modes() const {
  int n = 0;
  for (const auto& s : dof_names)
    if (s.rfind("mode_", 0) == 0) ++n;
  return n;
}

int dof_index(const ExchangeTable& table, const std::string& name) {
  for (std::size_t k = 0; k < table.dofs.size(); ++k)
    if (table.dofs[k].name == name) return static_cast<int>(k);
  return -1;
}

std::string exchange_units(const std::string& quantity, const ExchangeDof& i, const ExchangeDof* j) {
  const int rot = int(i.rotation) + (j ? int(j->rotation) : 0);
  if (quantity == "X") return i.rotation ? "N m/m" : "N/m";
  static const char* mass[3] = {"kg", "kg m", "kg m^2"};
  static const char* damp[3] = {"kg/s", "kg m/s", "kg m^2/s"};
  return quantity == "B" ? damp[rot] : mass[rot];
}

namespace {
const double kNan = std::numeric_limits<double>::quiet_NaN();
// B below 1e-3 omega A is the solver's rounding (HydroDatabaseOptions::floor_damping): the scale's floor.
constexpr double kDampingFloor = 1e-3;

// One comparison row over frequency indices [a, b) of the peer (mono at the same indices).
template <class Entry, class Scale>
ComparisonRow row(const std::string& q, const std::vector<double>& omega, std::size_t a, std::size_t b,
                  const Entry& entry, const Scale& scale) {
  ComparisonRow r;
  r.quantity = q;
  r.omega_lo = omega[a];
  r.omega_hi = omega[b - 1];
  r.frequencies = static_cast<int>(b - a);
  for (std::size_t k = a; k < b; ++k) {
    const double d = entry(k);
    if (!std::isnan(d)) r.difference = std::max(r.difference, d);
    r.scale = std::max(r.scale, scale(k));
  }
  r.relative = r.scale > 0 ? r.difference / r.scale : kNan;
  return r;
}
}  // namespace

std::vector<ComparisonRow> compare_hydro(const ForeignHydro& peer, const ExchangeTable& mono, int bands) {
  if (peer.omega.size() != mono.omega.size())
    throw NumericalError("compare-hydro: the monotower table is not on the peer's frequencies");
  const std::size_t nf = peer.omega.size();
  bands = std::max(1, std::min<int>(bands, static_cast<int>(std::max<std::size_t>(nf, 1))));
  std::vector<std::size_t> edges;
  for (int b = 0; b <= bands; ++b) edges.push_back(nf * static_cast<std::size_t>(b) / bands);
  // The peer's DOFs that monotower has (by name).
  std::vector<std::pair<int, int>> map;  // (peer, mono)
  for (std::size_t k = 0; k < peer.dof_names.size(); ++k) {
    const int m = dof_index(mono, peer.dof_names[k]);
    if (m >= 0) map.emplace_back(static_cast<int>(k), m);
  }
  std::vector<ComparisonRow> out;
  auto mat_rows = [&](const std::string& q, const std::vector<Eigen::MatrixXd>& P,
                      const std::vector<Eigen::MatrixXd>& M, double floor) {
    for (const auto& [pi, mi] : map)
      for (const auto& [pj, mj] : map) {
        if (pj < pi) continue;  // symmetric: the upper triangle (the peer's lower one is compared too)
        bool any = false;
        for (std::size_t k = 0; k < nf; ++k)
          any =
              any || std::abs(M[k](mi, mj)) > 0 || (!std::isnan(P[k](pi, pj)) && std::abs(P[k](pi, pj)) > 0);
        if (!any) continue;
        for (int b = 0; b < bands; ++b) {
          if (edges[b] == edges[b + 1]) continue;
          ComparisonRow r = row(
              q, peer.omega, edges[b], edges[b + 1],
              [&](std::size_t k) {
                const double d1 = std::abs(P[k](pi, pj) - M[k](mi, mj)),
                             d2 = std::abs(P[k](pj, pi) - M[k](mj, mi));
                return std::isnan(d1) ? d2 : std::isnan(d2) ? d1 : std::max(d1, d2);
              },
              [&](std::size_t k) {
                const double a = std::sqrt(std::abs(mono.added_mass[k](mi, mi) * mono.added_mass[k](mj, mj)));
                return std::max(std::sqrt(std::abs(M[k](mi, mi) * M[k](mj, mj))), floor * peer.omega[k] * a);
              });
          r.dof_i = mono.dofs[mi].name;
          r.dof_j = mono.dofs[mj].name;
          r.units = exchange_units(q, mono.dofs[mi], &mono.dofs[mj]);
          out.push_back(r);
        }
      }
  };
  mat_rows("A", peer.added_mass, mono.added_mass, 0.0);
  mat_rows("B", peer.damping, mono.damping, kDampingFloor);
  if (!peer.excitation.empty())
    for (const auto& [pi, mi] : map) {
      bool any = false;
      for (std::size_t k = 0; k < nf; ++k)
        any = any || std::abs(mono.excitation[k](mi)) > 0 || std::abs(peer.excitation[k](pi)) > 0;
      if (!any) continue;
      for (int b = 0; b < bands; ++b) {
        if (edges[b] == edges[b + 1]) continue;
        ComparisonRow r = row(
            "X", peer.omega, edges[b], edges[b + 1],
            [&](std::size_t k) { return std::abs(peer.excitation[k](pi) - mono.excitation[k](mi)); },
            [&](std::size_t k) { return std::abs(mono.excitation[k](mi)); });
        r.dof_i = mono.dofs[mi].name;
        r.units = exchange_units("X", mono.dofs[mi], nullptr);
        out.push_back(r);
      }
    }
  auto limit_rows = [&](const std::string& q, const Eigen::MatrixXd& P, const Eigen::MatrixXd& M, double w) {
    if (P.size() == 0) return;
    for (const auto& [pi, mi] : map)
      for (const auto& [pj, mj] : map) {
        if (pj < pi) continue;
        if (std::isnan(P(pi, pj)) || std::isnan(M(mi, mj)) || (P(pi, pj) == 0 && M(mi, mj) == 0)) continue;
        ComparisonRow r;
        r.quantity = q;
        r.dof_i = mono.dofs[mi].name;
        r.dof_j = mono.dofs[mj].name;
        r.omega_lo = r.omega_hi = w;
        r.frequencies = 1;
        r.difference = std::abs(P(pi, pj) - M(mi, mj));
        r.scale = std::sqrt(std::abs(M(mi, mi) * M(mj, mj)));
        r.relative = r.scale > 0 ? r.difference / r.scale : kNan;
        r.units = exchange_units("A", mono.dofs[mi], &mono.dofs[mj]);
        out.push_back(r);
      }
  };
  limit_rows("A(0)", peer.added_mass_zero, mono.added_mass_zero, 0.0);
  limit_rows("A(inf)", peer.added_mass_infinity, mono.added_mass_infinity,
             std::numeric_limits<double>::infinity());
  return out;
}

}  // namespace monotower
