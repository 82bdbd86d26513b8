// The loops of particle_lanes.hpp, included by one translation unit per instruction set, which
// defines REPOSE_LANES_WIDTH (doubles per vector register) and REPOSE_DRIFT_FUNCTION and
// REPOSE_FINISH_FUNCTION (its functions' names).
//
// Each line mirrors a line of BasicWorld::kick_and_drift or finish_particle (engine/world.cpp),
// with the same operations in the same order; a branch there on a particle's value is a select
// here. Past the range's end the last particle is repeated in the lanes (and nothing of it is
// written back). No #include beyond particle_lanes.hpp: see engine/laws/linear_lanes.hpp why.
#include "engine/particle_lanes.hpp"

#if !defined(REPOSE_DRIFT_FUNCTION) || !defined(REPOSE_FINISH_FUNCTION) || \
    !defined(REPOSE_LANES_WIDTH)
#error "define REPOSE_DRIFT_FUNCTION, REPOSE_FINISH_FUNCTION and REPOSE_LANES_WIDTH first"
#endif

namespace repose::engine::lanes {

namespace {

#include "engine/lanes_vector.inc"

// The lanes of particles i .. i + kWidth, or where fewer are left (whole false), of i .. end - 1
// with the last repeated.
struct Disks {
  std::size_t first;
  bool whole;
  std::size_t index[kWidth];
  Disks(std::size_t i, std::size_t end) : first(i), whole(i + kWidth <= end) {
    if (whole) return;
    for (int k = 0; k < kWidth; ++k) {
      index[k] = i + static_cast<std::size_t>(k) < end ? i + static_cast<std::size_t>(k) : end - 1;
    }
  }
  Lanes one(const double* p) const { return whole ? load(p + first) : gather(p, index); }
  void two(const double* p, Lanes& x, Lanes& y) const {
    if (whole) {
      load_pairs(p + 2 * first, x, y);
    } else {
      gather_pairs(p, index, x, y);
    }
  }
  // Stores the lanes of the particles in range.
  void put_one(double* p, Lanes v, std::size_t end) const {
    if (whole) {
      store(p + first, v);
      return;
    }
    for (std::size_t k = 0; first + k < end; ++k) p[first + k] = v[k];
  }
  void put_two(double* p, Lanes x, Lanes y, std::size_t end) const {
    if (whole) {
      store_pairs(p + 2 * first, x, y);
      return;
    }
    for (std::size_t k = 0; first + k < end; ++k) {
      p[2 * (first + k)] = x[k];
      p[2 * (first + k) + 1] = y[k];
    }
  }
};

// 1.0 where v > 0, -1.0 where v < 0, else 0.0 (not a number included).
inline Lanes sign_of(Lanes v) {
  return v > splat(0.0) ? splat(1.0) : (v < splat(0.0) ? splat(-1.0) : splat(0.0));
}

}  // namespace

void REPOSE_DRIFT_FUNCTION(DriftRange& range) {
  // A copy in locals: the stores (memcpy, which may alias anything) would otherwise make the
  // compiler reload every pointer from the range after each.
  const DriftRange r = range;
  const DiskMotion m = r.motion;
  const Lanes dt = splat(r.dt_s);
  const Lanes half = splat(0.5 * r.dt_s);
  const Lanes floor_y = splat(r.floor_y_m);
  // Each lane's largest squared move and whether it fell below the floor; a repeated last
  // particle changes neither.
  Lanes move_sq = splat(0.0);
  Mask below{};
  for (std::size_t i = r.begin; i < r.end; i += kWidth) {
    const Disks d(i, r.end);
    Lanes fx, fy, vx, vy, x, y, ref_x, ref_y;
    d.two(r.force, fx, fy);
    d.two(m.velocity, vx, vy);
    const Lanes half_over_m = half * d.one(m.inverse_mass);
    vx = vx + half_over_m * fx;
    vy = vy + half_over_m * fy;
    const Lanes w = d.one(m.angular_velocity) + half * d.one(m.inverse_inertia) * d.one(r.torque);
    d.two(m.position, x, y);
    x = x + dt * vx;
    y = y + dt * vy;
    const Lanes angle = d.one(m.angle) + dt * w;
    d.put_two(m.velocity, vx, vy, r.end);
    d.put_one(m.angular_velocity, w, r.end);
    d.put_two(m.position, x, y, r.end);
    d.put_one(m.angle, angle, r.end);
    d.two(r.reference, ref_x, ref_y);
    const Lanes dx = x - ref_x;
    const Lanes dy = y - ref_y;
    const Lanes d2 = dx * dx + dy * dy;
    move_sq = move_sq < d2 ? d2 : move_sq;  // std::max(move_sq, d2)
    below = below | (y < floor_y);
  }
  // The largest of the lanes' largest (a maximum, which no order of taking it changes).
  double largest = 0;
  for (int k = 0; k < kWidth; ++k) largest = largest < move_sq[k] ? move_sq[k] : largest;
  range.max_move_sq_m2 = largest;
  range.fell = any(below);
}

void REPOSE_FINISH_FUNCTION(const FinishRange& range) {
  const FinishRange r = range;  // in locals, as in the drift
  const DiskMotion m = r.motion;
  const Lanes gx = splat(r.gravity_x_m_s2);
  const Lanes gy = splat(r.gravity_y_m_s2);
  const Lanes alpha = splat(r.local_damping);
  const Lanes rate = splat(r.global_rate_per_s);
  const Lanes half = splat(0.5 * r.dt_s);
  for (std::size_t i = r.begin; i < r.end; i += kWidth) {
    const Disks d(i, r.end);
    Lanes fx, fy, vx, vy;
    d.two(r.contact_force, fx, fy);
    d.two(m.velocity, vx, vy);
    const Lanes mass = d.one(r.mass);
    Lanes torque = d.one(r.torque);
    Lanes w = d.one(m.angular_velocity);
    fx = fx + mass * gx;
    fy = fy + mass * gy;
    if (r.local_damping > 0) {  // F_d = -alpha |F| sign(v), each component
      fx = fx - alpha * abs_lanes(fx) * sign_of(vx);
      fy = fy - alpha * abs_lanes(fy) * sign_of(vy);
      torque = torque - alpha * abs_lanes(torque) * sign_of(w);
    }
    if (r.global_rate_per_s > 0) {
      const Lanes rate_m = rate * mass;
      fx = fx - rate_m * vx;
      fy = fy - rate_m * vy;
      torque = torque - rate * d.one(r.inertia) * w;
    }
    d.put_two(r.force, fx, fy, r.end);
    d.put_one(r.torque, torque, r.end);
    if (r.kick) {
      const Lanes half_over_m = half * d.one(m.inverse_mass);
      vx = vx + half_over_m * fx;
      vy = vy + half_over_m * fy;
      w = w + half * d.one(m.inverse_inertia) * torque;
      d.put_two(m.velocity, vx, vy, r.end);
      d.put_one(m.angular_velocity, w, r.end);
    }
  }
}

}  // namespace repose::engine::lanes
