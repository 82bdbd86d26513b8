// The blow-up guard's three tests on hand-made worlds: a particle faster than the limit, one
// outside the domain, and kinetic energy beyond twice what was available when the phase began
// (computed here from m g h and 1/2 m v^2 by hand); a world within all limits passes.
#include <gtest/gtest.h>

#include <numbers>

#include "study/aor/blowup_guard.hpp"

namespace repose::test {
namespace {

using engine::Vec;

engine::World one_disk(Vec position, Vec velocity) {
  engine::WorldDef def;
  def.mass_model = engine::MassModel::disk;
  def.thickness_m = 1e-3;
  engine::ParticleDef p;
  p.position = position;
  p.velocity = velocity;
  p.radius_m = 1e-3;
  p.density_kg_m3 = 1000;
  def.particles = {p};
  return engine::World(def);
}

study::BlowUpLimits limits() {
  return {/*max_speed_m_s=*/2.0, /*half_width_m=*/0.05, /*max_height_m=*/0.1,
          /*floor_height_m=*/-0.002, /*gravity_m_s2=*/9.81};
}

std::string failure(const study::BlowUpGuard& guard, const engine::World& world) {
  try {
    guard.check(world);
  } catch (const study::SimulationBlowUp& e) {
    EXPECT_EQ(e.step, world.step_count());
    return e.what();
  }
  return "";
}

TEST(BlowUpGuard, SpeedDomainAndEnergyLimits) {
  study::BlowUpGuard guard(limits());
  const engine::World calm = one_disk(Vec(0, 0.01), Vec(0.5, 0));
  guard.start_phase(calm, "settle", true);
  EXPECT_EQ(failure(guard, calm), "");

  const engine::World fast = one_disk(Vec(0, 0.01), Vec(0, -2.5));
  EXPECT_NE(failure(guard, fast).find("moves at 2.5 m/s, above solver.blowup_speed = 2 m/s"),
            std::string::npos)
      << failure(guard, fast);
  const engine::World outside = one_disk(Vec(0.06, 0.01), Vec(0, 0));
  EXPECT_NE(failure(guard, outside).find("left the test's domain"), std::string::npos);
  const engine::World high = one_disk(Vec(0, 0.11), Vec(0, 0));
  EXPECT_NE(failure(guard, high).find("left the test's domain"), std::string::npos);

  // Energy available in `calm`: 1/2 m 0.5^2 + m g (0.01 + 0.002). A speed v with
  // 1/2 m v^2 > 2 x that is a blow-up while no wall moves, and allowed while one does.
  const double m = 1000 * std::numbers::pi * 1e-6 * 1e-3;
  const double available = 0.5 * m * 0.25 + m * 9.81 * 0.012;
  EXPECT_NEAR(guard.available_energy_j(calm), available, 1e-12 * available);
  const double v_limit = std::sqrt(4 * available / m);  // 1/2 m v^2 = 2 x available
  ASSERT_LT(1.05 * v_limit, 2.0);                       // below the speed limit
  const engine::World hotter = one_disk(Vec(0, 0.01), Vec(1.05 * v_limit, 0));
  const engine::World warm = one_disk(Vec(0, 0.01), Vec(0.95 * v_limit, 0));
  EXPECT_NE(failure(guard, hotter).find("kinetic energy"), std::string::npos);
  EXPECT_NE(failure(guard, hotter).find("settle phase at step 0"), std::string::npos);
  EXPECT_EQ(failure(guard, warm), "");
  guard.start_phase(calm, "lift", false);
  EXPECT_EQ(failure(guard, hotter), "") << "walls moving: energy may come in";
}

}  // namespace
}  // namespace repose::test
