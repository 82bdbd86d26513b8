// Calibration files: the shipped ones load as the paper's sweeps; malformed ones are refused with
// file, line and key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "calibration_test_support.hpp"
#include "scratch_directory.hpp"
#include "study/calibration/calibration.hpp"
#include "study/calibration/calibration_file.hpp"

namespace repose::study {
namespace {

const std::string kDesigns = std::string(REPOSE_SOURCE_DIR) + "/designs/";

TEST(CalibrationFile, PaperSweepsAreTables3And4) {
  const CalibrationDef c = load_calibration(kDesigns + "pa3200_calibration.toml");
  ASSERT_EQ(c.parameters.size(), 2u);
  EXPECT_EQ(c.sweep_mode, SweepMode::one_at_a_time);
  EXPECT_EQ(c.parameters[0].sweep, (std::vector<double>{0.4, 0.5, 0.6, 0.7, 0.8}));
  EXPECT_EQ(c.parameters[1].sweep, (std::vector<double>{0.4, 0.45, 0.5, 0.55, 0.6}));
  EXPECT_EQ(c.target.n, 9u);
  EXPECT_NEAR(c.target.mean, 35.49, 0.005);  // Table 1
  // One at a time: 5 + 5 points, the shared (0.5, 0.5) simulated once.
  const std::vector<CalibrationPoint> points = sweep_points(c);
  EXPECT_EQ(points.size(), 10u);
  const StudyDesign d = points_design(c, points, "t");
  EXPECT_EQ(d.array.runs(), 9u);
  EXPECT_TRUE(d.common_seeds);
  // Common seeds: replicate 2 has the same seed at every point, replicates differ.
  EXPECT_EQ(d.run_config(0, 1).solver.seed, d.run_config(8, 1).solver.seed);
  EXPECT_NE(d.run_config(0, 0).solver.seed, d.run_config(0, 1).solver.seed);
  // The friction sweep holds the rolling resistance at its base value.
  EXPECT_DOUBLE_EQ(points[7].values[0], 0.5);
  EXPECT_DOUBLE_EQ(points[7].values[1], 0.5);
  EXPECT_DOUBLE_EQ(d.run_config(6, 0).material.contact.friction, 0.45);
}

TEST(CalibrationFile, TiedKeysAreSetTogether) {
  const CalibrationDef c = load_calibration(kDesigns + "pa3200_calibrate_rolling.toml");
  ASSERT_EQ(c.parameters.size(), 1u);
  EXPECT_EQ(c.parameters[0].keys.size(), 2u);
  CalibrationPoint p;
  p.values = {0.35};
  const TestConfig t = points_design(c, {p}, "t").run_config(0, 0);
  EXPECT_DOUBLE_EQ(t.material.contact.rolling_resistance, 0.35);
  EXPECT_DOUBLE_EQ(t.material.contact.wall_rolling_resistance, 0.35);
}

// A directory of this process's own (ctest runs each test in a process, several at once, and they
// would overwrite each other's files in a shared one), with a base configuration in it.
std::string scratch_dir() {
  const std::string dir = (test::scratch_directory() / "calibration_file").string();
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/base.toml") << "[psd]\nmin = 0.4e-3\nmax = 0.6e-3\n";
  return dir;
}

std::string refusal(const std::string& text) {
  const std::string path = scratch_dir() + "/calibration.toml";
  std::ofstream(path) << text;
  try {
    load_calibration(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(accepted)";
}

// Each file text is refused with a message that holds its expected words and names the file.
void expect_refusals(const std::vector<std::pair<std::string, std::string>>& cases) {
  for (const auto& [text, expected] : cases) {
    const std::string message = refusal(text);
    EXPECT_NE(message.find(expected), std::string::npos)
        << "expected '" << expected << "' in: " << message << "\nfor:\n"
        << text;
    EXPECT_NE(message.find("calibration.toml"), std::string::npos) << message;
  }
}

const std::string kHead = "[calibration]\nbase = \"base.toml\"\ntarget = 30.0\n";
const std::string kParameter =
    "[[parameter]]\nkey = \"material.rolling_resistance\"\nmin = 0.1\nmax = 0.8\n";

TEST(CalibrationFile, MalformedFilesAreRefused) {
  EXPECT_EQ(refusal(kHead + kParameter), "(accepted)");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {kHead + "replicate = 3\n" + kParameter,
       "calibration.toml:4: unknown key 'calibration.replicate' (did you mean "
       "'calibration.replicates'?"},
      {kHead + "replicates = 1\n" + kParameter, "calibration.replicates must be an integer >= 2"},
      {kHead + "target_measurements = [1.0, 2.0]\n" + kParameter, "not both"},
      {"[calibration]\nbase = \"base.toml\"\n" + kParameter, "needs target_measurements"},
      {kHead + "tolerance = -1.0\n" + kParameter, "calibration.tolerance must be >= 0"},
      {kHead + "sweep_mode = \"spiral\"\n" + kParameter, "must be \"grid\" or \"one_at_a_time\""},
      {kHead + "response = \"aor\"\n" + kParameter, "not a column of the aor test's result.csv"},
      {kHead + "max_replicates = 2\nreplicates = 4\n" + kParameter,
       "at least calibration.replicates"},
      {kHead, "no [[parameter]] blocks"},
      {kHead + "[[parameter]]\nkey = \"material.rolling_resistanse\"\nmin = 0.1\nmax = 0.8\n",
       "material.rolling_resistance"},  // the suggestion
      {kHead + "[[parameter]]\nkey = \"material.friction\"\nmin = 0.8\nmax = 0.1\n",
       "min 0.8 must be below max 0.1"},
      {kHead + "[[parameter]]\nkey = \"material.friction\"\nmin = -0.2\nmax = 0.5\n",
       "friction = -0.2 gives an invalid configuration"},
      {kHead + kParameter + "sweep = [0.1, 0.9]\n", "sweep value 0.9 is outside [min, max]"},
      {kHead + kParameter + "sweep = [0.5, 0.2]\n", "ascending"},
      {kHead + kParameter + kParameter, "belongs to two parameters"},
      {kHead + "[[parameter]]\nkey = \"solver.seed\"\nmin = 1.0\nmax = 5.0\n",
       "cannot be calibrated"},
      {kHead + "[[parameter]]\nmin = 0.1\nmax = 0.8\n", "needs key"},
      {kHead + "[[parameter]]\nkey = \"material.friction\"\nmax = 0.8\n", "needs min and max"},
  };
  expect_refusals(cases);
}

const std::string kTwoParameters =
    kParameter + "[[parameter]]\nkey = \"material.friction\"\nmin = 0.2\nmax = 0.7\n";
const std::string kAorTarget =
    "[[target]]\nname = \"aor\"\ntest = \"aor\"\nmeasurements = [30.0, 31.0, 32.0]\n";
const std::string kShearTarget =
    "[[target]]\ntest = \"shear\"\ntarget = 0.5\ntarget_sd = 0.05\ntarget_n = 4\n";

TEST(CalibrationFile, TargetBlocksMakeAJointCalibration) {
  const std::string path = scratch_dir() + "/joint.toml";
  std::ofstream(path) << "[calibration]\nbase = \"base.toml\"\ngrid = 4\n" + kAorTarget +
                             kShearTarget + kTwoParameters;
  const CalibrationDef c = load_calibration(path);
  EXPECT_TRUE(c.joint());
  ASSERT_EQ(c.targets.size(), 2u);
  EXPECT_EQ(c.grid, 4u);
  EXPECT_EQ(c.targets[0].test, TestKind::aor);
  EXPECT_EQ(c.targets[0].response, "aor_mean_deg");  // the test's main response
  EXPECT_DOUBLE_EQ(c.targets[0].target.mean, 31.0);
  EXPECT_DOUBLE_EQ(c.targets[0].target.sd, 1.0);
  EXPECT_EQ(c.targets[1].test, TestKind::shear);
  EXPECT_EQ(c.targets[1].response, "internal_friction");
  EXPECT_EQ(c.targets[1].name, "internal_friction");
  EXPECT_DOUBLE_EQ(c.targets[1].target.se, 0.025);  // 0.05 / sqrt(4)
  // A single [[target]] of the shear test is an ordinary calibration of that test.
  std::ofstream(path) << "[calibration]\nbase = \"base.toml\"\n" + kShearTarget + kParameter;
  const CalibrationDef one = load_calibration(path);
  EXPECT_FALSE(one.joint());
  EXPECT_EQ(one.test, TestKind::shear);
  EXPECT_EQ(one.response, "internal_friction");
  EXPECT_EQ(points_design(one, sweep_points(one), "t").test, TestKind::shear);
}

TEST(CalibrationFile, MalformedTargetsAreRefused) {
  const std::string head = "[calibration]\nbase = \"base.toml\"\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {head + kAorTarget + kShearTarget + kParameter,
       "2 targets and 1 parameters: a joint calibration needs as many"},
      {head + "[[target]]\ntest = \"slump\"\ntarget = 1.0\n" + kParameter,
       "target.test 'slump' is not a test (aor or shear)"},
      {head + "[[target]]\ntest = \"shear\"\nresponse = \"aor_mean_deg\"\ntarget = 1.0\n" +
           kParameter,
       "target.response 'aor_mean_deg' is not a column of the shear test's result.csv"},
      {head + "[[target]]\ntest = \"aor\"\n" + kParameter, "[[target]] needs measurements"},
      {head + "[[target]]\ntarget = 1.0\nmeasurements = [1.0, 2.0]\n" + kParameter, "not both"},
      {head + "[[target]]\ntarget = 1.0\ncolour = 2\n" + kParameter, "unknown key 'target.colour'"},
      {kHead + kAorTarget + kParameter, "the targets are in [[target]] blocks"},
      {head + kAorTarget + kAorTarget + kTwoParameters, "target name 'aor' is used twice"},
      {head + "grid = 1\n" + kAorTarget + kParameter, "calibration.grid must be an integer >= 2"},
  };
  expect_refusals(cases);
}

}  // namespace
}  // namespace repose::study
