// Calibrating contact parameters against a measured response (the paper's section 4, Tables 3-4),
// by sweep or by automatic noisy root finding.
//
// Every evaluated value is a one-factor study run by the study runner (thread pool, atomic
// per-job results, resume), with common random numbers: replicate q has the same seed at every
// value, so a sweep point and an automatic evaluation at the same value are the same simulations,
// and differences between values carry no packing noise of their own.
//
// Output directory (default results/<calibration name>):
//   --sweep:   sweep/ (the study), sweep.csv, sweep.svg, calibration.md, iso_aor.csv (grid of two
//              or more parameters), calibrated.toml (one parameter, one crossing)
//   automatic: evaluations/step_NN/ (a study per step), evaluations.csv, calibration.svg,
//              calibration.md, calibrated.toml
#pragma once

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "study/calibration/calibration_file.hpp"
#include "study/runner/design.hpp"
#include "study/stats/noisy_root.hpp"

namespace repose::study {

struct CalibrationRunOptions {
  std::string out_dir;  // default results/<calibration name>
  unsigned jobs = 0;    // workers; 0: all cores
  bool quiet = false;
  const std::atomic<bool>* interrupt = nullptr;
};

// One evaluated point: the value of every parameter and the replicates' response.
struct CalibrationPoint {
  std::vector<double> values;        // per parameter
  std::optional<std::size_t> swept;  // one_at_a_time: the parameter varied (others at base)
  std::vector<double> replicates;    // responses of the replicates that succeeded, in order
  SampleStats response;              // of them
  std::size_t failed = 0;
  std::string failure;  // the first failure's reason
};

// Where the swept response crosses the target, linearly interpolated between neighbours.
struct Crossing {
  std::size_t parameter = 0;   // the parameter solved for
  std::vector<double> values;  // every parameter's value at the crossing
  double x = 0, x_se = 0;      // the solved parameter and its standard uncertainty
};

struct SweepOutcome {
  std::vector<CalibrationPoint> points;
  std::vector<Crossing> crossings;
  // One parameter at a time (or one parameter): per parameter, the values consistent with the
  // target (study/stats/target_set.hpp); the answer is a point only where sets[i].is_point().
  std::vector<TargetSet> sets;
  std::string conclusion;  // in words, for calibration.md and the console
  bool calibrated_written = false;
  bool interrupted = false;
  std::size_t simulations = 0;
  double wall_time_s = 0;
  std::string out_dir;
};

struct AutoOutcome {
  NoisyRootResult root;
  bool calibrated_written = false;
  bool interrupted = false;
  double wall_time_s = 0;
  std::string out_dir;
};

// The points of a sweep: the grid of every parameter's sweep values, or each parameter's values
// with the others at their base values.
std::vector<CalibrationPoint> sweep_points(const CalibrationDef& c);

// A one-factor study whose levels are the given points (labels "name=value;...").
// Replicates first_replicate .. + replicates - 1 (replicates 0: the file's count).
StudyDesign points_design(const CalibrationDef& c, const std::vector<CalibrationPoint>& points,
                          const std::string& name, std::size_t first_replicate = 0,
                          std::size_t replicates = 0);

// The value of a numeric key in a configuration.
double config_number(const TestConfig& config, const std::string& key);

// Linear interpolation of the target crossing between two evaluations (noisy_root.hpp's formula).
// In the automatic mode every replicate must succeed (their seeds pair the evaluations).
Crossing interpolate_crossing(const NoisyEvaluation& a, const NoisyEvaluation& b,
                              const SampleStats& target);

SweepOutcome run_calibration_sweep(const CalibrationDef& c, const CalibrationRunOptions& options);

// One parameter only: throws ConfigError for more (the answer would not be unique).
AutoOutcome run_automatic_calibration(const CalibrationDef& c,
                                      const CalibrationRunOptions& options);

// The --dry-run text: the points or the ends, the estimated cost per simulation and in all.
std::string calibration_plan(const CalibrationDef& c, bool sweep);

}  // namespace repose::study
