// `monotower synthetic-record -o FILE.csv [--pga A] [--duration D] [--dt h] [--seed N] [--corner-periods TB,TC,TD]`:
// a spectrum-compatible synthetic ground acceleration (ground/SyntheticRecord.hpp: method, envelope, target),
// written as a CSV record (time [s], acceleration [m/s^2]) that `simulate` ([earthquake] file) and
// `response-spectrum` read. An example motion, not a site's design motion: the file says so.
#include <fmt/core.h>

#include <iostream>
#include <memory>
#include <string>

#include "cli/Commands.hpp"
#include "core/Errors.hpp"
#include "ground/SyntheticRecord.hpp"
#include "output/TextFile.hpp"

namespace monotower {
namespace {

struct SyntheticArgs {
  ground::SyntheticSettings settings;
  std::vector<double> corners;
  std::string output;
};

int run_synthetic(SyntheticArgs a) {
  if (a.output.size() < 4 || a.output.substr(a.output.size() - 4) != ".csv")
    throw InputError("command line", "-o", "\"" + a.output + "\"", "the output is FILE.csv");
  if (!a.corners.empty()) {
    if (a.corners.size() != 3)
      throw InputError("command line", "--corner-periods", std::to_string(a.corners.size()) + " values",
                       "give TB,TC,TD (s)");
    a.settings.tb = a.corners[0], a.settings.tc = a.corners[1], a.settings.td = a.corners[2];
  }
  const auto& s = a.settings;
  const ground::SyntheticRecord r = ground::synthetic_record(s, "command line");
  std::string text = "time [s],acceleration [m/s^2]\n";
  text += fmt::format(
      "# synthetic ground acceleration made by monotower {} synthetic-record: an EXAMPLE motion, not a site's "
      "design motion\n# method: Gasparini & Vanmarcke (1976) spectrum matching of random-phase cosines "
      "0.1-25 Hz, Saragoni-Hart envelope (rise {} s, strong motion to {} s, decay {} 1/s), {} iterations, "
      "linear baseline removed; phases from std::mt19937_64 seed {}\n# target 5 % PSA: pga {} m/s^2, "
      "TB {} s, TC {} s, TD {} s (the form of EN 1998-1 type 1; src/ground/SyntheticRecord.hpp); worst "
      "misfit over 0.05-4 s: {:.3f}\n",
      MONOTOWER_VERSION, s.rise, s.strong_end, s.decay, s.iterations, s.seed, s.pga, s.tb, s.tc, s.td,
      r.worst_misfit);
  for (std::size_t i = 0; i < r.record.acceleration.size(); ++i)
    text += fmt::format("{:.10g},{:.10g}\n", s.dt * static_cast<double>(i), r.record.acceleration[i]);
  write_text_atomically(a.output, text, "-o");
  std::cout << fmt::format(
      "synthetic record: {} samples at {} s, seed {}, 5 % PSA within {:.1f} % of the target "
      "over 0.05-4 s -> {}\n",
      r.record.acceleration.size(), s.dt, s.seed, 100 * r.worst_misfit, a.output);
  return 0;
}

}  // namespace

void register_synthetic_record(CLI::App& app, std::vector<CommandRunner>& runners) {
  auto args = std::make_shared<SyntheticArgs>();
  CLI::App* cmd = app.add_subcommand(
      "synthetic-record",
      "a spectrum-compatible synthetic ground acceleration (an example, not a design motion)");
  cmd->add_option("-o,--output", args->output, "FILE.csv (time [s], acceleration [m/s^2])")->required();
  cmd->add_option("--pga", args->settings.pga, "anchor of the target spectrum, m/s^2 (default 0.15 g)");
  cmd->add_option("--duration", args->settings.duration, "s (default 40)");
  cmd->add_option("--dt", args->settings.dt, "time step, s (default 0.01)");
  cmd->add_option("--seed", args->settings.seed, "seed of the random phases (default 1)");
  cmd->add_option("--corner-periods", args->corners, "TB,TC,TD of the target, s (default 0.15,0.5,2)")
      ->delimiter(',');
  runners.push_back({cmd, [args] { return run_synthetic(*args); }});
}

}  // namespace monotower
