// The outputs of a joint calibration (joint_calibration.hpp): evaluations.csv, solution_set.csv,
// joint.svg, calibration.md and, when it converged to a point, calibrated.toml.
#pragma once

#include "study/calibration/joint_calibration.hpp"

namespace repose::study {

// Writes the files into outcome.out_dir and sets outcome.conclusion and calibrated_written.
void write_joint_report(const CalibrationDef& c, JointOutcome& outcome);

// joint.svg of two parameters: each target's fitted response at its target value (solid) and
// its 95 % band (thin), the consistent set's outline (grey), the evaluated points (step 0
// circles, later steps squares numbered by step), and the solution with its 95 % ellipse.
std::string joint_svg(const CalibrationDef& c, const JointOutcome& outcome);

}  // namespace repose::study
