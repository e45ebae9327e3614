#pragma once
// Model file stage: reading the text decks of the wind-energy tools (BModes, OpenFAST ElastoDyn), whose
// lines hold "value label description" (BModes may write "value : label"), tables of numbers and quoted
// file names. Every error names the file, the line and what was expected (InputError, exit code 2).
#include <map>
#include <string>
#include <vector>

namespace monotower {

struct DeckValue {
  std::string text;      // the value as written (quotes removed)
  std::size_t line = 0;  // 0-based line index
};

class Deck {
 public:
  /// Reads the file; InputError when it cannot be read.
  explicit Deck(std::string path);
  const std::string& path() const { return path_; }
  const std::vector<std::string>& lines() const { return lines_; }
  /// "line N" (1-based) for index i.
  static std::string line_key(std::size_t i);
  bool has(const std::string& label) const { return values_.count(label) > 0; }
  const DeckValue* find(const std::string& label) const;
  /// The number labelled `label` (first occurrence); fallback when absent and not required.
  double number(const std::string& label, bool required, double fallback = 0.0) const;
  /// The number, required to be >= 0 (a mass, an inertia, a length): "must be a finite number >= 0".
  double non_negative(const std::string& label, bool required, double fallback = 0.0) const;
  /// The quoted or bare file name labelled `label`, resolved relative to this file's folder.
  std::string file_name(const std::string& label) const;
  /// The first n numbers of line i (a table row); `need` says what the row must hold.
  std::vector<double> row(std::size_t i, std::size_t n, const std::string& need) const;
  /// The first line index at or after `from` whose text contains `marker`; lines().size() when none.
  std::size_t find_line(const std::string& marker, std::size_t from = 0) const;

 private:
  std::string path_;
  std::vector<std::string> lines_;
  std::map<std::string, DeckValue> values_;
};

/// Whitespace-separated words of a line.
std::vector<std::string> deck_tokens(const std::string& line);

}  // namespace monotower
