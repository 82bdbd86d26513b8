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
// Several targets, for a joint calibration of as many parameters (calibration.hpp), each a
// [[target]] block instead of the [calibration] target keys:
//
//   [[target]]
//   test = "aor"                              # or "shear" (study/runner/test_kind.hpp)
//   response = "aor_mean_deg"                 # a column of that test's result.csv (default: its
//   main one) measurements = [36.1, 35.3, ...]          # or target = 35.49 (with target_sd,
//   target_n) tolerance = 0.25                          # optional: met within this, or within the
//   noise name = "angle of repose"                  # optional label (default: the response)
//
//   [calibration]
//   grid = 3                                  # joint: values per parameter of the first design
//
// A single [[target]] of any test works as the [calibration] target does.
//
// Loading checks every key and value (each sweep value and both ends are applied to the base and
// validated), and refuses, with file, line and key, anything a calibration would fail on later.
#pragma once

#include <string>
#include <vector>

#include "study/aor/test_config.hpp"
#include "study/runner/test_kind.hpp"
#include "study/stats/measurements.hpp"

namespace repose::study {

struct CalibrationParameter {
  std::string name;               // the label in tables (default: the first key without section)
  std::vector<std::string> keys;  // configuration keys set to the same value
  double min = 0, max = 0;
  std::vector<double> sweep;  // ascending
};

enum class SweepMode { grid, one_at_a_time };

// One measured target: the test and response it is compared with, and its statistics.
struct CalibrationTarget {
  std::string name;  // label in tables (default: the response)
  TestKind test = TestKind::aor;
  std::string response;
  std::vector<double> measurements;  // empty when given as a mean
  SampleStats target;
  double tolerance = 0;  // response units: met within this (or within the noise)
};

struct CalibrationDef {
  std::string path;  // the calibration file
  std::string name;  // [calibration] name, default the file's stem
  std::string base_path;
  TestConfig base;
  TestKind test = TestKind::aor;  // of the one target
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
  // [[target]] blocks: every target (one, or as many as parameters: a joint calibration); the
  // first also fills test, response, measurements and target above. Empty: the [calibration]
  // target is the one.
  std::vector<CalibrationTarget> targets;
  std::size_t grid = 3;  // joint: values per parameter of the first design
  std::vector<CalibrationParameter> parameters;

  bool joint() const { return targets.size() > 1; }
};

// Throws ConfigError naming file, line and key.
CalibrationDef load_calibration(const std::string& path);

}  // namespace repose::study
