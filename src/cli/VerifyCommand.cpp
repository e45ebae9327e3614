// `monotower verify FILE.h5 [--spectral] [--waves] [--channel tip/displacement] [--tolerance 0.005] [--json]`:
// the checks of a simulate output file (README, "Spectral check"): the spectral check against the direct
// eigenperiods it holds, the wave check against its transfer function, or (by default) those that fit the
// run (spectral/RunVerification.hpp).
#include <fmt/core.h>

#include <iostream>
#include <memory>
#include <string>

#include "cli/Commands.hpp"
#include "core/Errors.hpp"
#include "spectral/RunVerification.hpp"
#include "spectral/VerificationFile.hpp"
#include "spectral/VerificationText.hpp"
#include "spectral/WaveCheck.hpp"

namespace monotower {
namespace {

struct VerifyArgs {
  std::string file;
  spectral::VerifyRequest request;
  bool json = false;
  bool waves = false, spectral = false;
};

void print_wave_check(const std::string& file, const spectral::WaveCheckReport& rep) {
  std::cout << fmt::format("verify --waves {} ({} sea): response against /wave/transfer_function\n", file,
                           rep.kind);
  std::cout << fmt::format("  {:<20} {:<34} {:>14} {:>14} {:>11} {:>9}  {}\n", "channel", "quantity",
                           "measured", "expected", "error", "limit", "result");
  for (const auto& r : rep.rows)
    std::cout << fmt::format("  {:<20} {:<34} {:>14.6g} {:>14.6g} {:>11.3e} {:>9.3g}  {}\n", r.channel,
                             r.quantity, r.measured, r.expected, r.error, r.limit,
                             r.passed ? "ok" : "FAILED");
  for (const auto& n : rep.notes) std::cout << "  " << n << "\n";
}

std::string spectral_failure(const std::string& file, const spectral::VerificationReport& report) {
  if (!report.note.empty()) return file + ": the spectral check failed: " + report.note;
  return file + ": " + std::to_string(report.failures()) + " of " + std::to_string(report.modes.size()) +
         " modes failed the spectral check";
}

}  // namespace

int run_verify(const std::string& file, const spectral::RunChecks& checks,
               const spectral::VerifyRequest& request, bool json) {
  const spectral::RunVerification v = spectral::verify_run(file, checks, request);
  if (checks.spectral) {
    if (json)
      std::cout << spectral::verification_json(file, v.spectral) << "\n";
    else
      spectral::print_verification(std::cout, file, v.spectral);
  }
  if (checks.waves) print_wave_check(file, v.waves);
  if (checks.ground)  // [earthquake] (issue 20)
    std::cout << fmt::format(
        "verify {}: ground work against kinetic + potential + dissipated: residual {:.3g} of "
        "the peak work {:.6g} J (largest at t = {:.3f} s; allowed {:g}): {}\n",
        file, v.ground.residual, v.ground.peak_work, v.ground.time, spectral::kGroundEnergyTolerance,
        v.ground.passed ? "PASS" : "FAIL");
  if (checks.spectral && checks.waves && !json)
    std::cout << fmt::format("verify: spectral check {}, wave check {}\n",
                             v.spectral.passed ? "PASS" : "FAIL", v.waves.passed() ? "PASS" : "FAIL");
  std::string failed;
  if (checks.spectral && !v.spectral.passed) failed = spectral_failure(file, v.spectral);
  if (checks.waves && !v.waves.passed())
    failed +=
        (failed.empty() ? file + ": " : "; ") + "the wave response does not match its transfer function";
  if (checks.ground && !v.ground.passed)
    failed += (failed.empty() ? file + ": " : "; ") +
              "the ground's energy input does not balance the relative motion";
  if (!failed.empty()) throw CheckFailed(failed);
  return 0;
}

int run_fitting_checks(const std::string& file) {
  const spectral::RunChecks checks = spectral::checks_for_run(file);
  std::cout << "verify: " << checks.reason << "\n";
  return run_verify(file, checks, spectral::VerifyRequest{}, false);
}

void register_verify(CLI::App& app, std::vector<CommandRunner>& runners) {
  auto args = std::make_shared<VerifyArgs>();
  CLI::App* cmd = app.add_subcommand(
      "verify",
      "checks of a simulate output file: recovered periods against the direct eigenperiods (spectral), "
      "the wave response against its transfer function (--waves); by default those that fit the run");
  cmd->add_option("file", args->file, "HDF5 output file of simulate")->required();
  CLI::Option* channel = cmd->add_option(
      "--channel", args->request.channel,
      "time history to analyse (default: the scenario's [verify] channel, else tip/displacement)");
  CLI::Option* tolerance =
      cmd->add_option(
             "--tolerance", args->request.tolerance,
             "relative tolerance on the high-resolution period (default: the scenario's, else 0.005)")
          ->check(
              [](const std::string& v) {
                try {
                  return std::stod(v) > 0 ? std::string() : "value " + v + ": must be > 0, e.g. 0.005";
                } catch (const std::exception&) {
                  return "value " + v + ": must be a number > 0, e.g. 0.005";
                }
              },
              "> 0");
  CLI::Option* threshold =
      cmd->add_option("--threshold", args->request.peak_threshold,
                      "spectral peaks above this fraction of the largest are modes (default 0.01)")
          ->check(CLI::Range(0.0, 1.0));
  CLI::Option* expect =
      cmd->add_option("--expect", args->request.expect,
                      "modes that must be found, e.g. --expect Tc1 Tc2 (replaces the scenario's list)")
          ->each([args](const std::string&) { args->request.expect_given = true; });
  CLI::Option* json = cmd->add_flag("--json", args->json, "print the spectral report as JSON");
  cmd->add_flag("--spectral", args->spectral,
                "only the spectral check (default: the checks that fit the run: spectral for a release or "
                "a pulse, --waves for a wave run, both where both apply)");
  cmd->add_flag(
      "--waves", args->waves,
      "only the wave check: steady-state amplitude/phase (regular) or Welch spectrum and std (irregular) "
      "against the stored transfer function");
  runners.push_back(
      {cmd, [=] {
         spectral::RunChecks checks;
         // A spectral option asks for the spectral check; without --spectral or --waves
         // (or such an option), the checks that fit the run.
         const bool spectral_asked = args->spectral || channel->count() || tolerance->count() ||
                                     threshold->count() || expect->count() || json->count();
         if (args->waves && spectral_asked && !args->spectral)
           throw InputError(
               "verify --waves: --channel, --tolerance, --threshold, --expect and --json belong "
               "to the spectral check; add --spectral for both");
         if (args->waves || spectral_asked) {
           checks.waves = args->waves;
           checks.spectral = spectral_asked;
         } else {
           checks = spectral::checks_for_run(args->file);
           std::cout << "verify: " << checks.reason << "\n";
         }
         return run_verify(args->file, checks, args->request, args->json);
       }});
}

}  // namespace monotower
