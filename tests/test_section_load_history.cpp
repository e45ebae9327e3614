// Section loads in the time domain ([section_loads] heights, statespace/SectionLoadHistory, issue 11 item 3):
// on a dry, elastic-soil Draugen (no sea, empty shaft) with every mode retained and no structural damping,
// the integrated DOFs satisfy the Ritz equations of motion, whose rows xi_1 = 1 and xi_2 = z / L are the
// force and moment balance of the whole tower; so the shear and moment at z = 0 by equilibrium of the part
// above (inertia, gravity, the pulse) must equal the soil reactions k2 W(0), k4 W'(0) of /loads/base_shear
// and /loads/overturning_moment at every sample (global equilibrium, the 1e-6). Above a point load
// the shear and moment lose exactly its force and arm. Heights off the tower are refused (exit 2, one line);
// wet heights are tested in test_wet_section_loads.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "output/Hdf5File.hpp"
#include "support/CliRun.hpp"

using namespace monotower;
namespace fs = std::filesystem;

namespace {
fs::path write_scenario(const std::string& name, const std::string& heights, bool dry) {
  const fs::path dir = cli_run::work_dir("test_section_load_history_files");
  const fs::path p = dir / (name + ".toml");
  std::ofstream(p) << "name = \"" << name << "\"\nmodel = \"" MONOTOWER_SOURCE_DIR "/models/draugen.toml\"\n"
                   << (dry ? "[model_overrides]\n\"environment.sea_depth\" = 0.0\n"
                             "\"tower.inner_liquid_level\" = 7.0\n"
                           : "")
                   << "[initial]\nkind = \"tip_displacement\"\nvalue = 0.05\n"
                      "[[load]]\nkind = \"half_sine\"\nz = 150.0\nstart = 1.0\nduration = 0.5\npeak = 2.0e6\n"
                      "[simulation]\nduration = 20.0\nsample_interval = 0.01\nintegrator = \"exact\"\n"
                      "radiation = \"none\"\nmode_count = 1000\n"
                      "[section_loads]\nheights = "
                   << heights << "\n[output]\nfile = \"" << (dir / (name + ".h5")).string() << "\"\n";
  return p;
}
}  // namespace

TEST_CASE("Section loads in the time domain: at the base they equal the soil reactions", "[loads][cli]") {
  const fs::path p = write_scenario("dry-draugen", "[0.0, 149.999, 150.0, 250.0]", true);
  const cli_run::Run sim = cli_run::run("simulate", p);
  INFO(sim.err);
  REQUIRE(sim.code == 0);
  Hdf5Reader f(fs::path(p).replace_extension(".h5").string());
  const Eigen::MatrixXd V = f.read_matrix("/loads/section_shear"), M = f.read_matrix("/loads/section_moment");
  const std::vector<double> v0 = f.read("/loads/base_shear"), m0 = f.read("/loads/overturning_moment");
  const std::vector<double> t = f.read("/time");
  REQUIRE(V.rows() == static_cast<Eigen::Index>(v0.size()));
  REQUIRE(V.cols() == 4);
  CHECK(f.units("/loads/section_shear") == "N");
  CHECK(f.units("/loads/section_moment") == "N m");
  CHECK(f.units("/loads/section_heights") == "m");
  double vmax = 0, mmax = 0, verr = 0, merr = 0, jump_v = 0, jump_m = 0;
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    vmax = std::max(vmax, std::abs(v0[k]));
    mmax = std::max(mmax, std::abs(m0[k]));
    verr = std::max(verr, std::abs(V(i, 0) - v0[k]));
    merr = std::max(merr, std::abs(M(i, 0) - m0[k]));
    // Across the pulse at z = 150 m (a load at z acts on the part below z): the pulse P(t) = 2e6 sin(pi
    // (t - 1) / 0.5) on [1, 1.5) s plus the inertia of the 1 mm in between (~1e-5 of P).
    const double P =
        (t[k] >= 1.0 && t[k] < 1.5) ? 2.0e6 * std::sin(3.14159265358979323846 * (t[k] - 1.0) / 0.5) : 0.0;
    if (P > 1.0e6) {
      jump_v = std::max(jump_v, std::abs((V(i, 1) - V(i, 2)) - P) / P);
      jump_m = std::max(jump_m, std::abs((M(i, 1) - M(i, 2)) - 0.001 * V(i, 1)) / std::abs(M(i, 1)));
    }
  }
  INFO("shear error " << verr / vmax << ", moment error " << merr / mmax << ", jumps " << jump_v << " "
                      << jump_m);
  CHECK(vmax > 0);
  CHECK(verr < 1e-6 * vmax);
  CHECK(merr < 1e-6 * mmax);
  CHECK(jump_v < 1e-3);
  CHECK(jump_m < 1e-6);  // M(z - dz) = M(z) + V dz: the moment is continuous
}

TEST_CASE("Section loads in the time domain: heights off the tower and bad lists are refused",
          "[loads][cli]") {
  for (const std::string& h :
       {std::string("[300.0]"), std::string("[-1.0]"), std::string("[nan]"), std::string("[\"a\"]")}) {
    const fs::path p = write_scenario("wet-draugen", h, false);
    INFO(h);
    cli_run::check_bad_input("simulate", p, {"section_loads.heights"});
  }
}
