// A joint calibration: as many targets as parameters (for example the angle of repose and the
// internal friction of the direct shear test, for the sliding friction and the rolling
// resistance), solved together, because one response cannot fix two parameters.
//
// Method: a response surface fitted on a small design and refined around the solution.
//   1. Step 0 evaluates a grid of calibration.grid values per parameter over [min, max] (3 x 3
//      for two parameters), every point with `replicates` simulations of each test the targets
//      use, with common random numbers (replicate q has the same seed at every point and in
//      every step, so differences between points carry no packing noise of their own).
//   2. Each target's response is fitted as a quadratic in the parameters by weighted least squares
//      over every evaluation so far (study/stats/response_surface.hpp), and the point where the
//      fitted responses meet the targets is solved for (study/stats/joint_solution.hpp: the
//      roots, the independence of the sensitivities, the covariance J^-1 S J^-T and the set of
//      values consistent with the targets at 95 %).
//   3. When the solution is a point it is evaluated (the next step, the same replicates). The
//      targets are met when every target's simulated mean there lies within its tolerance or
//      within t(0.975, n - 1) sqrt(se_sim^2 + se_target^2) of the target; then the calibration
//      has converged and the answer is the solution of the fit that includes that evaluation.
//      Otherwise the evaluation joins the fit and step 2 repeats, at most max_evaluations times.
//   4. When the solution is not a point (the sensitivities are nearly parallel, several roots,
//      none, or a 95 % interval covering a parameter's whole range), the consistent set is the
//      answer and no point is reported or written.
//
// Output directory (default results/<calibration name>): evaluations/step_NN_<test>/ (a study per
// step and test), evaluations.csv, joint.svg (each target's fitted response over the parameter
// plane at its target value with its 95 % band, the evaluated points, the solution and its 95 %
// ellipse), solution_set.csv (the consistent set), calibration.md, calibrated.toml (converged
// point only).
#pragma once

#include <string>
#include <vector>

#include "study/calibration/calibration.hpp"
#include "study/stats/joint_solution.hpp"

namespace repose::study {

// One target's evaluation at one point.
struct JointEvaluation {
  std::size_t step = 0;
  std::size_t target = 0;      // index into CalibrationDef::targets
  std::vector<double> values;  // per parameter
  std::vector<double> replicates;
  SampleStats response;
  std::size_t failed = 0;
};

enum class JointStatus { converged, not_verified, not_determined };
const char* to_string(JointStatus status);  // "converged", "not verified", "not determined"

struct JointStep {
  JointSolution solution;             // of the fit after this step's evaluations
  std::vector<std::string> surfaces;  // each fit in words (ResponseSurface::describe)
};

struct JointOutcome {
  JointStatus status = JointStatus::not_determined;
  JointSolution solution;                 // the final one
  std::vector<ResponseSurface> surfaces;  // the final fits, one per target
  std::vector<JointStep> steps;
  std::vector<JointEvaluation> evaluations;
  std::vector<bool> met;  // at the last verified point, per target
  std::size_t simulations = 0;
  double wall_time_s = 0;
  bool calibrated_written = false;
  bool interrupted = false;
  std::string out_dir;
  std::string conclusion;  // in words
};

// Throws ConfigError for a file that is not a joint calibration (CalibrationDef::joint()).
JointOutcome run_joint_calibration(const CalibrationDef& c, const CalibrationRunOptions& options);

// The --dry-run text of a joint calibration: the first design and its simulations.
std::string joint_calibration_plan(const CalibrationDef& c);

}  // namespace repose::study
