// Threads and renumbering: a world's trajectory is bit-identical for any number of threads (the
// per-particle sums keep one order, world.hpp), also when the count changes during a run, and the
// renumbering at each rebuild carries the contact histories over with the bodies swapped.
#include <gtest/gtest.h>

#include "engine/neighbor_list.hpp"
#include "engine_scenes.hpp"

namespace repose::test {
namespace {

// 1,200 polydisperse disks falling onto a floor is open at one end (some fall off its
// end and are deleted), with a wall sweeping through the pile: rebuilds, renumbering, deletions,
// wall contacts, van der Waals and rolling resistance all happen within the run.
engine::WorldDef busy_box() {
  engine::WorldDef def = bare_world();
  // Strong gravity and soft contacts (a longer step), so that the pile forms within a few
  // thousand steps.
  def.gravity = Vec(0, -300);
  def.contact.effective_modulus_pa = 1e5;
  def.contact.normal_damping_ratio = 0.3;
  def.contact.friction = 0.5;
  def.contact.wall_friction = 0.4;
  def.contact.rolling_resistance = 0.2;
  def.contact.wall_rolling_resistance = 0.1;
  def.contact.rolling_damping_ratio = 0.3;
  def.contact.hamaker_j = 6.5e-20;
  def.walls.push_back({"floor", Vec(0, 0), Vec(0.03, 0), Vec(0, 0)});
  def.walls.push_back({"left", Vec(0, 0.06), Vec(0, 0), Vec(0, 0)});
  def.walls.push_back({"sweeper", Vec(0.04, 0.0), Vec(0.04, 0.06), Vec(-0.3, 0)});
  def.deletion_height_m = -2e-3;
  def.particles = random_disks(1200, 0.3e-3, 0.6e-3, 0.035, 0.06, 0.2, 17);
  return def;
}

struct Snapshot {
  std::uint64_t hash;
  double elastic_j;
  std::size_t contacts, particles;
  std::vector<Vec> wall_force;
};

Snapshot snapshot(const engine::World& w) {
  const engine::Observables o = w.observe();
  return {w.state_hash(), o.elastic_energy_j, o.contact_count, o.particle_count, w.wall_forces()};
}

void expect_same(const Snapshot& a, const Snapshot& b, const std::string& what) {
  EXPECT_EQ(a.hash, b.hash) << what;
  EXPECT_EQ(a.elastic_j, b.elastic_j) << what;  // exact: same sums in the same order
  EXPECT_EQ(a.contacts, b.contacts) << what;
  EXPECT_EQ(a.particles, b.particles) << what;
  ASSERT_EQ(a.wall_force.size(), b.wall_force.size());
  for (std::size_t k = 0; k < a.wall_force.size(); ++k) {
    EXPECT_EQ(a.wall_force[k].x(), b.wall_force[k].x()) << what << " wall " << k;
    EXPECT_EQ(a.wall_force[k].y(), b.wall_force[k].y()) << what << " wall " << k;
  }
}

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
  engine::NeighborList list;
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
  engine::NeighborList walls;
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
