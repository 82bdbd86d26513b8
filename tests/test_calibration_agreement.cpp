// The shipped quick calibration end to end, both methods (several minutes on two cores: its
// own executable, labelled "slow").
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "calibration_test_support.hpp"
#include "scratch_directory.hpp"
#include "study/calibration/calibration.hpp"

namespace repose::study {
namespace {

// The shipped quick calibration (designs/quick_calibration.toml, rolling resistance 0.05 .. 0.8
// against 27 degrees): above about 0.3 the scaled test's AOR is flat within its noise, so the
// automatic method and the sweep must each report what their evaluations support, and the two
// answers must agree within their uncertainties (two points within 2 combined u, or the sets
// overlap). A point answer writes calibrated.toml; a set writes none and says why.
TEST(CalibrationAgreement, QuickCalibrationAutomaticAndSweepAgreeWithinTheirUncertainties) {
  const CalibrationDef c =
      load_calibration(std::string(REPOSE_SOURCE_DIR) + "/designs/quick_calibration.toml");
  const std::string dir = (test::scratch_directory() / "calibration_quick_agreement").string();
  std::filesystem::remove_all(dir);
  CalibrationRunOptions o = quiet_run(dir + "/auto");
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

}  // namespace
}  // namespace repose::study
