// What the calibration tests share: a scratch directory of this process's own, a file's text, and
// the options of a quiet two-worker run.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

#include "study/calibration/calibration.hpp"

namespace repose::study {

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A run into out_dir on two workers, without progress lines.
inline CalibrationRunOptions quiet_run(const std::string& out_dir) {
  CalibrationRunOptions o;
  o.out_dir = out_dir;
  o.jobs = 2;
  o.quiet = true;
  return o;
}

}  // namespace repose::study
