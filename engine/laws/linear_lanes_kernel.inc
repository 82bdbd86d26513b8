// The loop of linear_lanes.hpp, included by one translation unit per instruction set, which
// defines REPOSE_LANES_FUNCTION (its function's name) and REPOSE_LANES_WIDTH (doubles per vector
// register: 2 for SSE2, 4 for AVX2, 8 for AVX-512).
//
// Written with GCC's vector types (engine/lanes_vector.inc), so that the lanes are exactly what
// is written. Each line mirrors a line of LinearRollingVdw::particle_contact and
// touching_contact (linear_rolling_vdw.hpp), with the same operations in the same order; a branch
// there is a select here, of values computed in every lane. std::max(a, b) is written
// a < b ? b : a and std::min(a, b) b < a ? b : a, as the standard library defines them, and |x|
// clears the sign bit, so that they agree for every input (not a number included).
//
// No #include beyond linear_lanes.hpp: see there why.
#include "engine/laws/linear_lanes.hpp"

#if !defined(REPOSE_LANES_FUNCTION) || !defined(REPOSE_LANES_WIDTH)
#error \
    "define REPOSE_LANES_FUNCTION and REPOSE_LANES_WIDTH before including linear_lanes_kernel.inc"
#endif

namespace repose::engine::lanes {

namespace {

#include "engine/lanes_vector.inc"

// Limits x to [-limit, limit] as std::min(std::max(x, -limit), limit); sets capped where
// !(|x| <= limit) (detail::cap_magnitude).
inline Lanes cap(Lanes x, Lanes limit, Mask& capped) {
  capped = ~(abs_lanes(x) <= limit);
  const Lanes minus_limit = -limit;
  const Lanes floor = x < minus_limit ? minus_limit : x;
  return limit < floor ? limit : floor;
}

// Asks the cache for the pair coefficients and histories kAheadEntries entries past entry e: a
// cache line of each coefficient's array and two of the histories' (two doubles per entry). A
// hint, which never faults, wherever it points; the address is computed as an integer, since it
// may lie past an array's end. Always inlined: GCC finds that a function made of prefetches has
// no effect, and deletes its calls.
constexpr std::size_t kAheadEntries = 512;
__attribute__((always_inline)) inline void prefetch_at(const double* array, std::size_t offset) {
  __builtin_prefetch(reinterpret_cast<const void*>(reinterpret_cast<std::uintptr_t>(array) +
                                                   offset * sizeof(double)));
}
__attribute__((always_inline)) inline void prefetch_ahead(const LinearPairBatch& b, std::size_t e) {
  const LinearPairFields& f = b.pair;
  const std::size_t ahead = e + kAheadEntries;
  prefetch_at(f.kn, ahead);
  prefetch_at(f.ks, ahead);
  prefetch_at(f.normal_dashpot, ahead);
  prefetch_at(f.shear_dashpot, ahead);
  prefetch_at(f.rolling_dashpot, ahead);
  prefetch_at(f.radius_1_m, ahead);
  prefetch_at(f.radius_2_m, ahead);
  prefetch_at(f.vdw_n_m2, ahead);
  prefetch_at(f.vdw_touching_n, ahead);
  prefetch_at(b.history, 2 * ahead);  // two doubles per entry: two lines per 8 entries
  prefetch_at(b.history, 2 * ahead + 8);
}

// The springs of the vector at lane: written at its entries e[k] but for the lanes past the batch's
// end and the skipped lanes (partner at or beyond the limit), left as they are; with two stores
// where neither is among them (plain).
inline void store_history(const LinearPairBatch& b, const std::size_t* e, std::uint32_t lane,
                          bool plain, Lanes shear, Lanes rolling) {
  if (plain) {
    store_pairs(b.history + 2 * e[0], shear, rolling);
    return;
  }
  for (int k = 0; k < kWidth && lane + static_cast<std::uint32_t>(k) < b.count; ++k) {
    if (b.partner[lane + k] >= b.partner_limit) continue;
    b.history[2 * e[k]] = shear[k];
    b.history[2 * e[k] + 1] = rolling[k];
  }
}

// The constants of the loop, each in every lane.
struct Splats {
  Lanes zero, half, cutoff, z0, friction, rolling_resistance, reach;
};

// One vector of a batch: lanes lane .. lane + kWidth, list entries e[k], bodies i[k] and j[k]
// (whole: no lane past the batch's end; plain: whole with no lane skipped). kPlain: a plain
// vector whose bodies are read straight from the batch's lists, and of whose entries only e[0]
// is read. Returns the bits of the lanes in range (none past the batch's end).
template <bool kPlain, class Index>
__attribute__((always_inline)) inline std::uint64_t one_vector(const LinearPairBatch& b,
                                                               std::uint32_t lane,
                                                               const std::size_t* e, const Index* i,
                                                               const Index* j, bool whole,
                                                               bool plain, const Splats& c) {
  whole = kPlain || whole;
  plain = kPlain || plain;
  const double dt = b.dt_s;
  const Lanes zero = c.zero;
  const Lanes half = c.half;
  const Lanes cutoff = c.cutoff;
  const Lanes z0 = c.z0;
  const Lanes reach = c.reach;
  const LinearPairFields& f = b.pair;
  const auto field = [&](const double* p) { return whole ? load(p + e[0]) : gather(p, e); };

  // Geometry: branch x_j - x_i, its length, the unit normal n (x if the centres coincide).
  Lanes xi, yi, xj, yj;
  gather_pairs(b.position, i, xi, yi);
  gather_pairs(b.position, j, xj, yj);
  const Lanes bx = xj - xi;
  const Lanes by = yj - yi;
  const Lanes dist_sq = bx * bx + by * by;
  const Lanes radius_1 = field(f.radius_1_m);
  const Lanes radius_2 = field(f.radius_2_m);
  const Lanes radius_sum = radius_1 + radius_2;
  const Mask in_range = dist_sq < (radius_sum + reach) * (radius_sum + reach);
  // Lanes past the batch's end repeat its last entry: not counted.
  const std::uint64_t live =
      lane_bits(in_range) &
      (whole ? ~std::uint64_t{0} : (std::uint64_t{1} << (b.count - lane)) - 1);
  if (live == 0) {  // no pair of this vector interacts: its springs are released, nothing more
    store_history(b, e, lane, plain, zero, zero);
    return 0;
  }
  const Lanes dist = sqrt_lanes(dist_sq);
  const Mask has_normal = dist > zero;
  const Lanes nx = has_normal ? bx / dist : splat(1.0);
  const Lanes ny = has_normal ? by / dist : zero;
  const Lanes overlap = radius_sum - dist;
  const Mask touching = overlap > zero;

  // Touching: the contact point midway through the overlap; t = perpendicular(n).
  const Lanes lever_1 = radius_1 - half * overlap;
  const Lanes lever_2 = radius_2 - half * overlap;
  const Lanes tx = -ny;
  const Lanes ty = nx;
  Lanes vxi, vyi, vxj, vyj;
  gather_pairs(b.velocity, i, vxi, vyi);
  gather_pairs(b.velocity, j, vxj, vyj);
  const Lanes rvx = vxj - vxi;
  const Lanes rvy = vyj - vyi;
  const Lanes w1 = gather(b.angular_velocity, i);
  const Lanes w2 = gather(b.angular_velocity, j);
  const Lanes normal_velocity = rvx * nx + rvy * ny;
  const Lanes slip_velocity = (rvx * tx + rvy * ty) - (w1 * lever_1 + w2 * lever_2);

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
                                c.friction * normal_spring, sliding);
  shear_spring = sliding ? shear_total : shear_spring;

  // 3. Rolling spring (k_r = ks Rbar^2, eq. 10; Rbar, eq. 11), dashpot and limit mu_r Rbar F_n
  // (eqs. 9-14).
  const Lanes relative_omega = w1 - w2;
  const Lanes rbar = radius_1 * radius_2 / radius_sum;
  const Lanes kr = field(f.ks) * rbar * rbar;
  Lanes rolling_spring = old_rolling - kr * relative_omega * dt;
  Mask rolling;
  const Lanes rolling_total = cap(rolling_spring - field(f.rolling_dashpot) * relative_omega,
                                  c.rolling_resistance * rbar * normal_spring, rolling);
  rolling_spring = rolling ? rolling_total : rolling_spring;

  const Lanes normal_total = normal_spring + normal_dashpot;
  const Lanes touch_fx = normal_total * nx + shear_total * tx;
  const Lanes touch_fy = normal_total * ny + shear_total * ty;
  const Lanes touch_t1 = -lever_1 * shear_total + rolling_total;
  const Lanes touch_t2 = -lever_2 * shear_total - rolling_total;

  // van der Waals: touching, eq. 6 at Z = Z0 (from the rebuild); apart, at the gap, zero at or
  // beyond the cutoff (van_der_waals_force_at).
  // Where no lane attracts (a law without van der Waals), each select below picks its second
  // value, so the division is not made.
  const Lanes vdw = field(f.vdw_n_m2);
  const Mask attracts = vdw > zero;
  Lanes apart_fx = zero, apart_fy = zero, fx = touch_fx, fy = touch_fy;
  if (any(attracts)) {
    const Lanes vdw_touching = field(f.vdw_touching_n);
    const Lanes gap = -overlap;
    const Lanes z = gap < z0 ? z0 : gap;
    const Lanes vdw_gap = gap >= cutoff ? zero : vdw / (z * z);
    apart_fx = attracts ? zero - vdw_gap * nx : zero;
    apart_fy = attracts ? zero - vdw_gap * ny : zero;
    fx = attracts ? touch_fx - vdw_touching * nx : touch_fx;
    fy = attracts ? touch_fy - vdw_touching * ny : touch_fy;
  }

  // The outputs, read by the caller only where the pair is in range (batch_in_range); the batch's
  // outputs have room for whole vectors (ContactLanes::kSize is a multiple of 8).
  store_pairs(b.force_xy + 2 * lane, touching ? fx : apart_fx, touching ? fy : apart_fy);
  store(b.torque_1 + lane, touching ? touch_t1 : zero);
  store(b.torque_2 + lane, touching ? touch_t2 : zero);
  // The springs: kept while touching, released otherwise; a skipped lane's left as it is.
  const Mask kept = in_range & touching;
  store_history(b, e, lane, plain, kept ? shear_spring : zero, kept ? rolling_spring : zero);
  return live;
}

// The loop, compiled with and without the prefetches (a test of the flag in every vector cost
// the lift about 1 %).
template <bool kPrefetch>
void pairs(const LinearPairBatch& b) {
  const Splats c{splat(0.0),
                 splat(0.5),
                 splat(b.vdw_cutoff_m),
                 splat(b.min_separation_m),
                 splat(b.pair.friction),
                 splat(b.pair.rolling_resistance),
                 splat(b.pair.reach_m)};
  // Whether a lane of the batch is skipped (never with one thread): else its whole vectors read
  // their bodies straight from the lists, without building the index arrays. (The largest
  // partner, a loop that the compiler makes in vector lanes; a test per lane that stops at the
  // first skipped one was a loop of branches, 8 % of the kernel.)
  std::uint32_t top = 0;
  for (std::uint32_t l = 0; l < b.count; ++l) top = top < b.partner[l] ? b.partner[l] : top;
  const bool skips = top >= b.partner_limit;
  std::uint64_t batch_in_range = 0;
  for (std::uint32_t lane = 0; lane < b.count; lane += kWidth) {
    if (!skips && lane + kWidth <= b.count) {
      const std::size_t e0 = b.first + lane;
      // Once per 8 entries (a cache line of each field).
      if (kPrefetch && e0 % 8 < kWidth) prefetch_ahead(b, e0);
      batch_in_range |=
          one_vector<true>(b, lane, &e0, b.body_1 + lane, b.partner + lane, true, true, c) << lane;
      continue;
    }
    // The lanes of this vector: entries e[k], bodies i[k] and j[k]. Past the batch's end the last
    // entry is repeated (and nothing of it is written back).
    // A skipped lane reads the row's particle as body 2.
    std::size_t e[kWidth], i[kWidth], j[kWidth];
    bool any_skipped = false;
    for (int k = 0; k < kWidth; ++k) {
      const std::uint32_t l = lane + static_cast<std::uint32_t>(k) < b.count
                                  ? lane + static_cast<std::uint32_t>(k)
                                  : b.count - 1;
      e[k] = b.first + l;
      i[k] = b.body_1[l];
      const std::uint32_t partner = b.partner[l];
      const bool skipped = partner >= b.partner_limit;
      any_skipped = any_skipped || skipped;
      j[k] = skipped ? i[k] : partner;
    }
    const bool whole = lane + kWidth <= b.count;
    if (kPrefetch && e[0] % 8 < kWidth) prefetch_ahead(b, e[0]);
    batch_in_range |= one_vector<false>(b, lane, e, i, j, whole, whole && !any_skipped, c) << lane;
  }
  *b.in_range = batch_in_range;
}

}  // namespace

void REPOSE_LANES_FUNCTION(const LinearPairBatch& b) {
  if (b.prefetch) {
    pairs<true>(b);
  } else {
    pairs<false>(b);
  }
}

}  // namespace repose::engine::lanes
