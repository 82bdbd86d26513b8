// World checkpoints (World::save_state / restore_state): a world restored from a saved state
// continues the trajectory bit for bit, and bytes of another world or format are refused.
#include <gtest/gtest.h>

#include "engine_scenes.hpp"

namespace repose::test {
namespace {

constexpr std::int64_t kSteps = 1500;

TEST(WorldState, ARestoredWorldContinuesTheTrajectoryBitForBit) {
  const engine::WorldDef def = busy_box();
  engine::World reference(def);
  reference.run(kSteps);
  const Snapshot expected = snapshot(reference);

  engine::World first(def);
  first.run(600);
  const std::int64_t rebuilds_at_save = first.neighbor_rebuilds();
  const std::string bytes = first.save_state();
  EXPECT_EQ(bytes, first.save_state()) << "saving changes nothing and is deterministic";
  // The second part of the run does what the test is about: rebuilds (with renumbering),
  // deletions and contacts that carry springs across the save.
  ASSERT_GT(reference.neighbor_rebuilds(), rebuilds_at_save + 3);
  ASSERT_LT(reference.particle_count(), first.particle_count()) << "no deletion after the save";
  ASSERT_GT(first.observe().elastic_energy_j, 0);

  for (int threads : {1, 2}) {
    engine::World resumed(def);  // a fresh world of the same definition, at step 0
    resumed.restore_state(bytes);
    EXPECT_EQ(resumed.step_count(), 600);
    EXPECT_EQ(resumed.time_s(), first.time_s());
    EXPECT_EQ(resumed.neighbor_rebuilds(), rebuilds_at_save);
    EXPECT_EQ(resumed.save_state(), bytes) << "the restored state saves to the same bytes";
    resumed.set_threads(threads);
    resumed.run(kSteps - 600);
    expect_same(expected, snapshot(resumed), std::to_string(threads) + " thread(s) after restore");
    EXPECT_EQ(resumed.time_s(), reference.time_s());
    EXPECT_EQ(resumed.step_count(), kSteps);
  }
}

TEST(WorldState, BytesOfAnotherWorldOrFormatAreRefusedAndChangeNothing) {
  const engine::WorldDef def = busy_box();
  engine::World saved(def);
  saved.run(200);
  const std::string bytes = saved.save_state();

  engine::World target(def);
  target.run(10);
  const std::uint64_t before = target.state_hash();
  auto refused = [&](const std::string& b, const std::string& why) {
    try {
      target.restore_state(b);
      ADD_FAILURE() << why << ": accepted";
    } catch (const engine::DefinitionError& e) {
      EXPECT_EQ(e.field(), "state") << why;
    }
    EXPECT_EQ(target.state_hash(), before) << why << ": the world changed";
  };
  refused("", "empty");
  refused("not a state at all", "garbage");
  for (std::size_t cut : {bytes.size() / 3, bytes.size() / 2, bytes.size() - 1}) {
    refused(bytes.substr(0, cut), "truncated to " + std::to_string(cut) + " bytes");
  }
  refused(bytes + "x", "trailing bytes");
  std::string other_format = bytes;
  other_format[std::string("repose world state\n").size()] ^= 0x7f;
  refused(other_format, "another format number");

  // A world of another definition: one wall fewer, or another time step.
  engine::WorldDef fewer_walls = def;
  fewer_walls.walls.pop_back();
  EXPECT_THROW(engine::World(fewer_walls).restore_state(bytes), engine::DefinitionError);
  engine::WorldDef other_step = def;
  other_step.time_step_s = 0.5 * saved.time_step_s();
  EXPECT_THROW(engine::World(other_step).restore_state(bytes), engine::DefinitionError);

  // And the bytes themselves were fine.
  target.restore_state(bytes);
  EXPECT_EQ(target.state_hash(), saved.state_hash());
}

}  // namespace
}  // namespace repose::test
