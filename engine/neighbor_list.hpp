// Neighbour search: a hashed cell grid that builds Verlet lists with a skin.
//
// Pairs closer than R_i + R_j + reach + skin are listed ("reach" is the van der Waals cutoff, since
// the attraction acts across small gaps); the list stays valid until the particles (or walls) have
// moved far enough to close the skin, and only then is it rebuilt. The grid is a hash table of
// cells of side 2 R_max + reach + skin, so its cost is linear in the particle count for any
// polydispersity and a few stray particles far away cost nothing. Each list entry carries the
// contact's history (shear spring, rolling moment), merged across rebuilds so that a contact keeps
// its springs when the list is rebuilt.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "engine/contact_model.hpp"
#include "engine/space.hpp"
#include "engine/wall.hpp"

namespace repose::engine {

// A list in compressed rows: entries offsets[i] .. offsets[i+1] belong to particle i, sorted by
// partner (a particle j > i, or a wall index).
struct NeighborList {
  std::vector<std::uint32_t> offsets{0};
  std::vector<std::uint32_t> partner;
  std::vector<ContactHistory> history;

  std::size_t rows() const { return offsets.size() - 1; }
  void clear(std::size_t row_count);
  // Re-indexes after a deletion: new_index[old] is the new index or -1. If partners_are_particles,
  // entries whose partner was deleted are dropped and partners are re-indexed too.
  void remap(const std::vector<std::int64_t>& new_index, std::size_t new_count,
             bool partners_are_particles);
  // Re-indexes after the particles were renumbered (new_index[old] = new, a permutation). For a
  // list of particle pairs, a pair whose two particles change order keeps its history with the
  // bodies swapped (swapped_bodies in contact_model.hpp); rows stay sorted by partner.
  void permute(const std::vector<std::uint32_t>& new_index, bool partners_are_particles);
};

class NeighborSearch {
 public:
  // reach_m: the extra range beyond touching where forces act (van der Waals cutoff, or 0).
  NeighborSearch(double reach_m, double skin_m) : reach_m_(reach_m), skin_m_(skin_m) {}

  double skin_m() const { return skin_m_; }

  // Rebuilds both lists for the current positions, keeping the history of entries present before.
  void rebuild(const std::vector<Vec>& position, const std::vector<double>& radius,
               const std::vector<Wall>& walls, NeighborList& pairs, NeighborList& wall_pairs);

  // Whether anything moved far enough since the last rebuild that a listed-out pair could now
  // interact: 2 max|dx_particle| > skin, or max|dx_particle| + max|dx_wall| > skin.
  // The caller passes max |dx_particle|^2 (computed while it moves them: see reference_position).
  bool needs_rebuild(double max_particle_move_sq, const std::vector<Wall>& walls) const;
  // Positions at the last rebuild (empty before the first).
  const std::vector<Vec>& reference_position() const { return reference_position_; }

  // Called after particles were deleted, so that the reference positions follow.
  void remap(const std::vector<std::int64_t>& new_index, std::size_t new_count);

  std::int64_t rebuild_count() const { return rebuilds_; }
  // Wall end points a at the last rebuild.
  const std::vector<Vec>& reference_wall_a() const { return reference_wall_a_; }
  // Sets what the last rebuild left (a checkpoint's, World::restore_state).
  void restore(std::vector<Vec> reference_position, std::vector<Vec> reference_wall_a,
               std::int64_t rebuilds) {
    reference_position_ = std::move(reference_position);
    reference_wall_a_ = std::move(reference_wall_a);
    rebuilds_ = rebuilds;
  }

 private:
  void build_pairs(const std::vector<Vec>& position, const std::vector<double>& radius,
                   NeighborList& pairs);
  void build_wall_pairs(const std::vector<Vec>& position, const std::vector<double>& radius,
                        const std::vector<Wall>& walls, NeighborList& wall_pairs);

  double reach_m_;
  double skin_m_;
  std::int64_t rebuilds_ = 0;
  std::vector<Vec> reference_position_;  // positions at the last rebuild
  std::vector<Vec> reference_wall_a_;    // wall end points at the last rebuild
  // Scratch, kept to avoid reallocations.
  std::vector<std::int64_t> cell_x_, cell_y_;
  std::vector<std::uint32_t> bucket_start_, bucket_particles_;
  std::vector<std::uint32_t> candidates_;
  NeighborList previous_;
};

}  // namespace repose::engine
