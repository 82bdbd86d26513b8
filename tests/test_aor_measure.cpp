// The contour measurement on synthetic heaps of known angle, and its refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "study/aor/aor_measure.hpp"
#include "synthetic_heap.hpp"

namespace repose::test {
namespace {

using engine::Vec;

TEST(HeapMeasurement, MeasuresSyntheticFlanksWithinHalfADegree) {
  for (double angle : {25.0, 35.0, 45.0}) {
    std::vector<Vec> x;
    std::vector<double> r;
    const double plate = 4e-3;
    synthetic_heap(angle, plate, x, r);
    const study::HeapMeasurement m = study::measure_heap(x, r, {plate, 0, 0.15, 0.85});
    ASSERT_TRUE(m.ok) << m.problem;
    EXPECT_NEAR(m.left.angle_deg, angle, 0.5) << "left flank of the " << angle << " deg heap";
    EXPECT_NEAR(m.right.angle_deg, angle, 0.5) << "right flank of the " << angle << " deg heap";
    EXPECT_NEAR(m.aor_mean_deg, angle, 0.5);
    EXPECT_GT(m.left.r2, 0.99);
    EXPECT_GT(m.left.points, 10u);
    // The fixed-base angle atan(2h/L) of a full triangle is its base angle, less the lattice gap.
    EXPECT_NEAR(m.fixed_base_angle_deg, angle, 2.0);
    EXPECT_EQ(m.particles, x.size());
  }
}

// An empty plate and a flat layer: test_heap_places.cpp.

TEST(HeapMeasurement, IgnoresParticlesOffThePlate) {
  std::vector<Vec> x;
  std::vector<double> r;
  synthetic_heap(35, 4e-3, x, r);
  const std::size_t on_plate = x.size();
  x.emplace_back(3e-3, 1e-3);  // beside the plate
  r.push_back(20e-6);
  x.emplace_back(0.5e-3, -1e-3);  // fallen below it
  r.push_back(20e-6);
  const study::HeapMeasurement m = study::measure_heap(x, r, {4e-3, 0, 0.15, 0.85});
  ASSERT_TRUE(m.ok);
  EXPECT_EQ(m.particles, on_plate);
  EXPECT_NEAR(m.aor_mean_deg, 35, 0.5);
}

}  // namespace
}  // namespace repose::test
