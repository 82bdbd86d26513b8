// The cone's measurement in space: a synthetic cone of known angle is read at that angle in every
// direction and by the cone fit; a heap steeper on one side tells its flanks apart.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "study/aor/cone_measure.hpp"
#include "synthetic_solid.hpp"

namespace repose::test {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

TEST(ConeMeasure, AConeOfKnownAngleReadsThatAngleInEveryDirectionAndByTheFit) {
  for (double angle : {25.0, 40.0}) {
    const double plate = 8e-3, t = std::tan(angle * kDeg);
    std::vector<engine::Vec3> x;
    std::vector<double> r;
    synthetic_solid([&](double px, double py) { return t * (0.5 * plate - std::hypot(px, py)); },
                    0.5 * plate, x, r);
    const study::ConeMeasurement m = study::measure_cone(x, r, {plate, 0, 0.15, 0.85, 3});
    ASSERT_TRUE(m.combined.ok) << m.combined.problem;
    ASSERT_EQ(m.directions.size(), 3u);
    EXPECT_DOUBLE_EQ(m.directions[1].azimuth_deg, 120.0);
    EXPECT_DOUBLE_EQ(m.directions[2].azimuth_deg, 240.0);
    // The lattice's staircase and the columns of 2 d_max: within 2 degrees.
    for (const auto& d : m.directions) {
      EXPECT_NEAR(d.heap.left.angle_deg, angle, 2.0) << angle << " at " << d.azimuth_deg;
      EXPECT_NEAR(d.heap.right.angle_deg, angle, 2.0) << angle << " at " << d.azimuth_deg;
    }
    EXPECT_NEAR(m.combined.aor_mean_deg, angle, 1.5);
    ASSERT_TRUE(m.cone.ok);
    EXPECT_NEAR(m.cone.angle_deg, angle, 1.5);
    EXPECT_GT(m.cone.r2, 0.95);
    EXPECT_GT(m.cone.points, 100u);
    EXPECT_NEAR(m.cone.apex_height_m, 0.5 * plate * t, 0.1 * 0.5 * plate * t);
    EXPECT_EQ(m.combined.particles, x.size());
  }
}

TEST(ConeMeasure, LeftIsTheSideOppositeTheAzimuth) {
  // A cone of base radius 3 mm, 40 degrees where x > 0 and 25 degrees where x < 0; one plane.
  const double plate = 8e-3, base = 3e-3;
  const double steep = std::tan(40 * kDeg), gentle = std::tan(25 * kDeg);
  std::vector<engine::Vec3> x;
  std::vector<double> r;
  synthetic_solid(
      [&](double px, double py) { return (px > 0 ? steep : gentle) * (base - std::hypot(px, py)); },
      0.5 * plate, x, r);
  const study::ConeMeasurement m = study::measure_cone(x, r, {plate, 0, 0.15, 0.85, 1});
  ASSERT_TRUE(m.combined.ok) << m.combined.problem;
  ASSERT_EQ(m.directions.size(), 1u);
  // Azimuth 0: right is +x (steep), left -x (gentle).
  EXPECT_NEAR(m.directions[0].heap.right.angle_deg, 40, 3);
  EXPECT_NEAR(m.directions[0].heap.left.angle_deg, 25, 3);
}

TEST(ConeMeasure, ThePlanesSpreadTheirFlanksEvenly) {
  // K planes hold 2K flanks 180/K apart: 0, 120, 240 for K = 3 (Table 1); 0, 90 for K = 2 (0 and
  // 180 would be one plane twice).
  EXPECT_DOUBLE_EQ(study::azimuth_step_deg(3), 120.0);
  EXPECT_DOUBLE_EQ(study::azimuth_step_deg(1), 360.0);
  EXPECT_DOUBLE_EQ(study::azimuth_step_deg(2), 90.0);
  EXPECT_DOUBLE_EQ(study::azimuth_step_deg(4), 45.0);
  const double plate = 8e-3, t = std::tan(30 * kDeg);
  std::vector<engine::Vec3> x;
  std::vector<double> r;
  synthetic_solid([&](double px, double py) { return t * (0.5 * plate - std::hypot(px, py)); },
                  0.5 * plate, x, r);
  const study::ConeMeasurement m = study::measure_cone(x, r, {plate, 0, 0.15, 0.85, 4});
  ASSERT_EQ(m.directions.size(), 4u);
  EXPECT_DOUBLE_EQ(m.directions[3].azimuth_deg, 135.0);
  // A plate too narrow for 8 columns is not measured, as in the plane.
  const study::ConeMeasurement narrow = study::measure_cone(x, r, {plate, 1.5e-3, 0.15, 0.85, 3});
  EXPECT_FALSE(narrow.combined.ok);
  EXPECT_NE(narrow.combined.problem.find("contour columns"), std::string::npos)
      << narrow.combined.problem;
}

TEST(ConeMeasure, ScatteredSpheresThatMissASectionReadAFlatHeapThere) {
  // Frictionless spheres run out into a few lying along the x axis: the sections at 120 and 240
  // degrees hold none of them.
  std::vector<engine::Vec3> x;
  std::vector<double> r;
  for (int k = -30; k <= 30; k += 3) {
    x.emplace_back(k * 1e-4, 0, 45e-6);
    r.push_back(45e-6);
  }
  const study::ConeMeasurement m = study::measure_cone(x, r, {8e-3, 0, 0.15, 0.85, 3});
  ASSERT_TRUE(m.combined.ok) << m.combined.problem;
  EXPECT_EQ(m.combined.shape, study::HeapShape::flat);
  EXPECT_EQ(m.directions[1].heap.aor_mean_deg, 0.0);
  EXPECT_EQ(m.directions[2].heap.aor_mean_deg, 0.0);
  EXPECT_LT(m.directions[0].heap.aor_mean_deg, 1.0);
  EXPECT_LT(m.combined.aor_mean_deg, 1.0);
}

TEST(ConeMeasure, AnEmptyPlateIsNotMeasured) {
  const study::ConeMeasurement m = study::measure_cone({}, {}, {8e-3, 1e-4, 0.15, 0.85, 3});
  EXPECT_FALSE(m.combined.ok);
  EXPECT_FALSE(m.combined.problem.empty());
  EXPECT_FALSE(m.cone.ok);
}

}  // namespace
}  // namespace repose::test
