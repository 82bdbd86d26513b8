// The particle-wall contacts of the linear law on the vector paths
// (LinearRollingVdw::wall_contacts, engine/laws/linear_wall_lanes_kernel.inc): lane for lane the
// bits of wall_contact with the wall's closest point, one contact at a time.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "engine/laws/linear_rolling_vdw.hpp"
#include "engine/vector_path.hpp"
#include "engine/wall.hpp"
#include "engine_scenes.hpp"

namespace repose::test {
namespace {

using engine::VectorPath;

// Contacts of every kind with three walls (a floor, a tilted segment moving as the lifted tube
// does, a short segment whose ends are the closest points): out of range, within the van der Waals
// cutoff, touching and sliding or rolling at the limits, past a segment's end, a centre on the
// wall (the wall's normal), a position or a spin that is not a number; and the reference, one
// contact at a time (wall_contact with the wall's closest point).
class WallLanes : public ::testing::Test {
 protected:
  void SetUp() override {
    engine::LinearRollingVdw::write_wall_geometry(walls, geometry);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const auto add = [&](Vec x, double r) { add_random_disk(p, x, r, rng); };
    const double r = 1e-4;
    // Above the floor at chosen gaps (metres, negative: overlap).
    for (double gap : {1e-3, 3e-5, 1.5e-5, 1e-9, 0.0, -1e-7, -2e-6, -5e-6, -1e-5}) {
      add(Vec(2e-4 * unit(rng), r + gap), r);
    }
    add(Vec(1e-4, 0), r);     // the centre on the floor (or within a rounding of it)
    add(Vec(-1e-3, 0), r);    // the centre at the floor's end a: the branch is 0, the wall's normal
    add(Vec(2e-4, 1e-4), r);  // the same at the tilted tube's end a
    add(Vec(-2.5e-4, 5e-4 + 1e-12), r);  // just above the ledge
    add(Vec(-1.5e-4, 5.5e-4), r);        // past the ledge's end b
    add(Vec(-3.5e-4, 4.9e-4), r);        // past its end a
    const double nan = std::numeric_limits<double>::quiet_NaN();
    add(Vec(nan, 1e-4), r);
    add(Vec(0, r - 1e-6), r);
    p.angular_velocity.back() = nan;
    add(Vec(1e-4, r - 1e-6), r);
    p.velocity.back() = Vec(-nan, 0);
    // Random particles near all three walls, to fill batches of every length.
    for (int k = 0; k < 700; ++k) add(Vec(5e-4 * unit(rng), 1e-3 * (0.5 + 0.5 * unit(rng))), r);

    // Each particle against every wall (wall list entries in particle order).
    for (std::uint32_t i = 0; i < p.position.size(); ++i) {
      for (std::uint32_t w = 0; w < walls.size(); ++w) particle.push_back(i), wall.push_back(w);
    }
    entries = particle.size();
    ASSERT_GE(entries, 2080u);  // batches of lengths 1 .. 64
    table.resize(entries);
    start.resize(entries);
    for (std::size_t e = 0; e < entries; ++e) {
      table.set(e, law.wall_pair(p, particle[e]));
      start[e] = {1e-3 * unit(rng), 1e-7 * unit(rng)};  // beyond the limits too
    }
    expected.resize(entries);
    active.resize(entries);
    expected_history = start;
    std::size_t touching = 0, apart = 0, out = 0;
    for (std::size_t e = 0; e < entries; ++e) {
      const engine::Wall& w = walls[wall[e]];
      const Vec x = p.position[particle[e]];
      active[e] = law.wall_contact(table[e], x - w.closest_point(x), w, p, particle[e], dt,
                                   expected_history[e], expected[e]);
      if (!active[e]) {
        ++out;
      } else if (expected_history[e].shear_force_n != 0) {
        ++touching;
      } else {
        ++apart;
      }
    }
    ASSERT_GT(touching, 20u);
    ASSERT_GT(apart, 5u);
    ASSERT_GT(out, 100u);
  }

  const engine::LinearRollingVdw law{every_part_of_the_law()};
  const std::vector<engine::Wall> walls = {
      {"floor", Vec(-1e-3, 0), Vec(1e-3, 0), Vec(0, 0)},
      {"tube", Vec(2e-4, 1e-4), Vec(3e-4, 9e-4), Vec(1e-3, 0.2)},
      {"ledge", Vec(-3e-4, 5e-4), Vec(-2e-4, 5e-4), Vec(0, 0)},
  };
  std::vector<double> geometry;
  engine::Particles p;
  std::vector<std::uint32_t> particle, wall;  // wall entry e joins particle[e] and wall[e]
  std::size_t entries = 0;
  engine::LinearPairTable table;
  std::vector<engine::LinearRollingVdwHistory> start;  // the springs before the step
  const double dt = 1e-6;
  std::vector<engine::ContactForce> expected;
  std::vector<bool> active;
  std::vector<engine::LinearRollingVdwHistory> expected_history;
};

// Batches of every length on every path.
TEST_F(WallLanes, GiveTheBitsOfOneContactAtATime) {
  for (VectorPath path : engine::kVectorPaths) {
    if (path == VectorPath::scalar || !engine::vector_path_supported(path)) continue;
    std::vector<engine::LinearRollingVdwHistory> history = start;
    std::uint32_t first = 0;
    std::size_t passed_over = 0;
    for (std::uint32_t length = 1; first < entries; length = length % 64 + 1) {
      engine::ContactLanes lanes;
      lanes.count = std::min<std::uint32_t>(length, static_cast<std::uint32_t>(entries) - first);
      lanes.body_1 = particle.data() + first;
      lanes.partner = wall.data() + first;
      law.wall_contacts(table, first, p, geometry.data(), dt, history.data(), path, lanes);
      EXPECT_TRUE(lanes.count == 64 || (lanes.in_range >> lanes.count) == 0)
          << engine::to_string(path) << " batch at " << first << ": bits past its end";
      passed_over += whole_vectors_out_of_range(active, first, lanes.count);
      for (std::uint32_t k = 0; k < lanes.count; ++k) {
        const std::size_t e = first + k;
        const std::string what =
            std::string(engine::to_string(path)) + " wall entry " + std::to_string(e);
        expect_lane(lanes, k, active[e], expected[e], expected_history[e], history[e], what);
      }
      first += lanes.count;
    }
    EXPECT_GT(passed_over, 3u) << "whole vectors out of range";
  }
}

}  // namespace
}  // namespace repose::test
