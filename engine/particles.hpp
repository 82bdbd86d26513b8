// The particle store: dense arrays (structure of arrays), hot data that the time step touches;
// one for each space (space.hpp): Particles of disks in the plane, Particles3 of spheres.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/space.hpp"

namespace repose::engine {

template <class S>
struct BasicParticles {
  using Space = S;
  using Vec = typename S::Vec;
  using Rotation = typename S::Rotation;

  // State (SI units).
  std::vector<Vec> position;               // m
  std::vector<Vec> velocity;               // m/s
  std::vector<Rotation> angle;             // rad (in space: the integral of the angular velocity)
  std::vector<Rotation> angular_velocity;  // rad/s
  // Constant properties.
  std::vector<double> radius;           // m
  std::vector<double> mass;             // kg
  std::vector<double> inertia;          // kg m^2 (a sphere's is the same about every axis)
  std::vector<double> inverse_mass;     // 1/kg
  std::vector<double> inverse_inertia;  // 1/(kg m^2)
  std::vector<std::uint32_t> id;        // index in WorldDef::particles, kept through deletions
  // Per step results.
  std::vector<Vec> force;          // N, total (contacts, gravity, damping)
  std::vector<Rotation> torque;    // N m, total
  std::vector<Vec> contact_force;  // N, sum of the contact forces alone

  std::size_t size() const { return position.size(); }

  // Calls f(name, array) for every array above, in this order (that of the checkpoint bytes):
  // the one list of what the store holds, for compaction, renumbering and checkpoints alike.
  template <class F>
  void for_each_array(F&& f) {
    each_array(*this, f);
  }
  template <class F>
  void for_each_array(F&& f) const {
    each_array(*this, f);
  }

  // Keeps the particles with keep[i] != 0, in order; returns the new index of every old index
  // (or -1 for a deleted one).
  std::vector<std::int64_t> compact(const std::vector<char>& keep);
  // Renumbers: particle order[k] becomes particle k.
  void permute(const std::vector<std::uint32_t>& order);

 private:
  template <class Store, class F>
  static void each_array(Store& p, F& f) {
    f("position", p.position);
    f("velocity", p.velocity);
    f("angle", p.angle);
    f("angular velocity", p.angular_velocity);
    f("radius", p.radius);
    f("mass", p.mass);
    f("inertia", p.inertia);
    f("inverse mass", p.inverse_mass);
    f("inverse inertia", p.inverse_inertia);
    f("id", p.id);
    f("force", p.force);
    f("torque", p.torque);
    f("contact force", p.contact_force);
  }
};

using Particles = BasicParticles<Plane>;
using Particles3 = BasicParticles<Space3>;

extern template struct BasicParticles<Plane>;
extern template struct BasicParticles<Space3>;

}  // namespace repose::engine
