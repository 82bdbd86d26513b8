// Verifications 3 and 4: Coulomb friction and rolling resistance against rigid-body mechanics.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/laws/linear_rolling_vdw.hpp"
#include "engine/time_step.hpp"
#include "engine_scenes.hpp"

namespace repose::test {
namespace {

constexpr double kG = 9.81;
constexpr double kRadius = 1e-3;

// A disk resting on a long horizontal plate at its equilibrium overlap m g / kn.
engine::WorldDef disk_on_plate(Vec gravity, Vec velocity, double omega) {
  engine::WorldDef def = bare_world(engine::MassModel::disk);
  def.gravity = gravity;
  def.contact.normal_damping_ratio = 0.5;
  def.contact.shear_damping_ratio = 0.2;
  def.walls.push_back({"plate", Vec(-1, 0), Vec(1, 0), Vec(0, 0)});
  engine::ParticleDef p = particle(Vec(0, kRadius), kRadius, velocity);
  p.angular_velocity = omega;
  def.particles = {p};
  engine::World probe(def);
  const double kn = engine::spring_stiffness(def.contact, engine::MassModel::disk, def.thickness_m,
                                             kRadius, std::numeric_limits<double>::infinity())
                        .kn;
  def.particles[0].position.y() = kRadius + probe.particles().mass[0] * gravity.y() / kn;
  return def;
}

TEST(Friction, SlidingDiskDeceleratesAtMuGThenRollsAtTwoThirdsOfItsSpeed) {
  const double mu = 0.3, v0 = 0.1;
  engine::WorldDef def = disk_on_plate(Vec(0, -kG), Vec(v0, 0), 0.0);
  def.contact.wall_friction = mu;
  engine::World world(def);
  // Sliding lasts t_s = v0 / (3 mu g) for a disk (I = m R^2 / 2).
  const double t_slide = v0 / (3 * mu * kG);
  while (world.time_s() < 0.5 * t_slide) world.step();
  const double v_mid = world.particles().velocity[0].x();
  EXPECT_NEAR(v_mid, v0 - mu * kG * world.time_s(), 0.01 * (mu * kG * world.time_s()));
  while (world.time_s() < 3 * t_slide) world.step();
  EXPECT_NEAR(world.particles().velocity[0].x(), 2.0 / 3.0 * v0, 0.01 * 2.0 / 3.0 * v0);
  // Rolling without slip: v + omega R = 0.
  EXPECT_NEAR(world.particles().velocity[0].x() + world.particles().angular_velocity[0] * kRadius,
              0.0, 1e-3 * v0);
}

// A disk on an incline of angle theta (gravity tilted instead of the plate), ample friction.
double incline_travel(double mu_r, double tan_theta, double duration_s) {
  return travel_on_plate(disk_on_plate(incline_gravity(kG, tan_theta), Vec(0, 0), 0.0), mu_r,
                         duration_s);
}

TEST(RollingResistance, DiskHoldsOnAnInclineBelowTheThresholdAndRollsAboveIt) {
  const double mu_r = 0.3, duration = 0.1;
  const double below = incline_travel(mu_r, 0.8 * mu_r, duration);
  EXPECT_LT(std::abs(below), 1e-3 * kRadius) << "must stay at rest when tan(theta) < mu_r";

  // Above it, the disk rolls with a = 2/3 g (sin theta - mu_r cos theta).
  const double tan_theta = 1.25 * mu_r;
  const double theta = std::atan(tan_theta);
  const double above = incline_travel(mu_r, tan_theta, duration);
  const double expected =
      0.5 * (2.0 / 3.0) * kG * (std::sin(theta) - mu_r * std::cos(theta)) * duration * duration;
  EXPECT_NEAR(above, expected, 0.02 * expected);
}

TEST(RollingResistance, RollingDiskStopsAfterTheAnalyticDistance) {
  const double mu_r = 0.2, v0 = 0.05;
  engine::WorldDef def = disk_on_plate(Vec(0, -kG), Vec(v0, 0), -v0 / kRadius);
  def.contact.wall_friction = 1.0;
  def.contact.wall_rolling_resistance = mu_r;
  engine::World world(def);
  // Deceleration (2/3) mu_r g for a disk: the rolling torque mu_r R m g dissipates 3/4 m v^2.
  const double expected = v0 * v0 / (2 * (2.0 / 3.0) * mu_r * kG);
  while (world.particles().velocity[0].x() > 0 && world.time_s() < 1.0) world.step();
  EXPECT_NEAR(world.particles().position[0].x(), expected, 0.02 * expected);
}

TEST(RollingResistance, SphereMassModelDeceleratesAtFiveSevenths) {
  const double mu_r = 0.2, v0 = 0.05;
  engine::WorldDef def = disk_on_plate(Vec(0, -kG), Vec(v0, 0), -v0 / kRadius);
  def.mass_model = engine::MassModel::sphere;
  def.contact.wall_friction = 1.0;
  def.contact.wall_rolling_resistance = mu_r;
  // Re-seat the sphere at its own equilibrium overlap.
  engine::World probe(def);
  const double kn =
      engine::spring_stiffness(def.contact, engine::MassModel::sphere, def.thickness_m, kRadius,
                               std::numeric_limits<double>::infinity())
          .kn;
  def.particles[0].position.y() = kRadius - probe.particles().mass[0] * kG / kn;
  engine::World world(def);
  const double expected = v0 * v0 / (2 * (5.0 / 7.0) * mu_r * kG);  // I = 2/5 m R^2
  while (world.particles().velocity[0].x() > 0 && world.time_s() < 1.0) world.step();
  EXPECT_NEAR(world.particles().position[0].x(), expected, 0.02 * expected);
}

}  // namespace
}  // namespace repose::test
