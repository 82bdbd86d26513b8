// The whole AOR procedure on a fast scaled scenario: about 540 disks of 0.3-0.6 mm in an 8 mm
// cylinder filled to 14 mm, lifted at 50 mm/s onto a 16 mm plate, with the modulus softened to
// 1e5 Pa (about 5 s per run on one core).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "engine/vector_path.hpp"
#include "scaled_aor_config.hpp"
#include "study/aor/aor_checkpoint.hpp"
#include "study/aor/aor_test.hpp"
#include "study/aor/packing.hpp"
#include "study/aor/psd.hpp"
#include "study/common/build_fingerprint.hpp"

namespace repose::test {
namespace {

TEST(AorScenario, FrictionlessDisksMakeALowHeap) {
  const study::AorResult r = study::run_aor_test(scaled({{"material.friction", "0"},
                                                         {"material.wall_friction", "0"},
                                                         {"material.rolling_resistance", "0"},
                                                         {"material.wall_rolling_resistance", "0"},
                                                         {"solver.seed", "1"}}));
  EXPECT_GT(r.particles_generated, 400u);
  EXPECT_LT(r.particles_generated, 700u);
  // A low heap or a flat one: a result either way (only an empty plate fails).
  ASSERT_TRUE(r.heap.ok) << r.heap.problem;
  EXPECT_LT(r.heap.aor_mean_deg, 12.0) << study::to_string(r.heap.shape) << " heap";
  EXPECT_LT(r.particles_retained, r.particles_generated) << "powder must have left the plate";
}

// test.fill = "porosity": the count follows from the porosity, the fill is generated at it and
// not trimmed, and the settled porosity is reported (settling closes the gaps: lower). The dense
// fill reports its porosity too, near drop and roll's 0.2.
TEST(AorScenario, ThePorosityFillGeneratesItsCountAtThePorosityAndReportsTheSettledOne) {
  const study::TestConfig c =
      scaled({{"test.fill", "\"porosity\""}, {"test.porosity", "0.35"}, {"solver.seed", "2"}});
  const study::AorResult r = study::run_aor_test(c);
  // The count: radii from the seed's sampler until their area is (1 - n) D h.
  study::PsdSampler sampler(c.psd, 2);
  const std::vector<double> radii =
      study::radii_for_area(0.65 * c.test.cylinder_diameter_m * c.test.fill_height(),
                            [&sampler] { return 0.5 * sampler.next_diameter_m(); });
  EXPECT_EQ(r.particles_generated, radii.size());
  // Within the last disk's area (0.6 mm of 8 x 14 mm^2: 2.5e-3).
  EXPECT_NEAR(r.porosity_generated, 0.35, 3e-3);
  EXPECT_GT(r.porosity_settled, 0.1);
  EXPECT_LT(r.porosity_settled, r.porosity_generated);
  ASSERT_TRUE(r.heap.ok) << r.heap.problem;

  const study::AorResult dense = study::run_aor_test(scaled({{"solver.seed", "2"}}));
  EXPECT_GT(dense.porosity_generated, 0.1);
  EXPECT_LT(dense.porosity_generated, 0.3);
  EXPECT_GT(dense.porosity_settled, 0.1);
  EXPECT_LT(dense.porosity_settled, 0.3);
}

TEST(AorScenario, RollingResistanceRaisesTheAngleAndBothFlanksAgree) {
  // A heap of a few hundred disks is rounded and irregular, so single flanks differ by up to
  // ~20 deg from run to run (measured: 33 vs 53 deg once at mu_r = 0.6); the procedure is
  // symmetric, so the flanks must agree on average over the seeds. The difference of a run's two
  // flanks has a standard deviation of about 7 deg (measured over these 18 runs), so the mean over
  // 18 runs has about 1.7 deg and the 5 deg tolerance is about 3 of those; with 3 seeds (6 runs)
  // it was 1.7 of them, and a change of summation order alone (cell sorting) once gave 8.7 deg.
  double low_sum = 0, high_sum = 0, left_sum = 0, right_sum = 0;
  int runs = 0;
  const double estimated_steps =
      study::estimate_cost(scaled({{"material.rolling_resistance", "0.1"}})).steps;
  double total_steps = 0;
  for (const char* seed : {"1", "2", "3", "4", "5", "6", "7", "8", "9"}) {
    const study::AorResult low = study::run_aor_test(
        scaled({{"material.rolling_resistance", "0.1"}, {"solver.seed", seed}}));
    const study::AorResult high = study::run_aor_test(
        scaled({{"material.rolling_resistance", "0.6"}, {"solver.seed", seed}}));
    // The cost estimate (`repose run --dry-run`): each run within a factor of 2 of its steps (the
    // run-out's length varies from seed to seed), the 18 runs within 30 % (below).
    for (const study::AorResult* r : {&low, &high}) {
      const auto steps = static_cast<double>(r->steps);
      EXPECT_GT(steps, 0.5 * estimated_steps) << "seed " << seed;
      EXPECT_LT(steps, 2.0 * estimated_steps) << "seed " << seed;
      total_steps += steps;
    }
    ASSERT_TRUE(low.heap.ok) << low.heap.problem;
    ASSERT_TRUE(high.heap.ok) << high.heap.problem;
    std::printf("seed %s: mu_r 0.1 -> %.2f deg (%.2f / %.2f), mu_r 0.6 -> %.2f deg (%.2f / %.2f)\n",
                seed, low.heap.aor_mean_deg, low.heap.left.angle_deg, low.heap.right.angle_deg,
                high.heap.aor_mean_deg, high.heap.left.angle_deg, high.heap.right.angle_deg);
    low_sum += low.heap.aor_mean_deg;
    high_sum += high.heap.aor_mean_deg;
    for (const study::AorResult* r : {&low, &high}) {
      left_sum += r->heap.left.angle_deg;
      right_sum += r->heap.right.angle_deg;
      ++runs;
      EXPECT_TRUE(r->lifted);
      EXPECT_LT(std::abs(r->heap.left.angle_deg - r->heap.right.angle_deg), 25.0);
    }
  }
  EXPECT_GT(high_sum / 9, low_sum / 9 + 3.0) << "mean over nine seeds";
  EXPECT_NEAR(total_steps, runs * estimated_steps, 0.3 * total_steps)
      << "the steps of " << runs << " runs, estimated " << estimated_steps << " each";
  std::printf("steps: %.0f per run (estimated %.0f)\n", total_steps / runs, estimated_steps);
  EXPECT_NEAR(left_sum / runs, right_sum / runs, 5.0) << "mean left and right flank angles";
}

TEST(AorScenario, SameSeedSameResultBitForBit) {
  const study::TestConfig c = scaled({{"solver.seed", "5"}, {"solver.rest_time_limit", "0.2"}});
  const study::AorResult a = study::run_aor_test(c);
  const study::AorResult b = study::run_aor_test(c);
  ASSERT_EQ(a.position.size(), b.position.size());
  for (std::size_t i = 0; i < a.position.size(); ++i) {
    ASSERT_EQ(a.position[i].x(), b.position[i].x());
    ASSERT_EQ(a.position[i].y(), b.position[i].y());
  }
  EXPECT_EQ(a.heap.aor_mean_deg, b.heap.aor_mean_deg);
  EXPECT_EQ(a.steps, b.steps);
  const study::AorResult other =
      study::run_aor_test(scaled({{"solver.seed", "6"}, {"solver.rest_time_limit", "0.2"}}));
  EXPECT_NE(other.heap.aor_mean_deg, a.heap.aor_mean_deg);
}

void expect_same_run(const study::AorResult& a, const study::AorResult& b,
                     const std::string& what) {
  ASSERT_EQ(a.position.size(), b.position.size()) << what;
  for (std::size_t i = 0; i < a.position.size(); ++i) {
    ASSERT_EQ(a.position[i].x(), b.position[i].x()) << what << ", disk " << i;
    ASSERT_EQ(a.position[i].y(), b.position[i].y()) << what << ", disk " << i;
  }
  EXPECT_EQ(a.heap.aor_mean_deg, b.heap.aor_mean_deg) << what;
  EXPECT_EQ(a.steps, b.steps) << what;
  EXPECT_EQ(a.settle_time_s, b.settle_time_s) << what;
  EXPECT_EQ(a.lift_time_s, b.lift_time_s) << what;
  EXPECT_EQ(a.rest_time_s, b.rest_time_s) << what;
  EXPECT_EQ(a.settled, b.settled) << what;
  EXPECT_EQ(a.lifted, b.lifted) << what;
  EXPECT_EQ(a.at_rest, b.at_rest) << what;
  EXPECT_EQ(a.particles_generated, b.particles_generated) << what;
  EXPECT_EQ(a.particles_retained, b.particles_retained) << what;
  EXPECT_EQ(a.sampled.d50_m, b.sampled.d50_m) << what;
}

// Forces a vector path (engine/vector_path.hpp) for the worlds created while it lives.
class ForcedVectorPath {
 public:
  explicit ForcedVectorPath(engine::VectorPath path) {
    if (const char* before = std::getenv("REPOSE_VECTOR_PATH")) saved_ = before;
    ::setenv("REPOSE_VECTOR_PATH", engine::to_string(path), 1);
  }
  ~ForcedVectorPath() {
    if (saved_) {
      ::setenv("REPOSE_VECTOR_PATH", saved_->c_str(), 1);
    } else {
      ::unsetenv("REPOSE_VECTOR_PATH");
    }
  }
  ForcedVectorPath(const ForcedVectorPath&) = delete;
  ForcedVectorPath& operator=(const ForcedVectorPath&) = delete;

 private:
  std::optional<std::string> saved_;
};

// Every vector path runs the whole test (fill, settling, lift, rest) to the same bits as the
// scalar path, and a checkpoint taken on one path resumes on another.
TEST(AorScenario, EveryVectorPathRunsTheSameTestAndResumesTheOthersCheckpoints) {
  const study::TestConfig c = scaled({{"solver.seed", "5"}, {"solver.rest_time_limit", "0.2"}});
  study::AorResult reference;
  {
    const ForcedVectorPath scalar(engine::VectorPath::scalar);
    reference = study::run_aor_test(c);
  }
  ASSERT_TRUE(reference.heap.ok) << reference.heap.problem;
  for (engine::VectorPath path : engine::kVectorPaths) {
    if (path == engine::VectorPath::scalar || !engine::vector_path_supported(path)) continue;
    const ForcedVectorPath forced(path);
    expect_same_run(reference, study::run_aor_test(c), engine::to_string(path));
  }
  // Checkpoints taken in the lift on the fastest path, the run resumed on the scalar one.
  std::vector<std::string> lift_checkpoints;
  {
    const ForcedVectorPath best(engine::best_vector_path());
    study::AorOptions o;
    o.checkpoint_every_s = 1e-9;
    o.checkpoint = [&](const study::AorCheckpoint& k) {
      if (k.phase == study::AorPhase::lift) lift_checkpoints.push_back(study::checkpoint_bytes(k));
    };
    o.cancelled = [&] { return lift_checkpoints.size() >= 3; };
    EXPECT_THROW(study::run_aor_test(c, o), study::RunCancelled);
  }
  ASSERT_GE(lift_checkpoints.size(), 3u);
  const ForcedVectorPath scalar(engine::VectorPath::scalar);
  const study::AorCheckpoint checkpoint = study::parse_checkpoint(lift_checkpoints[2]);
  study::AorOptions o;
  o.resume = &checkpoint;
  expect_same_run(reference, study::run_aor_test(c, o), "resumed on the scalar path");
}

// A run stopped by Ctrl-C leaves a checkpoint; resumed from it (through its bytes, as a file
// would carry it) the run ends exactly as the uninterrupted run: stopped in each phase, within a
// check interval (at a poll of the cancel flag) and at a check, and from a periodic checkpoint.
TEST(AorScenario, ARunResumedFromItsCheckpointEndsBitForBitAsTheUninterruptedRun) {
  // Check intervals of 0.01 s: about 3,800 steps, so that a stop can fall within one.
  const study::TestConfig c = scaled(
      {{"solver.seed", "5"}, {"solver.rest_time_limit", "0.2"}, {"solver.check_interval", "0.01"}});
  const study::AorResult reference = study::run_aor_test(c);
  ASSERT_TRUE(reference.heap.ok) << reference.heap.problem;
  const auto steps_per_check = static_cast<std::int64_t>(0.01 / reference.time_step_s);
  ASSERT_GT(steps_per_check, 2048);

  auto resumed_from = [&c](const std::string& bytes) {
    const study::AorCheckpoint checkpoint = study::parse_checkpoint(bytes);
    study::AorOptions o;
    o.resume = &checkpoint;
    return study::run_aor_test(c, o);
  };
  // Stopped once `steps` steps have passed since the phase was first reported (or the run began).
  struct Stop {
    study::AorPhase phase;
    std::int64_t steps;
  };
  for (const Stop stop : {Stop{study::AorPhase::settle, 1500}, Stop{study::AorPhase::lift, 100},
                          Stop{study::AorPhase::lift, 3000}, Stop{study::AorPhase::rest, 1500}}) {
    const std::string what = std::string("stopped in ") + study::to_string(stop.phase) + " after " +
                             std::to_string(stop.steps) + " steps";
    study::AorOptions o;
    std::int64_t steps = 0;
    bool in_phase = stop.phase == study::AorPhase::settle;
    o.frame_every = 1;
    o.frame = [&](const engine::World&) { steps += in_phase ? 1 : 0; };
    o.progress = [&](const study::AorProgress& p) { in_phase = in_phase || p.phase == stop.phase; };
    o.cancelled = [&] { return steps >= stop.steps; };
    std::string bytes;
    o.checkpoint = [&bytes](const study::AorCheckpoint& k) { bytes = study::checkpoint_bytes(k); };
    EXPECT_THROW(study::run_aor_test(c, o), study::RunCancelled) << what;
    ASSERT_FALSE(bytes.empty()) << what << ": no checkpoint";
    const study::AorCheckpoint k = study::parse_checkpoint(bytes);
    EXPECT_EQ(k.phase, stop.phase) << what;
    if (stop.steps > 0) {
      EXPECT_GT(k.steps_into_check, 0) << what << ": stopped within a check interval";
    } else {
      EXPECT_EQ(k.steps_into_check, steps_per_check) << what << ": stopped at a check";
    }
    EXPECT_GT(k.wall_time_s, 0) << what;
    EXPECT_EQ(study::checkpoint_bytes(k), bytes) << what << ": the bytes read back differ";
    expect_same_run(reference, resumed_from(bytes), what);
  }

  // Periodic checkpoints (here at every check): the sixth one taken in the lift.
  study::AorOptions o;
  o.checkpoint_every_s = 1e-9;
  std::vector<std::string> lift_checkpoints;
  o.checkpoint = [&](const study::AorCheckpoint& k) {
    if (k.phase == study::AorPhase::lift) lift_checkpoints.push_back(study::checkpoint_bytes(k));
  };
  expect_same_run(reference, study::run_aor_test(c, o), "taking checkpoints");
  ASSERT_GT(lift_checkpoints.size(), 6u);
  EXPECT_EQ(study::parse_checkpoint(lift_checkpoints[5]).steps_into_check, 0);
  expect_same_run(reference, resumed_from(lift_checkpoints[5]), "from a periodic checkpoint");

  // Another run's checkpoint is refused.
  const study::TestConfig other = scaled({{"solver.seed", "6"}, {"solver.rest_time_limit", "0.2"}});
  const study::AorCheckpoint foreign = study::parse_checkpoint(lift_checkpoints[5]);
  study::AorOptions wrong;
  wrong.resume = &foreign;
  EXPECT_THROW(study::run_aor_test(other, wrong), study::CheckpointMismatch);
  const study::TestConfig other_friction = scaled({{"solver.seed", "5"},
                                                   {"solver.rest_time_limit", "0.2"},
                                                   {"solver.check_interval", "0.01"},
                                                   {"material.friction", "0.41"}});
  EXPECT_THROW(study::run_aor_test(other_friction, wrong), study::CheckpointMismatch)
      << "same seed, another friction";
  // So is the same run's checkpoint written by another build (another compiler, options or
  // sources), saying so.
  study::AorCheckpoint other_build = study::parse_checkpoint(lift_checkpoints[5]);
  EXPECT_EQ(other_build.build, study::build_fingerprint());
  other_build.build = "0000000000000000";
  wrong.resume = &other_build;
  try {
    study::run_aor_test(c, wrong);
    ADD_FAILURE() << "another build's checkpoint was accepted";
  } catch (const study::CheckpointMismatch& e) {
    EXPECT_NE(std::string(e.what()).find("another build of Repose (build 0000000000000000"),
              std::string::npos)
        << e.what();
  }
}

// Ctrl-C must not wait for the next rest check, which can be a minute of wall time on the
// paper's finest runs: a check interval of 0.05 s here is thousands of steps, the run stops
// within 1,024.
TEST(AorScenario, ACancelledRunStopsWithinAThousandStepsWhateverTheCheckInterval) {
  const study::TestConfig c = scaled({{"solver.check_interval", "0.05"}});
  study::AorOptions o;
  std::int64_t steps = 0;
  o.frame_every = 1;
  o.frame = [&steps](const engine::World&) { ++steps; };
  o.cancelled = [] { return true; };  // interrupted before the first step
  EXPECT_THROW(study::run_aor_test(c, o), study::RunCancelled);
  EXPECT_GT(steps, 0);
  EXPECT_LE(steps, 1024);
  study::AorOptions plain;
  std::int64_t check_steps = 0;
  plain.frame_every = 1;
  plain.frame = [&check_steps](const engine::World&) { ++check_steps; };
  bool asked = false;
  plain.progress = [&asked](const study::AorProgress& p) {
    if (p.phase != study::AorPhase::fill) asked = true;
  };
  plain.cancelled = [&asked] { return asked; };  // interrupted at the first check
  EXPECT_THROW(study::run_aor_test(c, plain), study::RunCancelled);
  EXPECT_GT(check_steps, 4 * 1024) << "a check interval should hold many polls";
}

TEST(AorScenario, ATimeStepAboveTheLimitIsRefusedBeforeTheRun) {
  const study::TestConfig c = scaled({{"solver.time_step", "1e-3"}});
  try {
    study::run_aor_test(c);
    FAIL() << "accepted";
  } catch (const study::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("solver.time_step"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("stability limit"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace repose::test
