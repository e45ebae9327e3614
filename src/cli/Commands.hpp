#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <vector>

namespace monotower {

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

inline void register_commands(CLI::App& app, std::vector<CommandRunner>& runners) {
  register_eigen(app, runners);
  register_sweep(app, runners);
  register_hydro(app, runners);
  register_hydro_profile(app, runners);
  register_simulate(app, runners);
}

}  // namespace monotower
