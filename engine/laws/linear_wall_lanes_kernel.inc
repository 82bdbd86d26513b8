// The particle-wall loop of linear_lanes.hpp (LinearWallBatch), included by the units of
// linear_lanes_kernel.inc after it (whose vector helpers and cap() it uses), which define
// REPOSE_WALLS_FUNCTION (its function's name).
//
// Each line mirrors a line of Wall::closest_point (wall.hpp), LinearRollingVdw::wall_contact,
// touching_contact (linear_rolling_vdw.hpp) and van_der_waals_force_at (contact_parts.hpp), with
// the same operations in the same order; a branch there is a select here. The wall is body 1: its
// spin and lever are 0, so its terms are written with zeros (0 * 0 + x is not always x: -0.0).
// std::clamp(v, lo, hi) is v < lo ? lo : (hi < v ? hi : v), as std::min(std::max(v, lo), hi).

#if !defined(REPOSE_WALLS_FUNCTION)
#error "define REPOSE_WALLS_FUNCTION before including linear_wall_lanes_kernel.inc"
#endif

namespace repose::engine::lanes {

void REPOSE_WALLS_FUNCTION(const LinearWallBatch& b) {
  const double dt = b.dt_s;
  const Lanes zero = splat(0.0);
  const Lanes minus_zero = splat(-0.0);
  const Lanes one = splat(1.0);
  const Lanes cutoff = splat(b.vdw_cutoff_m);
  const Lanes z0 = splat(b.min_separation_m);
  const LinearPairFields& f = b.pair;
  const Lanes friction = splat(f.friction);
  const Lanes rolling_resistance = splat(f.rolling_resistance);
  const Lanes reach = splat(f.reach_m);
  std::uint64_t batch_in_range = 0;
  for (std::uint32_t lane = 0; lane < b.count; lane += kWidth) {
    // Past the batch's end the last entry is repeated (and nothing of it is written back).
    std::size_t e[kWidth], i[kWidth], w[kWidth];
    for (int k = 0; k < kWidth; ++k) {
      const std::uint32_t l = lane + static_cast<std::uint32_t>(k) < b.count
                                  ? lane + static_cast<std::uint32_t>(k)
                                  : b.count - 1;
      e[k] = b.first + l;
      i[k] = b.particle[l];
      w[k] = static_cast<std::size_t>(b.wall[l]) * kWallFields;
    }
    const bool whole = lane + kWidth <= b.count;
    const auto field = [&](const double* p) { return whole ? load(p + e[0]) : gather(p, e); };
    const auto wall_field = [&](int offset) { return gather(b.wall_geometry + offset, w); };

    // The closest point of the segment: a + s (b - a), s = clamp((p - a).(b - a) / |b - a|^2).
    Lanes px, py;
    gather_pairs(b.position, i, px, py);
    const Lanes ax = wall_field(0);
    const Lanes ay = wall_field(1);
    const Lanes abx = wall_field(2);
    const Lanes aby = wall_field(3);
    const Lanes s_free = ((px - ax) * abx + (py - ay) * aby) / wall_field(4);
    const Lanes s = s_free < zero ? zero : (one < s_free ? one : s_free);
    // The branch: the particle's centre less the closest point.
    const Lanes bx = px - (ax + s * abx);
    const Lanes by = py - (ay + s * aby);
    const Lanes dist_sq = bx * bx + by * by;
    // "Not at or beyond range": a centre that is not a number meets the wall.
    // The range (R + reach)^2, R = 0 + R2 (wall_pair's R, bit for bit: R > 0).
    const Lanes radius = field(f.radius_1_m) + field(f.radius_2_m);
    const Mask in_range = ~(dist_sq >= (radius + reach) * (radius + reach));
    const std::uint64_t live =
        lane_bits(in_range) &
        (whole ? ~std::uint64_t{0} : (std::uint64_t{1} << (b.count - lane)) - 1);
    if (live == 0) {  // no contact of this vector: its springs released, nothing more
      if (whole) {
        store_pairs(b.history + 2 * e[0], zero, zero);
      } else {
        for (int k = 0; k < kWidth && lane + static_cast<std::uint32_t>(k) < b.count; ++k) {
          b.history[2 * e[k]] = 0.0;
          b.history[2 * e[k] + 1] = 0.0;
        }
      }
      continue;
    }
    batch_in_range |= live << lane;
    const Lanes dist = sqrt_lanes(dist_sq);
    const Mask has_normal = dist > zero;
    const Lanes nx = has_normal ? bx / dist : wall_field(7);
    const Lanes ny = has_normal ? by / dist : wall_field(8);
    const Lanes overlap = radius - dist;
    const Mask touching = overlap > zero;

    // Touching: body 1 the wall (its velocity, no spin, lever 0), body 2 the particle (lever
    // dist: the contact point is on the wall); t = perpendicular(n).
    const Lanes tx = -ny;
    const Lanes ty = nx;
    Lanes vx, vy;
    gather_pairs(b.velocity, i, vx, vy);
    const Lanes rvx = vx - wall_field(5);
    const Lanes rvy = vy - wall_field(6);
    const Lanes spin = gather(b.angular_velocity, i);
    const Lanes normal_velocity = rvx * nx + rvy * ny;
    const Lanes slip_velocity = (rvx * tx + rvy * ty) - (zero * zero + spin * dist);

    // 1. Normal spring and dashpot.
    const Lanes normal_spring = field(f.kn) * overlap;
    const Lanes normal_dashpot = -field(f.normal_dashpot) * normal_velocity;

    // 2. Shear spring, dashpot and Coulomb limit.
    Lanes old_shear, old_rolling;
    if (whole) {
      load_pairs(b.history + 2 * e[0], old_shear, old_rolling);
    } else {
      gather_pairs(b.history, e, old_shear, old_rolling);
    }
    Lanes shear_spring = old_shear - field(f.ks) * slip_velocity * dt;
    Mask sliding;
    const Lanes shear_total = cap(shear_spring - field(f.shear_dashpot) * slip_velocity,
                                  friction * normal_spring, sliding);
    shear_spring = sliding ? shear_total : shear_spring;

    // 3. Rolling spring (k_r = ks Rbar^2, eq. 10, Rbar = R for a wall), dashpot and limit
    // mu_r Rbar F_n (eqs. 9-14).
    const Lanes relative_omega = zero - spin;
    const Lanes kr = field(f.ks) * radius * radius;
    Lanes rolling_spring = old_rolling - kr * relative_omega * dt;
    Mask rolling;
    const Lanes rolling_total = cap(rolling_spring - field(f.rolling_dashpot) * relative_omega,
                                    rolling_resistance * radius * normal_spring, rolling);
    rolling_spring = rolling ? rolling_total : rolling_spring;

    const Lanes normal_total = normal_spring + normal_dashpot;
    const Lanes touch_fx = normal_total * nx + shear_total * tx;
    const Lanes touch_fy = normal_total * ny + shear_total * ty;
    const Lanes touch_t1 = minus_zero * shear_total + rolling_total;  // -lever_1 F_s, lever_1 0
    const Lanes touch_t2 = -dist * shear_total - rolling_total;

    // van der Waals, eq. 7, at every gap below the cutoff (zero without attraction): subtracted
    // from the force, touching or not.
    Lanes fx = touching ? touch_fx : zero;
    Lanes fy = touching ? touch_fy : zero;
    const Lanes vdw = field(f.vdw_n_m2);
    const Lanes gap = -overlap;
    const Mask attracts =
        ~(vdw <= zero) & ~(gap >= cutoff);  // as the scalar test, for not a number
    Lanes vdw_force = zero;
    if (any(attracts)) {
      const Lanes z = gap < z0 ? z0 : gap;
      vdw_force = attracts ? vdw / (z * z) : zero;
    }
    fx = fx - vdw_force * nx;
    fy = fy - vdw_force * ny;

    store_pairs(b.force_xy + 2 * lane, fx, fy);
    store(b.torque_1 + lane, touching ? touch_t1 : zero);
    store(b.torque_2 + lane, touching ? touch_t2 : zero);
    // The springs: kept while touching, released otherwise.
    const Mask kept = in_range & touching;
    const Lanes new_shear = kept ? shear_spring : zero;
    const Lanes new_rolling = kept ? rolling_spring : zero;
    if (whole) {
      store_pairs(b.history + 2 * e[0], new_shear, new_rolling);
    } else {
      for (int k = 0; k < kWidth && lane + static_cast<std::uint32_t>(k) < b.count; ++k) {
        b.history[2 * e[k]] = new_shear[k];
        b.history[2 * e[k] + 1] = new_rolling[k];
      }
    }
  }
  *b.in_range = batch_in_range;
}

}  // namespace repose::engine::lanes
