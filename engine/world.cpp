// World: creation, the time step and the observables (see world.hpp for the step's stages).
#include "engine/world.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "engine/cell_grid.hpp"
#include "engine/fnv1a.hpp"
#include "engine/mass_model.hpp"
#include "engine/particle_lanes.hpp"
#include "engine/time_step.hpp"

namespace repose::engine {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The disks' motion as the particle lanes read it (engine/particle_lanes.hpp).
lanes::DiskMotion disk_motion(Particles& p) {
  return {p.position.data()->data(), p.velocity.data()->data(), p.angle.data(),
          p.angular_velocity.data(), p.inverse_mass.data(),     p.inverse_inertia.data()};
}

// The particle lanes of a vector path (never called with the scalar path).
void drift_in_lanes(VectorPath path, lanes::DriftRange& range) {
#if REPOSE_X86_LANES
  call_for_path<lanes::DriftRange&>(path, lanes::drift_sse2, lanes::drift_avx2, lanes::drift_avx512,
                                    range);
#else
  (void)path, (void)range;
  throw std::logic_error("drift_in_lanes: this build has no vector path");
#endif
}
void finish_in_lanes(VectorPath path, const lanes::FinishRange& range) {
#if REPOSE_X86_LANES
  call_for_path<const lanes::FinishRange&>(path, lanes::finish_sse2, lanes::finish_avx2,
                                           lanes::finish_avx512, range);
#else
  (void)path, (void)range;
  throw std::logic_error("finish_in_lanes: this build has no vector path");
#endif
}

}  // namespace

template <ContactLaw L>
BasicWorld<L>::BasicWorld(const WorldDef& def)
    : law_(def),
      mass_model_(def.particle_mass_model()),
      thickness_m_(def.thickness_m),
      gravity_(def.gravity),
      damping_(def.damping),
      deletion_height_m_(def.deletion_height_m),
      search_(0, 0) {
  def.validate();
  set_vector_path(default_vector_path());

  stability_limit_ = stability_limit(law_, def).time_step_s;
  dt_ = checked_time_step(law_, def);

  double r_min = kInfinity;
  for (const auto& pd : def.particles) r_min = std::min(r_min, pd.radius_m);
  const double skin =
      def.neighbor_skin_m > 0 ? def.neighbor_skin_m : (std::isinf(r_min) ? 0.0 : 0.2 * r_min);
  search_ = BasicNeighborSearch<Space, Wall>(law_.reach_m(), skin);

  for (std::size_t i = 0; i < def.particles.size(); ++i) {
    const BasicParticleDef<Space>& pd = def.particles[i];
    const MassProperties mp =
        mass_properties(mass_model_, pd.radius_m, pd.density_kg_m3, thickness_m_);
    p_.position.push_back(pd.position);
    p_.velocity.push_back(pd.velocity);
    p_.angle.push_back(pd.angle);
    p_.angular_velocity.push_back(pd.angular_velocity);
    p_.radius.push_back(pd.radius_m);
    p_.mass.push_back(mp.mass_kg);
    p_.inertia.push_back(mp.inertia_kg_m2);
    p_.inverse_mass.push_back(1.0 / mp.mass_kg);
    p_.inverse_inertia.push_back(1.0 / mp.inertia_kg_m2);
    p_.id.push_back(static_cast<std::uint32_t>(i));
  }
  p_.force.assign(p_.size(), Vec::Zero());
  p_.torque.assign(p_.size(), Space::no_rotation());
  p_.contact_force.assign(p_.size(), Vec::Zero());
  for (const auto& wd : def.walls) {
    if constexpr (Space::kDimension == 2) {
      walls_.push_back(Wall{wd.name, wd.a, wd.b, wd.velocity});
    } else {
      walls_.push_back(wd);  // in space a wall's definition is the wall at time 0
    }
  }
  wall_force_.assign(walls_.size(), Vec::Zero());

  delete_fallen_particles();
  rebuild_lists();
  // Forces at t = 0 from the initial positions; springs start unloaded (no increment).
  compute_forces(0.0, false);
}

template <ContactLaw L>
void BasicWorld<L>::set_wall_velocity(std::size_t wall, const Vec& velocity_m_s) {
  if (wall >= walls_.size()) throw DefinitionError("wall", "no wall " + std::to_string(wall));
  if (!velocity_m_s.allFinite()) throw DefinitionError("wall.velocity", "must be finite");
  walls_[wall].velocity = velocity_m_s;
}

template <ContactLaw L>
BasicWorld<L>::~BasicWorld() = default;
template <ContactLaw L>
BasicWorld<L>::BasicWorld(BasicWorld&&) noexcept = default;
template <ContactLaw L>
BasicWorld<L>& BasicWorld<L>::operator=(BasicWorld&&) noexcept = default;

template <ContactLaw L>
void BasicWorld<L>::set_threads(int threads) {
  if (threads < 1) throw DefinitionError("threads", "must be at least 1");
  if (threads == this->threads()) return;
  team_ = threads > 1 ? std::make_unique<ThreadTeam>(threads) : nullptr;
  prepare_thread_buffers();
}

template <ContactLaw L>
void BasicWorld<L>::set_vector_path(VectorPath path) {
  if (!vector_path_supported(path)) {
    throw DefinitionError(
        "vector_path", std::string(to_string(path)) + ": this CPU (or this build) cannot run it");
  }
  path_ = BatchedContactLaw<L> ? path : VectorPath::scalar;
}

template <ContactLaw L>
void BasicWorld<L>::kick_and_drift(std::size_t begin, std::size_t end, double& max_move_sq,
                                   bool& fell) {
  // Everything the loop reads besides the arrays' elements is held in locals: a store of an
  // Eigen vector (an SSE store, which may alias anything) would otherwise make the compiler
  // reload the time step and every array's data pointer from the World after each store.
  const double dt = dt_;
  const double half = 0.5 * dt;
  const double floor_y =
      deletion_height_m_ ? *deletion_height_m_ : -std::numeric_limits<double>::infinity();
  if constexpr (Space::kDimension == 2) {
    if (path_ != VectorPath::scalar && begin < end) {  // the same operations, many disks at once
      lanes::DriftRange range;
      range.motion = disk_motion(p_);
      range.force = p_.force.data()->data();
      range.torque = p_.torque.data();
      range.reference = search_.reference_position().data()->data();
      range.begin = begin;
      range.end = end;
      range.dt_s = dt;
      range.floor_y_m = floor_y;
      drift_in_lanes(path_, range);
      max_move_sq = range.max_move_sq_m2;
      fell = range.fell;
      return;
    }
  }
  Vec* const position = p_.position.data();
  Vec* const velocity = p_.velocity.data();
  Rotation* const angle = p_.angle.data();
  Rotation* const omega = p_.angular_velocity.data();
  const Vec* const force = p_.force.data();
  const Rotation* const torque = p_.torque.data();
  const double* const inverse_mass = p_.inverse_mass.data();
  const double* const inverse_inertia = p_.inverse_inertia.data();
  const Vec* const reference = search_.reference_position().data();
  double move_sq = 0;
  bool below = false;
  for (std::size_t i = begin; i < end; ++i) {
    const Vec v = velocity[i] + (half * inverse_mass[i]) * force[i];
    const Rotation w = omega[i] + half * inverse_inertia[i] * torque[i];
    const Vec x = position[i] + dt * v;
    velocity[i] = v;
    omega[i] = w;
    position[i] = x;
    angle[i] += dt * w;
    move_sq = std::max(move_sq, (x - reference[i]).squaredNorm());
    below = below | (x[Space::kVertical] < floor_y);
  }
  max_move_sq = move_sq;
  fell = below;
}

template <ContactLaw L>
void BasicWorld<L>::step() {
  const std::size_t n = p_.size();
  double max_move_sq = 0;
  bool fell = false;
  if (search_.reference_position().size() != n) {
    max_move_sq = kInfinity;  // no list for these particles yet
  }
  if (team_) {
    const int members = team_->size();
    std::vector<double>& move = member_move_sq_;
    std::vector<char>& below = member_fell_;
    // The force pass's ranges where they are this world's (each core then drifts the particles
    // it finished), else equal shares.
    const bool ranges =
        range_begin_.size() == static_cast<std::size_t>(members) + 1 && range_begin_.back() == n;
    team_->run([&](int m) {
      const auto [b, e] = ranges ? std::pair(range_begin_[static_cast<std::size_t>(m)],
                                             range_begin_[static_cast<std::size_t>(m) + 1])
                                 : share(n, m, members);
      bool f = false;
      kick_and_drift(b, e, move[static_cast<std::size_t>(m)], f);
      below[static_cast<std::size_t>(m)] = f ? 1 : 0;
    });
    for (int m = 0; m < members; ++m) {
      max_move_sq = std::max(max_move_sq, move[static_cast<std::size_t>(m)]);
      fell = fell || below[static_cast<std::size_t>(m)] != 0;
    }
  } else {
    double move = 0;
    kick_and_drift(0, n, move, fell);
    max_move_sq = std::max(max_move_sq, move);
  }
  for (Wall& w : walls_) {
    w.translate(dt_ * w.velocity);
  }
  if (fell) delete_fallen_particles();
  if (fell || search_.needs_rebuild(max_move_sq, walls_)) rebuild_lists();
  compute_forces(dt_, true);
  time_ += dt_;
  ++steps_;
}

template <ContactLaw L>
void BasicWorld<L>::delete_fallen_particles() {
  if (!deletion_height_m_) return;
  const double floor_y = *deletion_height_m_;
  const auto below = [floor_y](const Vec& x) { return x[Space::kVertical] < floor_y; };
  if (std::none_of(p_.position.begin(), p_.position.end(), below)) return;
  std::vector<char> keep(p_.size());
  for (std::size_t i = 0; i < p_.size(); ++i) keep[i] = below(p_.position[i]) ? 0 : 1;
  compact(keep);
}

template <ContactLaw L>
std::size_t BasicWorld<L>::remove_particles(const std::function<bool(std::size_t)>& remove) {
  std::vector<char> keep(p_.size());
  std::size_t removed = 0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    keep[i] = remove(i) ? 0 : 1;
    removed += keep[i] ? 0 : 1;
  }
  if (removed == 0) return 0;
  compact(keep);
  rebuild_lists();
  // Forces of the remaining particles without the removed ones' contacts (no spring increment).
  compute_forces(0.0, false);
  return removed;
}

template <ContactLaw L>
void BasicWorld<L>::compact(const std::vector<char>& keep) {
  const std::vector<std::int64_t> new_index = p_.compact(keep);
  pairs_.remap(new_index, p_.size(), true);
  wall_pairs_.remap(new_index, p_.size(), false);
  search_.remap(new_index, p_.size());
}

template <ContactLaw L>
void BasicWorld<L>::rebuild_lists() {
  sort_by_cell();
  search_.rebuild(p_.position, p_.radius, walls_, pairs_, wall_pairs_);
  refresh_pair_constants();
}

template <ContactLaw L>
void BasicWorld<L>::sort_by_cell() {
  const std::size_t n = p_.size();
  if (n < 2) return;
  // Cells of the neighbour grid's size; the curve visits them in 2 x 2 blocks, recursively.
  const double r_max = *std::max_element(p_.radius.begin(), p_.radius.end());
  const double cell = search_.cell_size_m(r_max);
  Vec origin = p_.position[0];
  for (const Vec& x : p_.position) origin = origin.cwiseMin(x);
  std::vector<std::pair<std::uint64_t, std::uint32_t>> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    key[i] = {morton_key<Space::kDimension>(p_.position[i] - origin, cell),
              static_cast<std::uint32_t>(i)};
  }
  if (std::is_sorted(key.begin(), key.end())) return;
  std::sort(key.begin(), key.end());
  std::vector<std::uint32_t> order(n), new_index(n);
  for (std::size_t k = 0; k < n; ++k) {
    order[k] = key[k].second;
    new_index[key[k].second] = static_cast<std::uint32_t>(k);
  }
  p_.permute(order);
  pairs_.permute(new_index, true);
  wall_pairs_.permute(new_index, false);
}

template <ContactLaw L>
void BasicWorld<L>::refresh_pair_constants() {
  const std::size_t n = p_.size();
  pair_k_.resize(pairs_.partner.size());
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t e = pairs_.offsets[i]; e < pairs_.offsets[i + 1]; ++e) {
      pair_k_.set(e, law_.particle_pair(p_, i, pairs_.partner[e]));
    }
  }
  if constexpr (BatchedContactLaw<L>) {  // each entry's row, for the batches
    pair_rows_.resize(pairs_.partner.size());
    for (std::size_t i = 0; i < n; ++i) {
      std::fill(pair_rows_.begin() + pairs_.offsets[i], pair_rows_.begin() + pairs_.offsets[i + 1],
                static_cast<std::uint32_t>(i));
    }
  }
  wall_k_.resize(wall_pairs_.partner.size());
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t e = wall_pairs_.offsets[i]; e < wall_pairs_.offsets[i + 1]; ++e) {
      wall_k_.set(e, law_.wall_pair(p_, i));
    }
  }
  if constexpr (BatchedContactLaw<L>) {  // each wall entry's particle, for the batches
    wall_rows_.resize(wall_pairs_.partner.size());
    for (std::size_t i = 0; i < n; ++i) {
      std::fill(wall_rows_.begin() + wall_pairs_.offsets[i],
                wall_rows_.begin() + wall_pairs_.offsets[i + 1], static_cast<std::uint32_t>(i));
    }
  }
  wall_out_.resize(wall_pairs_.partner.size());
  wall_active_.resize(wall_pairs_.partner.size());
  prepare_thread_buffers();
}

template <ContactLaw L>
void BasicWorld<L>::prepare_thread_buffers() {
  const std::size_t n = p_.size();
  const int members = threads();
  member_move_sq_.assign(static_cast<std::size_t>(members), 0.0);
  member_fell_.assign(static_cast<std::size_t>(members), 0);
  range_begin_.assign(static_cast<std::size_t>(members) + 1, n);
  range_begin_[0] = 0;
  // Ranges of about equal work, a particle weighing 1 and each of its list entries 2 (on the
  // paper's lift, about 2 entries per particle, the pairs' loop and sums take about 80 % of a
  // step, the particle's own work, its walls and its drift about 20 %: docs/performance.md).
  // Which member takes a particle changes no result: its sums are made in the same order.
  const std::uint32_t* const offsets = pairs_.offsets.data();
  const double total = static_cast<double>(n) + 2.0 * static_cast<double>(offsets[n]);
  for (std::size_t i = 0, m = 1; i < n && m < static_cast<std::size_t>(members); ++i) {
    const double work = static_cast<double>(i + 1) + 2.0 * static_cast<double>(offsets[i + 1]);
    while (m < static_cast<std::size_t>(members) &&
           work >= total * static_cast<double>(m) / members) {
      range_begin_[m++] = i + 1;
    }
  }
  // Pairs whose partner belongs to a later member: evaluated first (cross_), then summed into
  // their partner before the partner's own pairs (cross_in_, by partner, in entry order).
  cross_.clear();
  cross_in_.clear();
  if (members == 1) return;
  pair_out_.resize(pairs_.partner.size());
  for (int m = 0; m < members; ++m) {
    const std::size_t end = range_begin_[static_cast<std::size_t>(m) + 1];
    for (std::size_t i = range_begin_[static_cast<std::size_t>(m)]; i < end; ++i) {
      for (std::uint32_t e = pairs_.offsets[i]; e < pairs_.offsets[i + 1]; ++e) {
        if (pairs_.partner[e] >= end) cross_.push_back({static_cast<std::uint32_t>(i), e});
      }
    }
  }
  // cross_ is in entry order, so a stable sort by partner keeps each partner's in entry order.
  for (const auto& [i, e] : cross_) cross_in_.push_back({pairs_.partner[e], e});
  std::stable_sort(cross_in_.begin(), cross_in_.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
}

// The force of pair e (row i, partner j): false when the pair does not interact.
template <ContactLaw L>
inline bool BasicWorld<L>::pair_force(std::size_t i, std::uint32_t e, double dt_s,
                                      ContactForce& out) {
  const std::uint32_t j = pairs_.partner[e];
  return law_.particle_contact(pair_k_[e], p_.position[j] - p_.position[i], p_, i, j, dt_s,
                               pairs_.history[e], out);
}

// Particle-wall contacts: body 1 is the wall, body 2 the particle.
template <ContactLaw L>
void BasicWorld<L>::wall_forces_of(std::size_t i, double dt_s, Vec& force, Rotation& torque) {
  const Vec xi = p_.position[i];
  for (std::uint32_t e = wall_pairs_.offsets[i]; e < wall_pairs_.offsets[i + 1]; ++e) {
    const Wall& wall = walls_[wall_pairs_.partner[e]];
    ContactForce out;
    wall_active_[e] = 0;
    if (!law_.wall_contact(wall_k_[e], xi - wall.closest_point(xi), wall, p_, i, dt_s,
                           wall_pairs_.history[e], out)) {
      continue;
    }
    force += out.force_on_2;
    torque += out.torque_2;
    wall_out_[e] = out;
    wall_active_[e] = 1;
  }
}

// A particle whose pairs are summed (contact_force, torque): its walls' forces, the last of its
// sums; body forces and damping of the motion (eq. 3 and local damping); then the second half
// kick.
template <ContactLaw L>
inline void BasicWorld<L>::finish_particle(std::size_t i, Vec contact_force, Rotation torque,
                                           double dt_s, bool kick) {
  // Most particles have no wall in range: no call for them.
  if (wall_pairs_.offsets[i] != wall_pairs_.offsets[i + 1]) {
    wall_forces_of(i, dt_s, contact_force, torque);
  }
  const double alpha = damping_.local;
  const double rate = damping_.global_rate_per_s;
  p_.contact_force[i] = contact_force;
  Vec f = contact_force + p_.mass[i] * gravity_;
  if (alpha > 0) {
    // Each component against the sign of its velocity: F_d = -alpha |F| sign(v).
    const auto damp = [alpha](double& force_component, double velocity_component) {
      const double sign = velocity_component > 0 ? 1.0 : (velocity_component < 0 ? -1.0 : 0.0);
      force_component -= alpha * std::abs(force_component) * sign;
    };
    const Vec& v = p_.velocity[i];
    for (int d = 0; d < Space::kDimension; ++d) damp(f[d], v[d]);
    const Rotation& w = p_.angular_velocity[i];
    if constexpr (Space::kDimension == 2) {
      damp(torque, w);
    } else {
      for (int d = 0; d < 3; ++d) damp(torque[d], w[d]);
    }
  }
  if (rate > 0) {
    f -= rate * p_.mass[i] * p_.velocity[i];
    torque -= rate * p_.inertia[i] * p_.angular_velocity[i];
  }
  p_.force[i] = f;
  p_.torque[i] = torque;
  if (kick) {
    const double half = 0.5 * dt_s;
    p_.velocity[i] += (half * p_.inverse_mass[i]) * f;
    p_.angular_velocity[i] += half * p_.inverse_inertia[i] * torque;
  }
}

// Threads, first pass: member m's share of the pairs whose partner belongs to a later range than
// their row (each pair writes only its own output).
template <ContactLaw L>
void BasicWorld<L>::cross_pairs(int member, double dt_s) {
  const auto [begin, end] = share(cross_.size(), member, threads());
  for (std::size_t k = begin; k < end; ++k) {
    const auto [i, e] = cross_[k];
    PairOutput& o = pair_out_[e];
    o.active = pair_force(i, e, dt_s, o.force);
  }
}

// The start of each particle's sums in a thread's range: zero, plus what the earlier ranges'
// pairs gave it (cross_pairs), in entry order.
template <ContactLaw L>
void BasicWorld<L>::start_range_sums(std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) {
    p_.contact_force[i].setZero();
    p_.torque[i] = Space::no_rotation();
  }
  // Only the few particles with such pairs (cross_in_ is sorted by partner).
  const auto by_partner = [](const std::pair<std::uint32_t, std::uint32_t>& a, std::size_t j) {
    return a.first < j;
  };
  for (auto it = std::lower_bound(cross_in_.begin(), cross_in_.end(), begin, by_partner);
       it != cross_in_.end() && it->first < end; ++it) {
    const PairOutput& o = pair_out_[it->second];
    if (!o.active) continue;
    p_.contact_force[it->first] += o.force.force_on_2;
    p_.torque[it->first] += o.force.torque_2;
  }
}

// The force pass over particles begin..end (one thread's range; the whole world on one thread).
// Each particle's force is summed in list order: the pairs where it is the partner (first those
// of earlier ranges, evaluated by cross_pairs, then those of its own range as they come), then its
// own pairs, then its walls; then it is finished (body forces, damping, second half kick), which
// no later row reads.
template <ContactLaw L>
void BasicWorld<L>::force_range(std::size_t begin, std::size_t end, double dt_s, bool kick) {
  if constexpr (BatchedContactLaw<L>) {
    if (path_ != VectorPath::scalar) {
      force_range_in_lanes(begin, end, dt_s, kick);
      return;
    }
  }
  start_range_sums(begin, end);
  for (std::size_t i = begin; i < end; ++i) {
    Vec f_i = p_.contact_force[i];
    Rotation torque_i = p_.torque[i];
    for (std::uint32_t e = pairs_.offsets[i]; e < pairs_.offsets[i + 1]; ++e) {
      const std::uint32_t j = pairs_.partner[e];
      ContactForce o;
      if (j >= end) {  // evaluated by cross_pairs
        if (!pair_out_[e].active) continue;
        o = pair_out_[e].force;
      } else {
        if (!pair_force(i, e, dt_s, o)) continue;
        p_.contact_force[j] += o.force_on_2;
        p_.torque[j] += o.torque_2;
      }
      f_i -= o.force_on_2;
      torque_i += o.torque_1;
    }
    finish_particle(i, f_i, torque_i, dt_s, kick);
  }
}

namespace {
// Two doubles in one SSE2 register, lane by lane (GCC's vector extension).
typedef double Pair2 __attribute__((vector_size(16)));
inline Pair2 load2(const double* p) {
  Pair2 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store2(double* p, Pair2 v) {
  std::memcpy(p, &v, sizeof v);
}

// Adds a batch's lanes in range to the sums of the particles' contact forces (x, y pairs, N) and
// torques (N m), entry after entry: each lane's force to its partner (unless the partner is at or
// past end: another range's, which gets the sum from cross_in_), and minus it and its torques to
// its row. A lane out of range is passed over: it would add -0.0 or subtract +0.0, which changes
// no sum (x + -0.0 and x - +0.0 are x for every x). The row's sums are held in registers while its
// entries pass (no entry of rows >= r has r as its partner, so no other sum to r comes between),
// and stored at each row's end and at the batch's end.
// Each particle's x and y as one 16-byte load and store (the two sums are the same IEEE
// additions): a load of both after separate 8-byte stores of each would wait for the stores to
// reach the cache, where one store of both is forwarded to it.
inline void add_to_sums(const ContactLanes& lanes, std::size_t end, double* force_xy,
                        double* torque) {
  std::uint32_t row = lanes.body_1[0];
  Pair2 row_f = load2(force_xy + 2 * row);
  double row_torque = torque[row];
  for (std::uint64_t live = lanes.in_range; live != 0; live &= live - 1) {
    const auto k = static_cast<std::uint32_t>(__builtin_ctzll(live));
    const std::uint32_t r = lanes.body_1[k];
    const std::uint32_t j = lanes.partner[k];
    if (r != row) {
      store2(force_xy + 2 * row, row_f);
      torque[row] = row_torque;
      row = r;
      row_f = load2(force_xy + 2 * r);
      row_torque = torque[r];
    }
    const Pair2 f = load2(lanes.force_xy + 2 * k);
    if (j < end) {
      store2(force_xy + 2 * j, load2(force_xy + 2 * j) + f);
      torque[j] += lanes.torque_2[k];
    }
    row_f -= f;
    row_torque += lanes.torque_1[k];
  }
  store2(force_xy + 2 * row, row_f);
  torque[row] = row_torque;
}
}  // namespace

// force_range with the particle pairs evaluated in batches of consecutive list entries (the law's
// particle_contacts) and summed in list order, entry after entry across the rows: each entry adds
// its force to its partner and to its row's particle. Particle i's sums are then the same, in the
// same order, as force_range makes them: first what the earlier ranges gave (cross_in_), then the
// entries where it is the partner (rows before i, so earlier in the list), then its own row's
// entries, then (once its row is summed) its walls; and a batch reads only the mid-step motion of
// particles whose rows are not yet summed, which no finished particle changes. The range's wall
// contacts are evaluated first, many at once (wall_contacts_in_lanes). A particle is finished
// (its walls' forces added, body forces, second half kick) as soon as the batches have passed its
// row.
template <ContactLaw L>
void BasicWorld<L>::force_range_in_lanes(std::size_t begin, std::size_t end, double dt_s,
                                         bool kick) {
  if constexpr (!BatchedContactLaw<L>) {
    (void)begin, (void)end, (void)dt_s, (void)kick;  // never called: the path is scalar
  } else {
    if (begin == end) return;  // (an empty world's arrays may have no data at all)
    wall_contacts_in_lanes(begin, end, dt_s);
    start_range_sums(begin, end);
    // The arrays through plain pointers: reached through the World, they would be reloaded after
    // every store.
    const std::uint32_t* const offsets = pairs_.offsets.data();
    const std::uint32_t* const partner = pairs_.partner.data();
    const std::uint32_t* const row_of = pair_rows_.data();
    double* const force_xy = p_.contact_force.data()->data();  // x, y of particle 0, then 1, ...
    double* const torque = p_.torque.data();
    ContactLanes lanes;
    // Pairs with a partner in a later range were evaluated by cross_pairs: read nothing of it.
    lanes.partner_limit = static_cast<std::uint32_t>(end);
    // A world larger than the caches: the next entries' coefficients (the law) and partners (here)
    // asked for ahead. A partner is a neighbour in space, but the cell order puts some of them
    // thousands of rows on, whose lines the processor does not fetch ahead by itself.
    lanes.prefetch = p_.size() >= kPrefetchFromParticles;
    const double* const position = p_.position.data()->data();
    const double* const velocity = p_.velocity.data()->data();
    const double* const spin = p_.angular_velocity.data();
    std::size_t next = begin;  // the first particle not yet finished
    const std::uint32_t last = offsets[end];
    // This range's pairs evaluated by cross_pairs, the first at or after its first entry.
    auto cross = std::lower_bound(cross_.begin(), cross_.end(), offsets[begin],
                                  [](const std::pair<std::uint32_t, std::uint32_t>& a,
                                     std::uint32_t e) { return a.second < e; });
    for (std::uint32_t first = offsets[begin]; first < last; first += lanes.count) {
      lanes.count = std::min<std::uint32_t>(last - first, ContactLanes::kSize);
      lanes.body_1 = row_of + first;
      lanes.partner = partner + first;
      if (lanes.prefetch) {  // the next batch's partners, whose rows are far away in memory
        const std::uint32_t ahead_end =
            std::min<std::uint32_t>(last, first + 2 * ContactLanes::kSize);
        for (std::uint32_t a = first + ContactLanes::kSize; a < ahead_end; ++a) {
          const std::uint32_t j = partner[a];
          if (j >= end) continue;  // another range's: not read here, and its owner writes it
          __builtin_prefetch(force_xy + 2 * j, 1);
          __builtin_prefetch(torque + j, 1);
          __builtin_prefetch(position + 2 * j);
          __builtin_prefetch(velocity + 2 * j);
          __builtin_prefetch(spin + j);
        }
      }
      law_.particle_contacts(pair_k_, first, p_, dt_s, pairs_.history.data(), path_, lanes);
      // The skipped lanes add what cross_pairs found (cross_ is in entry order).
      for (; cross != cross_.end() && cross->second < first + lanes.count; ++cross) {
        const std::uint32_t k = cross->second - first;
        const PairOutput& o = pair_out_[cross->second];
        const std::uint64_t bit = std::uint64_t{1} << k;
        lanes.in_range = o.active ? lanes.in_range | bit : lanes.in_range & ~bit;
        lanes.force_xy[2 * k] = o.force.force_on_2.x();
        lanes.force_xy[2 * k + 1] = o.force.force_on_2.y();
        lanes.torque_1[k] = o.force.torque_1;
      }
      add_to_sums(lanes, end, force_xy, torque);
      const std::uint32_t summed = first + lanes.count;
      std::size_t done = next;
      while (done < end && offsets[done + 1] <= summed) ++done;
      finish_range_in_lanes(next, done, dt_s, kick);
      next = done;
    }
    finish_range_in_lanes(next, end, dt_s, kick);
  }
}

// finish_particle for particles begin..end, whose pairs are summed: their walls' forces (in 2D as
// wall_contacts_in_lanes left them, in 3D one by one), then the rest many at once
// (engine/particle_lanes.hpp).
template <ContactLaw L>
void BasicWorld<L>::finish_range_in_lanes(std::size_t begin, std::size_t end, double dt_s,
                                          bool kick) {
  if (begin == end) return;
  if constexpr (Space::kDimension != 2) {
    for (std::size_t i = begin; i < end; ++i) {
      finish_particle(i, p_.contact_force[i], p_.torque[i], dt_s, kick);
    }
  } else {
    // Their walls' forces (wall_contacts_in_lanes), the last of their sums, in list order.
    for (std::uint32_t e = wall_pairs_.offsets[begin]; e < wall_pairs_.offsets[end]; ++e) {
      if (!wall_active_[e]) continue;
      const std::uint32_t i = wall_rows_[e];
      p_.contact_force[i] += wall_out_[e].force_on_2;
      p_.torque[i] += wall_out_[e].torque_2;
    }
    lanes::FinishRange range;
    range.motion = disk_motion(p_);
    range.contact_force = p_.contact_force.data()->data();
    range.torque = p_.torque.data();
    range.force = p_.force.data()->data();
    range.mass = p_.mass.data();
    range.inertia = p_.inertia.data();
    range.begin = begin;
    range.end = end;
    range.gravity_x_m_s2 = gravity_.x();
    range.gravity_y_m_s2 = gravity_.y();
    range.local_damping = damping_.local;
    range.global_rate_per_s = damping_.global_rate_per_s;
    range.dt_s = dt_s;
    range.kick = kick;
    finish_in_lanes(path_, range);
  }
}

// The wall contacts of particles begin..end, many at once (the law's wall_contacts), into wall_out_
// and wall_active_ as wall_forces_of leaves them; finish_range_in_lanes adds them to the
// particles' sums. A wall contact reads only its particle's mid-step motion, which the force pass
// changes only when it finishes the particle, so they are evaluated at the pass's start, in
// batches of the whole range's wall entries (most particles have none).
template <ContactLaw L>
void BasicWorld<L>::wall_contacts_in_lanes(std::size_t begin, std::size_t end, double dt_s) {
  if constexpr (!BatchedContactLaw<L>) {
    (void)begin, (void)end, (void)dt_s;  // never called: the path is scalar
  } else {
    const std::uint32_t last = wall_pairs_.offsets[end];
    ContactLanes lanes;
    for (std::uint32_t first = wall_pairs_.offsets[begin]; first < last; first += lanes.count) {
      lanes.count = std::min<std::uint32_t>(last - first, ContactLanes::kSize);
      lanes.body_1 = wall_rows_.data() + first;
      lanes.partner = wall_pairs_.partner.data() + first;
      law_.wall_contacts(wall_k_, first, p_, wall_geometry_.data(), dt_s,
                         wall_pairs_.history.data(), path_, lanes);
      for (std::uint32_t k = 0; k < lanes.count; ++k) {
        const std::uint32_t e = first + k;
        const bool active = ((lanes.in_range >> k) & 1) != 0;
        wall_active_[e] = active ? 1 : 0;
        if (!active) continue;
        ContactForce& out = wall_out_[e];
        out.force_on_2 = Vec(lanes.force_xy[2 * k], lanes.force_xy[2 * k + 1]);
        out.torque_1 = lanes.torque_1[k];
        out.torque_2 = lanes.torque_2[k];
      }
    }
  }
}

template <ContactLaw L>
void BasicWorld<L>::sum_wall_forces() {
  for (Vec& f : wall_force_) f.setZero();
  for (std::uint32_t e = 0; e < wall_pairs_.partner.size(); ++e) {
    if (wall_active_[e]) wall_force_[wall_pairs_.partner[e]] -= wall_out_[e].force_on_2;
  }
}

template <ContactLaw L>
void BasicWorld<L>::compute_forces(double dt_s, bool kick) {
  if constexpr (BatchedContactLaw<L>) {
    if (path_ != VectorPath::scalar) law_.write_wall_geometry(walls_, wall_geometry_);
  }
  if (team_) {
    team_->run([&](int m) { cross_pairs(m, dt_s); });
    team_->run([&](int m) {
      const auto k = static_cast<std::size_t>(m);
      force_range(range_begin_[k], range_begin_[k + 1], dt_s, kick);
    });
  } else {
    force_range(0, p_.size(), dt_s, kick);
  }
  sum_wall_forces();
}

template <ContactLaw L>
Observables BasicWorld<L>::observe() const {
  Observables o;
  o.particle_count = p_.size();
  // The springs as the last force pass left them (positions have not moved since), summed in list
  // order.
  for (std::size_t i = 0; i < p_.size(); ++i) {
    for (std::uint32_t e = pairs_.offsets[i]; e < pairs_.offsets[i + 1]; ++e) {
      const std::uint32_t j = pairs_.partner[e];
      const double overlap = p_.radius[i] + p_.radius[j] - (p_.position[j] - p_.position[i]).norm();
      if (!law_.touches(overlap)) continue;
      o.elastic_energy_j += law_.elastic_energy(pair_k_[e], overlap, pairs_.history[e]);
      ++o.contact_count;
    }
  }
  for (std::size_t i = 0; i < p_.size(); ++i) {
    for (std::uint32_t e = wall_pairs_.offsets[i]; e < wall_pairs_.offsets[i + 1]; ++e) {
      const Wall& wall = walls_[wall_pairs_.partner[e]];
      const double overlap =
          p_.radius[i] - (p_.position[i] - wall.closest_point(p_.position[i])).norm();
      if (!law_.touches(overlap)) continue;
      o.elastic_energy_j += law_.elastic_energy(wall_k_[e], overlap, wall_pairs_.history[e]);
      ++o.contact_count;
    }
  }
  double speed_sum = 0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const double v2 = p_.velocity[i].squaredNorm();
    o.kinetic_translational_j += 0.5 * p_.mass[i] * v2;
    if constexpr (Space::kDimension == 2) {
      o.kinetic_rotational_j +=
          0.5 * p_.inertia[i] * p_.angular_velocity[i] * p_.angular_velocity[i];
    } else {
      o.kinetic_rotational_j += 0.5 * p_.inertia[i] * p_.angular_velocity[i].squaredNorm();
    }
    o.gravitational_potential_j -= p_.mass[i] * gravity_.dot(p_.position[i]);
    const double speed = std::sqrt(v2);
    o.max_speed_m_s = std::max(o.max_speed_m_s, speed);
    speed_sum += speed;
  }
  if (!p_.position.empty()) o.mean_speed_m_s = speed_sum / static_cast<double>(p_.size());
  return o;
}

template <ContactLaw L>
std::vector<ContactRecord> BasicWorld<L>::contacts() const {
  // The touching pairs of the current state, for inspection (tests, outputs); not the time step.
  std::vector<ContactRecord> out;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    for (std::uint32_t e = pairs_.offsets[i]; e < pairs_.offsets[i + 1]; ++e) {
      const std::uint32_t j = pairs_.partner[e];
      const double overlap = p_.radius[i] + p_.radius[j] - (p_.position[j] - p_.position[i]).norm();
      if (law_.touches(overlap)) out.push_back({j, static_cast<std::int64_t>(i), overlap});
    }
    for (std::uint32_t e = wall_pairs_.offsets[i]; e < wall_pairs_.offsets[i + 1]; ++e) {
      const std::uint32_t w = wall_pairs_.partner[e];
      const double overlap =
          p_.radius[i] - (p_.position[i] - walls_[w].closest_point(p_.position[i])).norm();
      if (law_.touches(overlap)) {
        out.push_back({static_cast<std::uint32_t>(i), -static_cast<std::int64_t>(w) - 1, overlap});
      }
    }
  }
  return out;
}

template <ContactLaw L>
std::uint64_t BasicWorld<L>::state_hash() const {
  // FNV-1a over the bytes of the dynamic state.
  Fnv1a h;
  const auto mix = [&h](const void* data, std::size_t bytes) { h.mix(data, bytes); };
  for (std::size_t i = 0; i < p_.size(); ++i) {
    mix(p_.position[i].data(), Space::kDimension * sizeof(double));
    mix(p_.velocity[i].data(), Space::kDimension * sizeof(double));
    mix(&p_.angle[i], sizeof(Rotation));
    mix(&p_.angular_velocity[i], sizeof(Rotation));
    mix(&p_.id[i], sizeof(std::uint32_t));
  }
  mix(&steps_, sizeof(steps_));
  return h.value();
}

template class BasicWorld<LinearRollingVdw>;
template class BasicWorld<HertzMindlin>;
template class BasicWorld<LinearRollingVdw3>;

}  // namespace repose::engine
