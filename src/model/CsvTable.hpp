#pragma once
// Model file stage: a numeric table in a CSV text file (used by [tower.sections] file = "...").
// Format: cells separated by commas, spaces around a cell ignored; blank lines and lines starting with '#'
// skipped; the first other line is the header naming the columns, every following line one row of numbers
// with as many cells as the header. The columns' meaning and units are the caller's (README).
#include <cstddef>
#include <istream>
#include <string>
#include <vector>

namespace monotower {

struct CsvTable {
  std::vector<std::string> header;           // column names as written
  std::vector<std::vector<double>> columns;  // columns[c][row], finite numbers
  std::vector<std::size_t> lines;            // the file line (1-based) of each row, for messages
  std::size_t header_line = 0;
};

/// Reads the table; `label` names the file in messages. InputError (label: "line N, column NAME" = cell:
/// rule) for an empty header cell, a row with another number of cells, a cell that is not a number, or
/// NaN / infinity; a file with no header line is an error too.
CsvTable read_csv_table(std::istream& in, const std::string& label);

}  // namespace monotower
