// The joint calibration recovers parameters it did not see (several minutes on two cores: its
// own executable, labelled "slow").
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "calibration_test_support.hpp"
#include "scratch_directory.hpp"
#include "study/calibration/joint_calibration.hpp"
#include "study/runner/runs_table.hpp"
#include "study/runner/study_runner.hpp"

namespace repose::study {
namespace {

constexpr double kTrueFriction = 0.4, kTrueRolling = 0.3;
constexpr std::size_t kTargetReplicates = 8;
constexpr unsigned long kTargetSeed = 90210;  // not the calibration's seed

// The response of one test at (mu, mu_r) = (0.4, 0.3), simulated with seeds the calibration does
// not use: the mean, sd and n of kTargetReplicates runs, as a measured target would be given.
SampleStats simulated_target(const CalibrationDef& c, TestKind test, const std::string& response,
                             const std::string& dir) {
  CalibrationDef t = c;
  t.test = test;
  t.response = response;
  t.seed = kTargetSeed;
  t.replicates = kTargetReplicates;
  CalibrationPoint p;
  p.values = {kTrueFriction, kTrueRolling};
  StudyRunOptions o;
  o.out_dir = dir;
  o.jobs = 2;
  o.quiet = true;
  run_study(points_design(t, {p}, "targets"), o);
  const RunsTable runs = read_runs_csv(dir + "/runs.csv");
  const std::size_t column = runs.result_column(response).value();
  std::vector<double> values;
  for (const RunsRow& row : runs.rows) {
    EXPECT_EQ(row.status, RunStatus::ok) << row.failure;
    if (row.status == RunStatus::ok) values.push_back(std::stod(row.results[column]));
  }
  return sample_stats(values);
}

// Whether the consistent set holds (0.4, 0.3): a grid point within one grid step of it.
bool set_holds_truth(const JointSolution& s, const CalibrationDef& c) {
  const double step0 = (c.parameters[0].max - c.parameters[0].min) / (kSetGrid - 1);
  const double step1 = (c.parameters[1].max - c.parameters[1].min) / (kSetGrid - 1);
  for (const std::vector<double>& x : s.set) {
    if (std::abs(x[0] - kTrueFriction) <= step0 && std::abs(x[1] - kTrueRolling) <= step1)
      return true;
  }
  return false;
}

// Targets made by simulating (0.4, 0.3) on the quick configuration with other seeds. The answer
// must be a point converged on (both targets met within their uncertainty at its last
// candidate) within two standard uncertainties of (0.4, 0.3) in each parameter; its consistent
// set must hold (0.4, 0.3) too.
TEST(JointCalibration, TheAnswerHoldsTheParametersThatMadeTheTargets) {
  CalibrationDef c =
      load_calibration(std::string(REPOSE_SOURCE_DIR) + "/designs/quick_joint_calibration.toml");
  ASSERT_TRUE(c.joint());
  ASSERT_EQ(c.parameters[0].keys[0], "material.friction");
  ASSERT_EQ(c.parameters[1].keys[0], "material.rolling_resistance");
  ASSERT_NE(c.seed, kTargetSeed);
  const std::string dir = (test::scratch_directory() / "joint_calibration_recovery").string();
  std::filesystem::remove_all(dir);
  for (std::size_t k = 0; k < c.targets.size(); ++k) {
    CalibrationTarget& t = c.targets[k];
    t.target = simulated_target(c, t.test, t.response, dir + "/target_" + std::to_string(k));
    t.measurements.clear();
    t.tolerance = 0;
  }
  CalibrationRunOptions o = quiet_run(dir + "/calibration");
  const JointOutcome j = run_joint_calibration(c, o);
  const JointSolution& s = j.solution;
  for (const char* f : {"calibration.md", "evaluations.csv", "joint.svg", "solution_set.csv"})
    EXPECT_TRUE(std::filesystem::exists(o.out_dir + "/" + f)) << f;
  EXPECT_EQ(std::filesystem::exists(o.out_dir + "/calibrated.toml"),
            j.status == JointStatus::converged);
  std::printf("%s (%s): %zu steps, %zu simulations, %.0f s\n%s", to_string(j.status),
              to_string(s.kind), j.steps.size(), j.simulations, j.wall_time_s,
              j.conclusion.c_str());
  ASSERT_EQ(j.status, JointStatus::converged) << j.conclusion;
  ASSERT_EQ(s.kind, JointKind::point);
  EXPECT_TRUE(j.met[0] && j.met[1]);
  EXPECT_LE(std::abs(s.x[0] - kTrueFriction), 2 * s.x_se[0])
      << "friction " << s.x[0] << " +- " << s.x_se[0];
  EXPECT_LE(std::abs(s.x[1] - kTrueRolling), 2 * s.x_se[1])
      << "rolling resistance " << s.x[1] << " +- " << s.x_se[1];
  EXPECT_TRUE(set_holds_truth(s, c)) << j.conclusion;
}

}  // namespace
}  // namespace repose::study
