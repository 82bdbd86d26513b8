// The drop-and-roll fill: no overlaps, inside the walls, dense, and every disk supported.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "study/aor/packing.hpp"
#include "study/aor/psd.hpp"

namespace repose::test {
namespace {

TEST(Packing, DropAndRollGivesADenseDepositWithoutOverlaps) {
  study::PsdDef psd;  // 20-100 um: size ratio 5
  study::PsdSampler sampler(psd, 4);
  std::vector<double> radii(4000);
  for (double& r : radii) r = 0.5 * sampler.next_diameter_m();
  const double x_min = -1e-3, x_max = 1e-3, top = 3e-3;
  const std::vector<study::DepositedDisk> d = study::drop_and_roll_deposition(
      radii, x_min, x_max, 0.0, top, [&sampler] { return sampler.uniform01(); });
  ASSERT_GT(d.size(), 1000u);
  double area = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double r = d[i].radius_m;
    ASSERT_GE(d[i].position.x() - r, x_min - 1e-12);
    ASSERT_LE(d[i].position.x() + r, x_max + 1e-12);
    ASSERT_GE(d[i].position.y() - r, -1e-12);
    ASSERT_LE(d[i].position.y() + r, top);
    area += std::numbers::pi * r * r;
    for (std::size_t j = i + 1; j < d.size(); ++j) {
      const double gap = (d[j].position - d[i].position).norm() - r - d[j].radius_m;
      ASSERT_GT(gap, -1e-12) << "disks " << i << " and " << j << " overlap";
    }
  }
  // Dense: the lower 80 % of the column (clear of the uneven top) is more than 75 % full.
  double lower = 0;
  for (const auto& disk : d) {
    if (disk.position.y() < 0.8 * top) lower += std::numbers::pi * disk.radius_m * disk.radius_m;
  }
  EXPECT_GT(lower / ((x_max - x_min) * 0.8 * top), 0.75);
  // Every disk rests on the floor or touches at least one disk below its centre.
  for (std::size_t i = 0; i < d.size(); ++i) {
    bool supported = std::abs(d[i].position.y() - d[i].radius_m) < 1e-9;
    for (std::size_t j = 0; j < d.size() && !supported; ++j) {
      if (j == i || d[j].position.y() >= d[i].position.y()) continue;
      const double gap = (d[j].position - d[i].position).norm() - d[i].radius_m - d[j].radius_m;
      supported = gap < 1e-9;
    }
    EXPECT_TRUE(supported) << "disk " << i << " floats";
  }
}

TEST(Packing, FarFromTheOriginEveryDiskIsPlacedWithoutOverlap) {
  // The same sizes in a 20 mm box 10 m from the origin: the angles of the rolling geometry are
  // rounded ~1e4 times more coarsely there. With a fixed angular tolerance 13 % of 1e5 such disks
  // could not be placed without overlap (and before the overlap check they were placed anyway).
  study::PsdDef psd;
  study::PsdSampler sampler(psd, 5);
  std::vector<double> radii(20000);
  for (double& r : radii) r = 0.5 * sampler.next_diameter_m();
  const double x_min = 10.0, x_max = 10.02;
  const std::vector<study::DepositedDisk> d = study::drop_and_roll_deposition(
      radii, x_min, x_max, 0.0, 1.0, [&sampler] { return sampler.uniform01(); });
  EXPECT_GE(d.size(), radii.size() - 2);  // measured: all 20,000
  // No overlap: each disk against those within reach (sorted by x).
  std::vector<std::size_t> order(d.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(),
            [&d](std::size_t a, std::size_t b) { return d[a].position.x() < d[b].position.x(); });
  std::size_t overlaps = 0;
  for (std::size_t a = 0; a < order.size(); ++a) {
    const study::DepositedDisk& p = d[order[a]];
    for (std::size_t b = a + 1; b < order.size(); ++b) {
      const study::DepositedDisk& q = d[order[b]];
      if (q.position.x() - p.position.x() > 200e-6) break;  // beyond two largest radii
      const double reach = p.radius_m + q.radius_m;
      if ((q.position - p.position).norm() < reach * (1 - 1e-9)) ++overlaps;
    }
  }
  EXPECT_EQ(overlaps, 0u);
}

// The porosity fill: the count from (1 - n) D h / mean disk area, all of them placed without
// overlap in the region, at the target porosity.
TEST(Packing, LooseDepositionPlacesThePorositysCountAtThatPorosity) {
  study::PsdDef psd;  // 20-100 um
  study::PsdSampler sampler(psd, 7);
  const double x_min = -1e-3, x_max = 1e-3, top = 3e-3, n = 0.30;
  const double region = (x_max - x_min) * top;
  const std::vector<double> radii = study::radii_for_area(
      (1 - n) * region, [&sampler] { return 0.5 * sampler.next_diameter_m(); });
  double area = 0;
  for (double r : radii) area += std::numbers::pi * r * r;
  // The count is (1 - n) x region / mean disk area of the sample, to the last disk.
  const double mean_area = area / static_cast<double>(radii.size());
  EXPECT_NEAR(static_cast<double>(radii.size()), (1 - n) * region / mean_area, 1.0);
  const std::vector<study::DepositedDisk> d = study::loose_deposition(
      radii, x_min, x_max, 0.0, top, [&sampler] { return sampler.uniform01(); });
  ASSERT_EQ(d.size(), radii.size());
  std::vector<engine::Vec> position;
  std::vector<double> radius;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double r = d[i].radius_m;
    EXPECT_DOUBLE_EQ(r, radii[i]);  // their own sizes, in order
    ASSERT_GE(d[i].position.x() - r, x_min - 1e-12);
    ASSERT_LE(d[i].position.x() + r, x_max + 1e-12);
    ASSERT_GE(d[i].position.y() - r, -1e-12);
    ASSERT_LE(d[i].position.y() + r, top);
    for (std::size_t j = i + 1; j < d.size(); ++j) {
      const double gap = (d[j].position - d[i].position).norm() - r - d[j].radius_m;
      ASSERT_GT(gap, -1e-12) << "disks " << i << " and " << j << " overlap";
    }
    position.push_back(d[i].position);
    radius.push_back(r);
  }
  // As generated, to within the last disk's area (100 um of 6 mm^2: 1.3e-3).
  EXPECT_NEAR(study::porosity_below(position, radius, x_min, x_max, 0.0, top), n, 1.5e-3);
  // Spread over the region, not packed at the bottom: the lower half is near the target too (its
  // disks lie as densely as the whole, the top layer's roughness aside).
  EXPECT_NEAR(study::porosity_below(position, radius, x_min, x_max, 0.0, 0.5 * top), n, 0.04);
}

TEST(Packing, APorosityBelowWhatDropAndRollReachesIsRefused) {
  study::PsdDef psd;
  study::PsdSampler sampler(psd, 7);
  const double x_min = -1e-3, x_max = 1e-3, top = 3e-3;
  // Drop and roll packs these disks to a porosity of about 0.2: 0.1 cannot be placed.
  const std::vector<double> radii = study::radii_for_area(
      0.9 * (x_max - x_min) * top, [&sampler] { return 0.5 * sampler.next_diameter_m(); });
  EXPECT_THROW(study::loose_deposition(radii, x_min, x_max, 0.0, top,
                                       [&sampler] { return sampler.uniform01(); }),
               study::PorosityTooLow);
}

TEST(Packing, PorosityBelowCountsTheSegmentOfADiskCrossingTheTop) {
  const double r = 1e-4;
  // A disk centred on the top line: half its area is inside; one at r/2 below: the segment
  // r^2 (acos(-1/2) + (1/2) sqrt(3)/2) = r^2 (2 pi/3 + sqrt(3)/4).
  const double box = 1e-3 * 1e-3;
  EXPECT_NEAR(study::porosity_below({engine::Vec(0, 1e-3)}, {r}, -5e-4, 5e-4, 0.0, 1e-3),
              1 - 0.5 * std::numbers::pi * r * r / box, 1e-12);
  EXPECT_NEAR(study::porosity_below({engine::Vec(0, 1e-3 - 0.5 * r)}, {r}, -5e-4, 5e-4, 0.0, 1e-3),
              1 - r * r * (2 * std::numbers::pi / 3 + std::sqrt(3.0) / 4) / box, 1e-12);
}

}  // namespace
}  // namespace repose::test
