#include "model/CsvTable.hpp"

#include <cmath>

#include "core/Errors.hpp"
#include "core/ValueText.hpp"

namespace monotower {
namespace {

std::string trimmed(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> out;
  std::size_t from = 0;
  for (;;) {
    const auto comma = line.find(',', from);
    out.push_back(trimmed(line.substr(from, comma == std::string::npos ? std::string::npos : comma - from)));
    if (comma == std::string::npos) return out;
    from = comma + 1;
  }
}

}  // namespace

CsvTable read_csv_table(std::istream& in, const std::string& label) {
  CsvTable t;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    const std::string text = trimmed(line);
    if (text.empty() || text[0] == '#') continue;
    const std::string where = "line " + std::to_string(number);
    std::vector<std::string> cells = cells_of(text);
    if (t.header.empty()) {
      for (std::size_t c = 0; c < cells.size(); ++c)
        if (cells[c].empty())
          throw InputError(
              label, where + ", column " + std::to_string(c + 1), "(empty)",
              "the header (the first line that is not blank or a # comment) must name every column");
      t.header = cells;
      t.header_line = number;
      t.columns.assign(cells.size(), {});
      continue;
    }
    if (cells.size() != t.header.size())
      throw InputError(label, where, std::to_string(cells.size()) + " cells",
                       "every row must have one cell per column of the header (" +
                           std::to_string(t.header.size()) + ", line " + std::to_string(t.header_line) + ")");
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::string key = where + ", column " + t.header[c];
      double v = 0;
      if (!parse_number_text(cells[c], v))
        throw InputError(label, key, "\"" + cells[c] + "\"", "must be a number (SI units)");
      if (!std::isfinite(v)) throw InputError(label, key, cells[c], "must be a finite number (SI units)");
      t.columns[c].push_back(v);
    }
    t.lines.push_back(number);
  }
  if (t.header.empty())
    throw InputError(label, "(header)", "(none)", "the file holds no header line naming the columns");
  return t;
}

}  // namespace monotower
