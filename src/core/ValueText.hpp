#pragma once
// Numbers as text in the input files and their messages: how a number is printed in the one-line input
// errors and notes (README, exit code 2), and how a cell of a text table is read as a number.
#include <cstdlib>
#include <sstream>
#include <string>

namespace monotower {

/// The ostream's shortest form at `significant` digits (10 by default: enough to tell apart any two inputs a
/// user typed).
inline std::string number_text(double v, int significant = 10) {
  std::ostringstream s;
  s.precision(significant);
  s << v;
  return s.str();
}

/// Reads the whole of `text` as one number (strtod's syntax: "nan" and "inf" are numbers here, so a caller
/// that needs a finite value checks it and can say so); false when anything else is in the text.
inline bool parse_number_text(const std::string& text, double& v) {
  if (text.empty()) return false;
  char* end = nullptr;
  v = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

}  // namespace monotower
