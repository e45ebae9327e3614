#pragma once
// A scenario from TOML text (the Python module's load_scenario of a string or a dict); load_scenario reads
// the file and calls it. A separate header so that Scenario.hpp, included nearly everywhere, stays as it is.
#include <string>
#include <vector>

#include "scenario/Scenario.hpp"

namespace monotower {

/// As load_scenario; `path` names the text in messages and its folder is where the scenario's relative
/// model path starts ("" or a bare name: the working directory).
Scenario load_scenario_text(const std::string& text, const std::string& path,
                            const std::vector<Override>& overrides = {});

}  // namespace monotower
