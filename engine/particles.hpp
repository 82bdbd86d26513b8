// The particle store: dense arrays (structure of arrays), hot data that the time step touches.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/space.hpp"

namespace repose::engine {

struct Particles {
  // State (SI units).
  std::vector<Vec> position;               // m
  std::vector<Vec> velocity;               // m/s
  std::vector<Rotation> angle;             // rad
  std::vector<Rotation> angular_velocity;  // rad/s
  // Constant properties.
  std::vector<double> radius;           // m
  std::vector<double> mass;             // kg
  std::vector<double> inertia;          // kg m^2
  std::vector<double> inverse_mass;     // 1/kg
  std::vector<double> inverse_inertia;  // 1/(kg m^2)
  std::vector<std::uint32_t> id;        // index in WorldDef::particles, kept through deletions
  // Per step results.
  std::vector<Vec> force;          // N, total (contacts, gravity, damping)
  std::vector<Rotation> torque;    // N m, total
  std::vector<Vec> contact_force;  // N, sum of the contact forces alone

  std::size_t size() const { return position.size(); }

  // Keeps the particles with keep[i] != 0, in order; returns the new index of every old index
  // (or -1 for a deleted one).
  std::vector<std::int64_t> compact(const std::vector<char>& keep);
  // Renumbers: particle order[k] becomes particle k.
  void permute(const std::vector<std::uint32_t>& order);
};

}  // namespace repose::engine
