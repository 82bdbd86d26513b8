// The vector paths (engine/vector_path.hpp, issue 23): the batched contact law gives, lane for
// lane, the bits of the one-pair law, and a world gives the same trajectory on every path, for any
// number of threads, also when the path changes during a run.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <memory>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/laws/linear_rolling_vdw.hpp"
#include "engine/vector_path.hpp"
#include "engine/world.hpp"
#include "engine_scenes.hpp"

namespace repose::test {
namespace {

using engine::VectorPath;

std::vector<VectorPath> supported_paths() {
  std::vector<VectorPath> out;
  for (VectorPath p : engine::kVectorPaths) {
    if (engine::vector_path_supported(p)) out.push_back(p);
  }
  return out;
}

TEST(VectorPath, NamesParseAndTheBestIsSupported) {
  for (VectorPath p : engine::kVectorPaths) {
    EXPECT_EQ(engine::parse_vector_path(engine::to_string(p)), p);
  }
  EXPECT_FALSE(engine::parse_vector_path("avx"));
  EXPECT_TRUE(engine::vector_path_supported(VectorPath::scalar));
  EXPECT_TRUE(engine::vector_path_supported(engine::best_vector_path()));
}

// Pairs of every kind, in one list: far apart (out of range), within the van der Waals cutoff,
// exactly touching, overlapping and sliding or rolling at the limits, centres coinciding, and a
// position that is not a number; and the reference, one pair at a time (particle_contact), which
// each path's batches must give bit for bit.
class Batch : public ::testing::Test {
 protected:
  void SetUp() override {
    law = std::make_unique<engine::LinearRollingVdw>(every_part_of_the_law());

    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const auto add = [&](Vec x, double r) { add_random_disk(p, x, r, rng); };
    // Particle 0 at the origin; its partners at chosen gaps (metres, negative: overlap).
    const double r = 1e-4;
    add(Vec(0, 0), r);
    const std::vector<double> gaps = {1e-3, 3e-5, 1.5e-5, 1e-9, 0.0, -1e-7, -2e-6, -5e-6, -1e-5};
    for (double gap : gaps) {
      const double angle = 3.141592653589793 * unit(rng);
      add((2 * r + gap) * Vec(std::cos(angle), std::sin(angle)), r);
    }
    add(Vec(0, 0), r);  // centres coincide with particle 0
    const double nan = std::numeric_limits<double>::quiet_NaN();
    add(Vec(nan, 0), r);
    // Touching particle 0 with a spin and a velocity that are not numbers, of either sign: the
    // forces are not a number, and their signs must be those of the scalar sums (x - y, not
    // x + (-y)).
    add(Vec(2 * r - 1e-6, 0), r);
    p.angular_velocity.back() = nan;
    add(Vec(0, 2 * r - 1e-6), r);
    p.velocity.back() = Vec(-nan, 0);
    // Random pairs among a cluster, to fill batches of every length.
    for (int k = 0; k < 120; ++k)
      add(Vec(6e-4 * unit(rng), 6e-4 * unit(rng)), r * (1 + 0.5 * unit(rng)));

    const auto n = static_cast<std::uint32_t>(p.position.size());
    for (std::uint32_t j = 1; j < n; ++j) row.push_back(0), partner.push_back(j);
    // Enough entries for batches of every length, 1 + 2 + ... + 64 = 2080.
    for (std::uint32_t i = 14; i < n && row.size() < 2100; ++i) {
      for (std::uint32_t j = i + 1; j < n && row.size() < 2100; ++j)
        row.push_back(i), partner.push_back(j);
    }
    ASSERT_GE(row.size(), 2080u);
    entries = row.size();
    table.resize(entries);
    start.resize(entries);
    for (std::size_t e = 0; e < entries; ++e) {
      table.set(e, law->particle_pair(p, row[e], partner[e]));
      // Springs beyond their limits too, so that the caps act.
      start[e] = {1e-3 * unit(rng), 1e-7 * unit(rng)};
    }

    // The reference: one pair at a time.
    expected.resize(entries);
    active.resize(entries);
    expected_history = start;
    for (std::size_t e = 0; e < entries; ++e) {
      const Vec branch = p.position[partner[e]] - p.position[row[e]];
      active[e] = law->particle_contact(table[e], branch, p, row[e], partner[e], dt,
                                        expected_history[e], expected[e]);
    }
    ASSERT_GT(std::count(active.begin(), active.end(), true), 20);
    std::set<std::uint64_t> nan_signs;  // the sign bits of the active not-a-number forces
    for (std::size_t e = 0; e < entries; ++e) {
      for (double v : {expected[e].force_on_2.x(), expected[e].force_on_2.y()}) {
        if (active[e] && std::isnan(v)) nan_signs.insert(std::bit_cast<std::uint64_t>(v) >> 63);
      }
    }
    ASSERT_EQ(nan_signs.size(), 2u) << "not-a-number forces of both signs";
    ASSERT_GT(std::count(active.begin(), active.end(), false), 5);
  }

  std::unique_ptr<engine::LinearRollingVdw> law;
  engine::Particles p;
  std::vector<std::uint32_t> row, partner;  // the list: entry e is the pair row[e], partner[e]
  std::size_t entries = 0;
  engine::LinearPairTable table;
  std::vector<engine::LinearRollingVdwHistory> start;  // the springs before the step
  const double dt = 1e-6;
  // One pair at a time: the forces, whether each pair interacts, the springs after the step.
  std::vector<engine::ContactForce> expected;
  std::vector<bool> active;
  std::vector<engine::LinearRollingVdwHistory> expected_history;
};

// Batches of every length on every path, with and without asking the cache for entries ahead
// (which points past the arrays' ends near the list's end).
TEST_F(Batch, GivesTheBitsOfOnePairAtATime) {
  for (VectorPath path : supported_paths()) {
    if (path == VectorPath::scalar) continue;
    for (const bool prefetch : {false, true}) {
      // Batches of lengths 1, 2, ..., 64 (tails of every width), one after another.
      std::vector<engine::LinearRollingVdwHistory> history = start;
      std::uint32_t first = 0;
      std::size_t passed_over = 0;
      for (std::uint32_t length = 1; first < entries; length = length % 64 + 1) {
        engine::ContactLanes lanes;
        lanes.prefetch = prefetch;
        lanes.count = std::min<std::uint32_t>(length, static_cast<std::uint32_t>(entries) - first);
        lanes.body_1 = row.data() + first;
        lanes.partner = partner.data() + first;
        law->particle_contacts(table, first, p, dt, history.data(), path, lanes);
        // No bit at or past the batch's end (the sums would read entries beyond it).
        EXPECT_TRUE(lanes.count == 64 || (lanes.in_range >> lanes.count) == 0)
            << engine::to_string(path) << " batch at " << first;
        passed_over += whole_vectors_out_of_range(active, first, lanes.count);
        for (std::uint32_t k = 0; k < lanes.count; ++k) {
          const std::size_t e = first + k;
          const std::string what = std::string(engine::to_string(path)) +
                                   (prefetch ? " (prefetch)" : "") + " entry " + std::to_string(e);
          expect_lane(lanes, k, active[e], expected[e], expected_history[e], history[e], what);
        }
        first += lanes.count;
      }
      EXPECT_GT(passed_over, 3u) << "whole vectors out of range";
    }
  }
}

// Every field of a pair, as bits (so that -0.0 and 0.0 differ).
std::vector<std::uint64_t> pair_bits(const engine::LinearRollingVdwPair& pc) {
  std::vector<std::uint64_t> out;
  for (double v :
       {pc.k.kn, pc.k.ks, pc.k.kr, pc.k.normal_dashpot, pc.k.shear_dashpot, pc.k.rolling_dashpot,
        pc.k.friction, pc.k.rolling_resistance, pc.radius_1_m, pc.radius_2_m, pc.radius_sum_m,
        pc.reach_m, pc.range_sq_m2, pc.effective_radius_m, pc.vdw_n_m2, pc.vdw_touching_n}) {
    out.push_back(std::bit_cast<std::uint64_t>(v));
  }
  return out;
}

// The table stores some fields and computes the others (the radius sum, range, Rbar, k_r): it
// gives back, bit for bit, the pairs that particle_pair and wall_pair made, of radii from 0.5 to
// 1.5 times the fixture's.
TEST_F(Batch, TheTableGivesBackEveryFieldOfItsPairs) {
  ASSERT_GT(law->reach_m(), 0);  // the range's reach is not a zero
  for (std::size_t e = 0; e < entries; ++e) {
    ASSERT_EQ(pair_bits(table[e]), pair_bits(law->particle_pair(p, row[e], partner[e])))
        << "entry " << e;
  }
  engine::LinearPairTable walls;
  walls.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) walls.set(i, law->wall_pair(p, i));
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_EQ(pair_bits(walls[i]), pair_bits(law->wall_pair(p, i))) << "wall entry " << i;
  }
}

// Friction, rolling resistance and reach are stored once per list: a pair of another material
// is refused, not silently given the list's.
TEST_F(Batch, TheTableRefusesAPairOfAnotherMaterial) {
  engine::LinearRollingVdwPair other = law->particle_pair(p, row[1], partner[1]);
  other.k.friction *= 2;
  EXPECT_THROW(table.set(1, other), std::logic_error);
  other = law->particle_pair(p, row[1], partner[1]);
  other.reach_m = 0;
  EXPECT_THROW(table.set(1, other), std::logic_error);
}

// A skipped lane (its partner at or beyond the limit) keeps its history and reads nothing of its
// partner, and the others of its vector are evaluated as without skips.
TEST_F(Batch, SkippedLanesKeepTheirHistoryAndReadNothingOfTheirPartner) {
  for (VectorPath path : supported_paths()) {
    if (path == VectorPath::scalar) continue;
    for (const bool prefetch : {false, true}) {
      // Entries 0..63 are row 0's, partners 1..64; those from 30 on are set past the end of the
      // particles (a kernel that read them would read out of bounds), and the limit is 30: lanes
      // 0-28 are evaluated and the rest skipped, so a vector of every width holds both. Batches of
      // 64 (whole vectors) and 31 (a tail).
      for (const std::uint32_t count : {64u, 31u}) {
        std::vector<std::uint32_t> limited(partner.begin(), partner.begin() + count);
        for (std::uint32_t& j : limited) j = j >= 30 ? 0xfffffffeu : j;
        std::vector<engine::LinearRollingVdwHistory> kept = start;
        engine::ContactLanes lanes;
        lanes.prefetch = prefetch;
        lanes.count = count;
        lanes.body_1 = row.data();
        lanes.partner = limited.data();
        lanes.partner_limit = 30;
        law->particle_contacts(table, 0, p, dt, kept.data(), path, lanes);
        std::uint32_t skipped = 0;
        for (std::uint32_t k = 0; k < lanes.count; ++k) {
          const std::string what = std::string(engine::to_string(path)) +
                                   (prefetch ? " (prefetch)" : "") + " batch of " +
                                   std::to_string(count) + ", lane " + std::to_string(k);
          const bool skip = limited[k] >= lanes.partner_limit;
          skipped += skip ? 1 : 0;
          const engine::LinearRollingVdwHistory& want = skip ? start[k] : expected_history[k];
          expect_bits(want.shear_force_n, kept[k].shear_force_n, what + " shear");
          expect_bits(want.rolling_moment_n_m, kept[k].rolling_moment_n_m, what + " rolling");
          if (skip) continue;
          EXPECT_EQ(active[k], ((lanes.in_range >> k) & 1) != 0) << what << " in range";
          if (!active[k]) continue;
          const engine::ContactForce& x = expected[k];
          expect_bits(x.force_on_2.x(), lanes.force_xy[2 * k], what + " x");
          expect_bits(x.force_on_2.y(), lanes.force_xy[2 * k + 1], what + " y");
          expect_bits(x.torque_1, lanes.torque_1[k], what + " torque 1");
          expect_bits(x.torque_2, lanes.torque_2[k], what + " torque 2");
        }
        EXPECT_EQ(skipped, count - 29);
      }
    }
  }
}

// A world large enough for the force pass to prefetch (BasicWorld::kPrefetchFromParticles): on
// the best path, with one thread and with two, it moves its disks as the scalar path, which does
// not prefetch.
TEST(VectorPath, AWorldLargeEnoughToPrefetchMovesAsTheScalarPath) {
  engine::WorldDef def = busy_box();
  def.walls.clear();
  add_box(def, 0.32, 0.32);
  def.deletion_height_m.reset();
  // Close and fast, so that many touch within the few steps.
  def.particles = random_disks(64000, 0.5e-3, 0.6e-3, 0.32, 0.32, 3.0, 17);
  ASSERT_GE(def.particles.size(),
            engine::BasicWorld<engine::LinearRollingVdw>::kPrefetchFromParticles);
  constexpr std::int64_t kSteps = 30;
  engine::World reference_world(def);
  reference_world.set_vector_path(VectorPath::scalar);
  reference_world.run(kSteps);
  const Snapshot reference = snapshot(reference_world);
  ASSERT_GT(reference.contacts, 1000u) << reference.contacts;
  for (const int threads : {1, 2}) {
    engine::World w(def);
    w.set_vector_path(engine::best_vector_path());
    w.set_threads(threads);
    w.run(kSteps);
    expect_same(reference, snapshot(w),
                std::string(engine::to_string(engine::best_vector_path())) + ", " +
                    std::to_string(threads) + " threads");
  }
}

// The settling box (rebuilds, renumbering, deletions, walls, van der Waals, rolling): the same
// trajectory on every path, with one thread and with three; with van der Waals and without (where
// the batch loop skips its division).
class EveryPath : public ::testing::TestWithParam<bool> {};

TEST_P(EveryPath, GivesTheSameTrajectory) {
  engine::WorldDef def = busy_box();
  if (!GetParam()) def.contact.hamaker_j = 0;
  constexpr std::int64_t kSteps = 1500;
  engine::World reference_world(def);
  reference_world.set_vector_path(VectorPath::scalar);
  EXPECT_EQ(reference_world.vector_path(), VectorPath::scalar);
  reference_world.run(kSteps);
  const Snapshot reference = snapshot(reference_world);
  ASSERT_GT(reference_world.neighbor_rebuilds(), 5);
  ASSERT_GT(reference.contacts, 300u);
  for (VectorPath path : supported_paths()) {
    for (int threads : {1, 3}) {
      engine::World w(def);
      w.set_vector_path(path);
      EXPECT_EQ(w.vector_path(), path);
      w.set_threads(threads);
      w.run(kSteps);
      expect_same(
          reference, snapshot(w),
          std::string(engine::to_string(path)) + ", " + std::to_string(threads) + " threads");
    }
  }
  // Changing the path between steps changes nothing either.
  engine::World changing(def);
  const std::vector<VectorPath> paths = supported_paths();
  for (std::int64_t s = 0; s < kSteps; s += 100) {
    changing.set_vector_path(paths[static_cast<std::size_t>(s / 100) % paths.size()]);
    changing.run(100);
  }
  expect_same(reference, snapshot(changing), "path changing every 100 steps");
}

INSTANTIATE_TEST_SUITE_P(VectorPath, EveryPath, ::testing::Values(true, false),
                         [](const ::testing::TestParamInfo<bool>& param) {
                           return param.param ? "WithVanDerWaals" : "WithoutVanDerWaals";
                         });

// The particles' own work many disks at once (engine/particle_lanes.hpp: the kick and drift, and
// the finish after the walls), with Cundall's local damping and global damping of the motion
// switched on: the same trajectory on every path, with one thread and with three. The count is
// not a multiple of any vector's lanes, so that the drift's last vector is partly empty (the
// finish's ranges, between two batches, are of every length).
// Each world is created on its path (REPOSE_VECTOR_PATH), so that the forces at t = 0 (the finish
// without the kick, the damping acting on the initial velocities) are compared too; gravity is
// tilted, so that both of its components enter the finish.
TEST(VectorPath, DampedMotionGivesTheSameTrajectoryOnEveryPath) {
  engine::WorldDef def = busy_box();
  def.gravity = Vec(40, -300);
  def.damping.local = 0.3;
  def.damping.global_rate_per_s = 20;
  def.particles = random_disks(1203, 0.3e-3, 0.6e-3, 0.035, 0.06, 0.2, 17);
  constexpr std::int64_t kSteps = 1500;
  const char* before = std::getenv("REPOSE_VECTOR_PATH");
  const std::string saved = before ? before : "";
  const auto world_on = [&def](VectorPath path) {
    ::setenv("REPOSE_VECTOR_PATH", engine::to_string(path), 1);
    auto w = std::make_unique<engine::World>(def);
    EXPECT_EQ(w->vector_path(), path);
    return w;
  };
  const std::unique_ptr<engine::World> reference_world = world_on(VectorPath::scalar);
  ASSERT_NE(reference_world->particle_count() % 8, 0u);
  reference_world->run(kSteps);
  const Snapshot reference = snapshot(*reference_world);
  ASSERT_GT(reference.contacts, 200u);
  for (VectorPath path : supported_paths()) {
    for (int threads : {1, 3}) {
      const std::unique_ptr<engine::World> w = world_on(path);
      w->set_threads(threads);
      w->run(kSteps);
      expect_same(
          reference, snapshot(*w),
          std::string(engine::to_string(path)) + ", " + std::to_string(threads) + " threads");
    }
  }
  if (before) {
    ::setenv("REPOSE_VECTOR_PATH", saved.c_str(), 1);
  } else {
    ::unsetenv("REPOSE_VECTOR_PATH");
  }
  // Without the damping the trajectory differs (the test sees the damping).
  def.damping = {};
  engine::World undamped(def);
  undamped.run(kSteps);
  EXPECT_NE(undamped.state_hash(), reference.hash);
}

TEST(VectorPath, AForcedPathIsReadFromTheEnvironmentAndCheckedAgainstTheCpu) {
  const char* before = std::getenv("REPOSE_VECTOR_PATH");
  const std::string saved = before ? before : "";
  ::setenv("REPOSE_VECTOR_PATH", "scalar", 1);
  EXPECT_EQ(engine::default_vector_path(), VectorPath::scalar);
  EXPECT_EQ(engine::World(busy_box()).vector_path(), VectorPath::scalar);
  ::setenv("REPOSE_VECTOR_PATH", "avx", 1);
  try {
    engine::default_vector_path();
    ADD_FAILURE() << "an unknown path was accepted";
  } catch (const engine::DefinitionError& e) {
    EXPECT_EQ(e.field(), "REPOSE_VECTOR_PATH");
    EXPECT_NE(std::string(e.what()).find("scalar, sse2, avx2 or avx512"), std::string::npos);
  }
  ::unsetenv("REPOSE_VECTOR_PATH");
  EXPECT_EQ(engine::default_vector_path(), engine::best_vector_path());
  for (VectorPath p : engine::kVectorPaths) {
    if (engine::vector_path_supported(p)) continue;
    engine::World w(busy_box());
    EXPECT_THROW(w.set_vector_path(p), engine::DefinitionError) << engine::to_string(p);
  }
  if (before) ::setenv("REPOSE_VECTOR_PATH", saved.c_str(), 1);
}

// A law without a batch loop takes the scalar path whatever is asked.
TEST(VectorPath, HertzMindlinStaysScalar) {
  engine::WorldDef def = busy_box();
  def.mass_model = engine::MassModel::sphere;
  def.contact.law = engine::ContactLawKind::hertz_mindlin;
  def.contact.hamaker_j = 0;
  engine::HertzMindlinDef& h = def.contact.hertz_mindlin;
  h.youngs_modulus_pa = 1e6;
  h.poisson_ratio = 0.3;
  h.wall_youngs_modulus_pa = 1e6;
  h.wall_poisson_ratio = 0.3;
  h.restitution = 0.5;
  engine::World w(def);
  w.set_vector_path(engine::best_vector_path());
  EXPECT_EQ(w.vector_path(), VectorPath::scalar);
}

}  // namespace
}  // namespace repose::test
