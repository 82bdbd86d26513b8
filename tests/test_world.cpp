// Verifications 6-9 and definition checks: Newton's third law, settling, neighbour search against
// brute force, determinism, the time-step limit and refused definitions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "engine/time_step.hpp"
#include "engine_scenes.hpp"

namespace repose::test {
namespace {

engine::WorldDef settling_box(unsigned seed) {
  engine::WorldDef def = bare_world();
  def.gravity = Vec(0, -9.81);
  def.contact.normal_damping_ratio = 0.3;
  def.contact.friction = 0.5;
  def.contact.wall_friction = 0.5;
  def.contact.rolling_resistance = 0.1;
  def.contact.wall_rolling_resistance = 0.1;
  def.contact.hamaker_j = 6.5e-20;
  add_box(def, 20e-3, 40e-3);
  def.particles = random_disks(150, 0.4e-3, 0.8e-3, 20e-3, 40e-3, 0.05, seed);
  return def;
}

TEST(World, ContactForcesObeyNewtonsThirdLawAndAPileComesToRest) {
  engine::WorldDef def = settling_box(3);
  def.damping.local = 0.2;
  // Frictionless side walls, so that the floor carries the whole weight (no Janssen effect).
  def.contact.wall_friction = 0;
  def.contact.wall_rolling_resistance = 0;
  engine::World world(def);
  std::size_t checks = 0;
  while (world.time_s() < 0.3) {
    world.run(500);
    Vec sum = Vec::Zero();
    double scale = 0;
    for (const Vec& f : world.particles().contact_force) {
      sum += f;
      scale += f.norm();
    }
    for (const Vec& f : world.wall_forces()) {
      sum += f;
      scale += f.norm();
    }
    if (scale > 0) {
      EXPECT_LT(sum.norm(), 1e-12 * scale);
      ++checks;
    }
  }
  EXPECT_GT(checks, 10u);
  const engine::Observables o = world.observe();
  EXPECT_EQ(o.particle_count, def.particles.size());
  EXPECT_GT(o.contact_count, o.particle_count);  // a packed pile
  // At rest: kinetic energy below 1e-6 of the pile's weight times the smallest radius.
  double weight = 0;
  for (double m : world.particles().mass) weight += m * 9.81;
  EXPECT_LT(o.kinetic_j(), 1e-6 * weight * 0.4e-3);
  // The floor carries the weight of the pile.
  EXPECT_NEAR(world.wall_forces()[0].y(), -weight, 1e-3 * weight);
}

// Brute force: every pair within interaction range must be in the Verlet list, and the touching
// pairs must be exactly the world's contacts.
void expect_lists_complete(const engine::World& world) {
  const auto& x = world.particles().position;
  const auto& r = world.particles().radius;
  const auto& list = world.of_law<engine::LinearRollingVdw>().neighbor_pairs();
  std::set<std::pair<std::uint32_t, std::uint32_t>> listed, touching_brute, touching_world;
  for (std::uint32_t i = 0; i < list.rows(); ++i) {
    for (std::uint32_t e = list.offsets[i]; e < list.offsets[i + 1]; ++e) {
      listed.insert({i, list.partner[e]});
    }
  }
  for (std::uint32_t i = 0; i < x.size(); ++i) {
    for (std::uint32_t j = i + 1; j < x.size(); ++j) {
      const double dist = (x[j] - x[i]).norm();
      if (dist < r[i] + r[j] + world.interaction_reach_m()) {
        EXPECT_TRUE(listed.count({i, j})) << "missing pair " << i << " " << j;
      }
      if (dist < r[i] + r[j]) touching_brute.insert({i, j});
    }
  }
  for (const engine::ContactRecord& c : world.contacts()) {
    if (c.other >= 0) touching_world.insert({static_cast<std::uint32_t>(c.other), c.particle});
  }
  EXPECT_EQ(touching_brute, touching_world);
}

TEST(NeighborSearch, FindsTheSameContactsAsBruteForceOnPolydispersePackings) {
  for (unsigned seed : {1u, 2u, 3u}) {
    engine::WorldDef def = bare_world();
    def.contact.hamaker_j = 6.5e-20;
    def.contact.vdw_cutoff_m = 20e-6;  // a long reach, to test that pairs across gaps are listed
    add_box(def, 30e-3, 30e-3);
    // Radius ratio 5:1, dense and moving fast.
    def.particles = random_disks(400, 0.2e-3, 1.0e-3, 30e-3, 30e-3, 1.0, seed);
    ASSERT_GT(def.particles.size(), 150u);
    engine::World world(def);
    const std::int64_t rebuilds_at_start = world.neighbor_rebuilds();
    for (int block = 0; block < 20; ++block) {
      world.run(97);
      expect_lists_complete(world);
    }
    EXPECT_GT(world.neighbor_rebuilds(), rebuilds_at_start) << "the test must cross rebuilds";
    EXPECT_LT(world.neighbor_rebuilds(), world.step_count()) << "lists must be reused";
  }
}

// Disks absurdly far away (1e300 m: a run gone wrong, or a restored checkpoint of finite but wild
// values) must not overflow the grid's cell indices (UBSan checks the conversions in CI), and the
// lists must still hold every pair: the far disks put every other disk into one clamped cell.
TEST(NeighborSearch, DisksFarAwayLeaveTheListsComplete) {
  engine::WorldDef def = settling_box(5);
  for (const Vec& far : {Vec(1e300, 0), Vec(-1e300, 1e300), Vec(0, -1e300)}) {
    def.particles.push_back(particle(far, 0.5e-3));
  }
  engine::World world(def);
  for (int block = 0; block < 5; ++block) {
    world.run(200);
    expect_lists_complete(world);
  }
  EXPECT_EQ(world.particle_count(), def.particles.size());
}

TEST(World, SameDefinitionGivesBitIdenticalState) {
  const engine::WorldDef def = settling_box(5);
  engine::World a(def), b(def);
  a.run(3000);
  b.run(3000);
  EXPECT_EQ(a.state_hash(), b.state_hash());
  engine::World c(settling_box(6));
  c.run(3000);
  EXPECT_NE(a.state_hash(), c.state_hash());
}

TEST(World, DeletesParticlesBelowTheDeletionHeightAndKeepsTheRest) {
  engine::WorldDef def = bare_world();
  def.gravity = Vec(0, -9.81);
  def.deletion_height_m = -1e-3;
  def.particles = {particle(Vec(0, 0), 1e-4), particle(Vec(1e-3, 0), 1e-4, Vec(0, 1.0)),
                   particle(Vec(2e-3, 0), 1e-4)};
  engine::World world(def);
  while (world.time_s() < 0.03) world.step();  // falls 4.4 mm without initial speed
  ASSERT_EQ(world.particle_count(), 1u);
  EXPECT_EQ(world.particles().id[0], 1u);
}

TEST(TimeStep, AStepAboveTheStabilityLimitIsRefused) {
  engine::WorldDef def = settling_box(1);
  const double limit = engine::stability_limit(def).time_step_s;
  ASSERT_GT(limit, 0);
  def.time_step_s = 1.01 * limit;
  try {
    engine::World world(def);
    FAIL() << "a step above the limit was accepted";
  } catch (const engine::DefinitionError& e) {
    EXPECT_EQ(e.field(), "time_step_s");
    EXPECT_NE(std::string(e.what()).find("stability limit"), std::string::npos) << e.what();
  }
  def.time_step_s = 0.99 * limit;
  EXPECT_NO_THROW(engine::World{def});
  def.time_step_s = 0;
  EXPECT_DOUBLE_EQ(engine::World(def).time_step_s(), def.time_step_safety * limit);
}

TEST(TimeStep, ShortContactsAreResolvedOrRefused) {
  // One disk of radius R on a plate: kn = 2 R t E / R = 2 t E against the wall (m_eff = m) and
  // t E against an equal disk (m_eff = m/2), so both give omega_n^2 = 2 t E / m, and
  // t_c = pi / (omega_n sqrt(1 - beta^2)) for the damped linear spring.
  engine::WorldDef def = bare_world();
  def.walls.push_back({"plate", Vec(-1, 0), Vec(1, 0), Vec(0, 0)});
  def.particles = {particle(Vec(0, 1), 1e-3)};
  const double r = 1e-3;
  const double m = def.particles[0].density_kg_m3 * std::numbers::pi * r * r * def.thickness_m;
  const double beta = def.contact.normal_damping_ratio;
  const double omega = std::sqrt(2 * def.thickness_m * def.contact.effective_modulus_pa / m);
  const double t_c = std::numbers::pi / (omega * std::sqrt(1 - beta * beta));
  EXPECT_NEAR(engine::shortest_contact_duration(def).duration_s, t_c, 1e-12 * t_c);

  // The automatic step resolves it by t_c / dt steps: one more than that is refused, naming the
  // safety factor that set the step; one fewer is accepted.
  const double dt = engine::World(def).time_step_s();
  def.min_steps_per_contact = t_c / dt + 1;
  try {
    engine::World world(def);
    FAIL() << "an unresolved contact was accepted";
  } catch (const engine::DefinitionError& e) {
    EXPECT_EQ(e.field(), "time_step_safety");
    EXPECT_NE(std::string(e.what()).find("by only"), std::string::npos) << e.what();
  }
  def.min_steps_per_contact = t_c / dt - 1;
  EXPECT_NO_THROW(engine::World{def});
  // A given step of t_c / 12 against a minimum of 15 steps: refused, naming the step.
  def.time_step_s = t_c / 12;
  ASSERT_LT(def.time_step_s, engine::stability_limit(def).time_step_s);
  def.min_steps_per_contact = 15;
  try {
    engine::World world(def);
    FAIL() << "an unresolved contact was accepted";
  } catch (const engine::DefinitionError& e) {
    EXPECT_EQ(e.field(), "time_step_s");
  }
  def.min_steps_per_contact = 10;
  EXPECT_NO_THROW(engine::World{def});
}

TEST(TimeStep, LimitIsSqrtMassOverStiffnessOfTheStiffestMode) {
  // One disk, walls present: the wall shear mode ks (1/m + R^2/I) = 3 ks / m is the stiffest.
  engine::WorldDef def = bare_world();
  def.walls.push_back({"plate", Vec(-1, 0), Vec(1, 0), Vec(0, 0)});
  def.particles = {particle(Vec(0, 1), 1e-3)};
  const double m = engine::World(def).particles().mass[0];
  const double kn =
      2 * def.thickness_m * def.contact.effective_modulus_pa;  // A E / L = 2 R t E / R
  const double ks = kn / def.contact.stiffness_ratio;
  const double expected = std::sqrt(1.0 / std::max(kn / m, 3 * ks / m));
  EXPECT_NEAR(engine::stability_limit(def).time_step_s, expected, 1e-12 * expected);
}

TEST(Definitions, InvalidFieldsAreRefusedByName) {
  auto field_of = [](const engine::WorldDef& def) -> std::string {
    try {
      engine::World world(def);
    } catch (const engine::DefinitionError& e) {
      return e.field();
    }
    return "";
  };
  engine::WorldDef def = bare_world();
  def.particles = {particle(Vec(0, 0), 1e-3)};
  EXPECT_EQ(field_of(def), "");
  engine::WorldDef no_model = def;
  no_model.mass_model.reset();
  EXPECT_EQ(field_of(no_model), "mass_model");
  engine::WorldDef negative = def;
  negative.particles.push_back(particle(Vec(1, 0), -1e-3));
  EXPECT_EQ(field_of(negative), "particles[1].radius_m");
  engine::WorldDef friction = def;
  friction.contact.friction = -0.1;
  EXPECT_EQ(field_of(friction), "contact.friction");
  engine::WorldDef damping = def;
  damping.contact.normal_damping_ratio = 1.0;
  EXPECT_EQ(field_of(damping), "contact.normal_damping_ratio");
  engine::WorldDef wall = def;
  wall.walls.push_back({"w", Vec(0, 0), Vec(0, 0), Vec(0, 0)});
  EXPECT_EQ(field_of(wall), "walls[0]");
  engine::WorldDef modulus = def;
  modulus.contact.effective_modulus_pa = 0;
  EXPECT_EQ(field_of(modulus), "contact.effective_modulus_pa");
}

}  // namespace
}  // namespace repose::test
