// Calibration files: a base test configuration, a measured target and the contact parameters to
// adjust (see designs/pa3200_calibration.toml).
//
//   [calibration]
//   base = "pa3200_base.toml"
//   target_measurements = [36.1, 35.3, ...]   # or target = 35.49 (with target_sd, target_n)
//   response = "aor_mean_deg"                 # a column of result.csv
//   replicates = 3                            # simulations per evaluated value, at first
//   max_replicates = 12                       # automatic: doubled up to this while undecided
//   seed = 7
//   tolerance = 0.25                          # response units: converged within this
//   max_evaluations = 8                       # automatic mode, the two ends included
//   sweep_mode = "grid"                       # or "one_at_a_time" (the paper's Tables 3 and 4)
//
//   [[parameter]]
//   key = "material.rolling_resistance"       # or keys = [...], set together
//   min = 0.4
//   max = 0.8
//   sweep = [0.4, 0.5, 0.6, 0.7, 0.8]         # default: 5 values from min to max
//
// Loading checks every key and value (each sweep value and both ends are applied to the base and
// validated), and refuses, with file, line and key, anything a calibration would fail on later.
#pragma once

#include <string>
#include <vector>

#include "study/aor/test_config.hpp"
#include "study/stats/measurements.hpp"

namespace repose::study {

struct CalibrationParameter {
  std::string name;               // the label in tables (default: the first key without section)
  std::vector<std::string> keys;  // configuration keys set to the same value
  double min = 0, max = 0;
  std::vector<double> sweep;  // ascending
};

enum class SweepMode { grid, one_at_a_time };

struct CalibrationDef {
  std::string path;  // the calibration file
  std::string name;  // [calibration] name, default the file's stem
  std::string base_path;
  TestConfig base;
  std::string response = "aor_mean_deg";
  std::size_t replicates = 3;
  std::size_t max_replicates = 0;  // 0: 4 x replicates
  unsigned long seed = 1;
  double tolerance = 0.25;
  std::size_t max_evaluations = 8;
  SweepMode sweep_mode = SweepMode::grid;
  // The target: the measurements' statistics, or a given mean (sd and n optional).
  std::vector<double> measurements;
  SampleStats target;
  std::vector<CalibrationParameter> parameters;
};

// Throws ConfigError naming file, line and key.
CalibrationDef load_calibration(const std::string& path);

}  // namespace repose::study
