#pragma once
// A progress line on stderr (issue 24): on a terminal one line rewritten in place with '\r'; when stderr is a
// file or a pipe (a batch job's log, a CI run), no '\r' (it leaves one long garbled line in a log) but a
// plain line at every tenth of the work and at its end.
#include <unistd.h>

#include <iostream>
#include <string>

namespace monotower {

class ProgressLine {
 public:
  ProgressLine() : terminal_(isatty(STDERR_FILENO) == 1) {}
  /// Shows `text` for a run `fraction` (0..1) done: always on a terminal, else at each new tenth.
  void update(double fraction, const std::string& text) {
    if (terminal_) {
      std::cerr << "\r" << text << std::flush;
      shown_ = true;
      return;
    }
    const int tenth = fraction >= 1.0 ? 10 : static_cast<int>(fraction * 10);
    if (tenth <= last_tenth_) return;
    last_tenth_ = tenth;
    std::cerr << text << "\n" << std::flush;
  }
  /// Ends the line on a terminal (nothing to do in a log).
  void finish() {
    if (terminal_ && shown_) std::cerr << "\n" << std::flush;
    shown_ = false;
  }
  bool terminal() const { return terminal_; }

 private:
  bool terminal_;
  bool shown_ = false;
  int last_tenth_ = -1;
};

}  // namespace monotower
