// Calibration end to end on a fast scaled DEM scenario (tests/data/calibration_auto.toml, about
// 390 disks): the automatic calibration of the rolling resistance over 0.05 .. 0.5 reports what
// its evaluations support (a point, or the set of consistent values), resumes, and agrees with a
// sweep of the same file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "calibration_test_support.hpp"
#include "scratch_directory.hpp"
#include "study/calibration/calibration.hpp"

namespace repose::study {
namespace {

const std::string kData = std::string(REPOSE_SOURCE_DIR) + "/tests/data/";

TEST(Calibration, AutomaticRollingResistanceReachesTheTargetAndAgreesWithASweep) {
  const CalibrationDef c = load_calibration(kData + "calibration_auto.toml");
  const std::string dir = (test::scratch_directory() / "calibration_scenario").string();
  std::filesystem::remove_all(dir);
  CalibrationRunOptions o = quiet_run(dir + "/auto");
  const AutoOutcome a = run_automatic_calibration(c, o);
  const NoisyRootResult& r = a.root;
  ASSERT_NE(r.status, NoisyRootStatus::out_of_range) << r.message;
  // A point has a finite uncertainty and writes calibrated.toml, which loads and holds it; a set
  // (measured here: [0.294, 0.5 or above], the AOR at 0.5 still within the noise of 27) writes
  // none and says so.
  const double top = c.parameters.at(0).max;
  EXPECT_EQ(a.calibrated_written, r.set.is_point());
  if (r.set.is_point()) {
    EXPECT_GT(r.x, 0.05);
    EXPECT_LT(r.x, top);
    EXPECT_GT(r.x_se, 0.0);
    EXPECT_TRUE(std::isfinite(r.x_se));
    const TestConfig calibrated = load_test_config(o.out_dir + "/calibrated.toml");
    EXPECT_DOUBLE_EQ(calibrated.material.contact.rolling_resistance, r.x);
  } else {
    EXPECT_TRUE(std::isinf(r.x_se));
    EXPECT_FALSE(std::filesystem::exists(o.out_dir + "/calibrated.toml"));
    EXPECT_NE(slurp(o.out_dir + "/calibration.md").find("No single value"), std::string::npos);
    // Open at the top: the evaluation at the top is consistent with the target.
    for (const NoisyEvaluation& e : r.evaluations) {
      if (e.x == top && r.set.shape == TargetSetShape::open) {
        EXPECT_LE(std::abs(e.response.mean - c.target.mean),
                  e.response.half_width / e.response.se * std::hypot(e.response.se, c.target.se));
      }
    }
  }
  EXPECT_NE(
      slurp(o.out_dir + "/calibration.md").find("Simulations: " + std::to_string(r.simulations)),
      std::string::npos);

  // Running it again resumes: nothing is simulated, the same answer comes back.
  const AutoOutcome again = run_automatic_calibration(c, o);
  EXPECT_EQ(again.root.x, r.x);
  EXPECT_EQ(again.root.evaluations.size(), r.evaluations.size());

  // The sweep of the same file, with the same common seeds: at the range's ends it runs the very
  // simulations the automatic mode started with, so their first replicates agree exactly.
  CalibrationRunOptions so = o;
  so.out_dir = dir + "/sweep";
  const SweepOutcome s = run_calibration_sweep(c, so);
  ASSERT_EQ(s.points.size(), 3u);
  ASSERT_EQ(r.evaluations[0].x, 0.05);
  ASSERT_EQ(r.evaluations[1].x, top);
  for (std::size_t q = 0; q < c.replicates; ++q) {
    EXPECT_EQ(s.points[0].replicates[q], r.evaluations[0].values[q]);
    EXPECT_EQ(s.points[2].replicates[q], r.evaluations[1].values[q]);
  }
  // The sweep's answer and the automatic one agree within their uncertainties (two points
  // within 2 combined standard uncertainties, or the sweep's set holds the automatic interval).
  ASSERT_EQ(s.sets.size(), 1u);
  EXPECT_TRUE(answers_agree(s.sets[0], r.set))
      << "sweep " << to_string(s.sets[0].shape) << " " << s.sets[0].description << "; automatic "
      << r.x << " +- " << r.x_se;
  EXPECT_TRUE(std::filesystem::exists(so.out_dir + "/sweep.svg"));
  EXPECT_EQ(std::filesystem::exists(so.out_dir + "/calibrated.toml"), s.sets[0].is_point());
}

TEST(Calibration, UnreachableTargetIsRefusedAfterTheEnds) {
  CalibrationDef c = load_calibration(kData + "calibration_auto.toml");
  c.target.mean = 60.0;  // no rolling resistance piles this scaled powder at 60 degrees
  c.replicates = 2;
  const CalibrationRunOptions o =
      quiet_run((test::scratch_directory() / "calibration_unreachable").string());
  std::filesystem::remove_all(o.out_dir);
  const AutoOutcome a = run_automatic_calibration(c, o);
  EXPECT_EQ(a.root.status, NoisyRootStatus::out_of_range);
  EXPECT_EQ(a.root.evaluations.size(), 2u);
  EXPECT_FALSE(a.calibrated_written);
  EXPECT_FALSE(std::filesystem::exists(o.out_dir + "/calibrated.toml"));
  EXPECT_NE(slurp(o.out_dir + "/calibration.md").find("Refused"), std::string::npos);
}

}  // namespace
}  // namespace repose::study
