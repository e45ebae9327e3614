// The Haskind excitation X(omega) in the HydroDatabase (issue 11, item 1: "X(omega) joins the
// hydrodynamic database"), Draugen (models/draugen.toml, matched solvers, Q = 25):
// - sample(omega): X_k and X_3 are those of a fresh radiation solve of an independent TrefftzExternal /
//   HeaveRadiation through haskind_horizontal / haskind_heave (the same solve: equal to rounding, 1e-14);
// - interpolated(omega) between the panel nodes against those fresh solves: the panels accept a set when
//   its Chebyshev tail is <= 1e-7 of max |X| (HydroDatabase.hpp); tolerance 1e-6 of max |X| (a factor 10
//   of margin, as test_hydro_database.cpp for A and B). X_3 relative to the largest |X_3| of the band
//   (it decays like Z_0(l2), test_wave_excitation.cpp);
// - both against the direct diffraction solution (WaveDiffraction, independent of the radiation
//   solve): within README's 5e-6 (test_wave_excitation.cpp: the truncation of the matched solutions);
// - the file keeps X bit for bit; a database of the strip level has no X, and asking for it is an
//   InputError.
// The hidden case "[measure]" (build/tests/test_hydro_excitation "[measure]") prints the interpolation error
// on 40 frequencies 0.02..120 rad/s quoted in README.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "basis/BeamBasis.hpp"
#include "core/Errors.hpp"
#include "geometry/TowerGeometry.hpp"
#include "hydro/HydroProblem.hpp"
#include "hydro/TrefftzExcitation.hpp"
#include "model/ModelFile.hpp"
#include "output/Hdf5File.hpp"
#include "output/HydroDatabaseFile.hpp"

using namespace monotower;

namespace {
const HydroLevel kT = HydroLevel::Trefftz;

struct Fresh {
  Model model;
  TowerGeometry geometry;
  BeamBasis basis;
  TrefftzExternal external;
  HeaveRadiation heave;
  explicit Fresh(const Model& m)
      : model(m),
        geometry(model),
        basis(model),
        external(geometry, basis, TrefftzOptions::from_model(model)),
        heave(geometry, HeaveOptions::from_model(model)) {}
  double rho() const { return model.environment.water_density; }
  double g() const { return model.environment.gravity; }
  double d() const { return model.environment.sea_depth; }
  Eigen::VectorXcd haskind(double w) const {
    return haskind_horizontal(external.radiation(w), rho(), g(), d());
  }
  std::complex<double> haskind3(double w) const { return haskind_heave(heave.radiation(w), rho(), g(), d()); }
};

Model draugen() { return load_model(std::string(MONOTOWER_SOURCE_DIR) + "/models/draugen.toml"); }

double max_rel(const Eigen::VectorXcd& x, const Eigen::VectorXcd& y) {
  return (x - y).cwiseAbs().maxCoeff() / y.cwiseAbs().maxCoeff();
}
}  // namespace

TEST_CASE("hydro database X: exact samples are the fresh Haskind X, and match diffraction",
          "[hydro-database][excitation]") {
  const Model m = draugen();
  const Fresh f(m);
  auto db = make_hydro_database(m, kT, kT);
  REQUIRE(db->has_excitation());
  REQUIRE(db->has_heave());
  const WaveDiffraction diffraction(f.geometry, TrefftzOptions::from_model(m), HeaveOptions::from_model(m));
  for (double w : {0.8, 1.6}) {
    INFO("omega = " << w);
    const HydroSample s = db->sample(w);
    const Eigen::VectorXcd Xf = f.haskind(w);
    REQUIRE(s.X.size() == f.basis.size());
    CHECK(max_rel(s.X, Xf) < 1e-14);
    CHECK(std::abs(s.x3 - f.haskind3(w)) <= 1e-14 * std::abs(f.haskind3(w)));
    const Eigen::VectorXcd Xb =
        diffraction_horizontal(diffraction, diffraction.solve(1, w), f.basis, m.tower.caisson_height);
    CHECK(max_rel(s.X, Xb) < 5e-6);  // test_wave_excitation.cpp: measured 2.4e-6 at 0.8 rad/s
  }
  // The table read, exact: the same numbers.
  Eigen::VectorXd grid(2);
  grid << 0.8, 1.6;
  const ExcitationCoefficients t = db->excitation(grid, true, "test", "X");
  CHECK(t.horizontal.row(1).transpose() == db->sample(1.6).X);
}

TEST_CASE("hydro database X: interpolated X against fresh Haskind solves and diffraction",
          "[hydro-database][excitation]") {
  const Model m = draugen();
  const Fresh f(m);
  auto db = make_hydro_database(m, kT, kT);
  const WaveDiffraction diffraction(f.geometry, TrefftzOptions::from_model(m), HeaveOptions::from_model(m));
  const std::vector<double> omega{0.37, 1.234, 2.9};  // between the nodes, in three octaves
  double worst = 0, worst_b = 0, worst3 = 0, x3max = 0;
  std::vector<std::complex<double>> x3i, x3f;
  for (double w : omega) {
    const HydroSample s = db->interpolated(w);
    const Eigen::VectorXcd Xf = f.haskind(w);
    worst = std::max(worst, max_rel(s.X, Xf));
    const Eigen::VectorXcd Xb =
        diffraction_horizontal(diffraction, diffraction.solve(1, w), f.basis, m.tower.caisson_height);
    worst_b = std::max(worst_b, max_rel(s.X, Xb));
    x3i.push_back(s.x3);
    x3f.push_back(f.haskind3(w));
    x3max = std::max(x3max, std::abs(x3f.back()));
  }
  for (std::size_t k = 0; k < omega.size(); ++k) worst3 = std::max(worst3, std::abs(x3i[k] - x3f[k]) / x3max);
  INFO("interpolated X vs fresh: " << worst << ", vs diffraction " << worst_b << ", X_3 " << worst3);
  CHECK(worst < 1e-6);
  CHECK(worst3 < 1e-6);
  CHECK(worst_b < 5e-6);
}

TEST_CASE("hydro database X: kept by the file, absent at the strip level", "[hydro-database][excitation]") {
  const Model m = draugen();
  auto db = make_hydro_database(m, kT, kT);
  const HydroSample s = db->sample(1.1), p = db->interpolated(1.3);
  const std::string path =
      (std::filesystem::temp_directory_path() / ("monotower_x_" + std::to_string(::getpid()) + ".h5"))
          .string();
  {
    Hdf5File file(path);
    write_hydro_database(file, *db);
    file.commit();
  }
  auto back = read_hydro_database(path, db->inputs(), nullptr);  // no solver: every read from the file
  std::filesystem::remove(path);
  CHECK(back->has_excitation());
  CHECK(back->sample(1.1).X == s.X);
  CHECK(back->sample(1.1).x3 == s.x3);
  CHECK(back->interpolated(1.3).X == p.X);
  CHECK(back->fresh_solves() == 0);

  auto strip = make_hydro_database(m, HydroLevel::Strip, kT);
  CHECK_FALSE(strip->has_excitation());
  CHECK(strip->sample(1.1).X.size() == 0);
  Eigen::VectorXd grid(1);
  grid << 1.0;
  CHECK_THROWS_AS(strip->excitation(grid, true, "model.toml", "rao"), InputError);
  // the message names the level (CHECK_THROWS_WITH also fails when nothing throws)
  CHECK_THROWS_WITH(strip->excitation(grid, false, "model.toml", "rao"), Catch::Contains("\"strip\""));
}

TEST_CASE("hydro database X: interpolation error on 40 frequencies (README)", "[.measure]") {
  // Errors relative to max |X| at that omega in the wave band (omega <= 4 rad/s: periods >= 1.6 s; X_3:
  // to the band's largest |X_3|, it decays like Z_0(l2)), and everywhere relative to the panels' scale
  // max(|X|, 1e-3 omega^2 |A|) (HydroDatabase.hpp).
  const Model m = draugen();
  const Fresh f(m);
  auto db = make_hydro_database(m, kT, kT);
  double band = 0, scaled = 0, band3 = 0, scaled3 = 0, x3max = 0;
  for (int k = 0; k < 40; ++k) {
    const double w = 0.02 * std::pow(120 / 0.02, (k + 0.5) / 40);  // between the panel nodes
    const HydroSample s = db->interpolated(w);
    const Eigen::VectorXcd X = f.haskind(w);
    const std::complex<double> x3 = f.haskind3(w);
    const RadiationResult r = f.external.radiation(w);
    const double a33 = f.heave.radiation(w).added_mass, dx = (s.X - X).cwiseAbs().maxCoeff();
    if (w <= 4) band = std::max(band, dx / X.cwiseAbs().maxCoeff());
    if (w <= 4) band3 = std::max(band3, std::abs(s.x3 - x3)), x3max = std::max(x3max, std::abs(x3));
    scaled = std::max(scaled, dx / std::max(X.cwiseAbs().maxCoeff(), 1e-3 * w * w * r.added_mass.norm()));
    scaled3 = std::max(scaled3, std::abs(s.x3 - x3) / std::max(std::abs(x3), 1e-3 * w * w * std::abs(a33)));
  }
  std::printf(
      "X: worst max|dX|/max|X| for omega <= 4: %.3g, scaled everywhere %.3g; X_3: %.3g, scaled %.3g; "
      "%ld fresh solves, %zu panels\n",
      band, scaled, band3 / x3max, scaled3, db->fresh_solves(), db->panels().size());
  CHECK(band < 1e-6);
  CHECK(scaled < 1e-6);
}
