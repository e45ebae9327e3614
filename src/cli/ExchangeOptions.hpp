#pragma once
// The options export and compare-hydro share (issue 22): --reference-point and --ulen, checked before any
// solve.
#include <CLI/CLI.hpp>
#include <cmath>
#include <string>

#include "core/Errors.hpp"
#include "core/ValueText.hpp"

namespace monotower {

struct ExchangeOptions {
  double reference_z = 0.0;  // m, 0 at the still-water level, up
  double ulen = 1.0;         // m, WAMIT's ULEN

  void add_to(CLI::App* cmd) {
    cmd->add_option("--reference-point", reference_z,
                    "z of the reference point on the axis, m from the still-water level up (default 0)");
    cmd->add_option("--ulen", ulen, "WAMIT's ULEN, m (default 1)");
  }
  void check(const std::string& file) const {
    if (!std::isfinite(reference_z))
      throw InputError(file, "--reference-point", number_text(reference_z),
                       "a finite z in m (0 at the still-water level, up)");
    if (!(ulen > 0) || !std::isfinite(ulen))
      throw InputError(file, "--ulen", number_text(ulen), "a length > 0 in m (WAMIT's ULEN)");
  }
};

}  // namespace monotower
