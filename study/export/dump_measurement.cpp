#include "study/export/dump_measurement.hpp"

#include "study/aor/aor_measure.hpp"
#include "study/aor/cone_measure.hpp"

namespace repose::study {

AorResult measure_dump_snapshot(const TestConfig& config, const DumpSnapshot& snapshot) {
  AorResult pile;
  pile.radius = snapshot.radius;
  pile.particles_retained = snapshot.id.size();
  if (config.test.dimensions == 3) {
    ConeMeasurement cone =
        measure_cone(snapshot.position3, snapshot.radius,
                     {config.test.plate_width_m, config.measure.column_width_m,
                      config.measure.fit_low, config.measure.fit_high, config.measure.directions});
    pile.dimensions = 3;
    pile.position3 = snapshot.position3;
    pile.heap = std::move(cone.combined);
    pile.directions = std::move(cone.directions);
    pile.cone = cone.cone;
  } else {
    pile.position = snapshot.position;
    pile.heap = measure_heap(snapshot.position, snapshot.radius,
                             {config.test.plate_width_m, config.measure.column_width_m,
                              config.measure.fit_low, config.measure.fit_high});
  }
  return pile;
}

}  // namespace repose::study
