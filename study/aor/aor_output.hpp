// Per-run outputs of the AOR test: result.csv, profile.csv, pile.svg and the VTK time series.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/world.hpp"
#include "study/aor/aor_test.hpp"

namespace repose::study {

// The heap's columns of result.csv with their values (its first ones: the angles, fits, shape,
// height), which a measurement of another code's heap also has (repose measure aor --dump).
std::vector<std::pair<std::string, std::string>> heap_fields(const HeapMeasurement& heap);
// The columns of result.csv with their values, in order (one list, so names and values agree):
// the same for every run, as runs.csv holds them.
std::vector<std::pair<std::string, std::string>> result_fields(const AorResult& result,
                                                               const TestConfig& config);
// The columns of result.csv, in order.
std::vector<std::string> result_columns();
// The columns a 3D run's result.csv adds after result_fields: the angle in each direction
// (aor_azNNN_deg, the mean of its two flanks, and each flank, NNN the azimuth in degrees) and
// the cone fitted to the whole surface (cone_aor_deg, cone_fit_r2, cone_apex_height_m,
// cone_points); none in 2D.
std::vector<std::pair<std::string, std::string>> space_fields(const AorResult& result);
// The header and data row of result.csv for a finished run.
std::string result_csv(const AorResult& result, const TestConfig& config);
// profile.csv and pile.svg; a failed run's (failure: why) are marked as such: profile.csv's first
// line is "# failed run: <why>", pile.svg's title says it.
std::string profile_csv(const HeapMeasurement& heap, const std::string& failure = "");
// A run's profile.csv: the heap's contour in 2D; in 3D every direction's, with its azimuth
// (direction_deg,x_m,height_m,occupied, x along the direction).
std::string profile_csv(const AorResult& result, const std::string& failure = "");
std::string pile_svg(const AorResult& result, const TestConfig& config,
                     const std::string& failure = "");

// A VTK time series ParaView opens: DIR/vtk/frame_NNNNNN.vtp (positions, radius, velocity, id)
// and DIR/vtk/series.pvd listing them with their times.
class VtkSeries {
 public:
  // resumed_at_step >= 0: a run resumed from a checkpoint at that step; the frames the directory's
  // series.pvd lists up to that step are kept in the series (later ones are written again).
  explicit VtkSeries(std::string directory, std::int64_t resumed_at_step = -1);
  void write_frame(const engine::World& world);
  void write_frame(const engine::World3& world);  // spheres in space

 private:
  template <class P>
  void write(const P& particles, double time_s, std::int64_t step);
  std::string directory_;
  std::vector<std::pair<double, std::string>> frames_;
  std::int64_t last_step_ = -1;
};

}  // namespace repose::study
