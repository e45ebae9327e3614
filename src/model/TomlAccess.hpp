#pragma once
// Checked access to a TOML table by dotted key paths ("tower.segment[0].z_from"), shared by the
// model and scenario files: parse, overrides, unknown-key check, and typed reads whose errors
// name the file, the key, the value and the rule.
#include <toml++/toml.h>

#include <initializer_list>
#include <set>
#include <string>
#include <vector>

#include "core/Errors.hpp"
#include "core/OptionNames.hpp"

namespace monotower {

enum class Rule { Finite, Positive, NonNegative };

/// Parses TOML text; a syntax error becomes an InputError naming the file and the line.
toml::table parse_toml_text(const std::string& text, const std::string& label);

/// Sets `key` (dotted, with [i] for entries of arrays of tables) to `value` parsed as a TOML value
/// (a bare word that is not TOML is taken as a string). Keys outside `schema` are errors.
void apply_override(toml::table& root, const std::string& key, const std::string& value,
                    const std::set<std::string>& schema, const std::string& label);

/// The key of `schema` nearest to `key` by edit distance (entries ending in "[]" aside), "" when none lies
/// within a few edits: the "did you mean ...?" of an unknown-key message.
std::string nearest_key(const std::string& key, const std::set<std::string>& schema);

/// Every key of `root` must be in `schema` (indices written as "[]").
void check_known_keys(const toml::table& root, const std::set<std::string>& schema, const std::string& label);

class TomlReader {
 public:
  TomlReader(const toml::table& root, std::string label) : root_(root), label_(std::move(label)) {}
  /// The unit of a key, for the messages of number() ("must be a number (N/m^2)"); unset: "SI units".
  void set_units(std::string (*unit_of)(const std::string& key)) { unit_of_ = unit_of; }
  bool has(const std::string& key) const;
  double number(const std::string& key, Rule rule) const;
  double number_or(const std::string& key, double fallback, Rule rule) const;
  int integer_or(const std::string& key, int fallback, int lo, int hi) const;
  bool boolean_or(const std::string& key, bool fallback) const;
  std::string string(const std::string& key) const;
  std::string string_or(const std::string& key, const std::string& fallback) const;
  std::string choice_or(const std::string& key, const std::string& fallback,
                        std::initializer_list<const char*> allowed) const;
  /// The enumerator named by the string at key (fallback when absent); InputError listing the names.
  template <class E, std::size_t N>
  E enum_or(const std::string& key, E fallback, const NameTable<E, N>& names) const {
    const std::string v = string_or(key, name_of(fallback, names));
    E out = fallback;
    if (!parse_name(v, names, out))
      throw InputError(label_, key, "\"" + v + "\"", "must be one of " + quoted_names(names));
    return out;
  }
  const toml::array* array(const std::string& key) const;
  /// The array of numbers at key, each finite and >= 0 (InputError naming the key otherwise).
  std::vector<double> number_array(const std::string& key) const;
  const toml::table* table(const std::string& key) const;
  std::string show(const toml::node& n) const;
  std::string show_key(const std::string& key) const;
  const std::string& label() const { return label_; }

 private:
  const toml::node* find(const std::string& key) const;
  std::string unit_text(const std::string& key) const;
  const toml::table& root_;
  std::string label_;
  std::string (*unit_of_)(const std::string& key) = nullptr;
};

}  // namespace monotower
