// The contour measurement on synthetic heaps of known angle, and its refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "study/aor/aor_measure.hpp"

namespace repose::test {
namespace {

using engine::Vec;

// Disks of diameter 20-40 um on a hexagonal lattice filling a symmetric triangle of base L and
// base angle `angle_deg` centred on x = 0 (a disk is kept when its whole body is inside).
void synthetic_heap(double angle_deg, double plate_m, std::vector<Vec>& x, std::vector<double>& r) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> radius(10e-6, 20e-6);
  const double slope = std::tan(angle_deg * std::numbers::pi / 180);
  const double pitch = 40e-6;
  const double half = 0.5 * plate_m;
  for (int row = 0;; ++row) {
    const double y = 20e-6 + row * pitch * std::sqrt(3.0) / 2;
    if (y > slope * half) break;
    for (double xc = -half + (row % 2 ? pitch / 2 : 0); xc < half; xc += pitch) {
      const double rad = radius(rng);
      // Inside the triangle: the disk's top stays below the flank line (normal distance).
      const double flank = slope * (half - std::abs(xc));
      if ((flank - y) * std::cos(std::atan(slope)) < rad) continue;
      x.emplace_back(xc, y);
      r.push_back(rad);
    }
  }
}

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
