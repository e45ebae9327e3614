// `monotower response-spectrum RECORD [--damping z]... [--periods T]... [-o FILE.csv|FILE.h5]`: the elastic
// response spectra (PSA, PSV, SD) of a ground-acceleration record by the exact piecewise-linear recursion
// (ground/ResponseSpectrum.hpp). Records: PEER AT2 (both header layouts), CSV or HDF5 with units
// (ground/GroundRecord.hpp). Every option is checked before the record is read, the record before the sweep.
#include <fmt/core.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "cli/Commands.hpp"
#include "core/Errors.hpp"
#include "core/ValueText.hpp"
#include "ground/GroundRecord.hpp"
#include "ground/ResponseSpectrum.hpp"
#include "output/GroundOutput.hpp"
#include "output/Hdf5File.hpp"
#include "output/TextFile.hpp"

namespace monotower {
namespace {

struct SpectrumArgs {
  ground::RecordRequest record;
  std::vector<std::string> dampings, periods;
  std::string output;
};

/// Numbers of a repeated, comma-separable option ("--periods 0.1,0.2 --periods 1"), each inside `allowed`.
std::vector<double> option_numbers(const std::vector<std::string>& texts, const std::string& option,
                                   double lowest, double below, const std::string& allowed) {
  std::vector<double> out;
  for (const std::string& text : texts) {
    std::size_t from = 0;
    while (from <= text.size()) {
      const std::size_t comma = std::min(text.find(',', from), text.size());
      const std::string t = text.substr(from, comma - from);
      double v = 0;
      if (!parse_number_text(t, v) || !std::isfinite(v) || v < lowest || !(v < below))
        throw InputError("command line", option, "\"" + t + "\"", allowed);
      out.push_back(v);
      from = comma + 1;
    }
  }
  if (out.empty() && !texts.empty())
    throw InputError("command line", option, "(empty)", "give at least one value: " + allowed);
  return out;
}

bool has_suffix(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

int run_response_spectrum(const SpectrumArgs& a) {
  // Options first (exit 2 before any reading).
  std::vector<double> zetas =
      option_numbers(a.dampings, "--damping", 0.0, 1.0, "a fraction of critical damping, 0 <= damping < 1");
  if (zetas.empty()) zetas = {0.05};
  std::vector<double> periods = option_numbers(a.periods, "--periods", 0.0, INFINITY, "a period > 0 s");
  for (double T : periods)
    if (!(T > 0)) throw InputError("command line", "--periods", number_text(T), "a period > 0 s");
  if (periods.empty()) periods = ground::log_spaced_periods(0.01, 10.0, 100);
  const bool h5 = has_suffix(a.output, ".h5") || has_suffix(a.output, ".hdf5");
  if (!a.output.empty() && !h5 && !has_suffix(a.output, ".csv"))
    throw InputError("command line", "-o", "\"" + a.output + "\"", "the output is FILE.csv or FILE.h5");
  const ground::GroundRecord rec = ground::read_ground_record(a.record);
  const std::vector<ground::SpectrumRow> rows =
      ground::response_spectrum(rec.acceleration, rec.dt, periods, zetas);
  for (const auto& r : rows)
    if (!std::isfinite(r.sd))
      throw NumericalError(fmt::format("response-spectrum: SD({} s, {}) is not finite", r.period, r.damping));
  double pga = 0;
  for (double x : rec.acceleration) pga = std::max(pga, std::abs(x));
  std::cout << fmt::format("{}: {} samples at dt = {:g} s ({:g} s), PGA = {:.6g} m/s^2 ({:.4g} g)\n",
                           rec.source, rec.acceleration.size(), rec.dt, rec.duration(), pga,
                           pga / ground::kStandardGravity);
  if (a.output.empty()) {
    std::cout << "period_s  damping  psa_m_s2     psv_m_s      sd_m\n";
    for (const auto& r : rows)
      std::cout << fmt::format("{:8.4g}  {:7.4g}  {:11.5e}  {:11.5e}  {:11.5e}\n", r.period, r.damping, r.psa,
                               r.psv, r.sd);
    return 0;
  }
  const std::string method =
      "exact piecewise-linear recursion (Nigam & Jennings 1969; Chopra, Dynamics of Structures, 5.2), "
      "peaks over the record's duration";
  if (h5) {
    Hdf5File f(a.output);
    write_spectrum_rows(f, "", rows, ", one row per period and damping");
    f.attribute("/", "record", rec.source);
    f.attribute("/", "record_description", rec.description);
    f.attribute("/", "record_dt", rec.dt);
    f.attribute("/", "record_pga", pga);
    f.attribute("/", "method", method);
    f.commit();
  } else {
    // The header row first (numpy's genfromtxt(names=True) and pandas read it), then one comment line
    // with the units, the record and the method (skipped by comments="#").
    std::string text = "period,damping,psa,psv,sd\n";
    text += fmt::format("# units: s,1,m/s^2,m/s,m; record {}, dt {} s; {}\n", rec.source, rec.dt, method);
    for (const auto& r : rows)
      text +=
          fmt::format("{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", r.period, r.damping, r.psa, r.psv, r.sd);
    write_text_atomically(a.output, text, "-o");
  }
  std::cout << fmt::format("{} rows ({} periods x {} dampings) -> {}\n", rows.size(), periods.size(),
                           zetas.size(), a.output);
  return 0;
}

}  // namespace

void register_response_spectrum(CLI::App& app, std::vector<CommandRunner>& runners) {
  auto args = std::make_shared<SpectrumArgs>();
  CLI::App* cmd = app.add_subcommand(
      "response-spectrum", "elastic response spectra (PSA, PSV, SD) of a ground-acceleration record");
  cmd->add_option("record", args->record.file,
                  "record file: PEER .AT2 (units of g), CSV (time [s], acceleration [units]) or HDF5")
      ->required();
  cmd->add_option("--damping", args->dampings, "fraction of critical damping, repeatable (default 0.05)");
  cmd->add_option("--periods", args->periods,
                  "oscillator periods in s, repeatable or comma-separated (default 100 from 0.01 to 10 s, "
                  "log-spaced)");
  cmd->add_option("-o,--output", args->output, "FILE.csv or FILE.h5 (default: a table on stdout)");
  cmd->add_option("--units", args->record.units,
                  "acceleration units of a CSV or HDF5 record that does not state them: g, m/s^2, cm/s^2");
  cmd->add_option("--dt", args->record.dt, "time step (s) of a one-column CSV record");
  cmd->add_option("--dataset", args->record.dataset,
                  "HDF5 dataset of the acceleration (default acceleration)");
  runners.push_back({cmd, [args] { return run_response_spectrum(*args); }});
}

}  // namespace monotower
