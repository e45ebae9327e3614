// Campaigns (issue 12): the draws against the requested distributions (closed-form moments written here,
// not taken from the code under test), grid order, LHS strata, determinism across -j, shards + merge,
// MPI ranks and resume (bit for bit against the serial run), failed samples, and bad campaign files.
// The CLI runs use strip hydrodynamics (a few ms per sample) to stay short.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>

#include "campaign/CampaignFile.hpp"
#include "campaign/Random.hpp"
#include "campaign/Sampler.hpp"
#include "campaign/Transport.hpp"
#include "core/Constants.hpp"
#include "output/Hdf5File.hpp"
#include "support/CliRun.hpp"

namespace fs = std::filesystem;
using namespace monotower;

namespace {
const std::string kCampaignDir = std::string(MONOTOWER_SOURCE_DIR) + "/scenarios/campaigns/";

campaign::Campaign campaign_from(const std::string& text) {
  // The label sits in scenarios/campaigns/ so that model = "../../models/draugen.toml" resolves.
  return campaign::load_campaign_text(text, kCampaignDir + "test.toml");
}

std::string header(const std::string& method, int samples, int seed = 11) {
  return "name = \"t\"\nmodel = \"../../models/draugen.toml\"\n[analysis]\nexternal = \"strip\"\n"
         "internal = \"strip\"\n[sampling]\nmethod = \"" +
         method + "\"\nsamples = " + std::to_string(samples) + "\nseed = " + std::to_string(seed) + "\n";
}
const std::string kKeep = "[outputs]\nkeep = [\"structural_periods[0]\"]\n";

struct Moments {
  double mean = 0, std = 0;
};
Moments moments(const std::vector<double>& v) {
  Moments m;
  for (double x : v) m.mean += x;
  m.mean /= double(v.size());
  for (double x : v) m.std += (x - m.mean) * (x - m.mean);
  m.std = std::sqrt(m.std / double(v.size() - 1));
  return m;
}

std::vector<std::vector<double>> columns(const campaign::Campaign& c) {
  const campaign::Sampler s(c);
  std::vector<std::vector<double>> cols(c.parameters.size());
  for (std::int64_t i = 0; i < c.samples; ++i) {
    const auto x = s.inputs(i);
    for (std::size_t k = 0; k < x.size(); ++k) cols[k].push_back(x[k]);
  }
  return cols;
}

double phi(double x) { return std::exp(-0.5 * x * x) / std::sqrt(2 * kPi); }
double Phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

// Every dataset of two campaign files equal bit for bit (NaN = NaN), attributes aside from none.
void require_same_file(const fs::path& a, const fs::path& b) {
  Hdf5Reader ra(a.string()), rb(b.string());
  for (const char* name :
       {"/inputs/values", "/outputs/values", "/status", "/statistics/mean", "/statistics/std",
        "/statistics/q05", "/statistics/q50", "/statistics/q95", "/statistics/spearman",
        "/statistics/histogram/edges", "/statistics/histogram/counts", "/failed/index"}) {
    INFO(name);
    const Eigen::MatrixXd x = ra.read_matrix(name), y = rb.read_matrix(name);
    REQUIRE(x.rows() == y.rows());
    REQUIRE(x.cols() == y.cols());
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      const double u = x.data()[i], v = y.data()[i];
      REQUIRE(((std::isnan(u) && std::isnan(v)) || std::memcmp(&u, &v, sizeof u) == 0));
    }
  }
  CHECK(ra.read_strings("/failed/reason") == rb.read_strings("/failed/reason"));
  CHECK(ra.read_strings("/campaign/file") == rb.read_strings("/campaign/file"));
}

fs::path write_file(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p;
}

// A small eigen campaign on Draugen (strip hydrodynamics), 24 samples, three inputs, one failing band.
std::string small_campaign(bool with_failures) {
  std::string s = "name = \"small\"\nmodel = \"" + std::string(MONOTOWER_SOURCE_DIR) +
                  "/models/draugen.toml\"\n[analysis]\nexternal = \"strip\"\ninternal = \"strip\"\n"
                  "[sampling]\nmethod = \"latin-hypercube\"\nsamples = 24\nseed = 5\n";
  s += with_failures ? "[[parameter]]\nkey = \"soil.shear_modulus\"\ndistribution = \"uniform\"\n"
                       "lower = -2.0e8\nupper = 9.0e8\n"
                     : "[[parameter]]\nkey = \"soil.shear_modulus\"\ndistribution = \"lognormal\"\n"
                       "mean = 5.0e8\nstd = 1.5e8\n";
  s += "[[parameter]]\nkey = \"top_body.mass\"\ndistribution = \"normal\"\nmean = 2.3e7\nstd = 2.0e6\n"
       "[[parameter]]\nkey = \"top_body.centre_of_gravity\"\ndistribution = \"discrete\"\n"
       "values = [5.0, 13.75, 20.0]\nweights = [1, 2, 1]\n"
       "[correlation]\nmatrix = [[1, 0.3, 0], [0.3, 1, 0], [0, 0, 1]]\n"
       "[outputs]\nkeep = [\"structural_periods[0:2]\", \"coupled_periods[0]\", \"heave_period\"]\n";
  return s;
}
}  // namespace

TEST_CASE("inverse normal CDF inverts Phi (std::erfc) to 1e-14", "[campaign]") {
  // Acklam's approximation (1.15e-9) plus one Halley step: Phi(Phi^{-1}(p)) = p to rounding of erfc.
  for (double p : {1e-12, 1e-8, 1e-4, 0.01, 0.02425, 0.1, 0.3, 0.5, 0.7, 0.9, 0.97575, 0.999, 1 - 1e-8}) {
    INFO("p = " << p);
    CHECK(Phi(campaign::inverse_normal_cdf(p)) == Approx(p).epsilon(1e-14).margin(1e-300));
  }
  CHECK(campaign::inverse_normal_cdf(0.5) == Approx(0.0).margin(1e-15));
  CHECK(campaign::inverse_normal_cdf(0.975) == Approx(1.959963984540054).epsilon(1e-13));  // tables
}

TEST_CASE("Monte Carlo draws match the requested distributions (moments, 20000 samples)", "[campaign]") {
  // Statistical tolerance: the sample mean within 5 standard errors sigma / sqrt(N) of the exact mean;
  // the sample standard deviation within 4 % of the exact one (5 standard errors of s for kurtosis
  // up to 5, which covers every distribution here). A seed is fixed, so the test is deterministic;
  // a 5-sigma miss would have probability < 1e-6 for a correct sampler.
  const int n = 20000;
  const auto c =
      campaign_from(header("monte-carlo", n) +
                    "[[parameter]]\nkey = \"soil.shear_modulus\"\ndistribution = \"lognormal\"\n"
                    "mean = 5.0e8\nstd = 1.5e8\n"
                    "[[parameter]]\nkey = \"top_body.mass\"\ndistribution = \"normal\"\n"
                    "mean = 2.3e7\nstd = 2.0e6\n"
                    "[[parameter]]\nkey = \"soil.poisson_ratio\"\ndistribution = \"uniform\"\n"
                    "lower = 0.25\nupper = 0.45\n"
                    "[[parameter]]\nkey = \"top_body.centre_of_gravity\"\n"
                    "distribution = \"truncated-normal\"\nmean = 13.75\nstd = 5.0\nlower = 5.0\n"
                    "upper = 30.0\n"
                    "[[parameter]]\nkey = \"top_body.radius_of_gyration\"\ndistribution = \"discrete\"\n"
                    "values = [20.0, 28.0, 36.0]\nweights = [1.0, 2.0, 1.0]\n" +
                    kKeep);
  const auto cols = columns(c);
  // truncated normal (Johnson, Kotz & Balakrishnan, Continuous Univariate Distributions 1, ch. 13)
  const double a = (5.0 - 13.75) / 5.0, b = (30.0 - 13.75) / 5.0, z = Phi(b) - Phi(a);
  const double tn_mean = 13.75 + 5.0 * (phi(a) - phi(b)) / z;
  const double tn_std =
      5.0 * std::sqrt(1 + (a * phi(a) - b * phi(b)) / z - std::pow((phi(a) - phi(b)) / z, 2));
  // discrete 20, 28, 36 with probabilities 1/4, 1/2, 1/4: mean 28, variance 32
  const std::vector<std::pair<double, double>> exact = {{5.0e8, 1.5e8},
                                                        {2.3e7, 2.0e6},
                                                        {0.35, 0.2 / std::sqrt(12.0)},
                                                        {tn_mean, tn_std},
                                                        {28.0, std::sqrt(32.0)}};
  for (std::size_t k = 0; k < exact.size(); ++k) {
    INFO("parameter " << k);
    const Moments m = moments(cols[k]);
    CHECK(std::abs(m.mean - exact[k].first) < 5 * exact[k].second / std::sqrt(double(n)));
    CHECK(m.std == Approx(exact[k].second).epsilon(0.04));
  }
  for (double x : cols[3]) REQUIRE((x >= 5.0 && x <= 30.0));
  std::set<double> support(cols[4].begin(), cols[4].end());
  CHECK(support == std::set<double>{20.0, 28.0, 36.0});
  // lognormal: ln X is normal with sigma^2 = ln(1 + cv^2): its sample std within 4 %
  std::vector<double> logs;
  for (double x : cols[0]) logs.push_back(std::log(x));
  CHECK(moments(logs).std == Approx(std::sqrt(std::log1p(0.09))).epsilon(0.04));
}

TEST_CASE("the Gaussian copula gives the requested correlation of the normal scores", "[campaign]") {
  // Two normal inputs with rho = 0.6: the sample correlation within 4 standard errors (1 - rho^2)/sqrt(N).
  const int n = 20000;
  const auto c =
      campaign_from(header("monte-carlo", n) +
                    "[[parameter]]\nkey = \"top_body.mass\"\ndistribution = \"normal\"\n"
                    "mean = 0.0\nstd = 1.0\n"
                    "[[parameter]]\nkey = \"top_body.centre_of_gravity\"\ndistribution = \"normal\"\n"
                    "mean = 0.0\nstd = 1.0\n[correlation]\nmatrix = [[1, 0.6], [0.6, 1]]\n" +
                    kKeep);
  const auto cols = columns(c);
  const Moments mx = moments(cols[0]), my = moments(cols[1]);
  double sxy = 0;
  for (int i = 0; i < n; ++i)
    sxy += (cols[0][std::size_t(i)] - mx.mean) * (cols[1][std::size_t(i)] - my.mean);
  const double r = sxy / (n - 1) / (mx.std * my.std);
  CHECK(std::abs(r - 0.6) < 4 * (1 - 0.36) / std::sqrt(double(n)));
}

TEST_CASE("Latin hypercube: one draw in each of the N strata of every input", "[campaign]") {
  const int n = 97;
  const auto c = campaign_from(header("latin-hypercube", n) +
                               "[[parameter]]\nkey = \"soil.poisson_ratio\"\ndistribution = \"uniform\"\n"
                               "lower = 0.0\nupper = 1.0\n"
                               "[[parameter]]\nkey = \"top_body.mass\"\ndistribution = \"uniform\"\n"
                               "lower = 0.0\nupper = 1.0\n" +
                               kKeep);
  const auto cols = columns(c);
  for (const auto& col : cols) {
    std::set<int> strata;
    for (double u : col) strata.insert(int(std::floor(u * n)));
    CHECK(strata.size() == std::size_t(n));
  }
  CHECK(cols[0] != cols[1]);  // each input its own permutation
}

TEST_CASE("grid order: the first parameter varies slowest", "[campaign]") {
  const auto c = campaign_from(
      "name = \"g\"\nmodel = \"../../models/draugen.toml\"\n[sampling]\nmethod = \"grid\"\n"
      "[[parameter]]\nkey = \"top_body.mass\"\nvalues = [1.0, 2.0, 3.0]\n"
      "[[parameter]]\nkey = \"soil.shear_modulus\"\nfrom = 10.0\nto = 1000.0\ncount = 3\nspacing = "
      "\"log\"\n" +
      kKeep);
  REQUIRE(c.samples == 9);
  const campaign::Sampler s(c);
  const std::vector<std::vector<double>> expected = {{1, 10},   {1, 100}, {1, 1000}, {2, 10},  {2, 100},
                                                     {2, 1000}, {3, 10},  {3, 100},  {3, 1000}};
  for (int i = 0; i < 9; ++i) {
    const auto x = s.inputs(i);
    CHECK(x[0] == expected[std::size_t(i)][0]);
    CHECK(x[1] == Approx(expected[std::size_t(i)][1]).epsilon(1e-14));
  }
}

TEST_CASE("a Monte Carlo sample depends only on (seed, index)", "[campaign]") {
  const std::string p =
      "[[parameter]]\nkey = \"top_body.mass\"\ndistribution = \"normal\"\nmean = 1.0\nstd = 1.0\n";
  const auto small = campaign_from(header("monte-carlo", 10) + p + kKeep);
  const auto large = campaign_from(header("monte-carlo", 1000) + p + kKeep);
  const auto other = campaign_from(header("monte-carlo", 10, 12) + p + kKeep);
  const campaign::Sampler a(small), b(large), o(other);
  for (int i = 0; i < 10; ++i) {
    CHECK(a.inputs(i) == b.inputs(i));
    CHECK(a.inputs(i) != o.inputs(i));
  }
  // std::mt19937_64's 10000th output is specified by the C++ standard ([rand.predef]): the generator
  // under the draws is portable.
  std::mt19937_64 g;
  g.discard(9999);
  CHECK(g() == 9981545732273789042ULL);
}

TEST_CASE("campaign CLI: -j, shards + merge, MPI ranks and resume give the serial file bit for bit",
          "[campaign]") {
  // A clean folder: a journal left by an earlier build's run has another campaign key (the software
  // version is part of it) and would be refused, rightly.
  fs::remove_all(cli_run::work_dir("campaign_determinism"));
  const fs::path dir = cli_run::work_dir("campaign_determinism");
  const fs::path file = write_file(dir / "small.toml", small_campaign(false));
  auto run = [&](const std::string& out, std::vector<std::string> args) {
    args.insert(args.begin(), {"-q", "-o", (dir / out).string()});
    const auto r = cli_run::run("campaign", file, args);
    INFO(r.err);
    REQUIRE(r.code == 0);
    return r;
  };
  run("serial.h5", {});
  run("threads.h5", {"-j", "2"});
  require_same_file(dir / "serial.h5", dir / "threads.h5");

  for (int k = 0; k < 3; ++k) run("sharded.h5", {"--shard", std::to_string(k) + "/3"});
  std::vector<std::string> shards;
  for (int k = 0; k < 3; ++k)
    shards.push_back((dir / ("sharded.shard-" + std::to_string(k) + "-of-3.journal")).string());
  auto merged =
      cli_run::run("campaign merge", shards[0], {shards[1], shards[2], "-o", (dir / "merged.h5").string()});
  INFO(merged.err);
  REQUIRE(merged.code == 0);
  require_same_file(dir / "serial.h5", dir / "merged.h5");

  SECTION("merge refuses a duplicate shard, a missing shard and another campaign's shard (exit 2)") {
    cli_run::check_bad_input("campaign merge", shards[0], {"shard", "given twice"},
                             {shards[0], shards[1], shards[2], "-o", (dir / "x.h5").string()});
    // A missing shard is named by its file (issue 24: the message named shard 0's file and "sample = 2").
    const cli_run::Run missing =
        cli_run::run("campaign merge", shards[0], {shards[1], "-o", (dir / "x.h5").string()});
    INFO("stderr: " << missing.err);
    CHECK(missing.code == 2);
    CHECK(missing.err.find('\n') == missing.err.size() - 1);
    CHECK(missing.err.find(shards[2]) != std::string::npos);
    CHECK(missing.err.find("not given") != std::string::npos);
    CHECK(!fs::exists(dir / "x.h5"));
    const fs::path other = write_file(dir / "other.toml", small_campaign(true));
    REQUIRE(
        cli_run::run("campaign", other, {"-q", "--shard", "1/3", "-o", (dir / "other.h5").string()}).code ==
        0);
    const std::string foreign = (dir / "other.shard-1-of-3.journal").string();
    cli_run::check_bad_input("campaign merge", foreign, {"another campaign"},
                             {shards[0], shards[2], "-o", (dir / "x.h5").string()});
  }

  SECTION("resume: a stopped run (with a torn last line) resumes without recomputing") {
    const fs::path out = dir / "resumed.h5";
    const fs::path journal = dir / "resumed.h5.journal";
    fs::remove(journal);
    fs::remove(out);
    const auto first = run("resumed.h5", {"--stop-after", "10"});
    REQUIRE(fs::exists(journal));
    REQUIRE(!fs::exists(out));
    // Mark one finished sample: if the resume recomputed it, the mark would be overwritten.
    std::string text = cli_run::read_file(journal);
    const auto line3 = text.find('\n', text.find('\n') + 1) + 1;  // first record
    const auto bar = text.find(" | ", line3);
    const auto end = text.find(' ', bar + 3);
    const std::string marked = text.substr(0, bar + 3) + "0x1p+0" + text.substr(end);
    const std::size_t first_index = std::stoul(text.substr(line3, text.find(' ', line3) - line3));
    std::ofstream(journal, std::ios::trunc) << marked << "23 ok 0x1.8p+2";  // a torn write
    const auto second = run("resumed.h5", {"-j", "2"});
    Hdf5Reader r(out.string());
    const Eigen::MatrixXd y = r.read_matrix("/outputs/values");
    CHECK(y(Eigen::Index(first_index), 0) == 1.0);  // kept from the journal, not recomputed
    Hdf5Reader s((dir / "serial.h5").string());
    const Eigen::MatrixXd ys = s.read_matrix("/outputs/values");
    for (Eigen::Index i = 0; i < ys.rows(); ++i)
      if (i != Eigen::Index(first_index))
        for (Eigen::Index j = 0; j < ys.cols(); ++j) REQUIRE(y(i, j) == ys(i, j));
    CHECK(!fs::exists(journal));
  }

  SECTION("two MPI ranks") {
    if (!campaign::Transport::built_with_mpi() || std::system("command -v mpirun > /dev/null 2>&1") != 0) {
      WARN("MPI not built (CMake found no MPI) or no mpirun: the two-rank run is skipped");
      return;
    }
    // ASAN_OPTIONS: in a sanitizer build, LeakSanitizer reports OpenMPI's own allocations at exit (its
    // plugins, strdup in libopen-pal: ~120 kB, none from monotower) and aborts the ranks; leaks of our code
    // are checked by every other test. No effect on an ordinary build.
    const std::string cmd = "ASAN_OPTIONS=detect_leaks=0 mpirun --allow-run-as-root --oversubscribe -np 2 '" +
                            std::string(MONOTOWER_BINARY) + "' campaign '" + file.string() + "' -q -o '" +
                            (dir / "mpi.h5").string() + "' > '" + (dir / "mpi.log").string() + "' 2>&1";
    const int status = std::system(cmd.c_str());
    INFO(cli_run::read_file(dir / "mpi.log"));
    REQUIRE(status == 0);
    require_same_file(dir / "serial.h5", dir / "mpi.h5");
  }
}

TEST_CASE("campaign CLI: a failing sample is recorded and the campaign goes on", "[campaign]") {
  const fs::path dir = cli_run::work_dir("campaign_failures");
  const fs::path file = write_file(dir / "failing.toml", small_campaign(true));
  const auto r = cli_run::run("campaign", file, {"-q", "-o", (dir / "failing.h5").string(), "--csv"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  Hdf5Reader h((dir / "failing.h5").string());
  const Eigen::MatrixXd x = h.read_matrix("/inputs/values"), y = h.read_matrix("/outputs/values");
  const std::vector<double> status = h.read("/status"), failed = h.read("/failed/index");
  const auto reasons = h.read_strings("/failed/reason");
  std::vector<double> expected;  // G_s <= 0 is refused by the model file (soil.shear_modulus must be > 0)
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    if (x(i, 0) <= 0) expected.push_back(double(i));
  REQUIRE(!expected.empty());
  CHECK(failed == expected);
  REQUIRE(reasons.size() == expected.size());
  for (const auto& why : reasons) CHECK(why.find("soil.shear_modulus") != std::string::npos);
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const bool bad = x(i, 0) <= 0;
    CHECK(status[std::size_t(i)] == (bad ? 0.0 : 1.0));
    CHECK(std::isnan(y(i, 0)) == bad);
  }
  CHECK(h.read("/statistics/count")[0] == double(x.rows()) - double(expected.size()));
  CHECK(fs::exists(dir / "failing.csv"));
}

TEST_CASE("bad campaign files: exit 2 with one line naming file, key and rule", "[campaign]") {
  const fs::path dir = cli_run::work_dir("campaign_bad");
  const std::string good = small_campaign(false);
  auto bad = [&](const std::string& name, const std::string& from, const std::string& to,
                 const std::vector<std::string>& fragments) {
    const fs::path f = write_file(dir / (name + ".toml"), cli_run::replaced(good, from, to));
    cli_run::check_bad_input("campaign", f, fragments, {"-q", "-o", (dir / (name + ".h5")).string()});
  };
  bad("unknown-key", "seed = 5", "seed = 5\nsede = 5", {"sampling.sede", "unknown key"});
  bad("bad-distribution", "\"lognormal\"", "\"weibull\"",
      {"parameter[0].distribution", "weibull", "must be one of"});
  bad("missing-std", "std = 1.5e8\n", "", {"parameter[0].std", "required"});
  bad("normal-with-bounds", "std = 2.0e6\n", "std = 2.0e6\nlower = 0.0\n",
      {"parameter[1].lower", "not a key"});
  bad("negative-std", "std = 2.0e6", "std = -2.0e6", {"parameter[1].std", "> 0"});
  bad("not-positive-definite", "0.3, 1, 0]", "0.3, 1, 0.99]", {"correlation.matrix", "symmetric"});
  bad("unknown-output", "\"heave_period\"", "\"heave_periods\"", {"outputs.keep[2]", "unknown output"});
  bad("statistic-without-scenario", "\"heave_period\"", "\"max(tip/displacement)\"",
      {"outputs.keep[2]", "scenario"});
  bad("unknown-model-key", "\"top_body.mass\"", "\"top_body.mas\"",
      {"central sample", "top_body.mas", "unknown key"});
  bad("invalid-central-value", "mean = 2.3e7", "mean = -2.3e7", {"central sample", "top_body.mass"});
  bad("bad-method", "\"latin-hypercube\"", "\"sobol\"", {"sampling.method", "must be one of"});
  bad("zero-samples", "samples = 24", "samples = 0", {"sampling.samples", "integer"});
  bad("weights-count", "weights = [1, 2, 1]", "weights = [1, 2]",
      {"parameter[2].weights", "one weight per value"});
}

TEST_CASE("scenario campaign: simulate per sample, time-history statistics and verification", "[campaign]") {
  // Release from a 0.1 m tip displacement (scenarios/monopile-free-decay.toml) with damping >= 0: the
  // largest tip displacement of the record is the initial one, 0.1 m (the record starts at t = 0).
  const fs::path dir = cli_run::work_dir("campaign_scenario");
  const fs::path file =
      write_file(dir / "decay.toml",
                 "name = \"decay\"\nscenario = \"" + std::string(MONOTOWER_SOURCE_DIR) +
                     "/scenarios/monopile-free-decay.toml\"\nset = [\"simulation.duration=20\"]\n"
                     "[analysis]\nexternal = \"strip\"\ninternal = \"strip\"\n"
                     "[sampling]\nmethod = \"monte-carlo\"\nsamples = 3\nseed = 1\n"
                     "[[parameter]]\nkey = \"damping.structural_ratio\"\ndistribution = \"uniform\"\n"
                     "lower = 0.0\nupper = 0.05\n[outputs]\nkeep = [\"max(tip/displacement)\", "
                     "\"absmax(tip/displacement)\", \"std(tip/displacement)\", \"verification/passed\"]\n");
  const auto r = cli_run::run("campaign", file, {"-q", "-j", "2", "-o", (dir / "decay.h5").string()});
  INFO(r.err);
  REQUIRE(r.code == 0);
  Hdf5Reader h((dir / "decay.h5").string());
  const Eigen::MatrixXd y = h.read_matrix("/outputs/values");
  CHECK(h.read_strings("/outputs/units") == std::vector<std::string>{"m", "m", "m", "1"});
  REQUIRE(h.read("/status") == std::vector<double>{1, 1, 1});
  for (Eigen::Index i = 0; i < y.rows(); ++i) {
    CHECK(y(i, 0) == Approx(0.1).epsilon(1e-9));
    CHECK(y(i, 1) == Approx(0.1).epsilon(1e-9));
    CHECK((y(i, 2) > 0 && y(i, 2) < 0.1));
    CHECK((y(i, 3) == 0.0 || y(i, 3) == 1.0));
  }
}
