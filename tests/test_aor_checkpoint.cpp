// The checkpoint header (study/aor/aor_checkpoint.hpp): every field survives the bytes exactly, and a
// damaged header is refused saying what is wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "study/aor/aor_checkpoint.hpp"

namespace repose::test {
namespace {

study::AorCheckpoint sample() {
  study::AorCheckpoint c;
  c.build = "fedcba9876543210";
  c.configuration = "0123456789abcdef";
  c.seed = 4294967296ul + 7;
  c.step = 123456789012;
  c.time_s = 0.1 + 0.2;  // not a short decimal: the bytes must keep every bit
  c.phase = study::AorPhase::rest;
  c.phase_start_s = std::nextafter(0.3, 1.0);
  c.steps_into_check = 1023;
  c.guard = {true, 1.0 / 3.0};
  c.settled = true;
  c.lifted = false;
  c.settle_time_s = 0.01;
  c.lift_time_s = 2.0 / 7.0;
  c.sampled = {13184, 29.5e-6, 24e-6, 31e-6, 38e-6};
  c.particles_generated = 13184;
  c.wall_time_s = 41234.5678;
  c.world_state = std::string("bytes\n\0with a zero and lines\n", 30);
  return c;
}

TEST(AorCheckpoint, EveryFieldSurvivesTheBytesExactly) {
  const study::AorCheckpoint a = sample();
  const study::AorCheckpoint b = study::parse_checkpoint(study::checkpoint_bytes(a));
  EXPECT_EQ(b.build, a.build);
  EXPECT_EQ(b.configuration, a.configuration);
  EXPECT_EQ(b.seed, a.seed);
  EXPECT_EQ(b.step, a.step);
  EXPECT_EQ(b.time_s, a.time_s);
  EXPECT_EQ(b.phase, a.phase);
  EXPECT_EQ(b.phase_start_s, a.phase_start_s);
  EXPECT_EQ(b.steps_into_check, a.steps_into_check);
  EXPECT_EQ(b.guard.energy_test, a.guard.energy_test);
  EXPECT_EQ(b.guard.budget_j, a.guard.budget_j);
  EXPECT_EQ(b.settled, a.settled);
  EXPECT_EQ(b.lifted, a.lifted);
  EXPECT_EQ(b.settle_time_s, a.settle_time_s);
  EXPECT_EQ(b.lift_time_s, a.lift_time_s);
  EXPECT_EQ(b.sampled.count, a.sampled.count);
  EXPECT_EQ(b.sampled.number_mean_m, a.sampled.number_mean_m);
  EXPECT_EQ(b.sampled.d10_m, a.sampled.d10_m);
  EXPECT_EQ(b.sampled.d50_m, a.sampled.d50_m);
  EXPECT_EQ(b.sampled.d90_m, a.sampled.d90_m);
  EXPECT_EQ(b.particles_generated, a.particles_generated);
  EXPECT_EQ(b.wall_time_s, a.wall_time_s);
  EXPECT_EQ(b.world_state, a.world_state);
}

TEST(AorCheckpoint, ADamagedHeaderIsRefusedSayingWhatIsWrong) {
  const std::string good = study::checkpoint_bytes(sample());
  auto refusal = [](const std::string& bytes) -> std::string {
    try {
      study::parse_checkpoint(bytes);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "accepted";
  };
  auto replaced = [&good](const std::string& from, const std::string& to) {
    std::string b = good;
    const std::size_t at = b.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return b.replace(at, from.size(), to);
  };
  EXPECT_NE(refusal("").find("not a Repose AOR checkpoint"), std::string::npos);
  EXPECT_NE(refusal("repose aor checkpoint 1\nconfiguration 0123456789abcdef\n")
                .find("a checkpoint of format version 1; this build reads version 2"),
            std::string::npos);
  EXPECT_NE(refusal(replaced("build ", "bulid ")).find("expected 'build'"), std::string::npos);
  EXPECT_NE(refusal(replaced("phase rest", "phase pour")).find("unknown phase 'pour'"),
            std::string::npos);
  EXPECT_NE(refusal(replaced("seed ", "sead ")).find("expected 'seed'"), std::string::npos);
  EXPECT_NE(refusal(replaced("settled 1", "settled 2")).find("settled: not 0 or 1"),
            std::string::npos);
  EXPECT_NE(refusal(replaced("steps_into_check 1023", "steps_into_check -1"))
                .find("steps_into_check: not a whole number"),
            std::string::npos);
  EXPECT_NE(refusal(replaced("budget_j 0x", "budget_j zz")).find("budget_j: not a number"),
            std::string::npos);
  EXPECT_NE(refusal(good.substr(0, good.size() - 3)).find("truncated"), std::string::npos);
  EXPECT_NE(refusal(good.substr(0, 60)).find("truncated"), std::string::npos);
  EXPECT_EQ(refusal(good), "accepted");
}

TEST(AorCheckpoint, TheConfigurationFingerprintFollowsEveryKey) {
  study::TestConfig a;
  study::TestConfig b = a;
  EXPECT_EQ(study::configuration_fingerprint(a), study::configuration_fingerprint(b));
  EXPECT_EQ(study::configuration_fingerprint(a).size(), 16u);
  study::apply_key(b, "material.rolling_resistance", "0.31", "test");
  EXPECT_NE(study::configuration_fingerprint(a), study::configuration_fingerprint(b));
  study::TestConfig c = a;
  study::apply_key(c, "solver.seed", "99", "test");
  EXPECT_NE(study::configuration_fingerprint(a), study::configuration_fingerprint(c));
}

}  // namespace
}  // namespace repose::test
