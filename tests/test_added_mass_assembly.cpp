// The assembly of the external added mass against closed forms (issue 25, item 6): a uniform bottom-mounted
// cylinder of radius a in water of depth d, whose strip-theory added mass per length is the classical
// rho pi a^2 (the displaced mass of a two-dimensional circle, C_a = 1), so the generalised matrix of the
// rigid pair xi_1 = 1, xi_2 = z / L is
//   A_11 = rho pi a^2 d,  A_12 = rho pi a^2 d^2 / (2 L),  A_22 = rho pi a^2 d^3 / (3 L^2)      (exactly),
// and every entry A_ij = rho pi a^2 \int_0^d xi_i xi_j dz (Gauss-Legendre here, 40 points per 10 m). The
// Trefftz level's rigid-lid limit A(0) of the translation is the same displaced mass exactly (the flow is
// two-dimensional for W = 1), and its A(omega) tends to it at long waves. Tolerances: 1e-12 (strip: a
// quadrature of polynomials), 1e-9 (Trefftz A(0), an eigenfunction sum), 2e-3 at omega = 0.02 (O((ka)^2 log
// ka), test_external_trefftz).
#include <catch2/catch.hpp>
#include <cmath>

#include "hydro/ExternalTrefftz.hpp"
#include "hydro/ExternalWater.hpp"
#include "model/ModelFile.hpp"
#include "support/CylinderModel.hpp"
#include "support/ModelSetup.hpp"

using namespace monotower;

TEST_CASE("Added mass assembly: a uniform cylinder has the classical rho pi a^2 per length",
          "[hydro][assembly]") {
  constexpr double kPi = 3.14159265358979323846, kRho = 1025.0;
  for (const double a : {4.25, 8.2}) {
    const double d = a < 5.0 ? 45.0 : 250.0, L = d + 40.0, c = 0.4 * d;
    INFO("a = " << a << ", d = " << d);
    const test_models::ModelSetup s(load_model_text(test_models::cylinder_toml(a, a, c, d, L), "cylinder"));
    const auto strip = make_strip_external(*s.geometry, *s.basis);
    const Eigen::MatrixXd A = strip->added_mass(1.0);
    const double m = kRho * kPi * a * a;
    CHECK(A(0, 0) == Approx(m * d).epsilon(1e-12));
    CHECK(A(0, 1) == Approx(m * d * d / (2.0 * L)).epsilon(1e-12));
    CHECK(A(1, 1) == Approx(m * d * d * d / (3.0 * L * L)).epsilon(1e-12));
    // every entry against rho pi a^2 \int_0^d xi_i xi_j dz, composite Gauss-Legendre (5 points per 1 m)
    const int Q = s.basis->size();
    Eigen::MatrixXd G = Eigen::MatrixXd::Zero(Q, Q);
    const double x5[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                          0.9061798459386640};
    const double w5[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                          0.2369268850561891};
    const int panels = static_cast<int>(std::ceil(d));
    Eigen::VectorXd v(Q), d1(Q), d2(Q);
    for (int p = 0; p < panels; ++p)
      for (int q = 0; q < 5; ++q) {
        const double h = d / panels, z = (p + 0.5) * h + 0.5 * h * x5[q];
        s.basis->evaluate_all(z, v, d1, d2);
        G += 0.5 * h * w5[q] * v * v.transpose();
      }
    for (int i = 0; i < Q; ++i)
      for (int j = 0; j < Q; ++j) CHECK(A(i, j) == Approx(m * G(i, j)).epsilon(1e-10).margin(1e-6 * m));
    // the Trefftz level: A(0) of the translation is the displaced mass; A(omega -> 0) tends to it
    const TrefftzExternal t(*s.geometry, *s.basis, TrefftzOptions::from_model(s.model));
    CHECK(t.added_mass_zero()(0, 0) == Approx(m * d).epsilon(1e-9));
    CHECK(t.added_mass(0.02)(0, 0) == Approx(m * d).epsilon(2e-3));
  }
}
