#pragma once
// Scenario stage: the [earthquake] table of a scenario (issue 20; docs/theory/earthquakes.md), read and checked
// before any heavy work. Its keys are rows of THE scenario-key table (scenario/ScenarioKeys.cpp: unit, default,
// allowed values, meaning), which the loader's schema and the manual's reference read.
#include <string>
#include <vector>

namespace monotower {

class TomlReader;

enum class BaselineCorrection { None, Linear };

struct EarthquakeSettings {
  bool present = false;  ///< [earthquake] given
  std::string file;      ///< the record, resolved relative to the scenario
  std::string units;     ///< "" = the file says (AT2: g)
  double dt = 0;         ///< s, one-column CSV only
  std::string dataset = "acceleration";
  double scale = 1;       ///< 1
  double target_pga = 0;  ///< m/s^2, 0: use scale
  double start = 0;       ///< s, simulation time of the record's first sample
  BaselineCorrection baseline = BaselineCorrection::Linear;
  std::string source_file;  ///< the scenario, for messages
};

/// Reads [earthquake] (absent: present = false). InputError naming the key for a value out of range, and for
/// earthquake.vertical_file (vertical ground motion is refused: docs/theory/earthquakes.md).
EarthquakeSettings read_earthquake_settings(const TomlReader& r, const std::string& scenario_path);

}  // namespace monotower
