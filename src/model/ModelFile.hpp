#pragma once
// Model file stage: TOML text -> checked Model. Two passes (parse, then check); unknown keys are errors.
#include <string>
#include <vector>

#include "model/Model.hpp"

namespace monotower {

/// One `--set key=value` override, e.g. "soil.shear_modulus=2.456e8" or
/// "tower.segment[0].youngs_modulus=7e10".
struct Override {
  std::string key;
  std::string value;
};

/// Parses "key=value"; throws InputError naming the argument when there is no '='.
Override parse_override(const std::string& argument);

/// Loads, applies overrides, checks. Throws InputError (one line: file, key, value, rule).
/// Warnings (e.g. a free surface where R_i is not constant) are appended to `warnings`.
Model load_model(const std::string& path, const std::vector<Override>& overrides = {},
                 std::vector<std::string>* warnings = nullptr);

/// Same from TOML text; `label` stands for the file name in messages.
Model load_model_text(const std::string& text, const std::string& label,
                      const std::vector<Override>& overrides = {},
                      std::vector<std::string>* warnings = nullptr);

}  // namespace monotower
