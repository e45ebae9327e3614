// The scenario key table (src/scenario/ScenarioKeys.cpp) against the loader: the loader's unknown-key check
// reads the table, so it cannot accept a key the table (and the manual's reference generated from it)
// lacks; this test checks the other direction: every value key of the table is really read, so none is
// accepted and then silently ignored. For each key, a scenario that makes the key's branch active (a
// [[load]] for load[].*, a regular, JONSWAP, tabulated or recorded sea for the keys of [waves]) is given a
// value of the wrong type; the loader must refuse it with an InputError that names the key.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/Errors.hpp"
#include "scenario/Scenario.hpp"
#include "scenario/ScenarioKeys.hpp"
#include "support/CliRun.hpp"

namespace {

namespace fs = std::filesystem;

/// A release of Draugen with one pulse (the tables [initial], [[load]], [simulation] ... present).
std::string base_scenario() {
  const std::string model = (fs::path(MONOTOWER_SOURCE_DIR) / "models" / "draugen.toml").string();
  return "name = \"keys\"\nmodel = \"" + model +
         "\"\n[initial]\nkind = \"tip_force\"\nvalue = 1.0e6\n[[load]]\nduration = 1.0\npeak = 1.0e5\n"
         "[simulation]\nduration = 10.0\nradiation = \"frozen\"\n";
}

/// The [waves] table under which a key of [waves] is read.
std::string waves_for(const std::string& key, const fs::path& record) {
  for (const char* k : {"waves.spectrum_omega", "waves.spectrum_density"})
    if (key == k)
      return "[waves]\nkind = \"irregular\"\nspectrum = \"table\"\nspectrum_omega = [0.5, 1.0, 1.5]\n"
             "spectrum_density = [0.1, 0.2, 0.1]\n";
  for (const char* k : {"waves.file", "waves.dataset", "waves.sample_rate"})
    if (key == k)
      return "[waves]\nkind = \"elevation\"\nfile = \"" + record.string() + "\"\nsample_rate = 2.0\n";
  for (const char* k : {"waves.spectrum", "waves.hs", "waves.tp", "waves.gamma", "waves.seed",
                        "waves.synthesis", "waves.components", "waves.omega_max"})
    if (key == k) return "[waves]\nkind = \"irregular\"\nhs = 2.0\ntp = 10.0\n";
  return "[waves]\nkind = \"regular\"\nheight = 1.0\nperiod = 10.0\n";
}

/// `key = value` set into the TOML text: replaces the key's line when the text has it, else appends it
/// to its table (a table header is added at the end when missing).
std::string with_value(std::string text, const std::string& key, const std::string& value) {
  const auto dot = key.rfind('.');
  std::string table = dot == std::string::npos ? "" : key.substr(0, dot);
  const std::string name = key.substr(dot == std::string::npos ? 0 : dot + 1);
  const bool array_table = table.size() > 2 && table.compare(table.size() - 2, 2, "[]") == 0;
  if (array_table) table = table.substr(0, table.size() - 2);
  const std::string header = array_table ? "[[" + table + "]]\n" : "[" + table + "]\n";
  if (table.empty()) {  // a top-level key: its line is at the top
    const auto at = text.find(name + " = ");
    REQUIRE(at != std::string::npos);
    return text.replace(at, text.find('\n', at) - at, name + " = " + value);
  }
  auto at = text.find(header);
  if (at == std::string::npos) return text + header + name + " = " + value + "\n";
  at += header.size();
  const auto line = text.find(name + " = ", at);
  const auto next = text.find("\n[", at);
  if (line != std::string::npos && (next == std::string::npos || line < next))
    return text.replace(line, text.find('\n', line) - line, name + " = " + value);
  return text.insert(at, name + " = " + value + "\n");
}

}  // namespace

TEST_CASE("scenario keys: every value key of the table is read by the loader (a wrong type is refused)",
          "[scenario][keys]") {
  const fs::path dir = cli_run::work_dir("test_scenario_keys");
  const fs::path record = dir / "elevation.csv";
  std::ofstream(record) << "0.0\n0.1\n0.0\n-0.1\n0.0\n0.1\n";
  int checked = 0;
  for (const monotower::ScenarioKey& k : monotower::scenario_keys()) {
    const std::string key = k.key;
    if (k.table || key == "model_overrides") continue;  // tables; [model_overrides] holds model keys
    std::string text = base_scenario();
    if (key.rfind("waves.", 0) == 0) text += waves_for(key, record);
    if (key == "damping.soil_model") text = with_value(text, "damping.soil_dashpots", "true");
    if (key == "load[].impulse") text = cli_run::replaced(text, "peak = 1.0e5\n", "");  // one of the two
    // A boolean where a number, string or array is read; a string where a boolean is read.
    const bool boolean_key = std::string(k.allowed) == "true, false";
    text = with_value(text, key, boolean_key ? "\"yes\"" : "true");
    const fs::path file = dir / "keys.toml";
    std::ofstream(file) << text;
    std::string message;
    try {
      monotower::load_scenario(file.string());
    } catch (const monotower::InputError& e) {
      message = e.what();
    }
    std::string named = key;
    const auto brackets = named.find("[]");
    if (brackets != std::string::npos) named.replace(brackets, 2, "[0]");
    INFO("key " << key << "\nscenario:\n" << text << "\nmessage: " << message);
    CHECK(message.find(named) != std::string::npos);
    ++checked;
  }
  CHECK(checked >= 50);  // 54 value keys today
}
