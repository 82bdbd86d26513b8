// World: creation, the time step and the observables (see world.hpp for the step's stages).
#include "engine/world.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "engine/contact_model.hpp"
#include "engine/fnv1a.hpp"
#include "engine/mass_model.hpp"
#include "engine/time_step.hpp"

namespace repose::engine {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace

World::World(const WorldDef& def)
    : contact_(def.contact),
      mass_model_(def.mass_model.value_or(MassModel::disk)),
      thickness_m_(def.thickness_m),
      gravity_(def.gravity),
      damping_(def.damping),
      deletion_height_m_(def.deletion_height_m),
      reach_m_(def.contact.hamaker_j > 0 ? def.contact.vdw_cutoff_m : 0.0),
      search_(0, 0) {
  def.validate();

  stability_limit_ = stability_limit(def).time_step_s;
  dt_ = checked_time_step(def);

  double r_min = kInfinity;
  for (const ParticleDef& pd : def.particles) r_min = std::min(r_min, pd.radius_m);
  const double skin =
      def.neighbor_skin_m > 0 ? def.neighbor_skin_m : (std::isinf(r_min) ? 0.0 : 0.2 * r_min);
  search_ = NeighborSearch(reach_m_, skin);

  for (std::size_t i = 0; i < def.particles.size(); ++i) {
    const ParticleDef& pd = def.particles[i];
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
  p_.torque.assign(p_.size(), 0.0);
  p_.contact_force.assign(p_.size(), Vec::Zero());
  for (const WallDef& wd : def.walls) walls_.push_back(Wall{wd.name, wd.a, wd.b, wd.velocity});
  wall_force_.assign(walls_.size(), Vec::Zero());

  delete_fallen_particles();
  rebuild_lists();
  // Forces at t = 0 from the initial positions; springs start unloaded (no increment).
  compute_forces(0.0, false);
}

void World::set_wall_velocity(std::size_t wall, const Vec& velocity_m_s) {
  if (wall >= walls_.size()) throw DefinitionError("wall", "no wall " + std::to_string(wall));
  if (!velocity_m_s.allFinite()) throw DefinitionError("wall.velocity", "must be finite");
  walls_[wall].velocity = velocity_m_s;
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

void World::set_threads(int threads) {
  if (threads < 1) throw DefinitionError("threads", "must be at least 1");
  if (threads == this->threads()) return;
  team_ = threads > 1 ? std::make_unique<ThreadTeam>(threads) : nullptr;
  prepare_thread_buffers();
}

void World::kick_and_drift(std::size_t begin, std::size_t end, double& max_move_sq, bool& fell) {
  // Everything the loop reads besides the arrays' elements is held in locals: a store of an
  // Eigen vector (an SSE store, which may alias anything) would otherwise make the compiler
  // reload the time step and every array's data pointer from the World after each store.
  const double dt = dt_;
  const double half = 0.5 * dt;
  const double floor_y =
      deletion_height_m_ ? *deletion_height_m_ : -std::numeric_limits<double>::infinity();
  Vec* const position = p_.position.data();
  Vec* const velocity = p_.velocity.data();
  double* const angle = p_.angle.data();
  double* const omega = p_.angular_velocity.data();
  const Vec* const force = p_.force.data();
  const double* const torque = p_.torque.data();
  const double* const inverse_mass = p_.inverse_mass.data();
  const double* const inverse_inertia = p_.inverse_inertia.data();
  const Vec* const reference = search_.reference_position().data();
  double move_sq = 0;
  bool below = false;
  for (std::size_t i = begin; i < end; ++i) {
    const Vec v = velocity[i] + (half * inverse_mass[i]) * force[i];
    const double w = omega[i] + half * inverse_inertia[i] * torque[i];
    const Vec x = position[i] + dt * v;
    velocity[i] = v;
    omega[i] = w;
    position[i] = x;
    angle[i] += dt * w;
    move_sq = std::max(move_sq, (x - reference[i]).squaredNorm());
    below = below | (x.y() < floor_y);
  }
  max_move_sq = move_sq;
  fell = below;
}

void World::step() {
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
    team_->run([&](int m) {
      const auto [b, e] = share(n, m, members);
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
    w.a += dt_ * w.velocity;
    w.b += dt_ * w.velocity;
  }
  if (fell) delete_fallen_particles();
  if (fell || search_.needs_rebuild(max_move_sq, walls_)) rebuild_lists();
  compute_forces(dt_, true);
  time_ += dt_;
  ++steps_;
}

void World::delete_fallen_particles() {
  if (!deletion_height_m_) return;
  const double floor_y = *deletion_height_m_;
  const auto below = [floor_y](const Vec& x) { return x.y() < floor_y; };
  if (std::none_of(p_.position.begin(), p_.position.end(), below)) return;
  std::vector<char> keep(p_.size());
  for (std::size_t i = 0; i < p_.size(); ++i) keep[i] = below(p_.position[i]) ? 0 : 1;
  compact(keep);
}

std::size_t World::remove_particles(const std::function<bool(std::size_t)>& remove) {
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

void World::compact(const std::vector<char>& keep) {
  const std::vector<std::int64_t> new_index = p_.compact(keep);
  pairs_.remap(new_index, p_.size(), true);
  wall_pairs_.remap(new_index, p_.size(), false);
  search_.remap(new_index, p_.size());
}

void World::rebuild_lists() {
  sort_by_cell();
  search_.rebuild(p_.position, p_.radius, walls_, pairs_, wall_pairs_);
  refresh_pair_constants();
}

namespace {

// Interleaves the low 32 bits of x and y (x in the even bits): the Morton (Z-order) code.
std::uint64_t morton(std::uint32_t x, std::uint32_t y) {
  auto spread = [](std::uint64_t v) {
    v &= 0xFFFFFFFFull;
    v = (v | (v << 16)) & 0x0000FFFF0000FFFFull;
    v = (v | (v << 8)) & 0x00FF00FF00FF00FFull;
    v = (v | (v << 4)) & 0x0F0F0F0F0F0F0F0Full;
    v = (v | (v << 2)) & 0x3333333333333333ull;
    v = (v | (v << 1)) & 0x5555555555555555ull;
    return v;
  };
  return spread(x) | (spread(y) << 1);
}

}  // namespace

void World::sort_by_cell() {
  const std::size_t n = p_.size();
  if (n < 2) return;
  // Cells of the neighbour grid's size; the curve visits them in 2 x 2 blocks, recursively.
  const double r_max = *std::max_element(p_.radius.begin(), p_.radius.end());
  const double cell = 2.0 * r_max + reach_m_ + search_.skin_m();
  Vec origin = p_.position[0];
  for (const Vec& x : p_.position) origin = origin.cwiseMin(x);
  std::vector<std::pair<std::uint64_t, std::uint32_t>> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec c = (p_.position[i] - origin) / cell;
    // Clamped to the curve's range: a particle 4e9 cells away (or not a number) only loses
    // locality.
    const auto clamped = [](double u) { return u < 4.0e9 ? u : 4.0e9; };
    const auto cx = static_cast<std::uint32_t>(clamped(c.x()));
    const auto cy = static_cast<std::uint32_t>(clamped(c.y()));
    key[i] = {morton(cx, cy), static_cast<std::uint32_t>(i)};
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

void World::refresh_pair_constants() {
  const ContactModelDef& c = contact_;
  const std::size_t n = p_.size();
  pair_k_.resize(pairs_.partner.size());
  for (std::size_t i = 0; i < n; ++i) {
    const double ri = p_.radius[i];
    for (std::uint32_t e = pairs_.offsets[i]; e < pairs_.offsets[i + 1]; ++e) {
      const std::uint32_t j = pairs_.partner[e];
      const double rj = p_.radius[j];
      PairConstants& pc = pair_k_[e];
      pc.radius_sum_m = ri + rj;
      pc.range_sq_m2 = (pc.radius_sum_m + reach_m_) * (pc.radius_sum_m + reach_m_);
      pc.effective_radius_m = ri * rj / (ri + rj);  // eq. 11
      const SpringStiffness s = spring_stiffness(c, mass_model_, thickness_m_, ri, rj);
      const double m_eff = 1.0 / (p_.inverse_mass[i] + p_.inverse_mass[j]);
      // eq. 16: I_r = 1 / (1/(I1 + m1 r1^2) + 1/(I2 + m2 r2^2)), needed by the rolling dashpot
      const double inertia_r = c.rolling_damping_ratio > 0
                                   ? 1.0 / (1.0 / (p_.inertia[i] + p_.mass[i] * ri * ri) +
                                            1.0 / (p_.inertia[j] + p_.mass[j] * rj * rj))
                                   : 0.0;
      pc.k = touching_coefficients(c, s.kn, s.ks, m_eff, pc.effective_radius_m, inertia_r,
                                   c.friction, c.rolling_resistance);
      // eq. 6 at unit gap: F = Q / (12 Z^2) d1 d2 / (d1 + d2)
      pc.vdw_n_m2 = van_der_waals_prefactor(c, 2 * ri, 2 * rj);
      pc.vdw_touching_n = van_der_waals_force_at(c, pc.vdw_n_m2, 0.0);
    }
  }
  wall_k_.resize(wall_pairs_.partner.size());
  for (std::size_t i = 0; i < n; ++i) {
    const double ri = p_.radius[i];
    for (std::uint32_t e = wall_pairs_.offsets[i]; e < wall_pairs_.offsets[i + 1]; ++e) {
      PairConstants& pc = wall_k_[e];
      pc.radius_sum_m = ri;
      pc.range_sq_m2 = (ri + reach_m_) * (ri + reach_m_);
      pc.effective_radius_m = ri;  // Rbar = R for a wall
      const SpringStiffness s = spring_stiffness(c, mass_model_, thickness_m_, ri, kInfinity);
      // eq. 16 with a wall of infinite inertia: I_r = I + m r^2.
      pc.k =
          touching_coefficients(c, s.kn, s.ks, p_.mass[i], ri, p_.inertia[i] + p_.mass[i] * ri * ri,
                                c.wall_friction, c.wall_rolling_resistance);
      pc.vdw_n_m2 = van_der_waals_prefactor(c, 2 * ri, kInfinity);
      pc.vdw_touching_n = van_der_waals_force_at(c, pc.vdw_n_m2, 0.0);
    }
  }
  wall_out_.resize(wall_pairs_.partner.size());
  wall_active_.resize(wall_pairs_.partner.size());
  prepare_thread_buffers();
}

void World::prepare_thread_buffers() {
  const std::size_t n = p_.size();
  const int members = threads();
  member_move_sq_.assign(static_cast<std::size_t>(members), 0.0);
  member_fell_.assign(static_cast<std::size_t>(members), 0);
  range_begin_.resize(static_cast<std::size_t>(members) + 1);
  for (int m = 0; m < members; ++m)
    range_begin_[static_cast<std::size_t>(m)] = share(n, m, members).first;
  range_begin_[static_cast<std::size_t>(members)] = n;
  // Pairs whose partner belongs to a later member: evaluated first (cross_), then summed into
  // their partner before the partner's own pairs (cross_in_, in entry order).
  cross_.assign(static_cast<std::size_t>(members), {});
  cross_in_offsets_.assign(n + 1, 0);
  cross_in_entry_.clear();
  if (members == 1) return;
  pair_out_.resize(pairs_.partner.size());
  for (int m = 0; m < members; ++m) {
    const std::size_t end = range_begin_[static_cast<std::size_t>(m) + 1];
    for (std::size_t i = range_begin_[static_cast<std::size_t>(m)]; i < end; ++i) {
      for (std::uint32_t e = pairs_.offsets[i]; e < pairs_.offsets[i + 1]; ++e) {
        if (pairs_.partner[e] >= end) {
          cross_[static_cast<std::size_t>(m)].push_back({static_cast<std::uint32_t>(i), e});
          ++cross_in_offsets_[pairs_.partner[e] + 1];
        }
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) cross_in_offsets_[i + 1] += cross_in_offsets_[i];
  cross_in_entry_.resize(cross_in_offsets_[n]);
  std::vector<std::uint32_t> fill(cross_in_offsets_.begin(), cross_in_offsets_.end() - 1);
  for (const auto& list : cross_) {  // members in order, so each partner's entries in entry order
    for (const auto& [i, e] : list) cross_in_entry_[fill[pairs_.partner[e]]++] = e;
  }
}

// The force of pair e (row i, partner j) known to be within range.
inline void World::pair_contact(std::size_t i, std::uint32_t e, double dt_s, ContactForce& out) {
  const std::uint32_t j = pairs_.partner[e];
  const PairConstants& pc = pair_k_[e];
  ContactHistory& history = pairs_.history[e];
  const Vec d = p_.position[j] - p_.position[i];
  const double dist = std::sqrt(d.squaredNorm());
  const Vec n = dist > 0 ? Vec(d / dist) : Vec(1, 0);
  const double overlap = pc.radius_sum_m - dist;
  if (overlap > 0) {
    // The contact point lies midway through the overlap.
    const ContactBody b1{p_.velocity[i], p_.angular_velocity[i], p_.radius[i] - 0.5 * overlap};
    const ContactBody b2{p_.velocity[j], p_.angular_velocity[j], p_.radius[j] - 0.5 * overlap};
    out = touching_contact(n, overlap, pc.effective_radius_m, pc.k, b1, b2, dt_s, history);
    // Touching, the gap is below Z0: eq. 6 at Z = Z0, computed at the rebuild.
    if (pc.vdw_n_m2 > 0) out.force_on_2 -= pc.vdw_touching_n * n;
  } else {
    history = ContactHistory{};  // apart: the springs are released
    out = ContactForce{};
    if (pc.vdw_n_m2 > 0)
      out.force_on_2 -= van_der_waals_force_at(contact_, pc.vdw_n_m2, -overlap) * n;
  }
}

// Whether pair e (row i) is within range; one that is not has its history reset.
inline bool World::pair_in_range(std::size_t i, std::uint32_t e) {
  const Vec d = p_.position[pairs_.partner[e]] - p_.position[i];
  if (d.squaredNorm() < pair_k_[e].range_sq_m2) return true;
  pairs_.history[e] = ContactHistory{};
  return false;
}

bool World::pair_force(std::size_t i, std::uint32_t e, double dt_s, ContactForce& out) {
  if (!pair_in_range(i, e)) return false;
  pair_contact(i, e, dt_s, out);
  return true;
}

// Particle-wall contacts: body 1 is the wall (infinite mass, no spin), body 2 the particle.
void World::wall_forces_of(std::size_t i, double dt_s, Vec& force, double& torque) {
  const Vec xi = p_.position[i];
  for (std::uint32_t e = wall_pairs_.offsets[i]; e < wall_pairs_.offsets[i + 1]; ++e) {
    const Wall& wall = walls_[wall_pairs_.partner[e]];
    const PairConstants& pc = wall_k_[e];
    ContactHistory& history = wall_pairs_.history[e];
    const Vec d = xi - wall.closest_point(xi);
    const double range = pc.radius_sum_m + reach_m_;
    const double dist_sq = d.squaredNorm();
    wall_active_[e] = 0;
    if (dist_sq >= range * range) {
      history = ContactHistory{};
      continue;
    }
    const double dist = std::sqrt(dist_sq);
    const Vec n = dist > 0 ? Vec(d / dist) : wall.unit_normal();
    const double overlap = pc.radius_sum_m - dist;
    ContactForce out;
    if (overlap > 0) {
      const ContactBody b1{wall.velocity, 0.0, 0.0};
      // The contact point is on the wall.
      const ContactBody b2{p_.velocity[i], p_.angular_velocity[i], dist};
      out = touching_contact(n, overlap, pc.effective_radius_m, pc.k, b1, b2, dt_s, history);
    } else {
      history = ContactHistory{};
    }
    out.force_on_2 -= van_der_waals_force_at(contact_, pc.vdw_n_m2, -overlap) * n;
    force += out.force_on_2;
    torque += out.torque_2;
    wall_out_[e] = out;
    wall_active_[e] = 1;
  }
}

// Body forces and damping of the motion (eq. 3 and local damping), then the second half kick.
inline void World::finish_particle(std::size_t i, Vec contact_force, double torque, double dt_s,
                                   bool kick) {
  const double alpha = damping_.local;
  const double rate = damping_.global_rate_per_s;
  p_.contact_force[i] = contact_force;
  Vec f = contact_force + p_.mass[i] * gravity_;
  if (alpha > 0) {
    const Vec& v = p_.velocity[i];
    f.x() -= alpha * std::abs(f.x()) * (v.x() > 0 ? 1.0 : (v.x() < 0 ? -1.0 : 0.0));
    f.y() -= alpha * std::abs(f.y()) * (v.y() > 0 ? 1.0 : (v.y() < 0 ? -1.0 : 0.0));
    const double w = p_.angular_velocity[i];
    torque -= alpha * std::abs(torque) * (w > 0 ? 1.0 : (w < 0 ? -1.0 : 0.0));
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

// Threads, first pass: the pairs of member m whose partner belongs to a later member.
void World::cross_pairs(int member, double dt_s) {
  for (const auto& [i, e] : cross_[static_cast<std::size_t>(member)]) {
    PairOutput& o = pair_out_[e];
    o.active = pair_force(i, e, dt_s, o.force);
  }
}

// The force pass over particles begin..end (one thread's range; the whole world on one thread).
// Each particle's force is summed in list order: the pairs where it is the partner (first those
// of earlier ranges, evaluated by cross_pairs, then those of its own range as they come), then its
// own pairs, then its walls; then it is finished (body forces, damping, second half kick), which
// no later row reads.
void World::force_range(std::size_t begin, std::size_t end, double dt_s, bool kick) {
  for (std::size_t i = begin; i < end; ++i) {
    p_.contact_force[i].setZero();
    p_.torque[i] = 0;
  }
  if (!cross_in_entry_.empty()) {
    for (std::size_t j = begin; j < end; ++j) {
      for (std::uint32_t k = cross_in_offsets_[j]; k < cross_in_offsets_[j + 1]; ++k) {
        const PairOutput& o = pair_out_[cross_in_entry_[k]];
        if (!o.active) continue;
        p_.contact_force[j] += o.force.force_on_2;
        p_.torque[j] += o.force.torque_2;
      }
    }
  }
  for (std::size_t i = begin; i < end; ++i) {
    Vec f_i = p_.contact_force[i];
    double torque_i = p_.torque[i];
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
    wall_forces_of(i, dt_s, f_i, torque_i);
    finish_particle(i, f_i, torque_i, dt_s, kick);
  }
}

void World::sum_wall_forces() {
  for (Vec& f : wall_force_) f.setZero();
  for (std::uint32_t e = 0; e < wall_pairs_.partner.size(); ++e) {
    if (wall_active_[e]) wall_force_[wall_pairs_.partner[e]] -= wall_out_[e].force_on_2;
  }
}

void World::compute_forces(double dt_s, bool kick) {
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

Observables World::observe() const {
  Observables o;
  o.particle_count = p_.size();
  // The springs as the last force pass left them (positions have not moved since), summed in list
  // order.
  for (std::size_t i = 0; i < p_.size(); ++i) {
    for (std::uint32_t e = pairs_.offsets[i]; e < pairs_.offsets[i + 1]; ++e) {
      const double overlap =
          pair_k_[e].radius_sum_m - (p_.position[pairs_.partner[e]] - p_.position[i]).norm();
      if (overlap <= 0) continue;
      o.elastic_energy_j += contact_elastic_energy(overlap, pair_k_[e].k, pairs_.history[e]);
      ++o.contact_count;
    }
  }
  for (std::size_t i = 0; i < p_.size(); ++i) {
    for (std::uint32_t e = wall_pairs_.offsets[i]; e < wall_pairs_.offsets[i + 1]; ++e) {
      const Wall& wall = walls_[wall_pairs_.partner[e]];
      const double overlap =
          wall_k_[e].radius_sum_m - (p_.position[i] - wall.closest_point(p_.position[i])).norm();
      if (overlap <= 0) continue;
      o.elastic_energy_j += contact_elastic_energy(overlap, wall_k_[e].k, wall_pairs_.history[e]);
      ++o.contact_count;
    }
  }
  double speed_sum = 0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const double v2 = p_.velocity[i].squaredNorm();
    o.kinetic_translational_j += 0.5 * p_.mass[i] * v2;
    o.kinetic_rotational_j += 0.5 * p_.inertia[i] * p_.angular_velocity[i] * p_.angular_velocity[i];
    o.gravitational_potential_j -= p_.mass[i] * gravity_.dot(p_.position[i]);
    const double speed = std::sqrt(v2);
    o.max_speed_m_s = std::max(o.max_speed_m_s, speed);
    speed_sum += speed;
  }
  if (!p_.position.empty()) o.mean_speed_m_s = speed_sum / static_cast<double>(p_.size());
  return o;
}

std::vector<ContactRecord> World::contacts() const {
  // The touching pairs of the current state, for inspection (tests, outputs); not the time step.
  std::vector<ContactRecord> out;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    for (std::uint32_t e = pairs_.offsets[i]; e < pairs_.offsets[i + 1]; ++e) {
      const std::uint32_t j = pairs_.partner[e];
      const double overlap = p_.radius[i] + p_.radius[j] - (p_.position[j] - p_.position[i]).norm();
      if (overlap > 0) out.push_back({j, static_cast<std::int64_t>(i), overlap});
    }
    for (std::uint32_t e = wall_pairs_.offsets[i]; e < wall_pairs_.offsets[i + 1]; ++e) {
      const std::uint32_t w = wall_pairs_.partner[e];
      const double overlap =
          p_.radius[i] - (p_.position[i] - walls_[w].closest_point(p_.position[i])).norm();
      if (overlap > 0) {
        out.push_back({static_cast<std::uint32_t>(i), -static_cast<std::int64_t>(w) - 1, overlap});
      }
    }
  }
  return out;
}

std::uint64_t World::state_hash() const {
  // FNV-1a over the bytes of the dynamic state.
  Fnv1a h;
  const auto mix = [&h](const void* data, std::size_t bytes) { h.mix(data, bytes); };
  for (std::size_t i = 0; i < p_.size(); ++i) {
    mix(p_.position[i].data(), 2 * sizeof(double));
    mix(p_.velocity[i].data(), 2 * sizeof(double));
    mix(&p_.angle[i], sizeof(double));
    mix(&p_.angular_velocity[i], sizeof(double));
    mix(&p_.id[i], sizeof(std::uint32_t));
  }
  mix(&steps_, sizeof(steps_));
  return h.value();
}

}  // namespace repose::engine
