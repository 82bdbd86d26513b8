// The cost estimate of an AOR run (estimate_cost, aor_test.hpp; `repose run --dry-run`) against
// the runs it estimates: the paper's L8 at the paper's fidelity, as published in
// results/pa3200_l8/runs.csv (disks generated, time steps, simulated time of each finished run).
// Those counts do not depend on the machine; the wall time is the steps at a measured rate
// (kEstimatedParticleStepsPerSecond, docs/performance.md), which a benchmark, not a test, checks.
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
  for (const char* name : {"run", "status", "particles_generated", "steps", "simulated_time_s"})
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
    const std::string what = "run " + std::to_string(run);
    // The porosity fill's count is (1 - n) A / mean area, up to the sampled sizes.
    EXPECT_NEAR(e.particles, disks, 0.05 * disks) << what;
    EXPECT_NEAR(e.simulated_time_s, simulated, 0.3 * simulated) << what;
    EXPECT_NEAR(e.steps, steps, 0.3 * steps) << what;
    EXPECT_NEAR(e.settle_time_s + e.lift_time_s + e.rest_time_s, e.simulated_time_s,
                1e-12 * e.simulated_time_s)
        << what;
    EXPECT_GT(e.particle_steps, e.particles_retained * e.steps) << what;
    EXPECT_LT(e.particle_steps, e.particles * e.steps) << what;
    ++checked;
  }
  EXPECT_GE(checked, 6);
}

}  // namespace
}  // namespace repose::test
