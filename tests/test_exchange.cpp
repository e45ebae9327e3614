// Hydrodynamic data exchange (issue 22): the WAMIT, BEMIO and Capytaine files of `export` against
// closed forms and conservation laws, and read back by monotower's own readers.
//  - the uniform bottom-mounted cylinder's surge force and pitch moment in the .3 file equal MacCamy-Fuchs
//    (written here: F = 4 rho g tanh(kd) / (k^2 H1'(ka)) in e^{-i omega t}, conjugated for WAMIT's e^{+i omega t},
//    divided by rho g ULEN^2, resp. rho g ULEN^3): 1e-6 (the issue's);
//  - the PER = -1 and PER = 0 rows of .1 equal A(0), A(inf) of the database in the rigid coordinates, the
//    change of coordinates written here by hand (xi_0 = 1, xi_1 = z / L on elastic soil): 5e-10 (ten digits);
//  - moving the reference point by D obeys A15' = A15 - D A11, A55' = A55 - 2 D A15 + D^2 A11,
//    X5' = X5 - D X1 (W = z - z_ref is a change of coordinates): 1e-12;
//  - with --modes all the generalised modes 7+ are the flexible basis functions themselves: their block of
//    .1 equals the database's A, B to the printed precision; the matrices are symmetric;
//  - own readers: WAMIT back to the table to the printed ten digits (5e-10), BEMIO and Capytaine exact.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "basis/BeamBasis.hpp"
#include "core/Errors.hpp"
#include "exchange/ExchangeTable.hpp"
#include "hydro/HydroProblem.hpp"
#include "model/ModelFile.hpp"
#include "output/ExchangeFiles.hpp"
#include "support/CylinderModel.hpp"

using namespace monotower;
using cd = std::complex<double>;

namespace {
constexpr double kRho = 1025.0, kG = 9.81, kPiT = 3.14159265358979323846;

// One folder per process under the system's temporary directory, removed at exit.
std::string temp_dir() {
  static const struct Folder {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("monotower-test-exchange-" + std::to_string(getpid()));
    Folder() { std::filesystem::create_directories(path); }
    ~Folder() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  } folder;
  return folder.path.string();
}

// K of omega^2 = g K tanh(K d) (Newton, from the deep-water guess).
double wave_number(double omega, double d) {
  double k = omega * omega / kG;
  for (int i = 0; i < 100; ++i) {
    const double f = kG * k * std::tanh(k * d) - omega * omega;
    const double df = kG * std::tanh(k * d) + kG * k * d / std::pow(std::cosh(k * d), 2);
    k -= f / df;
  }
  return k;
}
// H1^(1)'(x) = J1'(x) + i Y1'(x), J1' = J0 - J1 / x.
cd hankel1_prime(double x) {
  const double j = std::cyl_bessel_j(0.0, x) - std::cyl_bessel_j(1.0, x) / x;
  const double y = std::cyl_neumann(0.0, x) - std::cyl_neumann(1.0, x) / x;
  return {j, y};
}
// MacCamy-Fuchs (1954), wave elevation Re{e^{-i omega t}} at the axis: the force and the moment about the
// height z0 above the seabed, both e^{-i omega t}.
cd maccamy_fuchs_force(double omega, double a, double d) {
  const double k = wave_number(omega, d);
  return 4.0 * kRho * kG * std::tanh(k * d) / (k * k * hankel1_prime(k * a));
}
cd maccamy_fuchs_moment(double omega, double a, double d, double z0) {
  const double k = wave_number(omega, d), U = k * d;
  // int_0^d (z - z0) cosh(kz)/cosh(kd) dz = (d tanh U - (1 - sech U)/k) / k - z0 tanh(U) / k
  const double lever = (d * std::tanh(U) - (1.0 - 1.0 / std::cosh(U)) / k) / k - z0 * std::tanh(U) / k;
  return 4.0 * kRho * kG * lever / (k * hankel1_prime(k * a));
}

struct Row3 {
  double re, im;
};
// The .3 file parsed here (not by the reader under test): (period string, mode) -> (Re, Im).
std::map<std::pair<std::string, int>, Row3> parse3(const std::string& path) {
  std::map<std::pair<std::string, int>, Row3> out;
  std::ifstream in(path);
  std::string per, beta;
  int i;
  double mod, ph, re, im;
  while (in >> per >> beta >> i >> mod >> ph >> re >> im) out[{per, i}] = {re, im};
  return out;
}
// The .1 file: (PER, I, J) -> Abar (4 or 5 columns).
std::map<std::tuple<double, int, int>, std::pair<double, double>> parse1(const std::string& path) {
  std::map<std::tuple<double, int, int>, std::pair<double, double>> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    double per, a, b = 0;
    int i, j;
    s >> per >> i >> j >> a;
    if (!(s >> b)) b = 0;
    out[{per, i, j}] = {a, b};
  }
  return out;
}

struct Cylinder {
  double a = 4.25, d = 45.0;
  Model model = load_model_text(test_models::cylinder_toml(a, a, 0.4 * d, d, d + 50.0, 4), "cylinder");
  std::shared_ptr<HydroDatabase> db = make_hydro_database(model, HydroLevel::Trefftz, HydroLevel::Trefftz);
};
}  // namespace

TEST_CASE("export: the uniform cylinder's .3 file equals MacCamy-Fuchs in WAMIT's normalisation",
          "[exchange]") {
  const Cylinder c;
  const double ulen = 2.0, zref = -10.0;  // ULEN != 1 and a reference point below the surface exercise both
  ExchangeRequest rq;
  rq.omega = {0.3, 0.6, 1.0, 1.5, 2.5};
  rq.reference_z = zref;
  rq.kernel = false;
  const ExchangeTable t = exchange_table(c.model, *c.db, rq);
  const std::string root = temp_dir() + "/cyl";
  write_wamit(t, root, ulen);
  const auto x3 = parse3(root + ".3");
  for (double w : rq.omega) {
    INFO("omega = " << w);
    std::string per = wamit_period(w);
    per.erase(0, per.find_first_not_of(' '));  // the column's padding
    const cd F = std::conj(maccamy_fuchs_force(w, c.a, c.d)) / (kRho * kG * ulen * ulen);
    const cd M = std::conj(maccamy_fuchs_moment(w, c.a, c.d, c.d + zref)) / (kRho * kG * std::pow(ulen, 3));
    const Row3 s = x3.at({per, 1}), p = x3.at({per, 5});
    CHECK(std::abs(cd(s.re, s.im) - F) < 1e-6 * std::abs(F));  // measured ~1e-10 (ten printed digits)
    CHECK(std::abs(cd(p.re, p.im) - M) < 1e-6 * std::abs(M));
    CHECK(x3.at({per, 2}).re == 0.0);  // sway, roll and yaw are not excited at heading 0
    CHECK(x3.at({per, 4}).im == 0.0);
    CHECK(x3.at({per, 6}).re == 0.0);
  }
}

TEST_CASE(
    "export: the PER = -1 and PER = 0 rows are A(0) and A(inf) and the reference point moves as a change of "
    "coordinates",
    "[exchange]") {
  const Cylinder c;
  const BeamBasis basis(c.model);
  REQUIRE(basis.label(0) == "1");
  REQUIRE(basis.label(1) == "z");
  const double L = basis.length();
  ExchangeRequest rq;
  rq.omega = {0.5, 1.2};
  rq.kernel = false;
  rq.reference_z = 0.0;
  const ExchangeTable t0 = exchange_table(c.model, *c.db, rq);
  const std::string root = temp_dir() + "/limits";
  write_wamit(t0, root, 1.0);
  const auto one = parse1(root + ".1");
  const HydroLimits& lim = c.db->complete_limits();
  const double z0 = c.d;  // the reference point at the still-water level, in the seabed frame
  for (const auto& [per, A] :
       {std::pair{-1.0, lim.added_mass_zero}, std::pair{0.0, lim.added_mass_infinity}}) {
    INFO("PER = " << per);
    // W = 1 -> xi_0; W = z - z0 -> L xi_1 - z0 xi_0.
    const double a11 = A(0, 0), a15 = L * A(0, 1) - z0 * A(0, 0),
                 a55 = L * L * A(1, 1) - 2 * L * z0 * A(0, 1) + z0 * z0 * A(0, 0);
    CHECK(std::abs(one.at({per, 1, 1}).first * kRho - a11) < 5e-10 * std::abs(a11));
    CHECK(std::abs(one.at({per, 1, 5}).first * kRho - a15) < 5e-10 * std::abs(a15));
    CHECK(std::abs(one.at({per, 5, 5}).first * kRho - a55) < 5e-10 * std::abs(a55));
    CHECK(std::abs(one.at({per, 2, 4}).first + one.at({per, 1, 5}).first) == 0.0);  // A24 = -A15
  }
  rq.reference_z = -25.0;
  const ExchangeTable t1 = exchange_table(c.model, *c.db, rq);
  const double D = -25.0;
  for (std::size_t k = 0; k < rq.omega.size(); ++k) {
    const Eigen::MatrixXd& A = t0.added_mass[k];
    const Eigen::MatrixXd& A1 = t1.added_mass[k];
    CHECK(std::abs(A1(0, 4) - (A(0, 4) - D * A(0, 0))) < 1e-12 * std::abs(A(4, 4)));
    CHECK(std::abs(A1(4, 4) - (A(4, 4) - 2 * D * A(0, 4) + D * D * A(0, 0))) < 1e-12 * std::abs(A(4, 4)));
    const Eigen::MatrixXd& B = t0.damping[k];
    CHECK(std::abs(t1.damping[k](4, 4) - (B(4, 4) - 2 * D * B(0, 4) + D * D * B(0, 0))) <
          1e-12 * std::abs(B(4, 4)));
    const cd X5 = t0.excitation[k](4) - D * t0.excitation[k](0);
    CHECK(std::abs(t1.excitation[k](4) - X5) < 1e-12 * std::abs(X5));
  }
}

TEST_CASE("export --modes all: modes 7+ are the flexible basis functions and the own readers round-trip",
          "[exchange]") {
  const Cylinder c;
  const BeamBasis basis(c.model);
  ExchangeRequest rq;
  rq.omega = {0.4, 0.9, 1.7};
  rq.modes = ExchangeModeSet::All;
  rq.kernel = true;
  rq.kernel_frequencies = 300;
  const ExchangeTable t = exchange_table(c.model, *c.db, rq);
  const int F = basis.size() - 2;
  REQUIRE(static_cast<int>(t.dofs.size()) == 6 + F);
  REQUIRE(t.kernel.size() == 1001);
  for (std::size_t k = 0; k < rq.omega.size(); ++k) {
    const HydroSample s = c.db->sample(rq.omega[k]);
    // On elastic soil the paper basis is {1, z, sets}: the flexible functions are 2 .. Q-1.
    const Eigen::MatrixXd flexA = s.A.bottomRightCorner(F, F), tabA = t.added_mass[k].bottomRightCorner(F, F);
    CHECK((flexA - tabA).norm() <= 1e-14 * flexA.norm());
    CHECK((t.added_mass[k] - t.added_mass[k].transpose()).norm() <= 1e-9 * t.added_mass[k].norm());
  }
  const std::string dir = temp_dir();
  write_wamit(t, dir + "/all", 1.0);
  ExchangeFileInfo info;
  info.model_name = "cylinder";
  write_bemio(t, dir + "/all.h5", info);
  write_capytaine(t, dir + "/all.nc", info);
  const ForeignHydro w = read_foreign_hydro(dir + "/all", kRho, kG, 1.0);
  const ForeignHydro b = read_foreign_hydro(dir + "/all.h5", kRho, kG, 1.0);
  const ForeignHydro n = read_foreign_hydro(dir + "/all.nc", kRho, kG, 1.0);
  CHECK(b.format == "bemio");
  CHECK(n.format == "capytaine");
  for (const ForeignHydro* f : {&w, &b, &n}) {
    INFO(f->format);
    const double tol = f->format == "wamit" ? 5e-10 : 1e-14;  // ten printed digits / binary
    REQUIRE(f->omega.size() == rq.omega.size());
    REQUIRE(f->dof_names.size() == t.dofs.size());
    for (std::size_t k = 0; k < rq.omega.size(); ++k) {
      CHECK(std::abs(f->omega[k] - rq.omega[k]) <= tol * rq.omega[k]);
      for (std::size_t i = 0; i < t.dofs.size(); ++i) {
        const auto I = static_cast<Eigen::Index>(i);
        CHECK(std::abs(f->excitation[k](I) - t.excitation[k](I)) <= tol * t.excitation[k].norm());
        for (std::size_t j = 0; j < t.dofs.size(); ++j) {
          const auto J = static_cast<Eigen::Index>(j);
          const double a = std::isnan(f->added_mass[k](I, J)) ? 0.0 : f->added_mass[k](I, J);
          const double bb = std::isnan(f->damping[k](I, J)) ? 0.0 : f->damping[k](I, J);
          CHECK(std::abs(a - t.added_mass[k](I, J)) <= tol * t.added_mass[k].cwiseAbs().maxCoeff());
          CHECK(std::abs(bb - t.damping[k](I, J)) <= tol * t.damping[k].cwiseAbs().maxCoeff());
        }
      }
    }
  }
  // The WAMIT limits round trip too (A33(0) is not written: NaN both sides).
  CHECK(std::isnan(w.added_mass_zero(2, 2)));
  const Eigen::MatrixXd dz = (w.added_mass_infinity - t.added_mass_infinity).unaryExpr([](double v) {
    return std::isnan(v) ? 0.0 : v;
  });
  CHECK(dz.cwiseAbs().maxCoeff() <= 5e-10 * t.added_mass_infinity.cwiseAbs().maxCoeff());
}

TEST_CASE("export: rigid soil and a database without excitation are refused (exit 2)", "[exchange]") {
  const Cylinder c;
  ExchangeRequest rq;
  rq.omega = {1.0};
  Model rigid = c.model;
  rigid.soil.rigid = true;
  CHECK_THROWS_AS(exchange_table(rigid, *c.db, rq), InputError);
  const auto strip = make_hydro_database(c.model, HydroLevel::Strip, HydroLevel::Trefftz);
  CHECK_THROWS_AS(exchange_table(c.model, *strip, rq), InputError);
  rq.omega = {1.0, 0.5};
  CHECK_THROWS_AS(exchange_table(c.model, *c.db, rq), InputError);
}
