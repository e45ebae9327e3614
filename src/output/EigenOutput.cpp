#include "output/EigenOutput.hpp"

#include <fmt/format.h>

#include <cmath>

#include "output/Hdf5File.hpp"
#include "output/Json.hpp"

namespace monotower {

static std::string describe(const Mode& md) {
  return fmt::format("tip {:+.3f} m, base {:+.4f} m, base tilt x L {:+.4f} m", md.tip, md.base, md.base_tilt);
}

namespace {
// "2.1e-07", or "-" where no estimate was made or it is not a number.
std::string error_text(const std::vector<double>& e, std::size_t k) {
  return k < e.size() && std::isfinite(e[k]) ? fmt::format("{:.1e}", e[k]) : std::string("-");
}
}  // namespace
// A coupled mode: a sloshing one by its free surface, scaled to a wall elevation of 1 m (the structure then
// moves by millimetres; "tip +1.000 m" described a structure scaled up to 1 m under a huge wave); the others
// as the structural modes, with their wall elevation.
static std::string describe_coupled(const Mode& md, double wall) {
  if (md.kind == "sloshing" && std::abs(wall) > 0)
    return fmt::format("wall elevation +1 m: tip {:+.3e} m, base {:+.3e} m", md.tip / wall, md.base / wall);
  return describe(md) + fmt::format(", wall {:+.3g} m", wall);
}

void print_eigen_table(std::ostream& os, const EigenReport& r) {
  const bool est = r.errors.present;
  os << fmt::format("monotower eigen: {}   (external: {}, internal: {}; Q = {})\n", r.name, r.hydro_external,
                    r.hydro_internal, r.basis_size);
  if (!r.direction.empty()) os << "  direction: " << r.direction << " (tower.direction)\n";
  if (!r.basis_note.empty()) os << "  " << r.basis_note << "\n";
  if (est) os << "  est. error: relative, against a richer discretisation (" << r.errors.richer << ")\n";
  os << "\nStructural eigenperiods (57), sloshing neglected; mode scaled to max|W| = 1 m\n";
  // A dry tower is what a wind engineer runs in BModes: frequencies in Hz beside the periods.
  os << fmt::format("  {:>4}  {:>12}{}{}  {}\n", "k", "T_k [s]",
                    r.dry ? fmt::format("  {:>10}", "f_k [Hz]") : "",
                    est ? fmt::format("  {:>10}", "est. error") : "", "shape");
  for (std::size_t k = 0; k < r.structural.size(); ++k) {
    const double t = r.structural[k].period;
    os << fmt::format(
        "  {:>4}  {:>12.6f}{}{}  {}\n", k + 1, t, r.dry ? fmt::format("  {:>10.5f}", 1.0 / t) : "",
        est ? fmt::format("  {:>10}", error_text(r.errors.structural, k)) : "", describe(r.structural[k]));
  }
  if (!r.sloshing_periods.empty()) {
    os << "\nNatural sloshing periods (63)\n";
    for (std::size_t k = 0; k < r.sloshing_periods.size(); ++k)
      os << fmt::format("  T_s{:<2} {:>12.6f} s{}\n", k + 1, r.sloshing_periods[k],
                        est ? "   est. error " + error_text(r.errors.sloshing, k) : "");
  }
  if (!r.coupled.empty()) {
    os << "\nCoupled structure-sloshing eigenperiods (58)\n";
    os << fmt::format("  {:>4}  {:>12}{}  {:>10}  {:>9}  {}\n", "k", "T_ck [s]",
                      est ? fmt::format("  {:>10}", "est. error") : "", "kind", "slosh E", "shape");
    for (std::size_t k = 0; k < r.coupled.size(); ++k)
      os << fmt::format("  {:>4}  {:>12.6f}{}  {:>10}  {:>8.1f}%  {}\n", k + 1, r.coupled[k].period,
                        est ? fmt::format("  {:>10}", error_text(r.errors.coupled, k)) : "",
                        r.coupled[k].kind, 100 * r.coupled[k].sloshing_energy_share,
                        describe_coupled(r.coupled[k], r.coupled_wall_elevation[k]));
  }
  os << "\nHeave\n";
  if (std::isfinite(r.heave_dry_period)) {
    os << fmt::format("  dry heave period T0 (40)       {:>12.6f} s\n", r.heave_dry_period);
  } else {
    os << (r.soil.rigid ? (r.dry ? "  heave: not applicable (clamped base, no water)\n"
                                 : "  heave: not applicable (clamped base)\n")
                        : "  heave: not applicable\n");
  }
  if (std::isfinite(r.heave_period))
    os << fmt::format("  heave period T_c0 (40)         {:>12.6f} s   A33/M = {:.4f}{}\n", r.heave_period,
                      r.heave_added_mass_ratio,
                      est ? "   est. error " + error_text({r.errors.heave}, 0) : "");
  os << "\nMasses\n";
  os << fmt::format("  beam M_b                       {:>14.6e} kg\n", r.beam_mass);
  os << fmt::format("  contained liquid M_l           {:>14.6e} kg\n", r.liquid_mass);
  os << fmt::format("  top body M_p                   {:>14.6e} kg   I_p11 = {:.6e} kg m^2\n", r.top_mass,
                    r.top_inertia);
  os << "\nSoil springs (3)\n";
  if (r.soil.rigid) {
    os << "  rigid (clamped base)\n";
  } else {
    os << fmt::format("  k2 (horizontal)                {:>14.6e} N/m\n", r.soil.horizontal);
    os << fmt::format("  k3 (vertical)                  {:>14.6e} N/m\n", r.soil.vertical);
    os << fmt::format("  k4 (rocking)                   {:>14.6e} N m/rad\n", r.soil.rocking);
    if (r.soil.matrix)
      os << fmt::format("  K15 (coupling, base matrix)    {:>14.6e} N/rad\n", r.soil.coupling);
  }
}

std::string eigen_report_json(const EigenReport& r) {
  std::vector<double> ts, tc, ratios;
  std::vector<std::string> kinds, desc, coupled_desc;
  for (const auto& m : r.structural) ts.push_back(m.period), desc.push_back(describe(m));
  for (std::size_t k = 0; k < r.coupled.size(); ++k) {
    const Mode& m = r.coupled[k];
    tc.push_back(m.period), kinds.push_back(m.kind), ratios.push_back(m.sloshing_energy_share);
    coupled_desc.push_back(describe_coupled(m, r.coupled_wall_elevation[k]));
  }
  JsonObject hydro;
  hydro.add("external", r.hydro_external).add("internal", r.hydro_internal);
  JsonObject soil;
  soil.add("rigid", r.soil.rigid)
      .add("k2", r.soil.horizontal)
      .add("k3", r.soil.vertical)
      .add("k4", r.soil.rocking)
      .add("k15", r.soil.coupling);
  JsonObject o;
  o.add("name", r.name)
      .add("direction", r.direction)
      .add("hydro", hydro)
      .add("structural_periods", ts)
      .add("structural_descriptions", desc)
      .add("sloshing_periods", r.sloshing_periods)
      .add("coupled_periods", tc)
      .add("coupled_kinds", kinds)
      .add("coupled_sloshing_energy_share", ratios)
      .add("coupled_descriptions", coupled_desc)
      .add("coupled_wall_elevations", r.coupled_wall_elevation)
      .add("heave_dry_period", r.heave_dry_period)
      .add("heave_period", r.heave_period)
      .add("heave_added_mass_ratio", r.heave_added_mass_ratio)
      .add("beam_mass", r.beam_mass)
      .add("liquid_mass", r.liquid_mass)
      .add("top_mass", r.top_mass)
      .add("top_inertia", r.top_inertia)
      .add("soil", soil)
      .add("basis_size", r.basis_size)
      .add("basis_note", r.basis_note);
  if (r.dry) {
    std::vector<double> f;
    for (double t : ts) f.push_back(1.0 / t);
    o.add("structural_frequencies", f);
  }
  if (r.errors.present) {
    o.add("structural_period_errors", r.errors.structural)
        .add("coupled_period_errors", r.errors.coupled)
        .add("sloshing_period_errors", r.errors.sloshing)
        .add("heave_period_error", r.errors.heave)
        .add("error_estimate", "relative, against " + r.errors.richer);
  }
  return o.str();
}

namespace {

// Figures 6-7: the coupled modes (W_c(z), free surface) scaled so that the wave elevation at the shaft wall
// is +1 m at y = +r0. The sloshing coordinates beta_k of (58) give the elevation zeta(r) sin(theta) with
// zeta(r) = sum_k kappa_k beta_k f_k(r) (kinematic condition on the mean free surface; E_A, E_B of
// SloshingModes.hpp), f_k(r0) = 1, so the wall elevation is sum_k kappa_k beta_k.
void write_coupled_modes(Hdf5File& f, const EigenAnalysis& an, const std::vector<Mode>& modes,
                         const std::vector<double>& z) {
  const SloshingModes& s = an.sloshing();
  const int nc = static_cast<int>(modes.size()), qs = s.count(), nr = 101;
  const double r0 = s.radius();
  std::vector<double> r(nr);
  for (int i = 0; i < nr; ++i) r[static_cast<std::size_t>(i)] = r0 * i / (nr - 1);
  Eigen::MatrixXd w(nc, static_cast<Eigen::Index>(z.size())), eta(nc, nr), amp(nc, qs);
  std::vector<double> periods, share, wall_before, scaled_by_wall;
  std::vector<std::string> kinds;
  for (int k = 0; k < nc; ++k) {
    const Mode& m = modes[static_cast<std::size_t>(k)];
    Eigen::VectorXd e(qs);  // wall elevation of sloshing mode n in the mode as found (max |W| = 1 m)
    for (int n = 0; n < qs; ++n) e(n) = s.kappa(n) * m.sloshing(n);
    const double wall = e.sum();
    // A mode without any free-surface motion (no coupling) keeps max |W| = 1 m.
    const bool by_wall = std::abs(wall) > 1e-12;
    const double c = by_wall ? 1.0 / wall : 1.0;
    periods.push_back(m.period), share.push_back(m.sloshing_energy_share), kinds.push_back(m.kind);
    wall_before.push_back(wall), scaled_by_wall.push_back(by_wall ? 1.0 : 0.0);
    const auto v = an.deflection(m.weights, z);
    for (std::size_t i = 0; i < z.size(); ++i) w(k, static_cast<Eigen::Index>(i)) = c * v[i];
    amp.row(k) = c * e.transpose();
    for (int i = 0; i < nr; ++i) {
      double zeta = 0;
      for (int n = 0; n < qs; ++n) zeta += amp(k, n) * s.surface_shape(n, r[static_cast<std::size_t>(i)]);
      eta(k, i) = zeta;
    }
  }
  f.write("/coupled/periods", periods, "s", "coupled structure-sloshing eigenperiods T_ck of (58)");
  f.write_strings("/coupled/kinds", kinds,
                  "structural | sloshing | mixed (classification: docs/verification/paper.md)");
  f.write("/coupled/sloshing_energy_share", share, "1", "kinetic-energy share of the sloshing modes");
  f.write("/coupled/z", z, "m", "vertical coordinate above the seabed of /coupled/mode_shapes");
  f.write("/coupled/mode_shapes", w, "m",
          "W_c(z) per coupled mode (rows) on /coupled/z, scaled so that the wave elevation at the shaft wall "
          "is 1 m (figure 7)");
  f.write("/coupled/sloshing_amplitudes", amp, "m",
          "wall elevation kappa_n beta_n of natural sloshing mode n (columns) per coupled mode (rows), same "
          "scaling; the row sums are 1 m");
  f.write("/coupled/free_surface/r", r, "m", "radius on the mean inner free surface, 0..r0");
  f.write("/coupled/free_surface/elevation", eta, "m",
          "free-surface elevation zeta(r) per coupled mode (rows) in the Oyz plane at y = +r, theta = pi/2; "
          "F(-y) = -F(y); zeta(r0) = 1 m (figure 7)");
  f.attribute("/coupled/free_surface", "surface_height", s.surface());
  f.attribute("/coupled/free_surface", "surface_height_units", std::string("m"));
  f.write("/coupled/wall_elevation_unscaled", wall_before, "m",
          "wall elevation of each mode before scaling, when max |W| = 1 m");
  f.write("/coupled/scaled_by_wall_elevation", scaled_by_wall, "1",
          "1: scaled to a 1-m wall elevation; 0: no free-surface motion, max |W| = 1 m");
}

}  // namespace

void write_eigen_periods(Hdf5File& f, const EigenReport& r) {
  std::vector<double> ts;
  for (const auto& m : r.structural) ts.push_back(m.period);
  f.write("/eigen/structural_periods", ts, "s", "structural eigenperiods T_k of (57)");
  f.write("/eigen/sloshing_periods", r.sloshing_periods, "s", "natural sloshing periods T_sk of (63)");
  if (!r.coupled.empty()) {
    std::vector<double> tc;
    std::vector<std::string> kinds;
    for (const auto& m : r.coupled) tc.push_back(m.period), kinds.push_back(m.kind);
    f.write("/eigen/coupled_periods", tc, "s", "coupled structure-sloshing eigenperiods T_ck of (58)");
    f.write_strings("/eigen/coupled_kinds", kinds,
                    "structural | sloshing | mixed (classification: docs/verification/paper.md)");
  }
  f.write("/eigen/heave_dry_period", std::vector<double>{r.heave_dry_period}, "s",
          "dry heave period T0 of (40)");
  f.write("/eigen/heave_period", std::vector<double>{r.heave_period}, "s",
          "heave period T_c0, the root of (40) with A33 (NaN without heave added mass)");
}

std::vector<double> mode_shape_grid(const EigenAnalysis& an) {
  const double L = an.model().tower.length;
  std::vector<double> z;
  for (double s = 0; s < L; s += 1.0) z.push_back(s);
  z.push_back(L);
  return z;
}

Eigen::MatrixXd normalised_mode_shapes(const EigenAnalysis& an, const std::vector<Mode>& modes,
                                       const std::vector<double>& z) {
  Eigen::MatrixXd w(static_cast<Eigen::Index>(modes.size()), static_cast<Eigen::Index>(z.size()));
  for (std::size_t k = 0; k < modes.size(); ++k) {
    auto v = an.deflection(modes[k].weights, z);
    // normalise int_0^L W^2 dz = 1 (trapezoid on the grid), as figure 6
    double s = 0;
    for (std::size_t i = 1; i < z.size(); ++i)
      s += 0.5 * (z[i] - z[i - 1]) * (v[i] * v[i] + v[i - 1] * v[i - 1]);
    const double c = s > 0 ? 1.0 / std::sqrt(s) : 1.0;
    for (std::size_t i = 0; i < z.size(); ++i)
      w(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(i)) = c * v[i];
  }
  return w;
}

void write_eigen_hdf5(const std::string& path, const EigenAnalysis& an, const EigenReport& r,
                      const std::function<void(Hdf5File&)>& more) {
  const std::vector<double> z = mode_shape_grid(an);
  auto shapes = [&](const std::vector<Mode>& modes) { return normalised_mode_shapes(an, modes, z); };
  Hdf5File f(path);
  f.attribute("/", "model", an.model().source_text);
  f.attribute("/", "software_version", std::string(MONOTOWER_VERSION));
  f.attribute("/", "hydro_external", r.hydro_external);
  f.attribute("/", "hydro_internal", r.hydro_internal);
  f.write("/grid/z", z, "m", "vertical coordinate above the seabed");
  write_eigen_periods(f, r);
  f.write("/eigen/structural_modes", shapes(r.structural), "m^-1/2",
          "W(z) per mode (rows) on /grid/z, normalised int W^2 dz = 1");
  if (!r.coupled.empty()) {
    f.write("/eigen/coupled_modes", shapes(r.coupled), "m^-1/2",
            "structural component W_c(z) per coupled mode on /grid/z, int W^2 dz = 1");
    write_coupled_modes(f, an, r.coupled, z);
  }
  f.write("/eigen/heave_added_mass_ratio", std::vector<double>{r.heave_added_mass_ratio}, "1",
          "A33 / (M_p + M_b + M_l) at T_c0");
  if (r.errors.present) {
    const std::string against = " (relative, against a richer discretisation: " + r.errors.richer + ")";
    f.write("/eigen/structural_period_errors", r.errors.structural, "1",
            "estimated discretisation error of /eigen/structural_periods" + against);
    f.write("/eigen/sloshing_period_errors", r.errors.sloshing, "1",
            "estimated discretisation error of /eigen/sloshing_periods" + against);
    if (!r.coupled.empty())
      f.write("/eigen/coupled_period_errors", r.errors.coupled, "1",
              "estimated discretisation error of /eigen/coupled_periods" + against);
    f.write("/eigen/heave_period_error", std::vector<double>{r.errors.heave}, "1",
            "estimated discretisation error of /eigen/heave_period (NaN: no heave period)" + against);
  }
  f.write("/basis/size", std::vector<double>{double(r.basis_size)}, "1", an.basis().description());
  if (more) more(f);
  f.commit();
}

}  // namespace monotower
