// Progress of a long run on stderr: one line rewritten in place on a terminal, plain periodic
// lines otherwise (logs, CI).
#pragma once

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "study/aor/aor_test.hpp"

namespace repose::study {

class ProgressPrinter {
 public:
  explicit ProgressPrinter(double plain_interval_s = 5.0)
      : terminal_(::isatty(STDERR_FILENO) != 0), interval_s_(plain_interval_s) {}
  ~ProgressPrinter() {
    if (terminal_ && printed_) std::fputc('\n', stderr);
  }

  void operator()(const AorProgress& p) {
    const auto now = std::chrono::steady_clock::now();
    const bool new_phase = p.phase != last_phase_ || !printed_;
    const double since = std::chrono::duration<double>(now - last_print_).count();
    if (!new_phase && since < (terminal_ ? 0.25 : interval_s_)) return;
    last_print_ = now;
    last_phase_ = p.phase;
    printed_ = true;
    char eta[48] = "";
    if (std::isfinite(p.phase_eta_s) && p.phase_eta_s > 0) {
      std::snprintf(eta, sizeof eta, ", %s%.0f s left in phase",
                    p.phase == AorPhase::lift ? "" : "at most ", p.phase_eta_s);
    }
    std::fprintf(stderr, "%s[%-7s] t = %.5f s, %zu particles, %.0f steps/s%s%s",
                 terminal_ ? "\r\033[K" : "", to_string(p.phase), p.simulated_time_s, p.particles,
                 p.steps_per_second, eta, terminal_ ? "" : "\n");
    std::fflush(stderr);
  }

 private:
  bool terminal_;
  double interval_s_;
  bool printed_ = false;
  AorPhase last_phase_ = AorPhase::fill;
  std::chrono::steady_clock::time_point last_print_{};
};

}  // namespace repose::study
