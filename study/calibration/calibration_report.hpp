// The outputs of a calibration: sweep.csv / evaluations.csv, calibration.md, the SVG of the
// response against the parameter with the target band, iso_aor.csv, and calibrated.toml.
#pragma once

#include <string>

#include "study/calibration/calibration.hpp"

namespace repose::study {

// Write the files of a finished sweep and set outcome.conclusion; returns whether
// calibrated.toml was written (one parameter with one crossing).
bool write_sweep_report(const CalibrationDef& c, SweepOutcome& outcome);
// The same for an automatic calibration; calibrated.toml unless the target was out of range.
bool write_auto_report(const CalibrationDef& c, const AutoOutcome& outcome);

// The base configuration with the parameters set, as a TOML file headed by `heading`.
std::string calibrated_toml(const CalibrationDef& c, const std::vector<double>& values,
                            const std::string& heading);

}  // namespace repose::study
