// Calibration end to end on a fast scaled DEM scenario (tests/data/calibration_auto.toml, about
// 390 disks): the automatic calibration of the rolling resistance reaches the target, and what it
// simulated agrees with a sweep of the same file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "study/calibration/calibration.hpp"

namespace repose::study {
namespace {

const std::string kData = std::string(REPOSE_SOURCE_DIR) + "/tests/data/";

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Calibration, AutomaticRollingResistanceReachesTheTargetAndAgreesWithASweep) {
  const CalibrationDef c = load_calibration(kData + "calibration_auto.toml");
  const std::string dir = testing::TempDir() + "/calibration_scenario";
  std::filesystem::remove_all(dir);
  CalibrationRunOptions o;
  o.out_dir = dir + "/auto";
  o.jobs = 2;
  o.quiet = true;
  const AutoOutcome a = run_automatic_calibration(c, o);
  const NoisyRootResult& r = a.root;
  ASSERT_NE(r.status, NoisyRootStatus::out_of_range) << r.message;
  ASSERT_TRUE(r.at_answer.has_value());
  // Ends within 1 degree of the target.
  EXPECT_LE(std::abs(r.at_answer->response.mean - c.target.mean), 1.0) << r.message;
  EXPECT_GT(r.x, 0.05);
  EXPECT_LT(r.x, 0.8);
  EXPECT_GT(r.x_se, 0.0);
  EXPECT_TRUE(a.calibrated_written);
  // calibrated.toml loads and holds the answer.
  const TestConfig calibrated = load_test_config(o.out_dir + "/calibrated.toml");
  EXPECT_DOUBLE_EQ(calibrated.material.contact.rolling_resistance, r.x);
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
  ASSERT_EQ(r.evaluations[1].x, 0.8);
  for (std::size_t q = 0; q < c.replicates; ++q) {
    EXPECT_EQ(s.points[0].replicates[q], r.evaluations[0].values[q]);
    EXPECT_EQ(s.points[2].replicates[q], r.evaluations[1].values[q]);
  }
  // The sweep's interpolated crossing and the automatic answer agree within their combined
  // uncertainty (2 standard uncertainties).
  ASSERT_EQ(s.crossings.size(), 1u) << s.conclusion;
  const double combined = std::hypot(s.crossings[0].x_se, r.x_se);
  EXPECT_LE(std::abs(s.crossings[0].x - r.x), 2 * combined)
      << "sweep " << s.crossings[0].x << " +- " << s.crossings[0].x_se << ", automatic " << r.x
      << " +- " << r.x_se;
  EXPECT_TRUE(std::filesystem::exists(so.out_dir + "/sweep.svg"));
  EXPECT_TRUE(std::filesystem::exists(so.out_dir + "/calibrated.toml"));
}

// The shipped quick calibration (designs/quick_calibration.toml, rolling resistance 0.05 .. 0.8
// against 27 degrees): above about 0.3 the scaled test's AOR is flat within its noise, so the
// automatic method and the sweep must each report what their evaluations support, and the two
// answers must agree within their uncertainties (two points within 2 combined u, or the sets
// overlap). A point answer writes calibrated.toml; a set writes none and says why.
TEST(Calibration, QuickCalibrationAutomaticAndSweepAgreeWithinTheirUncertainties) {
  const CalibrationDef c =
      load_calibration(std::string(REPOSE_SOURCE_DIR) + "/designs/quick_calibration.toml");
  const std::string dir = testing::TempDir() + "/calibration_quick_agreement";
  std::filesystem::remove_all(dir);
  CalibrationRunOptions o;
  o.out_dir = dir + "/auto";
  o.jobs = 2;
  o.quiet = true;
  const AutoOutcome a = run_automatic_calibration(c, o);
  ASSERT_NE(a.root.status, NoisyRootStatus::out_of_range) << a.root.message;
  CalibrationRunOptions so = o;
  so.out_dir = dir + "/sweep";
  const SweepOutcome s = run_calibration_sweep(c, so);
  ASSERT_EQ(s.sets.size(), 1u);
  const TargetSet &automatic = a.root.set, &sweep = s.sets[0];
  EXPECT_TRUE(answers_agree(automatic, sweep))
      << "automatic: " << to_string(automatic.shape) << " " << automatic.description
      << "; sweep: " << to_string(sweep.shape) << " " << sweep.description;
  EXPECT_EQ(a.calibrated_written, automatic.is_point());
  EXPECT_EQ(s.calibrated_written, sweep.is_point());
  EXPECT_EQ(std::filesystem::exists(o.out_dir + "/calibrated.toml"), automatic.is_point());
  EXPECT_EQ(std::filesystem::exists(so.out_dir + "/calibrated.toml"), sweep.is_point());
  const std::string md = slurp(o.out_dir + "/calibration.md");
  EXPECT_NE(md.find(intervals_text(automatic.intervals)), std::string::npos) << md;
  if (!automatic.is_point()) {
    EXPECT_TRUE(std::isinf(a.root.x_se));
    EXPECT_NE(md.find("No single value"), std::string::npos) << md;
  }
  // The sweep runs the simulations the automatic mode started with at the range's ends.
  ASSERT_EQ(a.root.evaluations[0].x, 0.05);
  ASSERT_EQ(a.root.evaluations[1].x, 0.8);
  for (std::size_t q = 0; q < c.replicates; ++q) {
    EXPECT_EQ(s.points[0].replicates[q], a.root.evaluations[0].values[q]);
    EXPECT_EQ(s.points[3].replicates[q], a.root.evaluations[1].values[q]);
  }
}

TEST(Calibration, UnreachableTargetIsRefusedAfterTheEnds) {
  CalibrationDef c = load_calibration(kData + "calibration_auto.toml");
  c.target.mean = 60.0;  // no rolling resistance piles this scaled powder at 60 degrees
  c.replicates = 2;
  CalibrationRunOptions o;
  o.out_dir = testing::TempDir() + "/calibration_unreachable";
  std::filesystem::remove_all(o.out_dir);
  o.jobs = 2;
  o.quiet = true;
  const AutoOutcome a = run_automatic_calibration(c, o);
  EXPECT_EQ(a.root.status, NoisyRootStatus::out_of_range);
  EXPECT_EQ(a.root.evaluations.size(), 2u);
  EXPECT_FALSE(a.calibrated_written);
  EXPECT_FALSE(std::filesystem::exists(o.out_dir + "/calibrated.toml"));
  EXPECT_NE(slurp(o.out_dir + "/calibration.md").find("Refused"), std::string::npos);
}

}  // namespace
}  // namespace repose::study
