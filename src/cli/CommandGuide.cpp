// The --help footers and the manual's generated reference tables; see CommandGuide.hpp.
#include "cli/CommandGuide.hpp"

#include <iostream>
#include <memory>
#include <string>

#include "core/ValueText.hpp"
#include "model/ModelKeys.hpp"
#include "scenario/ScenarioKeys.hpp"

namespace monotower {
namespace {

struct CommandGuide {
  const char* path;  // "eigen", "campaign merge"; "" is monotower itself
  const char* example;
  const char* page;  // the manual page to read, relative to the repository
};

// One row per command. A command without a row gets only the manual's entry page; the docs checks
// (tools/check_docs.py, CTest docs_help) fail for it, so a new command is added here.
const std::vector<CommandGuide> kGuides = {
    {"", "monotower eigen models/draugen.toml", "docs/index.md"},
    {"eigen", "monotower eigen models/draugen.toml -o output/draugen-eigen.h5",
     "docs/tutorials/own-tower.md"},
    {"sweep", "monotower sweep models/draugen.toml --param soil.shear_modulus --from 1e7 --to 1e9 --log",
     "docs/tutorials/soil.md"},
    {"hydro", "monotower hydro models/draugen.toml -o output/hydro.h5", "docs/guide/hydro-database.md"},
    {"hydro-profile", "monotower hydro-profile models/draugen.toml --period 10 -o output/profile.csv",
     "docs/verification/paper.md"},
    {"simulate", "monotower simulate scenarios/draugen-free-decay.toml --verify",
     "docs/tutorials/free-decay.md"},
    {"verify", "monotower verify output/draugen-free-decay.h5", "docs/tutorials/free-decay.md"},
    {"import", "monotower import bmodes TOWER.bmi -o models/tower.toml",
     "docs/tutorials/import-wind-towers.md"},
    {"import bmodes", "monotower import bmodes TOWER.bmi -o models/tower.toml",
     "docs/tutorials/import-wind-towers.md"},
    {"import elastodyn", "monotower import elastodyn TOWER.dat --main ED.dat -o models/tower.toml",
     "docs/tutorials/import-wind-towers.md"},
    {"campaign", "monotower campaign scenarios/campaigns/draugen-uncertainty.toml -j 2",
     "docs/tutorials/campaigns.md"},
    {"campaign merge", "monotower campaign merge output/*.shard-*.journal -o output/campaign.h5",
     "docs/tutorials/campaigns.md"},
    {"rao", "monotower rao models/draugen.toml --height 100 --sea-state jonswap:hs=6,tp=12",
     "docs/tutorials/waves-raos.md"},
    {"export", "monotower export models/draugen.toml --format wamit -o output/draugen",
     "docs/guide/exchange.md"},
    {"compare-hydro", "monotower compare-hydro models/draugen.toml output/draugen.1 output/draugen.3",
     "docs/guide/exchange.md"},
    {"response-spectrum",
     "monotower response-spectrum tests/data/records/NIS090.AT2 --damping 0.02,0.05 -o out.csv",
     "docs/theory/earthquakes.md"},
    {"synthetic-record", "monotower synthetic-record --seed 1 -o output/synthetic.csv",
     "docs/theory/earthquakes.md"},
    {"transfer", "monotower transfer models/monopile.toml -o output/monopile-transfer.csv",
     "docs/theory/earthquakes.md"},
};

/// "campaign merge" for the subcommand merge of campaign; "" for the root.
std::string command_path(const CLI::App& app) {
  std::string path;
  for (const CLI::App* a = &app; a->get_parent(); a = a->get_parent())
    path = a->get_name() + (path.empty() ? "" : " " + path);
  return path;
}

void add_guides(CLI::App& app) {
  const std::string path = command_path(app);
  std::string footer = "Manual: docs/index.md";
  for (const CommandGuide& g : kGuides)
    if (path == g.path) footer = std::string("Example: ") + g.example + "\nManual: " + g.page;
  app.footer(footer);
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    if (!sub->get_group().empty()) add_guides(*sub);
}

/// A table cell: no line breaks, '|' escaped.
std::string cell(std::string s) {
  std::string out;
  for (char c : s) {
    if (c == '\n') c = ' ';
    if (c == '|') out += '\\';
    out += c;
  }
  return out.empty() ? " " : out;
}

std::string code(const std::string& s) { return s.empty() ? " " : "`" + s + "`"; }

void print_command(const CLI::App& app, std::ostream& out) {
  const std::string path = command_path(app);
  std::string label = "command-" + (path.empty() ? std::string("monotower") : path);
  for (char& c : label)
    if (c == ' ') c = '-';
  out << "(" << label << ")=\n";
  out << "## `monotower" << (path.empty() ? "" : " " + path) << "`\n\n" << app.get_description() << "\n\n";
  for (const CommandGuide& g : kGuides)
    if (path == g.path) {
      const std::string page = g.page;  // "docs/tutorials/own-tower.md" -> the document /tutorials/own-tower
      out << "Example: `" << g.example << "`; read also {doc}`/" << page.substr(5, page.size() - 8)
          << "`.\n\n";
    }
  const CLI::Option* help = app.get_help_ptr();  // -h,--help: every command has it
  const auto options =
      app.get_options([help](const CLI::Option* o) { return o != help && !o->get_group().empty(); });
  if (!options.empty()) {
    out << "| option | value | default | meaning |\n|---|---|---|---|\n";
    for (const CLI::Option* o : options) {
      const bool flag = o->get_items_expected_max() == 0;
      std::string value = flag ? "" : o->get_type_name();
      if (!flag && o->get_items_expected_max() > 1) value += " ...";
      std::string def = o->get_default_str();
      if (o->get_required()) def = "required";
      out << "| " << code(o->get_name(true, true)) << " | " << cell(value) << " | " << cell(def) << " | "
          << cell(o->get_description()) << " |\n";
    }
    out << "\n";
  }
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App* s) { return !s->get_group().empty(); }))
    print_command(*sub, out);
}

std::string range_text(const ModelKey& k) {
  if (!k.has_range()) return " ";
  std::string s = number_text(k.low) + " .. " + number_text(k.high);
  if (k.zero_ok) s += ", or 0";
  return s;
}

void print_model_keys(std::ostream& out) {
  out << "| key | unit | usual range | what the range covers |\n|---|---|---|---|\n";
  for (const ModelKey& k : model_keys()) {
    if (k.kind == ModelKey::Kind::Column) continue;
    const std::string key = k.kind == ModelKey::Kind::Table ? "[" + std::string(k.key) + "]" : k.key;
    out << "| " << code(key) << " | " << code(k.unit) << " | " << cell(range_text(k)) << " | "
        << cell(k.usual) << " |\n";
  }
  out << "\nColumns of `tower.profile` (each row `[z, R_e, R_i]`):\n\n"
      << "| column | unit | usual range | what the range covers |\n|---|---|---|---|\n";
  for (const ModelKey& k : model_keys())
    if (k.kind == ModelKey::Kind::Column)
      out << "| " << code(k.key) << " | " << code(k.unit) << " | " << cell(range_text(k)) << " | "
          << cell(k.usual) << " |\n";
}

void print_scenario_keys(std::ostream& out) {
  out << "| key | unit | default | allowed | meaning |\n|---|---|---|---|---|\n";
  for (const ScenarioKey& k : scenario_keys()) {
    const std::string key = k.table ? "[" + std::string(k.key) + "]" : k.key;
    out << "| " << code(key) << " | " << code(k.unit) << " | " << cell(k.default_value) << " | "
        << cell(k.allowed) << " | " << cell(k.meaning) << " |\n";
  }
}

}  // namespace

void add_command_guides(CLI::App& app) { add_guides(app); }

void register_manual_tables(CLI::App& app, std::vector<CommandRunner>& runners) {
  auto what = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("manual-tables", "the manual's generated reference tables (MyST)");
  cmd->group("");  // hidden: a maintenance command of tools/docs.sh
  cmd->add_option("table", *what, "commands | model-keys | scenario-keys")
      ->required()
      ->check(CLI::IsMember({"commands", "model-keys", "scenario-keys"}));
  CLI::App* root = &app;
  runners.push_back({cmd, [what, root] {
                       if (*what == "commands") print_command(*root, std::cout);
                       if (*what == "model-keys") print_model_keys(std::cout);
                       if (*what == "scenario-keys") print_scenario_keys(std::cout);
                       return 0;
                     }});
}

}  // namespace monotower
