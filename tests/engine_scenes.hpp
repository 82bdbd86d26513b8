// Small scenes shared by the engine tests.
#pragma once

#include <random>

#include "engine/world.hpp"

namespace repose::test {

using engine::Vec;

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

}  // namespace repose::test
