// The fill of the test in space: random sequential addition into a tube (no overlaps, inside the
// tube, every sphere placed, the same for a seed), and the volume of a sphere below a plane.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "study/aor/psd.hpp"
#include "study/aor/sphere_packing.hpp"

namespace repose::test {
namespace {

TEST(SpherePacking, RadiiForVolumeStopAtTheFirstThatReachesIt) {
  // Radii of 1 mm and 0.5 mm in turn (4.19e-9 and 5.2e-10 m^3): four spheres hold 9.4e-9 m^3,
  // short of 1e-8, and the fifth takes it over.
  int k = 0;
  const std::vector<double> radii =
      study::radii_for_volume(1e-8, [&k] { return k++ % 2 == 0 ? 1e-3 : 0.5e-3; });
  ASSERT_EQ(radii.size(), 5u);
  double volume = 0;
  for (double r : radii) volume += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double last = 4.0 / 3.0 * std::numbers::pi * std::pow(radii.back(), 3);
  EXPECT_GE(volume, 1e-8);
  EXPECT_LT(volume - last, 1e-8);
}

TEST(SpherePacking, RandomSequentialAdditionPlacesEverySphereInsideWithoutOverlaps) {
  study::PsdDef psd;
  psd.min_m = 60e-6;
  psd.max_m = 100e-6;
  study::PsdSampler sampler(psd, 3);
  const double tube = 0.6e-3, top = 2e-3;
  // A packing fraction of 0.25 of the region.
  const std::vector<double> radii = study::radii_for_volume(
      0.25 * std::numbers::pi * tube * tube * top, [&] { return 0.5 * sampler.next_diameter_m(); });
  const auto placed =
      study::random_sequential_fill(radii, tube, top, [&sampler] { return sampler.uniform01(); });
  ASSERT_EQ(placed.size(), radii.size());
  for (std::size_t i = 0; i < placed.size(); ++i) {
    const auto& s = placed[i];
    ASSERT_LE(std::hypot(s.position.x(), s.position.y()) + s.radius_m, tube * (1 + 1e-12));
    ASSERT_GE(s.position.z() - s.radius_m, 0.0);
    ASSERT_LE(s.position.z() + s.radius_m, top);
    if (i > 0) {
      ASSERT_LE(s.radius_m, placed[i - 1].radius_m) << "largest first";
    }
    for (std::size_t j = 0; j < i; ++j) {
      const double gap = (placed[j].position - s.position).norm() - s.radius_m - placed[j].radius_m;
      ASSERT_GE(gap, 0.0) << "spheres " << i << " and " << j << " overlap";
    }
  }
  // Spread over the whole height: each half holds between 40 and 60 % of the spheres.
  std::size_t lower = 0;
  for (const auto& s : placed) lower += s.position.z() < 0.5 * top;
  EXPECT_GT(lower, placed.size() * 4 / 10);
  EXPECT_LT(lower, placed.size() * 6 / 10);
}

TEST(SpherePacking, TheSameSeedGivesTheSameFillAndAnImpossibleOneGivesNone) {
  const std::vector<double> radii(200, 50e-6);
  auto fill = [&radii](unsigned seed, double top) {
    study::PsdSampler sampler(study::PsdDef{}, seed);
    return study::random_sequential_fill(radii, 0.5e-3, top,
                                         [&sampler] { return sampler.uniform01(); });
  };
  const auto a = fill(5, 2e-3), b = fill(5, 2e-3), c = fill(6, 2e-3);
  ASSERT_EQ(a.size(), 200u);
  ASSERT_EQ(b.size(), 200u);
  ASSERT_EQ(c.size(), 200u);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].position, b[i].position);
  EXPECT_NE(a[0].position, c[0].position);
  // 200 spheres of 100 um in a tube of 1 mm, 0.2 mm high: they hold a single layer of ~20.
  EXPECT_TRUE(fill(5, 0.2e-3).empty());
}

TEST(SpherePacking, VolumeBelowAPlaneIsTheCap) {
  const double r = 2e-3, full = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  EXPECT_EQ(study::sphere_volume_below(1.0, r, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(study::sphere_volume_below(1.0, r, 1.5), full);
  EXPECT_NEAR(study::sphere_volume_below(1.0, r, 1.0), 0.5 * full, 1e-15 * full);
  // Against the integral of the cross-sections, pi (r^2 - u^2) du from -r to top - z (midpoint
  // rule, 1e5 slices).
  for (double below : {0.3e-3, 1.1e-3, 3.7e-3}) {
    const double top = 1.0 - r + below;
    double integral = 0;
    const int n = 100000;
    for (int k = 0; k < n; ++k) {
      const double u = -r + (k + 0.5) * below / n;
      integral += std::numbers::pi * (r * r - u * u) * below / n;
    }
    EXPECT_NEAR(study::sphere_volume_below(1.0, r, top), integral, 1e-8 * full) << below;
  }
}

TEST(SpherePacking, PorosityInATubeOfTwoStackedSpheres) {
  // Two spheres of radius R stacked on the axis of a tube of radius R: up to 4 R they fill
  // 2 (4/3 pi R^3) of pi R^2 4 R, a porosity of 1/3; up to R, half a sphere of pi R^3: also 1/3.
  const double R = 1e-3;
  const std::vector<engine::Vec3> x = {{0, 0, R}, {0, 0, 3 * R}};
  const std::vector<double> r = {R, R};
  EXPECT_NEAR(study::porosity_in_tube(x, r, R, 4 * R), 1.0 / 3.0, 1e-14);
  EXPECT_NEAR(study::porosity_in_tube(x, r, R, R), 1.0 / 3.0, 1e-14);
}

}  // namespace
}  // namespace repose::test
