// Measuring the angle of repose of a heap: the contour method.
//
// The plate is cut into columns (about 2 d_max wide); the contour is the highest particle top
// (y + R) in each column; a least-squares line (GSL's gsl_fit_linear) is fitted to each flank
// between fit_low and fit_high of the heap height; the angle of each flank is atan(|slope|) and
// the angle of repose is their mean. The fixed-base angle atan(2 h / L) is reported beside it.
//
// The outermost column at each end of the plate holds the plate's edge, where disks roll off: its
// top is set by the edge, not by the flank (one run's right flank read 41.4 degrees with it and
// 30.9 without), so the flank fits leave those two columns out.
//
// A heap whose flanks hold too few contour points in the band (frictionless disks spread into a
// layer) is flat, not a failure: each flank is then fitted to all its occupied columns and the
// heap is flagged HeapShape::flat. Only an empty plate (or too few columns) is unmeasurable.
//
// The heap is what rests on the plate: place_particles tells the particles carried by the lifted
// cylinder's walls (cohesive powders cling to them) from the heap's, from the touching contacts,
// and the caller measures only the heap's.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/space.hpp"
#include "engine/world.hpp"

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
  double residual_m = 0;  // scatter of the points about the line: sqrt(SS_res / (n - 2)), m
  std::size_t points = 0;
  double x_from_m = 0, x_to_m = 0;  // extent of the fitted points
};

enum class HeapShape { normal, flat };
const char* to_string(HeapShape shape);

struct HeapMeasurement {
  bool ok = false;
  std::string problem;  // why not, when !ok
  HeapShape shape = HeapShape::normal;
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

// Where a particle is, from the touching contacts: a cluster of particles in contact (through
// particle-particle contacts) that touches the plate is the heap's; one that touches a cylinder
// wall and not the plate is carried by the walls; a particle or cluster touching neither is in
// flight (it counts with the heap: it falls on it or off the plate).
enum class ParticlePlace : std::uint8_t { heap, in_flight, on_wall };

// contacts: World::contacts(); plate_wall: the plate's wall index; the other walls are the
// cylinder's.
std::vector<ParticlePlace> place_particles(std::size_t particles,
                                           const std::vector<engine::ContactRecord>& contacts,
                                           std::size_t plate_wall);

}  // namespace repose::study
