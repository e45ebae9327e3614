// The state-space fit of the radiation kernel kept beside the hydrodynamic cache (timedomain/FitStore,
// output/FitStoreFile): a run that reads a stored fit writes the same file, bit for bit, as the run that
// computed it and as a run without any cache (--no-cache); a damaged entry is fitted again and rewritten;
// another kernel (another mode cut-off) gets an entry of its own.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>

#include "output/Hdf5File.hpp"
#include "support/CliRun.hpp"

namespace fs = std::filesystem;
using monotower::Hdf5Reader;

namespace {
std::vector<fs::path> fit_entries(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind("fit-", 0) == 0) out.push_back(e.path());
  return out;
}
}  // namespace

TEST_CASE("State-space fit cache: a stored fit gives the same bits", "[timedomain][cache][cli]") {
  const fs::path dir = cli_run::work_dir("fit_cache");
  const fs::path cache = dir / "cache";
  fs::remove_all(cache);
  fs::create_directories(cache);
  // This process's children read the cache from the variable (ctest sets the suite's own; this test uses
  // a folder of its own so that it sees every entry it makes).
  REQUIRE(setenv("MONOTOWER_CACHE", cache.string().c_str(), 1) == 0);
  const fs::path scenario = dir / "decay.toml";
  std::ofstream(scenario)
      << "name = \"fit-cache\"\nmodel = \"" MONOTOWER_SOURCE_DIR "/models/draugen.toml\"\n"
      << "[initial]\nkind = \"tip_force\"\nvalue = 1.0e6\n"
      << "[simulation]\nduration = 200.0\nsample_interval = 0.05\nintegrator = \"exact\"\n"
      << "radiation = \"state-space\"\n";
  auto run = [&](const std::string& out, std::vector<std::string> extra = {}) {
    std::vector<std::string> args{"-o", (dir / out).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const cli_run::Run r = cli_run::run("simulate", scenario, args);
    INFO(r.err);
    REQUIRE(r.code == 0);
    return (dir / out).string();
  };
  const Hdf5Reader fresh(run("fresh.h5"));
  const auto entries = fit_entries(cache);
  REQUIRE(entries.size() == 1);  // the horizontal block (a horizontal release integrates no heave)
  const Hdf5Reader cached(run("cached.h5"));
  CHECK(fit_entries(cache).size() == 1);
  const Hdf5Reader none(run("none.h5", {"--no-cache"}));
  for (const char* name :
       {"/tip/displacement", "/tip/acceleration", "/energy/radiated", "/loads/base_shear"}) {
    INFO(name);
    CHECK(cached.read(name) == fresh.read(name));  // bit for bit
    CHECK(none.read(name) == fresh.read(name));
  }
  CHECK(cached.read_matrix("/statespace/A") == fresh.read_matrix("/statespace/A"));
  // a damaged entry: fitted again (same bits) and rewritten readable
  std::ofstream(entries[0], std::ios::trunc) << "not an HDF5 file";
  const Hdf5Reader mended(run("mended.h5"));
  CHECK(mended.read("/tip/displacement") == fresh.read("/tip/displacement"));
  CHECK(Hdf5Reader(entries[0].string()).exists("/fit/A"));
  // another kernel, another entry
  run("cutoff.h5", {"--set", "simulation.mode_cutoff_period=0.5"});
  CHECK(fit_entries(cache).size() == 2);
}
