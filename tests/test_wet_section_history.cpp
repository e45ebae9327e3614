// Wet [section_loads] heights in the time domain (statespace/WetSectionHistory, issue 11): the hydrodynamic
// loads on the part above a wet section from the test fields' kernel, A(inf), Haskind X and contained
// liquid, post hoc from the samples.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/Constants.hpp"
#include "output/Hdf5File.hpp"
#include "statespace/WetSectionHistory.hpp"
#include "support/CliRun.hpp"
#include "support/SteadyState.hpp"

using namespace monotower;
namespace fs = std::filesystem;

TEST_CASE("Causal trapezoid convolution by FFT against a closed form", "[loads]") {
  // k(t) = e^{-t}, v(t) = sin t: int_0^t e^{-(t - s)} sin s ds = (sin t - cos t + e^{-t}) / 2. The trapezoid
  // rule's error is (h^2 / 12) t max|d^2/ds^2 (k v)| <= (h^2 / 12) t 2 (|(k v)''| <= 2 here); at h = 0.01
  // and t <= 20: 3.4e-4; the measured error is ~1e-6 (the integrand's second derivative is smaller).
  const double h = 0.01;
  const Eigen::Index n = 2001, nk = 1500;  // the kernel shorter than the signal: e^{-15} is dropped
  Eigen::VectorXd k(nk), v(n);
  for (Eigen::Index i = 0; i < nk; ++i) k[i] = std::exp(-h * static_cast<double>(i));
  for (Eigen::Index i = 0; i < n; ++i) v[i] = std::sin(h * static_cast<double>(i));
  const Eigen::VectorXd c = causal_convolution(k, v, h);
  REQUIRE(c.size() == n);
  double err = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double t = h * static_cast<double>(i);
    err = std::max(err, std::abs(c[i] - 0.5 * (std::sin(t) - std::cos(t) + std::exp(-t))));
  }
  CHECK(std::abs(c[0]) < 1e-15);  // the empty integral at t = 0 (FFT rounding only)
  CHECK(err < 2e-5);              // h^2 / 12 * 20 * 2 / 10: a tenth of the bound, ~10x the measured error
}

namespace {
fs::path regular_wave(const std::string& name, const std::string& extra_edit = "") {
  std::string text =
      cli_run::read_file(fs::path(MONOTOWER_SOURCE_DIR) / "scenarios/draugen-regular-wave.toml");
  text = cli_run::replaced(text, "model = \"../models/", "model = \"" MONOTOWER_SOURCE_DIR "/models/");
  text = cli_run::replaced(text, "structural_ratio = 0.01", "structural_ratio = 0.0");
  text = cli_run::replaced(text, "mode_cutoff_period = 0.2", "mode_cutoff_period = 0.05");
  // 300.03 s: the last sample falls off the 0.05-s grid (t = duration), the convolution's direct-sum case.
  text = cli_run::replaced(text, "duration = 800.0 ", "duration = 300.03 ");
  if (!extra_edit.empty()) text = cli_run::replaced(text, "excitation = \"trefftz\"", extra_edit);
  const fs::path dir = cli_run::work_dir("test_wet_section_history_files");
  text = cli_run::replaced(text, "file = \"output/draugen-regular-wave.h5\"",
                           "file = \"" + (dir / (name + ".h5")).string() + "\"");
  const fs::path p = dir / (name + ".toml");
  std::ofstream(p) << text << "[section_loads]\nheights = [0.0, 100.0, 200.0]\n";
  return p;
}
}  // namespace

TEST_CASE("Wet section loads in a regular wave equal rao --height and at z = 0 the soil reactions",
          "[loads][waves][cli][trefftz]") {
  // Draugen (sea and shaft liquid to 250 m: every height below 250 m is wet), T = 10 s, H = 5 m, no
  // structural damping (rao has none), modes to 0.05 s (15 retained), state-space radiation, 300.03 s: the
  // steady state fitted over the whole periods of the last third, y = A cos wt + B sin wt + C, must equal
  // a * H(omega) of `rao --height` within the tolerance of the base-load test in test_waves (0.5 %, 1 deg).
  // Measured (2026-12-18): |ratio - 1| <= 9e-5 and <= 0.004 deg at z = 0, 100, 200 m (2.7e-4 with
  // radiation = "convolution").
  const double period = 10.0, a = 2.5, w = 2 * kPi / period;
  const fs::path p = regular_wave("regular");
  const cli_run::Run sim = cli_run::run("simulate", p);
  INFO(sim.err);
  REQUIRE(sim.code == 0);
  Hdf5Reader f(fs::path(p).replace_extension(".h5").string());
  const auto t = f.read("/time");
  const Eigen::MatrixXd V = f.read_matrix("/loads/section_shear"), M = f.read_matrix("/loads/section_moment");
  REQUIRE(V.cols() == 3);
  const double start = t.back() - period * std::floor(t.back() / 3 / period);
  auto fitted = [&](const Eigen::MatrixXd& y, Eigen::Index col) {
    return testing::steady_amplitude(t, Eigen::VectorXd(y.col(col)), w, start, a);
  };
  const cli_run::CsvRow column =
      cli_run::draugen_rao_row(cli_run::work_dir("test_wet_section_history_files"), w,
                               {"--height", "0", "--height", "100", "--height", "200"});
  const std::vector<std::string> z = {"0", "100", "200"};
  for (Eigen::Index h = 0; h < 3; ++h) {
    const std::string zs = z[static_cast<std::size_t>(h)];
    const std::complex<double> v_rao(column["section_shear_z" + zs + "_re_N"],
                                     column["section_shear_z" + zs + "_im_N"]);
    const std::complex<double> m_rao(column["section_moment_z" + zs + "_re_Nm"],
                                     column["section_moment_z" + zs + "_im_Nm"]);
    const std::complex<double> v_sim = fitted(V, h), m_sim = fitted(M, h);
    INFO("z = " << zs << ": shear " << v_sim << " rao " << v_rao << ", moment " << m_sim << " rao " << m_rao);
    CHECK(std::abs(std::abs(v_sim) / std::abs(v_rao) - 1) < 0.005);
    CHECK(std::abs(std::arg(v_sim / v_rao)) * 180 / kPi < 1.0);
    CHECK(std::abs(std::abs(m_sim) / std::abs(m_rao) - 1) < 0.005);
    CHECK(std::abs(std::arg(m_sim / m_rao)) * 180 / kPi < 1.0);
  }
  // z = 0 on elastic soil: T_V = xi_1, T_M = L xi_2, so the section loads are the rows xi_1, xi_2 of the
  // equations of motion with the exact kernel, and the soil reactions k2 W(0), k4 W'(0) balance them
  // exactly only when those rows are integrated: with 15 of 31 modes retained the run satisfies the
  // projected rows only. Measured: max_t |V(0) - base shear| = 1.16e-3 of the peak base shear and 1.33e-3
  // for the moment, the same with radiation = "convolution" (so not the state-space fit; modal truncation).
  const std::vector<double> v0 = f.read("/loads/base_shear"), m0 = f.read("/loads/overturning_moment");
  const double verr = testing::relative_mismatch(Eigen::VectorXd(V.col(0)), v0);
  const double merr = testing::relative_mismatch(Eigen::VectorXd(M.col(0)), m0);
  INFO("z = 0 against the soil reactions: shear " << verr << ", moment " << merr);
  CHECK(verr < 3e-3);
  CHECK(merr < 3e-3);
}

TEST_CASE("Wet section heights with the strip excitation are refused", "[loads][cli][input]") {
  const fs::path p = regular_wave("strip", "excitation = \"strip\"");
  cli_run::check_bad_input("simulate", p, {"section_loads.heights", "trefftz"});
}

TEST_CASE("Wet section loads at z = 0 equal the soil reactions when every mode is integrated",
          "[loads][cli]") {
  // Draugen with its shaft liquid and sloshing modes, radiation = "none" (no external sea water in the run
  // or in the loads), every mode retained (31), the exact propagator, a tip release and a pulse at 150 m:
  // the integrated DOFs satisfy all Ritz rows, whose rows xi_1 = 1 and xi_2 = z / L are the force and
  // moment balance, so the section loads at z = 0 with the contained-liquid rows A_int[T] b'' and the
  // sloshing coupling D[., T] e'' / kappa must equal the soil reactions to rounding (the dry test's 1e-6;
  // measured 4e-13 of the peak, 5.6e-13 for the moment). A wrong sloshing scaling gave 2.3e-2 and 5.9e-2.
  const fs::path dir = cli_run::work_dir("test_wet_section_history_files");
  const fs::path p = dir / "liquid.toml";
  std::ofstream(p) << "name = \"liquid\"\nmodel = \"" MONOTOWER_SOURCE_DIR "/models/draugen.toml\"\n"
                   << "[initial]\nkind = \"tip_displacement\"\nvalue = 0.05\n"
                      "[[load]]\nkind = \"half_sine\"\nz = 150.0\nstart = 1.0\nduration = 0.5\npeak = 2.0e6\n"
                      "[simulation]\nduration = 20.0\nsample_interval = 0.01\nintegrator = \"exact\"\n"
                      "radiation = \"none\"\nmode_count = 1000\n"
                      "[section_loads]\nheights = [0.0, 100.0]\n[output]\nfile = \""
                   << (dir / "liquid.h5").string() << "\"\n";
  const cli_run::Run sim = cli_run::run("simulate", p);
  INFO(sim.err);
  REQUIRE(sim.code == 0);
  Hdf5Reader f((dir / "liquid.h5").string());
  const Eigen::MatrixXd V = f.read_matrix("/loads/section_shear"), M = f.read_matrix("/loads/section_moment");
  const std::vector<double> v0 = f.read("/loads/base_shear"), m0 = f.read("/loads/overturning_moment");
  const double verr = testing::relative_mismatch(Eigen::VectorXd(V.col(0)), v0);
  const double merr = testing::relative_mismatch(Eigen::VectorXd(M.col(0)), m0);
  INFO("shear " << verr << ", moment " << merr);
  CHECK(*std::max_element(v0.begin(), v0.end()) > 0);
  CHECK(verr < 1e-6);
  CHECK(merr < 1e-6);
}
