// The running simulation: particles, walls and contacts advanced by velocity Verlet.
//
// A World is created from a WorldDef (validated on creation; DefinitionError names the field) and
// then only stepped: the definition is not kept in sync with the state. One step is
//   1. half kick and drift: v += F/m dt/2, x += v dt (and the same for spin), walls move;
//   2. particles below the deletion height are removed;
//   3. the Verlet lists are rebuilt if anything moved half a skin;
//   4. forces: contacts (contact_model.hpp) in list order, gravity, motion damping;
//   5. second half kick: v += F/m dt/2.
// Contacts see the mid-step velocity, which is also the velocity over the step for the
// incremental shear and rolling springs. Everything runs in a fixed order on one thread, so the
// same definition gives bit-identical trajectories.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "engine/definitions.hpp"
#include "engine/neighbor_list.hpp"
#include "engine/particles.hpp"
#include "engine/wall.hpp"

namespace repose::engine {

struct Observables {
  double kinetic_translational_j = 0;    // sum 1/2 m v^2
  double kinetic_rotational_j = 0;       // sum 1/2 I omega^2
  double gravitational_potential_j = 0;  // sum -m g.x (zero at the origin)
  double elastic_energy_j = 0;  // normal, shear and rolling springs, at the last force pass
  double max_speed_m_s = 0;
  double mean_speed_m_s = 0;
  std::size_t contact_count = 0;  // touching particle-particle and particle-wall contacts
  std::size_t particle_count = 0;

  double kinetic_j() const { return kinetic_translational_j + kinetic_rotational_j; }
};

// One touching contact, for inspection and tests.
struct ContactRecord {
  std::uint32_t particle;  // index of body 2 (the particle, or the higher-index particle)
  std::int64_t other;      // index of the other particle, or -(wall + 1) for a wall
  double overlap_m;
};

class World {
 public:
  explicit World(const WorldDef& def);

  void step();
  void run(std::int64_t steps) {
    for (std::int64_t s = 0; s < steps; ++s) step();
  }

  // Time.
  double time_step_s() const { return dt_; }
  double stability_limit_s() const { return stability_limit_; }
  double time_s() const { return time_; }
  std::int64_t step_count() const { return steps_; }

  // Particles (indices change when particles are deleted; Particles::id does not).
  const Particles& particles() const { return p_; }
  std::size_t particle_count() const { return p_.size(); }
  MassModel mass_model() const { return mass_model_; }

  // Walls.
  const std::vector<Wall>& walls() const { return walls_; }
  void set_wall_velocity(std::size_t wall, const Vec& velocity_m_s);

  // Removes the particles for which remove(i) is true (their contacts go with them); returns how
  // many were removed. For procedures such as trimming a settled fill to its height.
  std::size_t remove_particles(const std::function<bool(std::size_t)>& remove);
  const std::vector<Vec>& wall_forces() const { return wall_force_; }  // N, on each wall

  Observables observe() const;
  std::vector<ContactRecord> contacts() const;
  std::uint64_t state_hash() const;
  std::int64_t neighbor_rebuilds() const { return search_.rebuild_count(); }
  const NeighborList& neighbor_pairs() const { return pairs_; }  // particle-particle Verlet list
  double interaction_reach_m() const { return reach_m_; }  // range beyond touching (vdW cutoff)
  const ContactModelDef& contact_model() const { return contact_; }

 private:
  void compute_forces(double dt_s);
  void delete_fallen_particles();
  void compact(const std::vector<char>& keep);

  ContactModelDef contact_;
  MassModel mass_model_;
  double thickness_m_;
  Vec gravity_;
  MotionDampingDef damping_;
  std::optional<double> deletion_height_m_;
  double reach_m_;

  Particles p_;
  std::vector<Wall> walls_;
  std::vector<Vec> wall_force_;
  NeighborSearch search_;
  NeighborList pairs_;
  NeighborList wall_pairs_;

  double dt_ = 0;
  double stability_limit_ = 0;
  double time_ = 0;
  std::int64_t steps_ = 0;
  double elastic_energy_ = 0;
  std::size_t touching_ = 0;
};

}  // namespace repose::engine
