// rao --sea-state (issue 11): response spectra S_r = |H|^2 S and their short-term statistics against closed
// forms written here independently:
//  * H = 1 on a Pierson-Moskowitz spectrum (DNV-RP-C205 (2010) 3.5.5.1): m0 = Hs^2 / 16 and
//    m2 = (5/32) Hs^2 wp^2 sqrt(pi/5) (substituting s = 1/omega, v = s^2 turns int omega^-3 e^{-c omega^-4}
//    into a Gaussian integral), so T_z = Tp sqrt(2 / (5 sqrt(pi/5))) = 0.71037 Tp;
//  * an oscillator H = 1/(k - m w^2 - i c w) in white noise S0: int_0^inf |H|^2 dw = pi / (2 k c) and
//    int_0^inf w^2 |H|^2 dw = pi / (2 m c) (residues), so T_z = 2 pi sqrt(m / k), the natural period;
//  * the Rayleigh most probable maximum sigma sqrt(2 ln(D / T_z));
// and the command's file against the trapezoid of its own H with an independent JONSWAP, plus bad input.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>

#include "output/Hdf5File.hpp"
#include "response/ResponseStatistics.hpp"
#include "support/CliRun.hpp"

using namespace monotower;

namespace {
constexpr double kPiTest = 3.14159265358979323846;

Eigen::VectorXd grid(double from, double to, int n) {
  Eigen::VectorXd w(n);
  for (int k = 0; k < n; ++k) w(k) = from + (to - from) * k / (n - 1);
  return w;
}

// DNV-RP-C205 3.5.5.1/3.5.5.2 (independent of waves/WaveSpectrum).
double pm(double w, double hs, double tp) {
  const double wp = 2 * kPiTest / tp;
  return 5.0 / 16.0 * hs * hs * std::pow(wp, 4) * std::pow(w, -5) * std::exp(-1.25 * std::pow(w / wp, -4));
}
double jonswap(double w, double hs, double tp, double gamma) {
  const double wp = 2 * kPiTest / tp, sigma = w <= wp ? 0.07 : 0.09;
  return (1 - 0.287 * std::log(gamma)) * pm(w, hs, tp) *
         std::pow(gamma, std::exp(-(w - wp) * (w - wp) / (2 * sigma * sigma * wp * wp)));
}
}  // namespace

TEST_CASE("Sea-state statistics: Pierson-Moskowitz moments and Rayleigh maximum in closed form",
          "[waves][response][sea-state]") {
  const double hs = 3.0, tp = 10.0, duration = 10800.0;
  const Eigen::VectorXd w = grid(0.05, 40.0, 40000);
  Eigen::VectorXd S(w.size());
  for (int k = 0; k < w.size(); ++k) S(k) = pm(w(k), hs, tp);
  const ResponseStatistics r = response_statistics(w, Eigen::VectorXcd::Ones(w.size()), S, duration);
  // Truncation above 40 rad/s: ~ (wp / 40)^4 / 4 ~ 1e-7 of m0; trapezoid on dw = 1e-3 ~ 1e-7.
  CHECK(r.m0 == Approx(hs * hs / 16).epsilon(1e-6));
  const double wp = 2 * kPiTest / tp;
  // m2's tail decays only like omega^-2: int_40^inf omega^2 S ~ (5/16) Hs^2 wp^4 / (2 * 40^2) (3e-4 of m2),
  // added back here; what remains is the trapezoid error.
  const double tail = 5.0 / 16.0 * hs * hs * std::pow(wp, 4) / (2 * 40.0 * 40.0);
  const double m2 = 5.0 / 32.0 * hs * hs * wp * wp * std::sqrt(kPiTest / 5);
  CHECK(r.m2 + tail == Approx(m2).epsilon(1e-6));
  CHECK(2 * kPiTest * std::sqrt(r.m0 / (r.m2 + tail)) ==
        Approx(tp * std::sqrt(2 / (5 * std::sqrt(kPiTest / 5)))).epsilon(1e-6));
  CHECK(r.significant == Approx(hs).epsilon(1e-6));
  const double n = duration / r.zero_crossing;
  CHECK(r.most_probable_max == Approx(hs / 4 * std::sqrt(2 * std::log(n))).epsilon(1e-6));
}

TEST_CASE("Sea-state statistics: an oscillator in white noise", "[waves][response][sea-state]") {
  const double k = 4.0e6, m = 1.0e5, c = 2 * 0.02 * std::sqrt(k * m), s0 = 0.3;  // 2 % damping
  const Eigen::VectorXd w = grid(1e-4, 200.0, 400001);
  Eigen::VectorXcd H(w.size());
  for (int j = 0; j < w.size(); ++j) H(j) = 1.0 / std::complex<double>(k - m * w(j) * w(j), -c * w(j));
  const ResponseStatistics r = response_statistics(w, H, Eigen::VectorXd::Constant(w.size(), s0), 3600.0);
  // Tails: int_200^inf |H|^2 ~ 1/(3 m^2 200^3) (1e-6 of m0); m2's tail 1/(m^2 200) is 5e-4 of m2 (the
  // white noise's m2 converges only like 1/omega): tolerances 1e-5 and 1e-3.
  CHECK(r.m0 == Approx(s0 * kPiTest / (2 * k * c)).epsilon(1e-5));
  CHECK(r.m2 == Approx(s0 * kPiTest / (2 * m * c)).epsilon(1e-3));
  CHECK(r.zero_crossing == Approx(2 * kPiTest * std::sqrt(m / k)).epsilon(1e-3));
}

TEST_CASE("rao --sea-state: the file's spectra and statistics, bad input",
          "[waves][response][sea-state][cli]") {
  const auto dir = cli_run::work_dir("rao_sea_state");
  const auto model = dir / "draugen.toml";
  cli_run::fs::copy_file(cli_run::fs::path(MONOTOWER_SOURCE_DIR) / "models/draugen.toml", model,
                         cli_run::fs::copy_options::overwrite_existing);
  const std::string out = (dir / "sea.h5").string();
  const cli_run::Run r = cli_run::run("rao", model,
                                      {"--omega-from", "0.1", "--omega-to", "2.5", "--count", "60",
                                       "--sea-state", "jonswap:hs=12,tp=14,gamma=3.3", "--duration", "3600",
                                       "--height", "100", "--height", "260", "-o", out});
  INFO(r.out << r.err);
  REQUIRE(r.code == 0);
  CHECK(r.out.find("4 sqrt(m0)") != std::string::npos);
  Hdf5Reader f(out);
  const auto w = f.read("/rao/omega");
  const Eigen::MatrixXd tip = f.read_matrix("/rao/tip"), shear = f.read_matrix("/loads/base_shear");
  // The trapezoid of |H|^2 S with the JONSWAP written above; 4 sqrt(m0); T_z; sigma sqrt(2 ln N).
  double m0 = 0, m2 = 0, v0 = 0;
  for (std::size_t k = 1; k < w.size(); ++k) {
    auto sr = [&](std::size_t j, const Eigen::MatrixXd& h) {
      return (h(j, 0) * h(j, 0) + h(j, 1) * h(j, 1)) * jonswap(w[j], 12, 14, 3.3);
    };
    const double dw = w[k] - w[k - 1];
    m0 += 0.5 * (sr(k - 1, tip) + sr(k, tip)) * dw;
    m2 += 0.5 * (w[k - 1] * w[k - 1] * sr(k - 1, tip) + w[k] * w[k] * sr(k, tip)) * dw;
    v0 += 0.5 * (sr(k - 1, shear) + sr(k, shear)) * dw;
  }
  CHECK(f.read("/sea_state/tip/std")[0] == Approx(std::sqrt(m0)).epsilon(1e-10));
  CHECK(f.read("/sea_state/tip/significant")[0] == Approx(4 * std::sqrt(m0)).epsilon(1e-10));
  // Issue 24: 4 sqrt(m0) is a double amplitude (as Hs), labelled so; the amplitude 2 sqrt(m0) stands beside
  // the most probable maximum, an amplitude too.
  CHECK(f.read("/sea_state/tip/significant_amplitude")[0] == Approx(2 * std::sqrt(m0)).epsilon(1e-10));
  CHECK(r.out.find("2-ampl. 4 sqrt(m0)") != std::string::npos);
  CHECK(r.out.find("MPM amplitude") != std::string::npos);
  const double tz = 2 * kPiTest * std::sqrt(m0 / m2);
  CHECK(f.read("/sea_state/tip/zero_crossing_period")[0] == Approx(tz).epsilon(1e-10));
  CHECK(f.read("/sea_state/tip/most_probable_maximum")[0] ==
        Approx(std::sqrt(m0) * std::sqrt(2 * std::log(3600 / tz))).epsilon(1e-10));
  CHECK(f.read("/sea_state/base_shear/std")[0] == Approx(std::sqrt(v0)).epsilon(1e-10));
  CHECK(f.units("/sea_state/tip/spectrum") == "(m)^2 s/rad");
  CHECK(f.units("/sea_state/base_shear/most_probable_maximum") == "N");
  // Section loads by equilibrium at the dry height (z = 260 m, above the sea and the contained liquid at
  // 250 m) and at the wet 100-m height (with the hydrodynamic rows of its test fields, SectionHydro): both
  // columns are finite and both get sea-state channels.
  const Eigen::MatrixXd sm = f.read_matrix("/loads/section_moment_real");
  REQUIRE(sm.cols() == 2);
  CHECK(std::isfinite(sm(0, 0)));
  CHECK(std::isfinite(sm(0, 1)));
  CHECK(f.units("/sea_state/section_moment_z260/std") == "N m");
  CHECK(f.units("/sea_state/section_moment_z100/std") == "N m");

  using cli_run::check_bad_input;
  const std::vector<std::string> g = {"--omega-from", "0.1", "--omega-to", "2", "--count", "5"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = g;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  check_bad_input("rao", model, {"--sea-state", "gamma", "[1, 7]"},
                  with({"--sea-state", "jonswap:hs=12,tp=14,gamma=8"}));
  check_bad_input("rao", model, {"--sea-state", "hs must be > 0"},
                  with({"--sea-state", "jonswap:hs=-1,tp=14"}));
  check_bad_input("rao", model, {"--sea-state", "tp must be > 0"}, with({"--sea-state", "pm:hs=2,tp=0"}));
  check_bad_input("rao", model, {"--sea-state", "needs hs and tp"}, with({"--sea-state", "jonswap:hs=2"}));
  check_bad_input("rao", model, {"--sea-state", "unknown spectrum"},
                  with({"--sea-state", "bretschneider:hs=2"}));
  check_bad_input("rao", model, {"--sea-state", "unknown key"},
                  with({"--sea-state", "pm:hs=2,tp=8,gamma=2"}));
  check_bad_input("rao", model, {"--duration", "needs --sea-state"}, with({"--duration", "60"}));
  check_bad_input("rao", model, {"--duration", "> 0"},
                  with({"--sea-state", "pm:hs=2,tp=8", "--duration", "-5"}));
}
