// The virtual direct shear test run end to end on a small box (about 150 disks of 0.3-0.6 mm in
// 8 x 4 mm, three normal stresses of 1-3 kPa on a 1e5 Pa modulus, a second or two a run): the
// servo holds the stress, the walls' forces balance, the internal friction responds to the
// contact friction and rolling resistance as it must, and threads change nothing.
#include <gtest/gtest.h>

#include <cmath>

#include "study/shear/shear_test.hpp"

namespace repose::test {
namespace {

study::TestConfig small_box(double mu, double mu_r, double wall_mu) {
  study::TestConfig c;
  const std::vector<std::pair<std::string, std::string>> keys = {
      {"material.effective_modulus", "1e5"},
      {"material.friction", std::to_string(mu)},
      {"material.rolling_resistance", std::to_string(mu_r)},
      {"material.wall_friction", std::to_string(wall_mu)},
      {"material.wall_rolling_resistance", std::to_string(mu_r)},
      {"psd.min", "0.3e-3"},
      {"psd.max", "0.6e-3"},
      {"solver.rest_speed", "2e-3"},
      {"solver.check_interval", "2e-3"},
      {"shear.box_width", "8e-3"},
      {"shear.box_height", "4e-3"},
      {"shear.shear_speed", "0.01"},
      {"shear.shear_displacement", "0.8e-3"},
      {"shear.normal_stresses", "[1e3, 2e3, 3e3]"},
      {"shear.sample_count", "50"}};
  for (const auto& [k, v] : keys) study::apply_key(c, k, v, "test");
  study::validate(c);
  return c;
}

// At the default shear speed (inertial number 5e-4 at the lowest stress: 5 mm/s here), the lid
// follows the dilating sample with a lag of u / G in stress (lid_servo.hpp), under 1 %.
TEST(ShearScenario, ServoHoldsTheStressWithinOnePercentOverTheShear) {
  study::TestConfig c = small_box(0.5, 0.5, 0.5);
  study::apply_key(c, "shear.shear_speed", "0", "test");
  const study::ShearResult r = study::run_shear_test(c);
  ASSERT_EQ(r.stresses.size(), 3u);
  for (const study::ShearStressResult& s : r.stresses) {
    EXPECT_TRUE(s.consolidated) << s.normal_stress_pa;
    EXPECT_NEAR(s.measured_normal_stress_pa / s.normal_stress_pa, 1.0, 0.01) << s.normal_stress_pa;
    // Every sample (a 50th of the shear, its start included) within 2 %.
    EXPECT_LT(s.normal_stress_max_deviation, 0.02) << s.normal_stress_pa;
    // The lid moved to hold it (the sample dilates or compacts as it is sheared).
    EXPECT_NE(s.lid_height_start_m, s.lid_height_end_m);
    EXPECT_EQ(s.particles_lost, 0u);
    std::printf("sigma %.0f Pa: mean %.2f Pa, largest sample deviation %.2f %%\n",
                s.normal_stress_pa, s.measured_normal_stress_pa,
                100 * s.normal_stress_max_deviation);
  }
}

// Over the shear, what the lower half pushes the upper half and the lid receive: the powder's net
// horizontal force is its mass times its mean acceleration, which averages out in a steady shear.
TEST(ShearScenario, HorizontalWallForcesBalanceWithinOnePercent) {
  const study::ShearResult r = study::run_shear_test(small_box(0.5, 0.5, 0.5));
  for (const study::ShearStressResult& s : r.stresses) {
    EXPECT_LT(s.force_imbalance, 0.01) << s.normal_stress_pa;
    double push = 0, receive = 0;
    for (const study::ShearCurveSample& c : s.curve) {
      push += c.lower_push_n;
      receive += c.upper_receive_n;
    }
    EXPECT_GT(push, 0);
    EXPECT_NEAR(receive / push, 1.0, 0.01) << s.normal_stress_pa;
  }
}

// The paper's material gives mu_i around 0.5 (Table 2); a frictionless, rolling-free assembly
// shears at a much lower stress ratio (2D frictionless disks: about 0.1-0.2 in the literature).
TEST(ShearScenario, FrictionlessAssemblyHasMuchLowerInternalFriction) {
  const study::ShearResult rough = study::run_shear_test(small_box(0.5, 0.5, 0.5));
  const study::ShearResult smooth = study::run_shear_test(small_box(0.0, 0.0, 0.0));
  std::printf("mu_i: rough %.3f, frictionless %.3f\n", rough.internal_friction,
              smooth.internal_friction);
  EXPECT_GT(rough.internal_friction, 0.4);
  EXPECT_LT(smooth.internal_friction, 0.5 * rough.internal_friction);
  EXPECT_GT(rough.fit_r2, 0.9);
}

// The same fill (same seed) sheared with less sliding friction, or less rolling resistance,
// gives a lower internal friction.
TEST(ShearScenario, InternalFrictionRisesWithSlidingFrictionAndRollingResistance) {
  const double base = study::run_shear_test(small_box(0.5, 0.5, 0.5)).internal_friction;
  const double low_mu = study::run_shear_test(small_box(0.1, 0.5, 0.5)).internal_friction;
  const double low_mu_r = study::run_shear_test(small_box(0.5, 0.05, 0.5)).internal_friction;
  std::printf("mu_i: (0.5, 0.5) %.3f, mu 0.1: %.3f, mu_r 0.05: %.3f\n", base, low_mu, low_mu_r);
  EXPECT_LT(low_mu, base - 0.1);
  EXPECT_LT(low_mu_r, base - 0.1);
}

bool same_result(const study::ShearResult& a, const study::ShearResult& b) {
  if (a.stresses.size() != b.stresses.size() || a.internal_friction != b.internal_friction ||
      a.cohesion_pa != b.cohesion_pa || a.residual_friction != b.residual_friction) {
    return false;
  }
  for (std::size_t k = 0; k < a.stresses.size(); ++k) {
    const auto &x = a.stresses[k], &y = b.stresses[k];
    if (x.steps != y.steps || x.curve.size() != y.curve.size() ||
        x.lid_height_end_m != y.lid_height_end_m || x.max_overlap_over_d != y.max_overlap_over_d) {
      return false;
    }
    for (std::size_t i = 0; i < x.curve.size(); ++i) {
      if (x.curve[i].shear_stress_pa != y.curve[i].shear_stress_pa ||
          x.curve[i].normal_stress_pa != y.curve[i].normal_stress_pa) {
        return false;
      }
    }
  }
  return true;
}

TEST(ShearScenario, ResultIsBitIdenticalForAnyThreadCount) {
  study::TestConfig c = small_box(0.5, 0.5, 0.5);
  study::apply_key(c, "shear.normal_stresses", "[1e3, 3e3]", "test");
  const study::ShearResult one = study::run_shear_test(c);
  study::ShearOptions options;
  options.threads = [] { return 3; };
  options.particles_per_thread = 40;  // about 150 disks: three threads really step it
  int used = 0;
  options.progress = [&used](const std::string&) { ++used; };
  const study::ShearResult three = study::run_shear_test(c, options);
  EXPECT_GT(used, 0);
  EXPECT_TRUE(same_result(one, three));
  EXPECT_EQ(one.internal_friction, three.internal_friction);
}

TEST(ShearScenario, CancelledRunThrows) {
  study::ShearOptions options;
  options.cancelled = [] { return true; };
  EXPECT_THROW(study::run_shear_test(small_box(0.5, 0.5, 0.5), options), study::RunCancelled);
}

}  // namespace
}  // namespace repose::test
