// The contact-law seam: everything the engine asks of a contact law, and nothing else.
//
// A law is a class chosen at compile time (BasicWorld<Law>, world.hpp), so that its evaluation
// inlines into the force loop; engine/law_choice.hpp names the one the engine is built with. The
// world, the neighbour lists, the time step and the checkpoints only call the members below; the
// law decides everything else: its equations, its per-pair coefficients, what a contact
// remembers, how far it reaches. LAMMPS's GRANULAR package composes such a law from normal,
// damping, tangential, rolling and twisting sub-models, MercuryDPM calls it a species; here a law
// is one class, and sub-models, where a law has them, are its own business.
//
// The world passes a contact's geometry and its bodies: body 1 and body 2 (for a particle-wall
// contact body 1 is the wall), the branch vector from body 1's centre (or the wall's closest
// point) to body 2's centre, and the particle store with the bodies' indices, which the law reads
// only for the pairs that need it (most listed pairs are apart: loading their velocities first
// would cost the force loop about 10 %). The law returns the force on body 2 (body 1 receives its
// opposite) and the torques on both.
#pragma once

#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/definitions.hpp"
#include "engine/particles.hpp"
#include "engine/space.hpp"
#include "engine/vector_path.hpp"
#include "engine/wall.hpp"

namespace repose::engine {

// What one contact does to its two bodies over a step, in space S.
template <class S>
struct BasicContactForce {
  typename S::Vec force_on_2 = S::Vec::Zero();       // N; body 1 receives -force_on_2
  typename S::Rotation torque_1 = S::no_rotation();  // N m
  typename S::Rotation torque_2 = S::no_rotation();  // N m
};
using ContactForce = BasicContactForce<Plane>;

// The members of a contact law L (one line each; engine/laws/linear_rolling_vdw.hpp is the
// reference implementation):
//  - L::Space: the space its bodies move in (space.hpp); below, the particles, vectors, walls,
//    forces and world definition are that space's (BasicParticles<L::Space>, ...);
//  - L(const WorldDef&): the law of a world (its definition fields live in WorldDef);
//  - L::kKind: its ContactLawKind (definitions.hpp), which the checkpoints record;
//  - L::History: what a contact remembers from step to step, a struct of doubles;
//    History{} is a released contact (apart);
//    L::History::kFields: its double members in the order the checkpoints write them;
//    h.swapped_bodies(): the same contact seen with its bodies numbered the other way round;
//  - L::Pair: the per-pair coefficients, computed at each neighbour-list rebuild;
//    particle_pair(particles, i, j), wall_pair(particles, i): those of a particle pair (i < j)
//    and of particle i against a wall;
//  - reach_m(): how far beyond touching a pair still interacts (m; the neighbour search lists
//    pairs within it plus the skin, and sizes its cells by it);
//  - touches(overlap_m): whether a pair whose radii overlap by overlap_m (negative: a gap) is in
//    contact (counted as a contact, carries elastic energy);
//  - particle_contact(pair, branch, particles, i, j, dt, history, out): the force of a listed
//    particle pair (i < j) over a step of dt; false (out untouched, history released) when the
//    pair does not interact (touching, or within the reach);
//  - wall_contact(pair, branch, wall, particles, i, dt, history, out): the same for particle i
//    and a wall;
//  - elastic_energy(pair, overlap_m, history): the energy stored in a touching contact (J);
//  - stiffest_mode_rad2_s2(radius, mass, inertia, with_walls): the largest squared angular
//    frequency of the contacts a particle can have, for the stability limit (time_step.hpp);
//  - shortest_duration_s(radius, mass, with_walls): the shortest duration of its contacts.
// A batch of consecutive list entries for a law that evaluates many pairs at once (a
// BatchedContactLaw): the caller fills count, body_1, partner and partner_limit, the law the
// outputs. For a batch of particle-wall entries (wall_contacts), body_1 is each lane's particle
// and partner its wall, and the outputs are the wall law's (the force on the particle, torque_1
// the wall's, torque_2 the particle's).
struct ContactLanes {
  static constexpr std::uint32_t kSize = 64;  // entries per batch
  std::uint32_t count = 0;
  const std::uint32_t* body_1 = nullptr;   // count values, lane k's: the row's particle
  const std::uint32_t* partner = nullptr;  // count values, lane k's: the partner
  // A lane whose partner is at or beyond it is skipped: evaluated elsewhere (another thread's
  // range), so its partner is not read (body 2 is the row's particle), its history is left alone
  // and its outputs are meaningless.
  std::uint32_t partner_limit = UINT32_MAX;
  // Whether the law should ask the cache for the coefficients and histories of entries further on
  // (a world larger than the caches, where the world also prefetches the next batch's partners);
  // changes no result.
  bool prefetch = false;
  // Bit k set where lane k's pair interacts (is in range; a skipped lane's bit is meaningless).
  // A pair that does not adds nothing to its bodies' sums and is not summed.
  std::uint64_t in_range = 0;
  static_assert(kSize <= 64, "one bit per lane");
  // What lane k gives its bodies where its bit is set (elsewhere meaningless): force_xy is added
  // to body 2 and subtracted from body 1 (as the scalar sum subtracts: x - y and x + (-y) differ
  // in the sign of a not-a-number y), torque_1 and torque_2 added. The forces are x and y side by
  // side (lane k's at 2k and 2k + 1), as the particles' are. A skipped lane's force_xy is not
  // added to its partner and its torque_2 is not read; its force_xy and torque_1 are what its row
  // gets, from elsewhere. No bit is set at or past count.
  double force_xy[2 * kSize];  // N, on body 2
  double torque_1[kSize];      // N m
  double torque_2[kSize];      // N m
};

// The per-pair coefficients of a list as the world stores them: Law::PairTable where the law has
// one (resize, set, operator[] by entry), else an array of Law::Pair.
template <class Pair>
struct PairArray {
  std::vector<Pair> pairs;
  std::size_t size() const { return pairs.size(); }
  void resize(std::size_t n) { pairs.resize(n); }
  void set(std::size_t e, const Pair& pair) { pairs[e] = pair; }
  const Pair& operator[](std::size_t e) const { return pairs[e]; }
};
template <class L>
struct PairTableOf {
  using type = PairArray<typename L::Pair>;
};
template <class L>
requires requires {
  typename L::PairTable;
}
struct PairTableOf<L> {
  using type = typename L::PairTable;
};

template <class L>
concept ContactLaw = requires {
  typename L::Space;
}
&&std::constructible_from<L, const BasicWorldDef<typename L::Space>&>&&
    std::default_initializable<typename L::History>&&
        std::default_initializable<typename L::Pair>&& requires(
            const L law, typename L::History& history, const typename L::Pair& pair,
            const BasicParticles<typename L::Space>& particles,
            const typename L::Space::Vec& branch,
            const typename WallsOf<typename L::Space>::Wall& wall, std::size_t i,
            BasicContactForce<typename L::Space>& out) {
  { L::kKind } -> std::convertible_to<ContactLawKind>;
  { L::History::kFields.size() } -> std::convertible_to<std::size_t>;
  { *L::History::kFields.begin() } -> std::convertible_to<double L::History::*>;
  { history.swapped_bodies() } -> std::same_as<typename L::History>;
  { law.particle_pair(particles, std::size_t{}, std::size_t{}) } -> std::same_as<typename L::Pair>;
  { law.wall_pair(particles, std::size_t{}) } -> std::same_as<typename L::Pair>;
  { law.reach_m() } -> std::same_as<double>;
  { law.touches(0.0) } -> std::same_as<bool>;
  { law.particle_contact(pair, branch, particles, i, i, 0.0, history, out) } -> std::same_as<bool>;
  { law.wall_contact(pair, branch, wall, particles, i, 0.0, history, out) } -> std::same_as<bool>;
  { law.elastic_energy(pair, 0.0, history) } -> std::same_as<double>;
  { law.stiffest_mode_rad2_s2(0.0, 0.0, 0.0, true) } -> std::same_as<double>;
  { law.shortest_duration_s(0.0, 0.0, true) } -> std::same_as<double>;
};

// A law that also evaluates a batch of consecutive list entries at once, on a vector path
// (vector_path.hpp), with the bits of particle_contact.
template <class L>
concept BatchedContactLaw = ContactLaw<L> &&
    requires(const L law, const typename PairTableOf<L>::type& table, const Particles& particles,
             typename L::History* history, ContactLanes& lanes) {
  law.particle_contacts(table, std::uint32_t{}, particles, 0.0, history, VectorPath::sse2, lanes);
  law.wall_contacts(table, std::uint32_t{}, particles, static_cast<const double*>(nullptr), 0.0,
                    history, VectorPath::sse2, lanes);
};

}  // namespace repose::engine
