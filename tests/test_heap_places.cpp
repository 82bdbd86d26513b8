// The heap apart from what the walls carry (place_particles), profiles with wall columns, a
// disturbed plate-edge column, the flank residual scatter and flat heaps (aor_measure.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "study/aor/aor_measure.hpp"

namespace repose::test {
namespace {

using engine::ContactRecord;
using engine::Vec;
using study::ParticlePlace;

constexpr double kPlate = 4e-3;  // m

// Disks of diameter 20-40 um on a hexagonal lattice filling a symmetric triangle of base `base_m`
// and base angle `angle_deg` centred on x = 0, on the plate (as in test_aor_measure.cpp; a base
// wider than the plate makes a heap cut off by the plate's edges, a fixed-base heap).
void synthetic_heap(double angle_deg, std::vector<Vec>& x, std::vector<double>& r,
                    double base_m = kPlate) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> radius(10e-6, 20e-6);
  const double slope = std::tan(angle_deg * std::numbers::pi / 180);
  const double pitch = 40e-6, half = 0.5 * kPlate, half_base = 0.5 * base_m;
  for (int row = 0;; ++row) {
    const double y = 20e-6 + row * pitch * std::sqrt(3.0) / 2;
    if (y > slope * half_base) break;
    for (double xc = -half + (row % 2 ? pitch / 2 : 0); xc < half; xc += pitch) {
      const double rad = radius(rng);
      if ((slope * (half_base - std::abs(xc)) - y) * std::cos(std::atan(slope)) < rad) continue;
      x.emplace_back(xc, y);
      r.push_back(rad);
    }
  }
}

TEST(ParticlePlaces, ClustersOnThePlateAreTheHeapsThoseOnlyOnAWallAreCarried) {
  // Wall 0 is the plate, walls 1 and 2 the cylinder's. Particles:
  //   0-1-2: a chain from the plate (0 on the plate) up to 2, which also touches wall 1;
  //   3-4:   a cluster on wall 2 only (clinging);  5: touches wall 1 alone;
  //   6:     touches nothing (in flight);  7-8: two in contact, touching no wall (in flight).
  const std::vector<ContactRecord> contacts = {{0, -1, 1e-6}, {1, 0, 1e-6}, {2, 1, 1e-6},
                                               {2, -2, 1e-6}, {4, 3, 1e-6}, {3, -3, 1e-6},
                                               {5, -2, 1e-6}, {8, 7, 1e-6}};
  const std::vector<ParticlePlace> place = study::place_particles(9, contacts, 0);
  const std::vector<ParticlePlace> expected = {
      ParticlePlace::heap,      ParticlePlace::heap,      ParticlePlace::heap,
      ParticlePlace::on_wall,   ParticlePlace::on_wall,   ParticlePlace::on_wall,
      ParticlePlace::in_flight, ParticlePlace::in_flight, ParticlePlace::in_flight};
  EXPECT_EQ(place, expected);
  // The order of the contacts does not matter.
  std::vector<ContactRecord> reversed(contacts.rbegin(), contacts.rend());
  EXPECT_EQ(study::place_particles(9, reversed, 0), expected);
}

TEST(ParticlePlaces, ALongChainHangingFromAWallIsCarriedWhole) {
  // 200 disks in a chain from wall 1 downwards, none on the plate; then the last one lands on it.
  std::vector<ContactRecord> contacts = {{0, -2, 1e-6}};
  for (std::uint32_t i = 1; i < 200; ++i) contacts.push_back({i, i - 1, 1e-6});
  for (ParticlePlace p : study::place_particles(200, contacts, 0)) {
    EXPECT_EQ(p, ParticlePlace::on_wall);
  }
  contacts.push_back({199, -1, 1e-6});
  for (ParticlePlace p : study::place_particles(200, contacts, 0)) {
    EXPECT_EQ(p, ParticlePlace::heap);
  }
}

TEST(HeapContour, AProfileWithWallColumnsIsMeasuredOnTheHeap) {
  // A 35 degree heap, and disks carried by the walls at x = +-1 mm, up to 3 times the heap's
  // height: measured with them, the heap height is the walls' and the band holds no flank; the
  // heap's particles alone give the heap.
  std::vector<Vec> x;
  std::vector<double> r;
  synthetic_heap(35, x, r);
  const std::size_t heap = x.size();
  const double height = std::tan(35 * std::numbers::pi / 180) * 0.5 * kPlate;
  for (double y = height; y < 3 * height; y += 40e-6) {
    for (double side : {-1.0, 1.0}) {
      x.emplace_back(side * 1e-3, y);
      r.push_back(20e-6);
    }
  }
  const study::HeapMeasurement all = study::measure_heap(x, r, {kPlate, 0, 0.15, 0.85});
  EXPECT_GT(all.heap_height_m, 2.5 * height);
  EXPECT_TRUE(!all.ok || all.shape == study::HeapShape::flat || all.aor_mean_deg > 45)
      << "the wall columns spoil a measurement of every particle";
  const std::vector<Vec> heap_x(x.begin(), x.begin() + static_cast<long>(heap));
  const std::vector<double> heap_r(r.begin(), r.begin() + static_cast<long>(heap));
  const study::HeapMeasurement m = study::measure_heap(heap_x, heap_r, {kPlate, 0, 0.15, 0.85});
  ASSERT_TRUE(m.ok) << m.problem;
  EXPECT_EQ(m.shape, study::HeapShape::normal);
  EXPECT_NEAR(m.aor_mean_deg, 35, 0.5);
  EXPECT_LT(m.heap_height_m, 1.05 * height);
}

TEST(HeapContour, AnEdgeColumnLoweredOrRaisedDoesNotMoveTheFlanks) {
  // A 30 degree heap cut off by the plate's edges (base 1.6 L: the flank meets the edge at 3/8 of
  // the heap's height, inside the fit band). In the outermost contour column at each edge (2 d_max
  // = 80 um wide) the disks above half the flank's height there roll off (lowered), or a stack
  // reaches 80 % of the heap's height (raised): the flanks read as the undisturbed heap's, to
  // 0.5 deg, and the residual scatter stays that of the lattice.
  const double base = 1.6 * kPlate, slope = std::tan(30 * std::numbers::pi / 180);
  std::vector<Vec> x0;
  std::vector<double> r0;
  synthetic_heap(30, x0, r0, base);
  const study::HeapMeasurement reference = study::measure_heap(x0, r0, {kPlate, 0, 0.15, 0.85});
  ASSERT_TRUE(reference.ok) << reference.problem;
  ASSERT_NEAR(reference.aor_mean_deg, 30, 0.5);
  const double edge = 0.5 * kPlate - 80e-6;
  const double at_edge = slope * 0.5 * (base - kPlate);  // the flank's height at the edge, m
  for (bool raise : {false, true}) {
    std::vector<Vec> x;
    std::vector<double> r;
    for (std::size_t i = 0; i < x0.size(); ++i) {
      if (!raise && std::abs(x0[i].x()) > edge && x0[i].y() + r0[i] > 0.5 * at_edge) continue;
      x.push_back(x0[i]);
      r.push_back(r0[i]);
    }
    if (raise) {
      for (double side : {-1.0, 1.0}) {
        for (double y = at_edge; y < 0.8 * reference.heap_height_m; y += 40e-6) {
          x.emplace_back(side * (edge + 40e-6), y);
          r.push_back(20e-6);
        }
      }
    }
    const char* what = raise ? "raised" : "lowered";
    const study::HeapMeasurement m = study::measure_heap(x, r, {kPlate, 0, 0.15, 0.85});
    ASSERT_TRUE(m.ok) << m.problem;
    EXPECT_NEAR(m.left.angle_deg, reference.left.angle_deg, 0.5) << what;
    EXPECT_NEAR(m.right.angle_deg, reference.right.angle_deg, 0.5) << what;
    EXPECT_NEAR(m.aor_mean_deg, 30, 0.5) << what;
    EXPECT_LT(m.left.residual_m, 20e-6) << what;
    EXPECT_LT(m.right.residual_m, 20e-6) << what;
  }
}

TEST(HeapContour, ResidualScatterIsTheStandardErrorOfTheFit) {
  // Columns of a straight 30 degree flank with alternating +-e bumps: the residuals about the
  // fitted line are close to +-e, so sqrt(SS / (n - 2)) is e sqrt(n / (n - 2)) within the
  // slope's small share of the bumps.
  std::vector<Vec> x;
  std::vector<double> r;
  synthetic_heap(30, x, r);
  const study::HeapMeasurement smooth = study::measure_heap(x, r, {kPlate, 0, 0.15, 0.85});
  ASSERT_TRUE(smooth.ok);
  const double e = 40e-6, width = 80e-6;
  int k = 0;
  for (double xc = -0.5 * kPlate + 0.5 * width; xc < 0; xc += width, ++k) {
    // A disk on top of the left flank's column at that x, raised by e in every other column.
    const double top = smooth.left.intercept_m + smooth.left.slope * xc;
    if (k % 2 == 0) {
      x.emplace_back(xc, top + e - 20e-6);
      r.push_back(20e-6);
    }
  }
  const study::HeapMeasurement bumpy = study::measure_heap(x, r, {kPlate, 0, 0.15, 0.85});
  ASSERT_TRUE(bumpy.ok);
  EXPECT_GT(bumpy.left.residual_m, 0.7 * 0.5 * e) << "half the columns raised by e: +-e/2";
  EXPECT_LT(bumpy.left.residual_m, 1.5 * 0.5 * e);
  EXPECT_LT(smooth.left.residual_m, 0.5 * bumpy.left.residual_m);
}

TEST(HeapContour, AFlatLayerIsAFlatHeapOfNoAngleAndAnEmptyPlateFails) {
  const study::HeapMeasurement empty = study::measure_heap({}, {}, {kPlate, 0, 0.15, 0.85});
  EXPECT_FALSE(empty.ok);
  EXPECT_NE(empty.problem.find("no particles"), std::string::npos);
  // One layer of equal disks: every column has the same height, no flank points in 15-85 %.
  std::vector<Vec> x;
  std::vector<double> r;
  for (double xc = -1.99e-3; xc < 2e-3; xc += 40e-6) {
    x.emplace_back(xc, 20e-6);
    r.push_back(20e-6);
  }
  const study::HeapMeasurement layer = study::measure_heap(x, r, {kPlate, 0, 0.15, 0.85});
  ASSERT_TRUE(layer.ok) << layer.problem;
  EXPECT_EQ(layer.shape, study::HeapShape::flat);
  EXPECT_LT(layer.aor_mean_deg, 0.01);
  EXPECT_EQ(std::string(study::to_string(layer.shape)), "flat");
  // Two layers, the second over the middle half: a low mound of one disk's height over 1 mm,
  // atan(40 um / 1 mm) = 2.3 deg at most (the outer layer lies in the band: a normal fit).
  for (double xc = -1e-3; xc < 1e-3; xc += 40e-6) {
    x.emplace_back(xc, 60e-6);
    r.push_back(20e-6);
  }
  const study::HeapMeasurement mound = study::measure_heap(x, r, {kPlate, 0, 0.15, 0.85});
  ASSERT_TRUE(mound.ok) << mound.problem;
  EXPECT_LT(mound.aor_mean_deg, 2.3);
}

}  // namespace
}  // namespace repose::test
