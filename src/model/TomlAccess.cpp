#include "model/TomlAccess.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "core/Errors.hpp"
#include "core/ValueText.hpp"

namespace monotower {
namespace {

struct PathPart {
  std::string name;
  long index = -1;  // -1: not indexed
};

std::vector<PathPart> split_path(const std::string& key, const std::string& label) {
  std::vector<PathPart> parts;
  std::stringstream ss(key);
  std::string item;
  while (std::getline(ss, item, '.')) {
    PathPart p;
    auto br = item.find('[');
    if (br != std::string::npos) {
      auto close = item.find(']', br);
      if (close == std::string::npos || close + 1 != item.size())
        throw InputError(label, key, "", "malformed key: write an index as name[i]");
      p.name = item.substr(0, br);
      try {
        p.index = std::stol(item.substr(br + 1, close - br - 1));
      } catch (...) {
        throw InputError(label, key, "", "malformed index: write name[i] with i = 0, 1, ...");
      }
      if (p.index < 0) throw InputError(label, key, "", "an index must be >= 0");
    } else {
      p.name = item;
    }
    if (p.name.empty()) throw InputError(label, key, "", "malformed key (empty component)");
    parts.push_back(p);
  }
  return parts;
}

std::string normalised(const std::vector<PathPart>& parts) {
  std::string s;
  for (const auto& p : parts) {
    if (!s.empty()) s += ".";
    s += p.name;
    if (p.index >= 0) s += "[]";
  }
  return s;
}

std::string node_text(const toml::node& n) {
  std::ostringstream s;
  if (auto str = n.as_string())
    s << '"' << str->get() << '"';
  else if (auto d = n.as_floating_point())
    s << number_text(d->get());
  else if (auto i = n.as_integer())
    s << i->get();
  else if (auto b = n.as_boolean())
    s << (b->get() ? "true" : "false");
  else if (auto a = n.as_array())
    s << *a;
  else if (n.is_table())
    s << "{table}";
  std::string out = s.str();
  for (auto& c : out)
    if (c == '\n') c = ' ';
  if (out.size() > 80) out = out.substr(0, 77) + "...";
  return out;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// The rule of an unknown-key message, with the nearest known key when there is one.
std::string unknown_key_rule(const std::string& key, const std::set<std::string>& schema,
                             const std::string& what) {
  const std::string near = nearest_key(key, schema);
  return "unknown key" + (near.empty() ? std::string() : ": did you mean " + near + "?") +
         " (see the manual's reference, docs/reference/, for " + what + ")";
}

void walk(const toml::table& t, const std::string& prefix, const std::set<std::string>& schema,
          const std::string& label) {
  for (const auto& [k, v] : t) {
    const std::string path = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (!schema.count(path))
      throw InputError(label, path, node_text(v), unknown_key_rule(path, schema, "the keys of this file"));
    if (auto sub = v.as_table()) walk(*sub, path, schema, label);
    if (auto arr = v.as_array()) {
      if (schema.count(path + "[]")) {
        for (std::size_t i = 0; i < arr->size(); ++i) {
          auto tab = (*arr)[i].as_table();
          if (!tab)
            throw InputError(label, path + "[" + std::to_string(i) + "]", node_text((*arr)[i]),
                             "must be a table ([[" + path + "]])");
          walk(*tab, path + "[]", schema, label);
        }
      }
    }
  }
}

}  // namespace

toml::table parse_toml_text(const std::string& text, const std::string& label) {
  try {
    return toml::parse(text, label);
  } catch (const toml::parse_error& e) {
    std::ostringstream s;
    s << label << ": (file) = line " << e.source().begin.line << ": not valid TOML (" << e.description()
      << ")";
    throw InputError(s.str());
  }
}

void apply_override(toml::table& root, const std::string& key, const std::string& value,
                    const std::set<std::string>& schema, const std::string& label) {
  const std::string where = "--set " + key;
  auto parts = split_path(key, where);
  const std::string norm = normalised(parts);
  if (!schema.count(norm) || norm.back() == ']')
    throw InputError(where, key, value, unknown_key_rule(norm, schema, "the keys of " + label));
  // Parse the value as a TOML value; a bare word is a string.
  toml::table holder;
  try {
    holder = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    holder = toml::table{{"v", value}};
  }
  toml::table* cur = &root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    const auto& p = parts[i];
    if (p.index >= 0) {
      auto arr = (*cur)[p.name].as_array();
      if (!arr || static_cast<std::size_t>(p.index) >= arr->size())
        throw InputError(where, key, value,
                         "index " + std::to_string(p.index) + " is outside the " +
                             std::to_string(arr ? arr->size() : 0) + " entries of " + p.name + " in " +
                             label);
      cur = (*arr)[static_cast<std::size_t>(p.index)].as_table();
      if (!cur) throw InputError(where, key, value, p.name + " is not an array of tables");
    } else {
      if (!cur->contains(p.name)) cur->insert(p.name, toml::table{});
      cur = (*cur)[p.name].as_table();
      if (!cur) throw InputError(where, key, value, p.name + " is not a table");
    }
  }
  cur->insert_or_assign(parts.back().name, *holder.get("v"));
}

std::string nearest_key(const std::string& key, const std::set<std::string>& schema) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, key.size() / 6) + 1;
  for (const auto& k : schema) {
    if (k.size() >= 2 && k.compare(k.size() - 2, 2, "[]") == 0) continue;
    const std::size_t d = edit_distance(key, k);
    if (d < best_distance) best_distance = d, best = k;
  }
  return best;
}

void check_known_keys(const toml::table& root, const std::set<std::string>& schema,
                      const std::string& label) {
  walk(root, "", schema, label);
}

const toml::node* TomlReader::find(const std::string& key) const {
  auto parts = split_path(key, label_);
  const toml::node* cur = &root_;
  for (const auto& p : parts) {
    auto tab = cur->as_table();
    if (!tab) return nullptr;
    cur = tab->get(p.name);
    if (!cur) return nullptr;
    if (p.index >= 0) {
      auto arr = cur->as_array();
      if (!arr || static_cast<std::size_t>(p.index) >= arr->size()) return nullptr;
      cur = arr->get(static_cast<std::size_t>(p.index));
    }
  }
  return cur;
}

std::string TomlReader::unit_text(const std::string& key) const {
  const std::string u = unit_of_ ? unit_of_(key) : "";
  return u.empty() ? "SI units" : u;
}

bool TomlReader::has(const std::string& key) const { return find(key) != nullptr; }

std::string TomlReader::show(const toml::node& n) const { return node_text(n); }
std::string TomlReader::show_key(const std::string& key) const {
  auto n = find(key);
  return n ? node_text(*n) : std::string("(missing)");
}

double TomlReader::number(const std::string& key, Rule rule) const {
  auto n = find(key);
  if (!n) throw InputError(label_, key, "(missing)", "required key: give a number (" + unit_text(key) + ")");
  auto v = n->value<double>();
  if (!v || !(n->is_floating_point() || n->is_integer()))
    throw InputError(label_, key, node_text(*n), "must be a number (" + unit_text(key) + ")");
  const double x = *v;
  if (!std::isfinite(x)) throw InputError(label_, key, node_text(*n), "must be finite");
  if (rule == Rule::Positive && !(x > 0)) throw InputError(label_, key, node_text(*n), "must be > 0");
  if (rule == Rule::NonNegative && !(x >= 0)) throw InputError(label_, key, node_text(*n), "must be >= 0");
  return x;
}

double TomlReader::number_or(const std::string& key, double fallback, Rule rule) const {
  return has(key) ? number(key, rule) : fallback;
}

int TomlReader::integer_or(const std::string& key, int fallback, int lo, int hi) const {
  auto n = find(key);
  if (!n) return fallback;
  auto v = n->as_integer();
  if (!v || v->get() < lo || v->get() > hi)
    throw InputError(label_, key, node_text(*n),
                     "must be an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
  return static_cast<int>(v->get());
}

bool TomlReader::boolean_or(const std::string& key, bool fallback) const {
  auto n = find(key);
  if (!n) return fallback;
  auto v = n->as_boolean();
  if (!v) throw InputError(label_, key, node_text(*n), "must be true or false");
  return v->get();
}

std::string TomlReader::string(const std::string& key) const {
  auto n = find(key);
  if (!n) throw InputError(label_, key, "(missing)", "required key: give a string");
  auto v = n->as_string();
  if (!v) throw InputError(label_, key, node_text(*n), "must be a string");
  return v->get();
}

std::string TomlReader::string_or(const std::string& key, const std::string& fallback) const {
  return has(key) ? string(key) : fallback;
}

std::string TomlReader::choice_or(const std::string& key, const std::string& fallback,
                                  std::initializer_list<const char*> allowed) const {
  std::string v = string_or(key, fallback);
  std::string list;
  for (auto a : allowed) {
    if (v == a) return v;
    list += (list.empty() ? "" : ", ") + std::string("\"") + a + "\"";
  }
  throw InputError(label_, key, "\"" + v + "\"", "must be one of " + list);
}

std::vector<double> TomlReader::number_array(const std::string& key) const {
  const toml::array* a = array(key);
  std::vector<double> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    auto v = (*a)[i].value<double>();
    if (!v || !std::isfinite(*v) || *v < 0)
      throw InputError(label_, key, show_key(key), "must be an array of finite numbers >= 0");
    out.push_back(*v);
  }
  return out;
}

const toml::array* TomlReader::array(const std::string& key) const {
  auto n = find(key);
  if (!n) throw InputError(label_, key, "(missing)", "required key: give an array");
  auto a = n->as_array();
  if (!a) throw InputError(label_, key, node_text(*n), "must be an array");
  return a;
}

const toml::table* TomlReader::table(const std::string& key) const {
  auto n = find(key);
  return n ? n->as_table() : nullptr;
}

}  // namespace monotower
