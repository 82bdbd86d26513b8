// Verification 5: the Hamaker attraction of eqs. 6-8 and its range, and the attached / falling
// disk under a ceiling.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "engine/laws/linear_rolling_vdw.hpp"
#include "engine_scenes.hpp"

namespace repose::test {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

engine::ContactModelDef hamaker() {
  engine::ContactModelDef c;
  c.hamaker_j = 6.5e-20;
  c.min_separation_m = 4e-10;
  c.vdw_cutoff_m = 1e-7;
  return c;
}

TEST(VanDerWaals, ForceFollowsTheHamakerFormulas) {
  const engine::ContactModelDef c = hamaker();
  const double q = c.hamaker_j, d1 = 40e-6, d2 = 90e-6, z = 5e-9;
  // eq. 6: two particles.
  EXPECT_DOUBLE_EQ(engine::van_der_waals_force(c, d1, d2, z),
                   q / (12 * z * z) * d1 * d2 / (d1 + d2));
  // eq. 8: equal particles, Q d / (24 Z^2).
  EXPECT_NEAR(engine::van_der_waals_force(c, d1, d1, z), q * d1 / (24 * z * z), 1e-15);
  // eq. 7: particle and wall, Q d / (12 Z^2).
  EXPECT_DOUBLE_EQ(engine::van_der_waals_force(c, d1, kInf, z), q * d1 / (12 * z * z));
}

TEST(VanDerWaals, RangeIsBoundedBelowByZ0AndCutOff) {
  const engine::ContactModelDef c = hamaker();
  const double d = 60e-6;
  const double at_z0 = c.hamaker_j * d / (12 * c.min_separation_m * c.min_separation_m);
  EXPECT_DOUBLE_EQ(engine::van_der_waals_force(c, d, kInf, c.min_separation_m), at_z0);
  EXPECT_DOUBLE_EQ(engine::van_der_waals_force(c, d, kInf, 0.0), at_z0);    // touching
  EXPECT_DOUBLE_EQ(engine::van_der_waals_force(c, d, kInf, -2e-6), at_z0);  // overlapping
  const double inside = 0.999 * c.vdw_cutoff_m;
  EXPECT_DOUBLE_EQ(engine::van_der_waals_force(c, d, kInf, inside),
                   c.hamaker_j * d / (12 * inside * inside));
  EXPECT_EQ(engine::van_der_waals_force(c, d, kInf, c.vdw_cutoff_m), 0.0);
  EXPECT_EQ(engine::van_der_waals_force(c, d, kInf, 1e-3), 0.0);
  engine::ContactModelDef off = c;
  off.hamaker_j = 0;
  EXPECT_EQ(engine::van_der_waals_force(off, d, kInf, 1e-9), 0.0);
}

// A 10 um sphere touching a ceiling, gravity down, with Q set for a given attraction / weight.
double ceiling_drop(double attraction_over_weight) {
  engine::WorldDef def = bare_world(engine::MassModel::sphere);
  def.gravity = Vec(0, -9.81);
  def.contact.normal_damping_ratio = 0.5;
  def.walls.push_back({"ceiling", Vec(-1e-3, 0), Vec(1e-3, 0), Vec(0, 0)});
  const double r = 10e-6;
  def.particles = {particle(Vec(0, -r), r)};
  const double weight = engine::World(def).particles().mass[0] * 9.81;
  def.contact.min_separation_m = 4e-10;
  def.contact.vdw_cutoff_m = 1e-7;
  // eq. 7 at Z = Z0: F = Q d / (12 Z0^2).
  def.contact.hamaker_j = attraction_over_weight * weight * 12 * 4e-10 * 4e-10 / (2 * r);
  engine::World world(def);
  while (world.time_s() < 2e-3) world.step();
  return -r - world.particles().position[0].y();  // how far it moved down
}

TEST(VanDerWaals, DiskStaysUnderACeilingWhenAttractionExceedsWeight) {
  EXPECT_LT(std::abs(ceiling_drop(2.0)), 1e-9);
  EXPECT_GT(ceiling_drop(0.5), 10e-6);  // it fell by more than its radius in 2 ms
}

}  // namespace
}  // namespace repose::test
