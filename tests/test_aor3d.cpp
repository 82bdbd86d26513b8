// The angle-of-repose test in space (test.dimensions = 3) end to end on a tiny tube (a few hundred
// spheres, seconds a run): a cone measured in three directions and fitted to the surface, the same
// result from a checkpoint. (The same result from any thread count is the engine's, tested on
// World3 in test_world3.cpp.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "study/aor/aor_checkpoint.hpp"
#include "study/aor/aor_output.hpp"
#include "study/aor/aor_test.hpp"
#include "tiny3d_config.hpp"

namespace repose::test {
namespace {

void expect_same_run(const study::AorResult& a, const study::AorResult& b,
                     const std::string& what) {
  ASSERT_EQ(a.position3.size(), b.position3.size()) << what;
  for (std::size_t i = 0; i < a.position3.size(); ++i) {
    ASSERT_EQ(a.position3[i], b.position3[i]) << what << ", sphere " << i;
  }
  EXPECT_EQ(a.heap.aor_mean_deg, b.heap.aor_mean_deg) << what;
  EXPECT_EQ(a.cone.angle_deg, b.cone.angle_deg) << what;
  EXPECT_EQ(a.steps, b.steps) << what;
  EXPECT_EQ(a.lift_time_s, b.lift_time_s) << what;
  EXPECT_EQ(a.rest_time_s, b.rest_time_s) << what;
  EXPECT_EQ(a.particles_retained, b.particles_retained) << what;
  EXPECT_EQ(a.porosity_settled, b.porosity_settled) << what;
  ASSERT_EQ(a.directions.size(), b.directions.size()) << what;
  for (std::size_t k = 0; k < a.directions.size(); ++k) {
    EXPECT_EQ(a.directions[k].heap.left.angle_deg, b.directions[k].heap.left.angle_deg) << what;
    EXPECT_EQ(a.directions[k].heap.right.angle_deg, b.directions[k].heap.right.angle_deg) << what;
  }
}

TEST(AorInSpace, ATinyConeIsMeasuredInThreeDirectionsAndFittedToItsSurface) {
  const study::TestConfig c = tiny3d();
  const study::AorResult r = study::run_aor_test(c);
  ASSERT_TRUE(r.heap.ok) << r.heap.problem;
  EXPECT_TRUE(r.lifted);
  ASSERT_EQ(r.directions.size(), 3u);
  EXPECT_EQ(r.position3.size(), r.radius.size());
  EXPECT_GT(r.particles_generated, 400u);
  EXPECT_LT(r.particles_generated, 600u);
  EXPECT_TRUE(r.settled);
  EXPECT_TRUE(r.at_rest);
  // The porosity's count: (1 - 0.4) of the tube up to the fill height is spheres, the last one
  // taking it over; porosity_generated is that count's porosity.
  const study::AorFill fill = study::generate_fill(c, c.solver.seed);
  ASSERT_EQ(fill.spheres.size(), r.particles_generated);
  double volume = 0, largest = 0;
  for (const study::DepositedSphere& s : fill.spheres) {
    const double v = 4.0 / 3.0 * M_PI * s.radius_m * s.radius_m * s.radius_m;
    volume += v;
    largest = std::max(largest, v);
  }
  const double target = 0.6 * M_PI * 3.5e-3 * 3.5e-3 * 8e-3;
  EXPECT_GE(volume, target);
  EXPECT_LT(volume, target + largest);
  EXPECT_NEAR(r.porosity_generated, 1 - volume / (M_PI * 3.5e-3 * 3.5e-3 * 8e-3), 1e-12);
  // Inserted over (1 - n) / 0.3 = twice the fill height, 15 % taller for each retry (a tube 7
  // diameters wide needs one).
  const double retries = std::log(fill.insertion_top_m / 16e-3) / std::log(1.15);
  EXPECT_NEAR(retries, std::round(retries), 1e-9);
  EXPECT_GE(std::round(retries), 0.0);
  EXPECT_LE(std::round(retries), 2.0);
  // Settled spheres are denser than the insertion (0.7) and not denser than a random close
  // packing (0.36).
  EXPECT_LT(r.porosity_settled, 0.6);
  EXPECT_GT(r.porosity_settled, 0.3);
  double mean = 0;
  for (const study::DirectionProfile& d : r.directions) {
    EXPECT_GT(d.heap.aor_mean_deg, 10) << d.azimuth_deg;
    EXPECT_LT(d.heap.aor_mean_deg, 60) << d.azimuth_deg;
    mean += d.heap.aor_mean_deg / 3;
  }
  EXPECT_NEAR(r.heap.aor_mean_deg, mean, 1e-12);
  ASSERT_TRUE(r.cone.ok);
  EXPECT_NEAR(r.cone.angle_deg, r.heap.aor_mean_deg, 10);
  // result.csv: the columns every run has, then those of the directions and the cone, with
  // their values.
  const std::string csv = study::result_csv(r, c);
  const std::size_t eol = csv.find('\n');
  std::map<std::string, std::string> row;
  std::stringstream names(csv.substr(0, eol)), values(csv.substr(eol + 1));
  for (std::string name, value;
       std::getline(names, name, ',') && std::getline(values, value, ',');) {
    row[name] = value;
  }
  auto value = [&row](const std::string& column) {
    EXPECT_EQ(row.count(column), 1u) << column;
    return std::stod(row[column]);
  };
  EXPECT_NEAR(value("aor_mean_deg"), r.heap.aor_mean_deg, 1e-8);
  EXPECT_NEAR(value("aor_az000_deg"), r.directions[0].heap.aor_mean_deg, 1e-8);
  EXPECT_NEAR(value("aor_az120_left_deg"), r.directions[1].heap.left.angle_deg, 1e-8);
  EXPECT_NEAR(value("aor_az240_right_deg"), r.directions[2].heap.right.angle_deg, 1e-8);
  EXPECT_NEAR(value("cone_aor_deg"), r.cone.angle_deg, 1e-8);
  EXPECT_EQ(value("cone_points"), static_cast<double>(r.cone.points));
  EXPECT_EQ(study::result_columns().size() + 13, row.size()) << "3 x 3 directions, 4 of the cone";
  const std::string profile = study::profile_csv(r);
  EXPECT_EQ(profile.rfind("direction_deg,x_m,height_m,occupied\n0,", 0), 0u);
  EXPECT_NE(profile.find("\n120,"), std::string::npos);
  EXPECT_NE(profile.find("\n240,"), std::string::npos);
}

TEST(AorInSpace, ARunResumedFromACheckpointInTheLiftEndsBitForBitAsTheUninterruptedRun) {
  const study::TestConfig c = tiny3d();
  const study::AorResult reference = study::run_aor_test(c);
  study::AorOptions o;
  o.checkpoint_every_s = 1e-9;
  std::vector<std::string> lift;
  o.checkpoint = [&](const study::AorCheckpoint& k) {
    if (k.phase == study::AorPhase::lift) lift.push_back(study::checkpoint_bytes(k));
  };
  expect_same_run(reference, study::run_aor_test(c, o), "taking checkpoints");
  ASSERT_GT(lift.size(), 4u);
  const study::AorCheckpoint k = study::parse_checkpoint(lift[3]);
  study::AorOptions resumed;
  resumed.resume = &k;
  expect_same_run(reference, study::run_aor_test(c, resumed), "resumed in the lift");
  // Another seed's run refuses it.
  EXPECT_THROW(study::run_aor_test(tiny3d({{"solver.seed", "4"}}), resumed),
               study::CheckpointMismatch);
}

}  // namespace
}  // namespace repose::test

namespace repose::test {
namespace {

// The must-show on the tiny tube, one seed: rolling resistance 0.6 raises the cone well
// above 0.1, and frictionless spheres run out into a flat layer (designs/quick3d.toml over three
// seeds: 27.2, 11.0 and 0.05 degrees, docs/space3d.md).
TEST(AorInSpace, RollingResistanceRaisesTheConeAndFrictionlessSpheresLieFlat) {
  auto angle = [](const std::vector<std::pair<std::string, std::string>>& keys) {
    const study::AorResult r = study::run_aor_test(tiny3d(keys));
    EXPECT_TRUE(r.heap.ok) << r.heap.problem;
    return r.heap.aor_mean_deg;
  };
  const double high =
      angle({{"material.rolling_resistance", "0.6"}, {"material.wall_rolling_resistance", "0.6"}});
  const double low =
      angle({{"material.rolling_resistance", "0.1"}, {"material.wall_rolling_resistance", "0.1"}});
  const double none = angle({{"material.friction", "0"},
                             {"material.wall_friction", "0"},
                             {"material.rolling_resistance", "0"},
                             {"material.wall_rolling_resistance", "0"}});
  EXPECT_GT(high, low + 8) << high << " against " << low;
  EXPECT_LT(none, 5);
  EXPECT_GT(low, none);
}

}  // namespace
}  // namespace repose::test
