// Section loads by equilibrium of the part above a section (loads/SectionLoads, issue 11 item 2, dry part):
// on a dry, elastic-soil Draugen (no sea, empty shaft) driven by a harmonic tip force P, the Ritz solution
// (K - omega^2 M) b = P xi(L) must satisfy, at z = 0, V(0) = k2 W(0) and M(0) = k4 W'(0) (the soil reactions:
// global equilibrium, the 1e-6; here to rounding, since T_V = xi_1 and T_M = L xi_2 there), and along
// the shaft the structural moment E I W''(z) of the Ritz solution converges to the equilibrium moment as the
// basis grows (README "Section loads by equilibrium").
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>

#include "basis/BeamBasis.hpp"
#include "geometry/TowerGeometry.hpp"
#include "loads/SectionLoads.hpp"
#include "model/ModelFile.hpp"
#include "structure/StructuralMatrices.hpp"

using namespace monotower;
using cd = std::complex<double>;

namespace {
struct Solved {
  Model model;
  std::unique_ptr<TowerGeometry> geometry;
  std::unique_ptr<BeamBasis> basis;
  StructuralMatrices st;
  Eigen::VectorXcd b;
};

std::unique_ptr<Solved> solve_dry(double omega, double tip_force, const std::string& functions,
                                  bool rotary = false) {
  auto s = std::make_unique<Solved>();
  s->model = load_model(MONOTOWER_SOURCE_DIR "/models/draugen.toml",
                        {{"environment.sea_depth", "0.0"},
                         {"tower.inner_liquid_level", "7.0"},  // = shaft_bottom: empty shaft
                         {"discretisation.beam_functions", functions},
                         {"physics.rotary_inertia", rotary ? "true" : "false"}});
  s->geometry = std::make_unique<TowerGeometry>(s->model);
  s->basis = std::make_unique<BeamBasis>(s->model);
  s->st = assemble_structure(*s->geometry, *s->basis);
  Eigen::VectorXd v, d1, d2;
  s->basis->evaluate_all(s->model.tower.length, v, d1, d2);
  const Eigen::MatrixXd D = s->st.stiffness - omega * omega * s->st.mass;
  s->b = D.partialPivLu().solve(tip_force * v).cast<cd>();
  return s;
}
}  // namespace

TEST_CASE("Section loads by equilibrium: at the base they equal the soil reactions", "[loads]") {
  for (bool rotary : {false, true})
    for (double omega : {0.0, 1.05, 3.0}) {
      const double P = 1.0e6;
      const auto s = solve_dry(omega, P, "[16, 4, 3]", rotary);
      REQUIRE(lowest_dry_section(*s->geometry) == 0.0);
      const SectionLoad base = section_load_above(*s->geometry, *s->basis, s->b, omega, 0.0, P);
      const BaseReaction soil = base_reaction(*s->basis, s->st.soil, Eigen::Vector3d::Zero(), s->b, omega);
      INFO("omega " << omega << " rotary " << rotary << " V " << base.shear << " soil " << soil.shear << " M "
                    << base.moment << " soil " << soil.moment);
      CHECK(std::abs(base.shear - soil.shear) < 1e-9 * std::abs(soil.shear));
      CHECK(std::abs(base.moment - soil.moment) < 1e-9 * std::abs(soil.moment));
      // Static: the shear is the tip force all along the shaft (no inertia), to rounding.
      if (omega == 0.0)
        CHECK(std::abs(section_load_above(*s->geometry, *s->basis, s->b, 0.0, 150.0, P).shear - P) <
              1e-9 * P);
    }
}

TEST_CASE("Section loads by equilibrium: E I W'' converges to them", "[loads]") {
  // omega = 1.05 rad/s (between the first two bending modes of the dry tower), z = 100 and 200 m. The
  // equilibrium moment itself is an integral of w and converges like w; E I W'' converges slower.
  const double omega = 1.05, P = 1.0e6;
  std::vector<double> gap100, gap200;
  for (const char* f : {"[8, 2, 2]", "[16, 4, 3]", "[32, 8, 6]"}) {
    const auto s = solve_dry(omega, P, f);
    for (double z : {100.0, 200.0}) {
      const cd eq = section_load_above(*s->geometry, *s->basis, s->b, omega, z, P).moment;
      const cd ritz = bending_moment(*s->geometry, *s->basis, s->b, z);
      (z == 100.0 ? gap100 : gap200).push_back(std::abs(ritz - eq) / std::abs(eq));
    }
  }
  INFO("gaps at 100 m " << gap100[0] << " " << gap100[1] << " " << gap100[2] << "; at 200 m " << gap200[0]
                        << " " << gap200[1] << " " << gap200[2]);
  CHECK(gap100.back() < gap100.front());
  CHECK(gap200.back() < gap200.front());
  CHECK(gap100.back() < 0.01);
  CHECK(gap200.back() < 0.01);
}

TEST_CASE("Section loads by equilibrium: wet sections are refused", "[loads][input]") {
  const Model model = load_model(MONOTOWER_SOURCE_DIR "/models/draugen.toml");
  const TowerGeometry geometry(model);
  const BeamBasis basis(model);
  CHECK(lowest_dry_section(geometry) == Approx(250.0));
  CHECK_THROWS_WITH(section_load_above(geometry, basis, Eigen::VectorXcd::Zero(basis.size()), 1.0, 100.0),
                    Catch::Contains("dry sections"));
}
