#pragma once
// The manual's side of the command line: the one table of command -> example and manual page that ends
// every command's --help, and the hidden `manual-tables` command that prints the reference tables of the
// manual (docs/reference/generated/) from the code's own tables, so that the manual cannot drift.
#include <CLI/CLI.hpp>
#include <vector>

#include "cli/Commands.hpp"

namespace monotower {

/// Ends the help of `app` and of every subcommand with "Example: ..." and "Manual: docs/...".
void add_command_guides(CLI::App& app);

/// `monotower manual-tables commands|model-keys|scenario-keys`: the manual's generated reference pages
/// (MyST Markdown) on stdout. Hidden from --help; run by tools/docs.sh.
void register_manual_tables(CLI::App& app, std::vector<CommandRunner>& runners);

}  // namespace monotower
