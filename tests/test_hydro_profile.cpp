// `monotower hydro-profile` (figures 4-5 of the paper, eq. (70)) through the executable, on a slender
// bottom-mounted uniform cylinder (radius a = 2 m, depth d = 100 m), against the exact eigenfunction
// solution of tests/reference/UniformCylinder (wall potential phi(a, z) = sum_j c_j Z_j(z) R_j(a), 400
// vertical modes, includes nothing from src/).
//
// Why strip theory holds there, and how well: the two-dimensional dipole phi_2D = -(a^2 / r) W(z) meets the
// body condition phi_r(a) = W and, for W'' = 0, Laplace's equation; it misses the free-surface (and, for
// W = z, the seabed) condition. The dipole decays like 1/r, so the image correction from a boundary at
// distance D is of relative order (a / D)^2 (algebraic, not exponential), and W'' != 0 adds O(a^2 W'' / W).
// So strip theory is the slender limit a -> 0 at fixed z, which the second case checks on the exact solution.
// Measured at T = 4 s (ka = 0.50): exact vs strip at mid-depth 2.1e-3 (xi_1), 3.0e-3 (xi_2), 1.2e-2 (xi_3)
// for a = 2 m, falling 4x per halving of a. The Trefftz curves (q2 = 40) against the exact wall potential:
// worst 5.8e-3 of max |R_e W| over z < d - 2a (the truncated sum oscillates with period 2 pi / k_q2 = 5 m,
// amplitude ~5e-4 at mid-depth, largest just below the waterline corner), 3e-10 for -psibar (only the
// propagating term carries it). Tolerances: 6e-3 (README: "within 5.8e-3") and 1e-6.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/Constants.hpp"
#include "reference/UniformCylinder.hpp"

using monotower::kPi;

namespace {
constexpr double kRho = 1025.0;
constexpr double a = 2.0, d = 100.0, L = 120.0, l2 = 10.0;
constexpr double kTrefftzPointwiseTol = 6e-3;  // of max |R_e W|, z < d - 2a (see the head comment)
constexpr double kTrefftzDampingTol = 1e-6;    // of max |psibar|
constexpr double kStripSlenderTol = 2e-3;      // a = 0.5 m, d/4 < z < d/2, of max |R_e W|

std::string slender_cylinder_toml(double radius) {
  char buf[2048];
  std::snprintf(buf, sizeof buf, R"(name = "slender cylinder"
[environment]
gravity = 9.81
sea_depth = %.17g
water_density = 1025.0
[tower]
length = %.17g
caisson_height = %.17g
shaft_bottom = 5.0
inner_liquid_level = 5.0
profile = [[0.0, %.17g, %.17g], [%.17g, %.17g, %.17g]]
[[tower.segment]]
z_from = 0.0
z_to = %.17g
density = 7850.0
youngs_modulus = 2.1e11
[soil]
shear_modulus = 5.0e8
poisson_ratio = 0.3
foundation_radius = 2.0
[top_body]
mass = 0.0
[discretisation]
beam_functions = [3, 0, 0]
external_trefftz = 40
)",
                d, L, l2, radius, std::min(1.0, 0.5 * radius), L, radius, std::min(1.0, 0.5 * radius), L);
  return buf;
}

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    FAIL("no column " << name);
    return -1;
  }
};

Csv read_csv(const std::string& path) {
  std::ifstream in(path);
  Csv c;
  std::string line, cell;
  std::getline(in, line);
  std::istringstream h(line);
  while (std::getline(h, cell, ',')) c.header.push_back(cell);
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::vector<double> row;
    while (std::getline(s, cell, ',')) row.push_back(std::stod(cell));
    c.rows.push_back(row);
  }
  return c;
}

int run(const std::string& args) {
  const std::string cmd = std::string(MONOTOWER_BINARY) + " " + args + " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::filesystem::path scratch() {
  auto p = std::filesystem::temp_directory_path() / ("monotower-hydro-profile-" + std::to_string(::getpid()));
  std::filesystem::create_directories(p);
  return p;
}
}  // namespace

// The three curves of the default set: xi_1 = 1, xi_2 = z / L, xi_3 = (z - l2)^2 / (L - l2)^2 above l2
// (set 59, k = 0; BeamBasis.hpp).
std::vector<monotower::reference::ModeShape> basis_shapes() {
  using monotower::reference::ModeShape;
  return {ModeShape::surge(),
          ModeShape::pitch(L),
          {"xi59_0", [](double z) { return z > l2 ? std::pow((z - l2) / (L - l2), 2) : 0.0; },
           [](double z) { return z > l2 ? 2 * (z - l2) / std::pow(L - l2, 2) : 0.0; }}};
}

TEST_CASE("hydro-profile: slender cylinder, Trefftz curves against the exact solution", "[hydro]") {
  const auto dir = scratch();
  const std::string model = (dir / "cylinder.toml").string(), csv = (dir / "profile.csv").string();
  std::ofstream(model) << slender_cylinder_toml(a);
  const double omega = 2 * kPi / 4.0;
  REQUIRE(run("hydro-profile " + model + " --period 4 --points 200 -o " + csv) == 0);
  const Csv c = read_csv(csv);
  REQUIRE(c.rows.size() == 202);  // 200 uniform heights plus l2 from below and from above
  CHECK(c.header.size() == 2 + 3 * 7);
  for (const auto& h : c.header) CHECK(h.find(" [") != std::string::npos);  // every column names its unit
  const int iz = c.column("z [m]"), iR = c.column("R_e [m]");

  const monotower::reference::UniformCylinder exact(a, d, kRho, 9.81);
  const auto shapes = basis_shapes();
  std::vector<double> z;
  for (const auto& r : c.rows) z.push_back(r[static_cast<std::size_t>(iz)]);
  for (int f = 0; f < 3; ++f) {
    const std::string p = "xi" + std::to_string(f + 1);
    const auto col = [&](const std::string& name) {
      return static_cast<std::size_t>(c.column(p + " " + name));
    };
    const std::size_t iw = col("[1]"), is = col("strip -psi [m]"), it = col("trefftz -psi [m]"),
                      ib = col("trefftz -psibar [m]"), ias = col("strip added mass [kg/m]"),
                      iat = col("trefftz added mass [kg/m]"), ibd = col("trefftz damping [kg/(m s)]");
    const auto phi = exact.wall_potential(omega, shapes[static_cast<std::size_t>(f)], z);
    double scale = 0, scale_b = 0;
    for (std::size_t i = 0; i < z.size(); ++i) {
      scale = std::max(scale, std::abs(c.rows[i][is]));
      scale_b = std::max(scale_b, std::abs(phi[i].imag()));
    }
    double worst_t = 0, worst_b = 0;
    for (std::size_t i = 0; i < z.size(); ++i) {
      const auto& r = c.rows[i];
      const double R = r[static_cast<std::size_t>(iR)], W = shapes[static_cast<std::size_t>(f)].w(z[i]);
      CHECK(R == a);
      CHECK(r[iw] == Approx(W).margin(1e-9));
      CHECK(r[is] == Approx(R * W).margin(1e-9));  // (70), right side
      // the densities are pi rho R times the potentials, (68), (69); the damping pi rho omega R psibar
      CHECK(r[ias] == Approx(kPi * kRho * R * R * W).margin(1e-6));
      CHECK(r[iat] == Approx(kPi * kRho * R * r[it]).epsilon(1e-8).margin(1e-6));
      CHECK(r[ibd] == Approx(-kPi * kRho * omega * R * r[ib]).epsilon(1e-8).margin(1e-9));
      // Trefftz (the command) against the exact series: psi = Re phi, psibar = -Im phi; below the
      // waterline corner z > d - 2a, where the truncated sum oscillates most
      if (z[i] < d - 2 * a) worst_t = std::max(worst_t, std::abs(r[it] + phi[i].real()) / scale);
      worst_b = std::max(worst_b, std::abs(r[ib] - phi[i].imag()) / scale_b);
    }
    INFO(p << ": Trefftz vs exact " << worst_t << " (-psi), " << worst_b << " (-psibar)");
    std::printf("hydro-profile %s: Trefftz vs exact %.2e (-psi, z < d - 2a), %.2e (-psibar)\n", p.c_str(),
                worst_t, worst_b);
    CHECK(worst_t < kTrefftzPointwiseTol);
    CHECK(worst_b < kTrefftzDampingTol);
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("hydro-profile: strip theory is the slender limit of the exact solution", "[hydro]") {
  // The command's strip curve ("strip -psi", R_e W of eq. (70)) against the exact -psi in the middle of the
  // water column, d/4 < z < d/2, relative to max |R_e W| there, for a = 2, 1, 0.5 m: O(a^2) (O(a^2 log a) for
  // xi_3, whose W'' jumps at l2), so each halving of the radius must cut it by more than 2.5 (4 in the
  // limit; measured 4.0-4.1 for xi_1, xi_2, 3.1-3.2 for xi_3), and at a = 0.5 m it must be below 2e-3
  // (measured 1.3e-4, 1.9e-4, 1.2e-3). (The Trefftz curve is held against the exact one in the case above.)
  const auto dir = scratch();
  const auto shapes = basis_shapes();
  const double omega = 2 * kPi / 4.0;
  double last[3] = {0, 0, 0};
  for (double radius : {2.0, 1.0, 0.5}) {
    const std::string model = (dir / "slender.toml").string(), csv = (dir / "slender.csv").string();
    std::ofstream(model) << slender_cylinder_toml(radius);
    REQUIRE(run("hydro-profile " + model + " --period 4 --points 200 -o " + csv) == 0);
    const Csv c = read_csv(csv);
    const int iz = c.column("z [m]");
    std::vector<double> z;
    std::vector<std::size_t> rows;
    for (std::size_t i = 0; i < c.rows.size(); ++i) {
      const double zi = c.rows[i][static_cast<std::size_t>(iz)];
      if (zi >= d / 4 && zi <= d / 2) {
        z.push_back(zi);
        rows.push_back(i);
      }
    }
    REQUIRE(z.size() > 40);
    const monotower::reference::UniformCylinder exact(radius, d, kRho, 9.81);
    for (int f = 0; f < 3; ++f) {
      const std::string p = "xi" + std::to_string(f + 1);
      const auto is = static_cast<std::size_t>(c.column(p + " strip -psi [m]"));
      const auto phi = exact.wall_potential(omega, shapes[static_cast<std::size_t>(f)], z);
      double dev = 0, top = 0;
      for (std::size_t k = 0; k < z.size(); ++k) {
        const auto& r = c.rows[rows[k]];
        dev = std::max(dev, std::abs(-phi[k].real() - r[is]));
        top = std::max(top, std::abs(r[is]));
      }
      dev /= top;
      std::printf("strip vs exact, %s, a = %.1f m: max |-psi - R W| / max |R W| = %.2e on d/4 < z < d/2\n",
                  p.c_str(), radius, dev);
      INFO(p << ", a = " << radius << ": " << dev << " (previous radius " << last[f] << ")");
      if (last[f] > 0) CHECK(dev < last[f] / 2.5);
      last[f] = dev;
    }
  }
  for (double l : last) CHECK(l < kStripSlenderTol);
  std::filesystem::remove_all(dir);
}

TEST_CASE("hydro-profile: Draugen runs, bad input exits 2 with a message", "[hydro]") {
  const auto dir = scratch();
  const std::string csv = (dir / "draugen.csv").string();
  const std::string draugen = std::string(MONOTOWER_SOURCE_DIR) + "/models/draugen.toml";
  REQUIRE(run("hydro-profile " + draugen + " --period 4 -o " + csv) == 0);
  const Csv c = read_csv(csv);
  CHECK(c.rows.size() == 202);
  CHECK(c.column("xi3 trefftz added mass [kg/m]") > 0);  // xi_1, xi_2 and the first of set (59)
  CHECK(run("hydro-profile " + draugen + " --period -1 -o " + csv) == 2);
  CHECK(run("hydro-profile " + draugen + " --period 4 --function 99 -o " + csv) == 2);
  CHECK(run("hydro-profile " + draugen + " --period 4 --set environment.sea_depth=0 -o " + csv) == 2);
  std::filesystem::remove_all(dir);
}
