// The progress of a long run on stderr, for the whole tool (one AOR test, a study): on a terminal
// one line rewritten in place, at most every terminal_interval_s; otherwise (logs, CI) plain
// lines, at most every plain_interval_s, so that a log is not flooded.
#pragma once

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace repose::study {

class ProgressLine {
 public:
  ProgressLine(double terminal_interval_s, double plain_interval_s)
      : terminal_(::isatty(STDERR_FILENO) != 0),
        interval_s_(terminal_ ? terminal_interval_s : plain_interval_s) {}
  ~ProgressLine() {
    if (terminal_ && printed_) std::fputc('\n', stderr);  // the next output starts a line
  }
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  // Whether a line shown now would be printed: the first one, one after the interval, or a
  // `forced` one (a new phase, say).
  bool due(bool forced = false) const {
    const double since = std::chrono::duration<double>(Clock::now() - last_print_).count();
    return forced || !printed_ || since >= interval_s_;
  }
  // Prints `text` if due(forced).
  void show(const std::string& text, bool forced = false) {
    if (!due(forced)) return;
    last_print_ = Clock::now();
    printed_ = true;
    std::fprintf(stderr, "%s%s%s", terminal_ ? "\r\033[K" : "", text.c_str(),
                 terminal_ ? "" : "\n");
    std::fflush(stderr);
  }

 private:
  using Clock = std::chrono::steady_clock;
  bool terminal_;
  double interval_s_;
  bool printed_ = false;
  Clock::time_point last_print_{};
};

}  // namespace repose::study
