// Verification 2: without damping, friction or rolling resistance the contact law is conservative,
// and velocity Verlet keeps the total energy (kinetic + elastic) of a dense packing to 0.1 % over
// 1e5 steps. The no-tension spring has a kink at first touch, so every collision leaves an
// O((omega dt)^2) energy error that does not cancel; the errors random-walk. Measured drifts over
// 1e5 steps of this scene at 0.3 m/s: 0.09 % at safety 0.2 (the default), 0.11 % at 0.1, 0.02 % at
// 0.05; at 1 m/s, 1 % at 0.2. The test runs at 0.05 of the stability limit.
#include <gtest/gtest.h>

#include <algorithm>

#include "engine_scenes.hpp"

namespace repose::test {
namespace {

TEST(Energy, DenseElasticPackingConservesEnergy) {
  engine::WorldDef def = bare_world();
  const double width = 12e-3, height = 12e-3;
  add_box(def, width, height);
  def.particles = random_disks(36, 0.85e-3, 1.0e-3, width, height, 0.3, 11);
  def.time_step_safety = 0.05;
  ASSERT_EQ(def.particles.size(), 25u);  // a 5 x 5 jittered lattice: packing fraction ~ 0.5
  engine::World world(def);

  auto total = [&world] {
    const engine::Observables o = world.observe();
    return o.kinetic_j() + o.elastic_energy_j;
  };
  const double initial = total();
  double worst = 0;
  std::size_t contacts_seen = 0;
  for (int s = 0; s < 100000; ++s) {
    world.step();
    if (s % 100 == 0) {
      worst = std::max(worst, std::abs(total() - initial) / initial);
      contacts_seen += world.observe().contact_count;
    }
  }
  EXPECT_GT(contacts_seen, 200u) << "the packing must actually collide";
  // Drift over the run, and the largest excursion on the way (Verlet's bounded O(dt^2) error).
  EXPECT_LT(std::abs(total() - initial) / initial, 1e-3);
  EXPECT_LT(worst, 1e-3);
}

}  // namespace
}  // namespace repose::test
