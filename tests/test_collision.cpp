// Verification 1: head-on collision of two disks with the linear spring-dashpot against the
// analytic restitution coefficient e = exp(-pi beta / sqrt(1 - beta^2)) and contact duration
// t_c = pi / (omega_0 sqrt(1 - beta^2)), omega_0 = sqrt(kn / m_eff).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/laws/linear_rolling_vdw.hpp"
#include "engine/time_step.hpp"
#include "engine_scenes.hpp"

namespace repose::test {
namespace {

struct CollisionOutcome {
  double restitution;
  double duration_s;
};

CollisionOutcome collide(double beta, engine::MassModel model) {
  engine::WorldDef def = bare_world(model);
  def.contact.normal_damping_ratio = beta;
  const double radius = 1e-3, speed = 0.05;
  def.particles = {particle(Vec(-radius - 1e-6, 0), radius, Vec(speed, 0)),
                   particle(Vec(radius + 1e-6, 0), radius, Vec(-speed, 0))};
  // Resolve the contact by 400 steps. The dashpot sees the mid-step velocity, an O(dt) lag: at this
  // resolution the error in e stays below 1 % up to beta = 0.4 (1.1 % at beta = 0.5, 2.4 % at 0.7
  // where e = 0.046; 0.25 % there with 4000 steps).
  engine::World probe(def);
  const double m_eff = 0.5 * probe.particles().mass[0];
  const double kn =
      engine::spring_stiffness(def.contact, model, def.thickness_m, radius, radius).kn;
  const double duration = std::numbers::pi / (std::sqrt(kn / m_eff) * std::sqrt(1 - beta * beta));
  def.time_step_s = duration / 400;
  engine::World world(def);

  std::int64_t touching_steps = 0;
  bool started = false;
  for (int s = 0; s < 100000; ++s) {
    world.step();
    const bool touching = world.observe().contact_count > 0;
    if (touching) {
      started = true;
      ++touching_steps;
    } else if (started) {
      break;
    }
  }
  const auto& v = world.particles().velocity;
  return {-(v[1].x() - v[0].x()) / (-2 * speed),
          static_cast<double>(touching_steps) * world.time_step_s()};
}

TEST(Collision, RestitutionAndDurationMatchTheLinearSpringDashpot) {
  for (double beta : {0.05, 0.2, 0.3, 0.4}) {
    for (auto model : {engine::MassModel::disk, engine::MassModel::sphere}) {
      const CollisionOutcome got = collide(beta, model);
      const double e = std::exp(-std::numbers::pi * beta / std::sqrt(1 - beta * beta));
      EXPECT_NEAR(got.restitution, e, 0.01 * e) << "beta " << beta;
      // Analytic duration, with the same kn and m_eff as the run.
      engine::WorldDef def = bare_world(model);
      const double radius = 1e-3;
      def.particles = {particle(Vec(0, 0), radius)};
      const double m_eff = 0.5 * engine::World(def).particles().mass[0];
      const double kn =
          engine::spring_stiffness(def.contact, model, def.thickness_m, radius, radius).kn;
      const double duration =
          std::numbers::pi / (std::sqrt(kn / m_eff) * std::sqrt(1 - beta * beta));
      EXPECT_NEAR(got.duration_s, duration, 0.02 * duration) << "beta " << beta;
    }
  }
}

TEST(Collision, NoDampingConservesTheRelativeSpeed) {
  const CollisionOutcome got = collide(0.0, engine::MassModel::disk);
  EXPECT_NEAR(got.restitution, 1.0, 1e-4);
}

}  // namespace
}  // namespace repose::test
