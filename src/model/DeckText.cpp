#include "model/DeckText.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/Errors.hpp"
#include "core/ValueText.hpp"

namespace monotower {
namespace {

std::string unquoted(std::string s) {
  if (s.size() >= 2 && (s.front() == '"' || s.front() == '\'') && s.back() == s.front())
    return s.substr(1, s.size() - 2);
  return s;
}

// "value label ..." or "value : label ..."; the label loses a trailing ':' (BModes writes "radius:").
// A quoted value may hold no blanks (both tools' file names are single words).
bool value_and_label(const std::vector<std::string>& t, std::string& value, std::string& label) {
  if (t.size() < 2) return false;
  std::size_t k = 1;
  if (t[k] == ":" && t.size() > 2) ++k;
  label = t[k];
  while (!label.empty() && label.back() == ':') label.pop_back();
  value = unquoted(t[0]);
  return !label.empty();
}

}  // namespace

std::vector<std::string> deck_tokens(const std::string& line) {
  std::istringstream s(line);
  std::vector<std::string> t;
  std::string w;
  while (s >> w) t.push_back(w);
  return t;
}

Deck::Deck(std::string path) : path_(std::move(path)) {
  std::ifstream in(path_);
  if (!in || std::filesystem::is_directory(path_))
    throw InputError(path_, "(file)", path_, "cannot be read: give an existing file");
  std::string l;
  while (std::getline(in, l)) {
    if (!l.empty() && l.back() == '\r') l.pop_back();
    lines_.push_back(l);
  }
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    std::string value, label;
    if (value_and_label(deck_tokens(lines_[i]), value, label) && !values_.count(label))
      values_[label] = {value, i};
  }
}

std::string Deck::line_key(std::size_t i) { return "line " + std::to_string(i + 1); }

const DeckValue* Deck::find(const std::string& label) const {
  const auto it = values_.find(label);
  return it == values_.end() ? nullptr : &it->second;
}

double Deck::number(const std::string& label, bool required, double fallback) const {
  const DeckValue* v = find(label);
  if (!v) {
    if (!required) return fallback;
    throw InputError(path_, label, "(missing)", "required: a line \"value " + label + " ...\"");
  }
  double x;
  if (!parse_number_text(v->text, x) || !std::isfinite(x))
    throw InputError(path_, line_key(v->line) + " " + label, v->text, "must be a finite number");
  return x;
}

double Deck::non_negative(const std::string& label, bool required, double fallback) const {
  const double x = number(label, required, fallback);
  if (x < 0) {
    const DeckValue* v = find(label);
    throw InputError(path_, line_key(v->line) + " " + label, v->text, "must be a finite number >= 0");
  }
  return x;
}

std::string Deck::file_name(const std::string& label) const {
  const DeckValue* v = find(label);
  if (!v) throw InputError(path_, label, "(missing)", "required: a line \"\\\"file\\\" " + label + " ...\"");
  namespace fs = std::filesystem;
  const fs::path p(v->text);
  const std::string resolved =
      (p.is_absolute() ? p : fs::path(path_).parent_path() / p).lexically_normal().string();
  if (!fs::is_regular_file(resolved))
    throw InputError(path_, line_key(v->line) + " " + label, v->text,
                     "names a file that cannot be read (" + resolved + "; relative to this file's folder)");
  return resolved;
}

std::vector<double> Deck::row(std::size_t i, std::size_t n, const std::string& need) const {
  if (i >= lines_.size()) throw InputError(path_, line_key(i), "(end of file)", need);
  const auto t = deck_tokens(lines_[i]);
  if (t.size() < n) throw InputError(path_, line_key(i), "\"" + lines_[i] + "\"", need);
  std::vector<double> c(n);
  for (std::size_t k = 0; k < n; ++k)
    if (!parse_number_text(t[k], c[k]) || !std::isfinite(c[k]))
      throw InputError(path_, line_key(i), t[k], "must be a finite number (" + need + ")");
  return c;
}

std::size_t Deck::find_line(const std::string& marker, std::size_t from) const {
  for (std::size_t i = from; i < lines_.size(); ++i)
    if (lines_[i].find(marker) != std::string::npos) return i;
  return lines_.size();
}

}  // namespace monotower
