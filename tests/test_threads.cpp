// Threads and renumbering: a world's trajectory is bit-identical for any number of threads (the
// per-particle sums keep one order, world.hpp), also when the count changes during a run, and the
// renumbering at each rebuild carries the contact histories over with the bodies swapped.
#include <gtest/gtest.h>

#include "engine/world.hpp"
#include "engine_scenes.hpp"

namespace repose::test {
namespace {

TEST(Threads, TrajectoryIsBitIdenticalForAnyNumberOfThreads) {
  const engine::WorldDef def = busy_box();
  constexpr std::int64_t kSteps = 1500;
  engine::World one(def);
  one.run(kSteps);
  const Snapshot reference = snapshot(one);
  // The run did what the test is about.
  ASSERT_GT(one.neighbor_rebuilds(), 5);
  ASSERT_LT(reference.particles, def.particles.size()) << "no particle was deleted";
  ASSERT_GT(reference.contacts, 300u);
  for (int threads : {2, 3, 4}) {
    engine::World w(def);
    w.set_threads(threads);
    EXPECT_EQ(w.threads(), threads);
    w.run(kSteps);
    expect_same(reference, snapshot(w), std::to_string(threads) + " threads");
  }
  // Changing the count between steps changes nothing either.
  engine::World changing(def);
  for (std::int64_t s = 0; s < kSteps; s += 100) {
    changing.set_threads(1 + static_cast<int>((s / 100) % 3));
    changing.run(100);
  }
  expect_same(reference, snapshot(changing), "threads changing every 100 steps");
  EXPECT_THROW(changing.set_threads(0), engine::DefinitionError);
}

TEST(NeighborList, RenumberingKeepsHistoriesWithTheBodiesSwapped) {
  // Rows 0..2; entries (0,1), (0,2), (1,2) with distinct histories.
  engine::BasicWorld<engine::LinearRollingVdw>::List list;
  list.offsets = {0, 2, 3, 3};
  list.partner = {1, 2, 2};
  list.history = {{1.0, 10.0}, {2.0, 20.0}, {3.0, 30.0}};
  // Old particle 0 becomes 2, 1 becomes 0, 2 becomes 1.
  list.permute({2, 0, 1}, true);
  // New pairs: (2,0) -> (0,2) swapped; (2,1) -> (1,2) swapped; (0,1) kept in order.
  ASSERT_EQ(list.offsets, (std::vector<std::uint32_t>{0, 2, 3, 3}));
  ASSERT_EQ(list.partner, (std::vector<std::uint32_t>{1, 2, 2}));
  // Row 0: (0,1) was old (1,2): kept as it was; (0,2) was old (0,1), swapped.
  EXPECT_EQ(list.history[0].shear_force_n, 3.0);
  EXPECT_EQ(list.history[0].rolling_moment_n_m, 30.0);
  EXPECT_EQ(list.history[1].shear_force_n, 1.0);         // F_s along t on body 2 is unchanged
  EXPECT_EQ(list.history[1].rolling_moment_n_m, -10.0);  // the moment on body 1 changes sign
  // Row 1: (1,2) was old (0,2), swapped.
  EXPECT_EQ(list.history[2].shear_force_n, 2.0);
  EXPECT_EQ(list.history[2].rolling_moment_n_m, -20.0);

  // A wall list: rows move, partners (walls) stay.
  engine::BasicWorld<engine::LinearRollingVdw>::List walls;
  walls.offsets = {0, 1, 1, 3};
  walls.partner = {0, 0, 1};
  walls.history = {{1.0, 1.0}, {2.0, 2.0}, {3.0, 3.0}};
  walls.permute({2, 0, 1}, false);
  EXPECT_EQ(walls.offsets, (std::vector<std::uint32_t>{0, 0, 2, 3}));
  EXPECT_EQ(walls.partner, (std::vector<std::uint32_t>{0, 1, 0}));
  EXPECT_EQ(walls.history[0].shear_force_n, 2.0);
  EXPECT_EQ(walls.history[2].rolling_moment_n_m, 1.0);
}

}  // namespace
}  // namespace repose::test
