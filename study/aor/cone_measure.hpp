// Measuring the angle of repose of a conical heap in space (test.dimensions = 3), as the paper's
// Table 1 reads its cone: in K = measure.directions vertical planes through the heap's axis (the
// tube's, z). A plane holds two opposite flanks, so the planes' 2K flanks are spread evenly, 180/K
// apart: the planes lie at azimuths 0, 360/K, 2 x 360/K, ... for an odd K (0, 120 and 240 degrees
// for the default 3, as Table 1) and at 0, 180/K, ... for an even K (0 and 90 for K = 2).
//
// In each direction the spheres whose centres lie within half a column width of the plane are
// projected onto it (s along the direction, z up) and measured by the contour method of the plane
// (aor_measure.hpp, measure_heap): columns of measure.column_width (0: 2 d_max) along s, each
// holding its highest sphere top, each flank fitted between fit_low and fit_high of the heap
// height. Every direction gives two flanks: "left" is the side at azimuth + 180 degrees, "right"
// the side at the azimuth itself.
//
// A section that holds no sphere while the plate holds some (frictionless spheres scattered over
// it), or only spheres at the plate's rim, reads a flat heap of 0 degrees; only an empty plate is
// not measured.
//
// A second estimate fits a cone to the whole surface: the plate is cut into square cells of the
// column width, each holding its highest sphere top; the cells between fit_low and fit_high of
// the heap's height, except those within a column width of the plate's rim (where spheres roll
// off), give a least-squares line height = h0 - tan(alpha) rho in the distance rho of the cell's
// centre from the axis (gsl_fit_linear).
#pragma once

#include <vector>

#include "engine/space.hpp"
#include "study/aor/aor_measure.hpp"

namespace repose::study {

struct DirectionProfile {
  double azimuth_deg = 0;
  HeapMeasurement heap;  // the section's contour and flank fits (s along the azimuth)
};

struct ConeFit {
  bool ok = false;
  double angle_deg = 0;      // atan(tan alpha)
  double apex_height_m = 0;  // h0, the fitted cone's height on the axis
  double r2 = 0;
  std::size_t points = 0;  // surface cells fitted
};

struct ConeMeasurement {
  // The directions together, as result.csv's heap columns read them: aor_mean_deg the mean of
  // every flank; left and right the means of the directions' left and right flank angles, with
  // the smallest r2 and the largest residual of any; heap_height_m the mean of the directions'
  // heights; flat if any direction is; ok if every direction is (problem: the first that is not).
  // Its contour is the first direction's.
  HeapMeasurement combined;
  std::vector<DirectionProfile> directions;
  ConeFit cone;
};

struct ConeSettings {
  double plate_diameter_m;  // L: the plate is the disk of radius L/2 about the axis at z = 0
  double column_width_m;    // 0: 2 d_max of the spheres given
  double fit_low = 0.15;
  double fit_high = 0.85;
  int directions = 3;
};

// The azimuth (deg) between the measurement planes: 360/K for an odd K, 180/K for an even one.
double azimuth_step_deg(int directions);

ConeMeasurement measure_cone(const std::vector<engine::Vec3>& position,
                             const std::vector<double>& radius, const ConeSettings& settings);

}  // namespace repose::study
