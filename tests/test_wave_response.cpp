// The `rao` command's bad-input contract. The frequency-domain wave response itself (tip, base shear,
// overturning moment, section loads) is checked against an independent closed form in
// tests/test_rigid_cylinder.cpp (a rigid cylinder on soil springs: hand-built M and K, the eigenfunction
// A, B and MacCamy-Fuchs X), and its tip acceleration against a time-domain run in tests/test_waves.cpp.
// (The global-equilibrium check that stood here re-evaluated rows xi_1, xi_2 of the system just solved, so
// it could fail only with the LU solve: `rao` still prints that residual as a run-time diagnostic.)
#include <catch2/catch.hpp>

#include "support/CliRun.hpp"

TEST_CASE("rao: bad input", "[waves][response][cli]") {
  // a copy of the model in the build tree (check_bad_input writes FILE.out/.err beside it)
  const auto dir = cli_run::work_dir("rao_bad_input");
  const auto model = dir / "draugen.toml";
  cli_run::fs::copy_file(cli_run::fs::path(MONOTOWER_SOURCE_DIR) / "models/draugen.toml", model,
                         cli_run::fs::copy_options::overwrite_existing);
  cli_run::check_bad_input("rao", model, {"--external", "strip", "trefftz"},
                           {"--external", "strip", "-o", (dir / "x.h5").string()});
  cli_run::check_bad_input("rao", model, {"--omega-from", "0 < omega-from < omega-to"},
                           {"--omega-from", "2", "--omega-to", "1", "-o", (dir / "x.h5").string()});
  cli_run::check_bad_input("rao", model, {"-o", ".h5 or .csv"}, {"-o", (dir / "x.txt").string()});
}
