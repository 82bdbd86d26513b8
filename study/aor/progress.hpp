// Progress of one AOR test on stderr (repose aor), through the tool's progress line
// (study/common/progress_line.hpp): rewritten at most four times a second on a terminal, every
// 5 s otherwise, and at once when the phase changes.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

#include "study/aor/aor_test.hpp"
#include "study/common/progress_line.hpp"

namespace repose::study {

// "[lift   ] t = 0.12345 s, 2400 particles, 1800 steps/s, 25 s left in phase"
inline std::string aor_progress_text(const AorProgress& p) {
  char eta[48] = "";
  if (std::isfinite(p.phase_eta_s) && p.phase_eta_s > 0) {
    std::snprintf(eta, sizeof eta, ", %s%.0f s left in phase",
                  p.phase == AorPhase::lift ? "" : "at most ", p.phase_eta_s);
  }
  char text[192];
  std::snprintf(text, sizeof text, "[%-7s] t = %.5f s, %zu particles, %.0f steps/s%s",
                to_string(p.phase), p.simulated_time_s, p.particles, p.steps_per_second, eta);
  return text;
}

class ProgressPrinter {
 public:
  explicit ProgressPrinter(double plain_interval_s = 5.0) : line_(0.25, plain_interval_s) {}

  void operator()(const AorProgress& p) {
    const bool new_phase = !shown_ || p.phase != last_phase_;
    if (!line_.due(new_phase)) return;
    last_phase_ = p.phase;
    shown_ = true;
    line_.show(aor_progress_text(p), new_phase);
  }

 private:
  ProgressLine line_;
  bool shown_ = false;
  AorPhase last_phase_ = AorPhase::fill;
};

}  // namespace repose::study
