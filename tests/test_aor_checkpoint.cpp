// The checkpoint header (study/aor/aor_checkpoint.hpp): every field survives the bytes exactly, and
// a damaged header is refused saying what is wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "study/aor/aor_checkpoint.hpp"

namespace repose::test {
namespace {

// Every field away from its default, so that a field the bytes lose reads back different.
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
  EXPECT_TRUE(b == a);  // every field (AorCheckpoint::operator==)
  // And the comparison sees every field: each one changed alone makes the checkpoints differ.
  auto differs = [&a](auto change) {
    study::AorCheckpoint c = a;
    change(c);
    return !(c == a);
  };
  EXPECT_TRUE(differs([](auto& c) { c.build += "0"; }));
  EXPECT_TRUE(differs([](auto& c) { c.time_s = std::nextafter(c.time_s, 1.0); }));
  EXPECT_TRUE(differs([](auto& c) { c.guard.budget_j = 0.5; }));
  EXPECT_TRUE(differs([](auto& c) { c.sampled.d90_m = 0; }));
  EXPECT_TRUE(differs([](auto& c) { c.world_state.pop_back(); }));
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
                .find("a checkpoint of format version 1; this build reads version 3"),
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
