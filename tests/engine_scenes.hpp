// Small scenes shared by the engine tests.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "engine/laws/linear_rolling_vdw.hpp"
#include "engine/world.hpp"

namespace repose::test {

using engine::Vec;

// Equal as bits (so that -0.0 differs from 0.0 and a not-a-number equals itself).
inline void expect_bits(double expected, double actual, const std::string& what) {
  EXPECT_EQ(std::bit_cast<std::uint64_t>(expected), std::bit_cast<std::uint64_t>(actual))
      << what << ": expected " << expected << ", got " << actual;
}

// Lane k of a batch of the linear law (ContactLanes) against the same contact evaluated alone:
// whether it is in range (active), what it gives its bodies (x) there, and its springs after the
// step (want), bit for bit.
inline void expect_lane(const engine::ContactLanes& lanes, std::uint32_t k, bool active,
                        const engine::ContactForce& x, const engine::LinearRollingVdwHistory& want,
                        const engine::LinearRollingVdwHistory& got, const std::string& what) {
  EXPECT_EQ(active, ((lanes.in_range >> k) & 1) != 0) << what << " in range";
  if (active) {
    expect_bits(x.force_on_2.x(), lanes.force_xy[2 * k], what + " force x");
    expect_bits(x.force_on_2.y(), lanes.force_xy[2 * k + 1], what + " force y");
    expect_bits(x.torque_1, lanes.torque_1[k], what + " torque 1");
    expect_bits(x.torque_2, lanes.torque_2[k], what + " torque 2");
  }
  expect_bits(want.shear_force_n, got.shear_force_n, what + " shear");
  expect_bits(want.rolling_moment_n_m, got.rolling_moment_n_m, what + " rolling");
}

// The whole vectors of 8 (and so of 4 and 2) lanes, in a batch of count entries from first, with
// no contact active (in range): the batch kernels pass over them after the range test, releasing
// their springs.
inline std::size_t whole_vectors_out_of_range(const std::vector<bool>& active, std::uint32_t first,
                                              std::uint32_t count) {
  std::size_t out = 0;
  for (std::uint32_t k = 0; k + 8 <= count; k += 8) {
    bool none = true;
    for (std::uint32_t l = k; l < k + 8; ++l) none = none && !active[first + l];
    out += none ? 1 : 0;
  }
  return out;
}

// Appends a disk of radius r at x to p: 1000 kg/m^3 (1 m thick), each velocity component drawn in
// (-0.05, 0.05) m/s and the spin in (-50, 50) rad/s from rng.
inline void add_random_disk(engine::Particles& p, Vec x, double r, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  p.position.push_back(x);
  p.velocity.push_back(Vec(0.05 * unit(rng), 0.05 * unit(rng)));
  p.angle.push_back(0);
  p.angular_velocity.push_back(50 * unit(rng));
  p.radius.push_back(r);
  const double m = 1000 * 3.141592653589793 * r * r;
  p.mass.push_back(m);
  p.inertia.push_back(0.5 * m * r * r);
  p.inverse_mass.push_back(1 / m);
  p.inverse_inertia.push_back(1 / (0.5 * m * r * r));
  p.id.push_back(static_cast<std::uint32_t>(p.id.size()));
}

// A world definition with the contact model switched to its simplest form: no van der Waals, no
// friction, no rolling resistance, no damping. Tests switch on what they examine.
inline engine::WorldDef bare_world(engine::MassModel model = engine::MassModel::disk) {
  engine::WorldDef def;
  def.mass_model = model;
  def.gravity = Vec(0, 0);
  def.contact.hamaker_j = 0;
  def.contact.friction = 0;
  def.contact.wall_friction = 0;
  def.contact.rolling_resistance = 0;
  def.contact.wall_rolling_resistance = 0;
  def.contact.normal_damping_ratio = 0;
  def.contact.shear_damping_ratio = 0;
  return def;
}

inline engine::ParticleDef particle(Vec position, double radius, Vec velocity = Vec(0, 0)) {
  engine::ParticleDef p;
  p.position = position;
  p.radius_m = radius;
  p.velocity = velocity;
  return p;
}

// The linear law with every part acting, for the tests of its batches against one contact at a
// time: friction and rolling resistance (mu = 0.3, mu_r = 0.2, the same at walls), damping of all
// three modes, van der Waals (Q = 6.5e-20 J, cutoff 20 um), soft springs (E* = 1 MPa) on 1 m
// disks.
inline engine::WorldDef every_part_of_the_law() {
  engine::WorldDef def = bare_world();
  def.contact.friction = 0.3;
  def.contact.rolling_resistance = 0.2;
  def.contact.wall_friction = 0.3;
  def.contact.wall_rolling_resistance = 0.2;
  def.contact.normal_damping_ratio = 0.3;
  def.contact.shear_damping_ratio = 0.2;
  def.contact.rolling_damping_ratio = 0.4;
  def.contact.hamaker_j = 6.5e-20;
  def.contact.vdw_cutoff_m = 2e-5;
  def.contact.effective_modulus_pa = 1e6;
  def.thickness_m = 1.0;
  return def;
}

// A closed box of four walls, [0, width] x [0, height].
inline void add_box(engine::WorldDef& def, double width, double height) {
  def.walls.push_back({"floor", Vec(0, 0), Vec(width, 0), Vec(0, 0)});
  def.walls.push_back({"right", Vec(width, 0), Vec(width, height), Vec(0, 0)});
  def.walls.push_back({"ceiling", Vec(width, height), Vec(0, height), Vec(0, 0)});
  def.walls.push_back({"left", Vec(0, height), Vec(0, 0), Vec(0, 0)});
}

// Non-overlapping disks with radii uniform in [r_min, r_max] on a jittered square lattice filling
// [0, width] x [0, height], with random velocities up to speed.
inline std::vector<engine::ParticleDef> random_disks(std::size_t count, double r_min, double r_max,
                                                     double width, double height, double speed,
                                                     unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double pitch = 2.0 * r_max * 1.02;
  const auto columns = static_cast<std::size_t>(width / pitch);
  std::vector<engine::ParticleDef> out;
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t cx = k % columns, cy = k / columns;
    const double r = r_min + (r_max - r_min) * unit(rng);
    const double slack = pitch / 2 - r;
    Vec x((static_cast<double>(cx) + 0.5) * pitch + slack * (2 * unit(rng) - 1) * 0.9,
          (static_cast<double>(cy) + 0.5) * pitch + slack * (2 * unit(rng) - 1) * 0.9);
    if (x.y() + r > height) break;
    const double angle = 2 * 3.141592653589793 * unit(rng);
    out.push_back(particle(x, r, speed * unit(rng) * Vec(std::cos(angle), std::sin(angle))));
  }
  return out;
}

// 1,200 polydisperse disks falling onto a floor open at one end (some fall off its
// end and are deleted), with a wall sweeping through the pile: rebuilds, renumbering, deletions,
// wall contacts, van der Waals and rolling resistance all happen within the run.
inline engine::WorldDef busy_box() {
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

// What tests compare between two runs that must agree bit for bit.
struct Snapshot {
  std::uint64_t hash;
  double elastic_j;
  std::size_t contacts, particles;
  std::vector<Vec> wall_force;
};

inline Snapshot snapshot(const engine::World& w) {
  const engine::Observables o = w.observe();
  return {w.state_hash(), o.elastic_energy_j, o.contact_count, o.particle_count, w.wall_forces()};
}

inline void expect_same(const Snapshot& a, const Snapshot& b, const std::string& what) {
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

// Gravity of g (m/s^2) tilted for an incline of slope tan_theta: along +x down the slope, and
// into the plate.
inline Vec incline_gravity(double g_m_s2, double tan_theta) {
  const double theta = std::atan(tan_theta);
  return Vec(g_m_s2 * std::sin(theta), -g_m_s2 * std::cos(theta));
}

// How far (m, along +x) the one particle of def, at rest on its plate, travels in duration_s with
// ample friction (1) and the plate's rolling resistance mu_r (rolling damping 0.3).
inline double travel_on_plate(engine::WorldDef def, double mu_r, double duration_s) {
  def.contact.wall_friction = 1.0;
  def.contact.wall_rolling_resistance = mu_r;
  def.contact.rolling_damping_ratio = 0.3;
  engine::World world(def);
  while (world.time_s() < duration_s) world.step();
  return world.particles().position[0].x();
}

}  // namespace repose::test
