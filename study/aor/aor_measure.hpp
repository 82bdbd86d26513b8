// Measuring the angle of repose of a heap: the contour method.
//
// The plate is cut into columns (about 2 d_max wide); the contour is the highest particle top
// (y + R) in each column; a least-squares line (GSL's gsl_fit_linear) is fitted to each flank
// between fit_low and fit_high of the heap height; the angle of each flank is atan(|slope|) and
// the angle of repose is their mean. The fixed-base angle atan(2 h / L) is reported beside it.
#pragma once

#include <string>
#include <vector>

#include "engine/space.hpp"

namespace repose::study {

struct ContourColumn {
  double x_m;       // centre of the column
  double height_m;  // highest particle top in the column (0 for an empty column)
  bool occupied;
};

struct FlankFit {
  bool ok = false;
  double angle_deg = 0;
  double slope = 0, intercept_m = 0;  // height = intercept + slope x
  double r2 = 0;
  std::size_t points = 0;
  double x_from_m = 0, x_to_m = 0;  // extent of the fitted points
};

struct HeapMeasurement {
  bool ok = false;
  std::string problem;  // why not, when !ok
  std::vector<ContourColumn> contour;
  FlankFit left, right;
  double aor_mean_deg = 0;
  double heap_height_m = 0;
  double fixed_base_angle_deg = 0;  // atan(2 h / L)
  std::size_t particles = 0;        // particles on the plate that were measured
};

struct MeasureSettings {
  double plate_width_m;   // L, the plate spans [-L/2, L/2] at y = 0
  double column_width_m;  // 0: 2 d_max of the particles given
  double fit_low = 0.15;
  double fit_high = 0.85;
};

HeapMeasurement measure_heap(const std::vector<engine::Vec>& position,
                             const std::vector<double>& radius, const MeasureSettings& settings);

}  // namespace repose::study
