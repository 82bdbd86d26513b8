// The cost estimate of an AOR run (estimate_cost, aor_test.hpp; `repose run --dry-run`) against
// the runs it estimates: the paper's L8 at the paper's fidelity, as published in
// results/pa3200_l8/runs.csv (disks generated, time steps, simulated time of each finished run).
// Those counts do not depend on the machine; the wall time is the particle-steps at a rate
// measured on whole runs (kEstimatedParticleStepsPerSecond, docs/performance.md), which no test
// can check.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <map>
#include <string>

#include "study/aor/aor_test.hpp"
#include "study/common/csv.hpp"
#include "study/runner/design.hpp"

namespace repose::test {
namespace {

TEST(CostEstimate, ThePapersL8RunsTakeTheEstimatedStepsWithinThirtyPercent) {
  const study::StudyDesign d = study::load_design(REPOSE_SOURCE_DIR "/designs/pa3200_l8.toml");
  const auto records = study::read_csv_file(REPOSE_SOURCE_DIR "/results/pa3200_l8/runs.csv");
  ASSERT_GT(records.size(), 1u);
  std::map<std::string, std::size_t> column;
  for (std::size_t k = 0; k < records[0].fields.size(); ++k) column[records[0].fields[k]] = k;
  for (const char* name :
       {"run", "status", "particles_generated", "steps", "simulated_time_s", "lift_time_s"})
    ASSERT_TRUE(column.count(name)) << name;
  int checked = 0;
  for (std::size_t i = 1; i < records.size(); ++i) {
    const auto& f = records[i].fields;
    if (f[column["status"]] != "ok") continue;
    const std::size_t run = std::stoul(f[column["run"]]);
    const study::AorCostEstimate e = study::estimate_cost(d.run_config(run - 1, 0));
    const double disks = std::stod(f[column["particles_generated"]]);
    const double steps = std::stod(f[column["steps"]]);
    const double simulated = std::stod(f[column["simulated_time_s"]]);
    const double lift = std::stod(f[column["lift_time_s"]]);
    const std::string what = "run " + std::to_string(run);
    // The porosity fill's count is (1 - n) A / mean area, up to the sampled sizes.
    EXPECT_NEAR(e.particles, disks, 0.05 * disks) << what;
    EXPECT_NEAR(e.simulated_time_s, simulated, 0.3 * simulated) << what;
    EXPECT_NEAR(e.steps, steps, 0.3 * steps) << what;
    // The lift, the longest phase (the settle and the run-out vary more: 0.02-0.04 s and
    // 0.10-0.19 s in these runs, estimated 0.035 and 0.14 s).
    EXPECT_NEAR(e.lift_time_s, lift, 0.3 * lift) << what;
    // The fill is much more than the plate holds, so the run-out ends with fewer particles.
    EXPECT_LT(e.particles_retained, 0.5 * e.particles) << what;
    EXPECT_GT(e.particle_steps, e.particles_retained * e.steps) << what;
    EXPECT_LT(e.particle_steps, e.particles * e.steps) << what;
    ++checked;
  }
  EXPECT_GE(checked, 6);
}

}  // namespace
}  // namespace repose::test

namespace repose::test {
namespace {

// In 3D the fill's count is the porosity's by volume: the estimate holds the generated count of
// designs/quick3d.toml within 2 %, and its time step the run's within 0.1 %; the rate is the 3D
// one.
TEST(CostEstimate, InSpaceTheSphereCountAndTheTimeStepAreTheRunsOwn) {
  const study::TestConfig c = study::load_test_config(REPOSE_SOURCE_DIR "/designs/quick3d.toml");
  const study::AorCostEstimate e = study::estimate_cost(c);
  const study::AorFill fill = study::generate_fill(c, 1);
  const double generated = static_cast<double>(fill.spheres.size());
  EXPECT_NEAR(e.particles, generated, 0.02 * generated);
  const engine::World3 world(study::aor_world_definition3(c, fill));
  // (The estimate's is psd.min's; the smallest sphere drawn is a little larger.)
  EXPECT_NEAR(e.time_step_s, world.time_step_s(), 1e-3 * world.time_step_s());
  EXPECT_DOUBLE_EQ(e.particle_steps_per_second, study::kEstimatedParticleStepsPerSecond3);
  // The settle starts from the insertion region's top, twice the fill height at n = 0.4.
  EXPECT_NEAR(e.settle_time_s, std::sqrt(2 * fill.insertion_top_m / 9.81), 1e-12);
}

}  // namespace
}  // namespace repose::test
