// World: creation, the time step and the observables (see world.hpp for the step's stages).
#include "engine/world.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "engine/contact_model.hpp"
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
  search_.rebuild(p_.position, p_.radius, walls_, pairs_, wall_pairs_);
  // Forces at t = 0 from the initial positions; springs start unloaded (no increment).
  compute_forces(0.0);
}

void World::set_wall_velocity(std::size_t wall, const Vec& velocity_m_s) {
  if (wall >= walls_.size()) throw DefinitionError("wall", "no wall " + std::to_string(wall));
  if (!velocity_m_s.allFinite()) throw DefinitionError("wall.velocity", "must be finite");
  walls_[wall].velocity = velocity_m_s;
}

void World::step() {
  const double half = 0.5 * dt_;
  const std::size_t n = p_.size();
  for (std::size_t i = 0; i < n; ++i) {
    p_.velocity[i] += (half * p_.inverse_mass[i]) * p_.force[i];
    p_.angular_velocity[i] += half * p_.inverse_inertia[i] * p_.torque[i];
    p_.position[i] += dt_ * p_.velocity[i];
    p_.angle[i] += dt_ * p_.angular_velocity[i];
  }
  for (Wall& w : walls_) {
    w.a += dt_ * w.velocity;
    w.b += dt_ * w.velocity;
  }
  delete_fallen_particles();
  if (search_.needs_rebuild(p_.position, walls_)) {
    search_.rebuild(p_.position, p_.radius, walls_, pairs_, wall_pairs_);
  }
  compute_forces(dt_);
  for (std::size_t i = 0; i < p_.size(); ++i) {
    p_.velocity[i] += (half * p_.inverse_mass[i]) * p_.force[i];
    p_.angular_velocity[i] += half * p_.inverse_inertia[i] * p_.torque[i];
  }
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
  // Forces of the remaining particles without the removed ones' contacts (no spring increment).
  compute_forces(0.0);
  return removed;
}

void World::compact(const std::vector<char>& keep) {
  const std::vector<std::int64_t> new_index = p_.compact(keep);
  pairs_.remap(new_index, p_.size(), true);
  wall_pairs_.remap(new_index, p_.size(), false);
  search_.remap(new_index, p_.size());
}

void World::compute_forces(double dt_s) {
  const std::size_t n = p_.size();
  const ContactModelDef& c = contact_;
  for (std::size_t i = 0; i < n; ++i) {
    p_.contact_force[i].setZero();
    p_.torque[i] = 0;
  }
  for (Vec& f : wall_force_) f.setZero();
  elastic_energy_ = 0;
  touching_ = 0;

  // Particle-particle contacts.
  for (std::size_t i = 0; i < n; ++i) {
    const Vec xi = p_.position[i];
    const double ri = p_.radius[i];
    for (std::uint32_t e = pairs_.offsets[i]; e < pairs_.offsets[i + 1]; ++e) {
      const std::uint32_t j = pairs_.partner[e];
      ContactHistory& history = pairs_.history[e];
      const Vec d = p_.position[j] - xi;
      const double rj = p_.radius[j];
      const double range = ri + rj + reach_m_;
      const double dist_sq = d.squaredNorm();
      if (dist_sq >= range * range) {
        history = ContactHistory{};
        continue;
      }
      const double dist = std::sqrt(dist_sq);
      ContactGeometry g;
      g.normal = dist > 0 ? Vec(d / dist) : Vec(1, 0);
      g.overlap_m = ri + rj - dist;
      g.effective_radius_m = ri * rj / (ri + rj);  // eq. 11

      ContactCoefficients k;
      ContactBody b1, b2;
      b1.velocity = p_.velocity[i];
      b1.omega = p_.angular_velocity[i];
      b2.velocity = p_.velocity[j];
      b2.omega = p_.angular_velocity[j];
      if (g.overlap_m > 0) {
        const SpringStiffness s = spring_stiffness(c, mass_model_, thickness_m_, ri, rj);
        const double m_eff = 1.0 / (p_.inverse_mass[i] + p_.inverse_mass[j]);
        // eq. 16: I_r = 1 / (1/(I1 + m1 r1^2) + 1/(I2 + m2 r2^2)), needed by the rolling dashpot
        const double inertia_r = c.rolling_damping_ratio > 0
                                     ? 1.0 / (1.0 / (p_.inertia[i] + p_.mass[i] * ri * ri) +
                                              1.0 / (p_.inertia[j] + p_.mass[j] * rj * rj))
                                     : 0.0;
        k = touching_coefficients(c, s.kn, s.ks, m_eff, g.effective_radius_m, inertia_r, c.friction,
                                  c.rolling_resistance);
        // The contact point lies midway through the overlap.
        b1.lever_m = ri - 0.5 * g.overlap_m;
        b2.lever_m = rj - 0.5 * g.overlap_m;
      }
      const double vdw = van_der_waals_force(c, 2 * ri, 2 * rj, -g.overlap_m);
      const ContactResult r = evaluate_contact(g, k, b1, b2, vdw, dt_s, history);
      p_.contact_force[j] += r.force_on_2;
      p_.contact_force[i] -= r.force_on_2;
      p_.torque[i] += r.torque_1;
      p_.torque[j] += r.torque_2;
      elastic_energy_ += r.elastic_energy_j;
      touching_ += r.touching ? 1 : 0;
    }
  }

  // Particle-wall contacts: body 1 is the wall (infinite mass, no spin), body 2 the particle.
  for (std::size_t i = 0; i < n; ++i) {
    const Vec xi = p_.position[i];
    const double ri = p_.radius[i];
    for (std::uint32_t e = wall_pairs_.offsets[i]; e < wall_pairs_.offsets[i + 1]; ++e) {
      const std::uint32_t w = wall_pairs_.partner[e];
      ContactHistory& history = wall_pairs_.history[e];
      const Wall& wall = walls_[w];
      const Vec d = xi - wall.closest_point(xi);
      const double range = ri + reach_m_;
      const double dist_sq = d.squaredNorm();
      if (dist_sq >= range * range) {
        history = ContactHistory{};
        continue;
      }
      const double dist = std::sqrt(dist_sq);
      ContactGeometry g;
      g.normal = dist > 0 ? Vec(d / dist) : wall.unit_normal();
      g.overlap_m = ri - dist;
      g.effective_radius_m = ri;  // Rbar = R for a wall

      ContactCoefficients k;
      ContactBody b1, b2;
      b1.velocity = wall.velocity;
      b2.velocity = p_.velocity[i];
      b2.omega = p_.angular_velocity[i];
      if (g.overlap_m > 0) {
        const SpringStiffness s = spring_stiffness(c, mass_model_, thickness_m_, ri, kInfinity);
        // eq. 16 with a wall of infinite inertia: I_r = I + m r^2.
        k = touching_coefficients(c, s.kn, s.ks, p_.mass[i], ri,
                                  p_.inertia[i] + p_.mass[i] * ri * ri, c.wall_friction,
                                  c.wall_rolling_resistance);
        b2.lever_m = dist;  // the contact point is on the wall
      }
      const double vdw = van_der_waals_force(c, 2 * ri, kInfinity, -g.overlap_m);
      const ContactResult r = evaluate_contact(g, k, b1, b2, vdw, dt_s, history);
      p_.contact_force[i] += r.force_on_2;
      wall_force_[w] -= r.force_on_2;
      p_.torque[i] += r.torque_2;
      elastic_energy_ += r.elastic_energy_j;
      touching_ += r.touching ? 1 : 0;
    }
  }

  // Body forces and damping of the motion (eq. 3 and local damping).
  const double alpha = damping_.local;
  const double rate = damping_.global_rate_per_s;
  for (std::size_t i = 0; i < n; ++i) {
    Vec f = p_.contact_force[i] + p_.mass[i] * gravity_;
    double torque = p_.torque[i];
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
  }
}

Observables World::observe() const {
  Observables o;
  o.particle_count = p_.size();
  o.elastic_energy_j = elastic_energy_;
  o.contact_count = touching_;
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
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const void* data, std::size_t bytes) {
    const auto* c = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < bytes; ++k) {
      h ^= c[k];
      h *= 1099511628211ull;
    }
  };
  for (std::size_t i = 0; i < p_.size(); ++i) {
    mix(p_.position[i].data(), 2 * sizeof(double));
    mix(p_.velocity[i].data(), 2 * sizeof(double));
    mix(&p_.angle[i], sizeof(double));
    mix(&p_.angular_velocity[i], sizeof(double));
    mix(&p_.id[i], sizeof(std::uint32_t));
  }
  mix(&steps_, sizeof(steps_));
  return h;
}

}  // namespace repose::engine
