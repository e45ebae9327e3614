#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <vector>

namespace monotower {
namespace spectral {
struct VerifyRequest;
struct RunChecks;
}  // namespace spectral
struct Scenario;
enum class HydroLevel;
class HydroDatabase;
struct AnalysisOptions;

struct CommandRunner {
  CLI::App* command;
  std::function<int()> run;
};

/// Each command file adds its subcommand here (EigenCommand.cpp, ...).
void register_eigen(CLI::App& app, std::vector<CommandRunner>& runners);
void register_sweep(CLI::App& app, std::vector<CommandRunner>& runners);
void register_hydro(CLI::App& app, std::vector<CommandRunner>& runners);
void register_hydro_profile(CLI::App& app, std::vector<CommandRunner>& runners);
void register_simulate(CLI::App& app, std::vector<CommandRunner>& runners);
void register_verify(CLI::App& app, std::vector<CommandRunner>& runners);
void register_import(CLI::App& app, std::vector<CommandRunner>& runners);
void register_campaign(CLI::App& app, std::vector<CommandRunner>& runners);
void register_rao(CLI::App& app, std::vector<CommandRunner>& runners);
void register_export(CLI::App& app, std::vector<CommandRunner>& runners);
void register_compare_hydro(CLI::App& app, std::vector<CommandRunner>& runners);
void register_response_spectrum(CLI::App& app, std::vector<CommandRunner>& runners);  // issue 20
void register_synthetic_record(CLI::App& app, std::vector<CommandRunner>& runners);   // issue 20
void register_transfer(CLI::App& app, std::vector<CommandRunner>& runners);           // issue 20
/// The checks `checks` of a simulate output file, printed (VerifyCommand.cpp): 0 on a pass; throws
/// CheckFailed (exit 1) on a failed or missing mode, a still record or a failed wave row, InputError on
/// bad input.
int run_verify(const std::string& file, const spectral::RunChecks& checks,
               const spectral::VerifyRequest& request, bool json);
/// The checks that fit the run in `file` (spectral/RunVerification.hpp), with the scenario's settings
/// (simulate --verify).
int run_fitting_checks(const std::string& file);

inline void register_commands(CLI::App& app, std::vector<CommandRunner>& runners) {
  register_eigen(app, runners);
  register_sweep(app, runners);
  register_hydro(app, runners);
  register_hydro_profile(app, runners);
  register_simulate(app, runners);
  register_verify(app, runners);
  register_import(app, runners);
  register_campaign(app, runners);
  register_rao(app, runners);
  register_export(app, runners);
  register_compare_hydro(app, runners);
  register_response_spectrum(app, runners);  // issue 20
  register_synthetic_record(app, runners);   // issue 20
  register_transfer(app, runners);           // issue 20
}

}  // namespace monotower
