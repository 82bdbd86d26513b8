// The linear rolling van der Waals law over many pairs at once (issue 23): the same equations as
// LinearRollingVdw::particle_contact and wall_contact (linear_rolling_vdw.hpp), written as loops
// without branches over a batch of consecutive list entries, so that the compiler evaluates 2, 4
// or 8 contacts in the lanes of one vector register.
//
// The loops (linear_lanes_kernel.inc for particle pairs, linear_wall_lanes_kernel.inc for
// particle-wall contacts) are compiled three times, in translation units of their own:
// for the baseline x86-64 (SSE2), for AVX2 and for AVX-512 (F, DQ, VL); engine/vector_path.hpp
// picks one at run time from what the CPU has. Every unit is compiled with -ffp-contract=off (no
// fused multiply-add: AVX2 and AVX-512 have it, and it rounds once where the scalar code rounds
// twice) and -fno-math-errno (so that sqrt is the instruction, correctly rounded in every lane).
// Each lane performs the scalar code's IEEE operations in the scalar code's order, and the branches
// become selects of values computed either way, so every path gives the scalar path's bits.
//
// This header is the units' whole interface, plain pointers and doubles: the units include no
// Eigen and no standard containers, so that no inline function compiled for AVX can be chosen by
// the linker for the baseline code (one definition rule).
#pragma once

#include <cstddef>
#include <cstdint>

namespace repose::engine::lanes {

// The pair coefficients of a whole list, one array per field (structure of arrays), indexed by
// list entry, and those that every pair of the list shares; with them the loops compute the rest
// of LinearRollingVdw::Pair (linear_rolling_vdw.hpp) with particle_pair's and wall_pair's
// operations: the radius sum R1 + R2, the range (R1 + R2 + reach)^2, Rbar = R1 R2 / (R1 + R2)
// (eq. 11; R2 for a wall, whose R1 is 0) and k_r = ks Rbar^2 (eq. 10). Each step streams the
// arrays once, so what is computed from them in a few operations is not stored (issue 23).
struct LinearPairFields {
  const double* kn;               // N/m
  const double* ks;               // N/m
  const double* normal_dashpot;   // N s/m
  const double* shear_dashpot;    // N s/m
  const double* rolling_dashpot;  // N m s/rad
  const double* radius_1_m;       // R1, body 1's (0 for a wall)
  const double* radius_2_m;       // R2, body 2's
  const double* vdw_n_m2;
  const double* vdw_touching_n;
  double friction;            // mu: the list's one material pair
  double rolling_resistance;  // mu_r
  double reach_m;             // how far beyond touching a pair interacts (m)
};

// One batch: list entries first .. first + count, lane k = entry first + k.
struct LinearPairBatch {
  LinearPairFields pair;
  std::uint32_t first = 0;
  std::uint32_t count = 0;
  const std::uint32_t* body_1 = nullptr;   // per lane: the row's particle
  const std::uint32_t* partner = nullptr;  // per lane: the partner
  // A lane whose partner is at or beyond it is skipped (evaluated elsewhere): body 2 is read as
  // the row's particle, and its history is left as it is.
  std::uint32_t partner_limit = 0xffffffffu;
  // The particles: positions and velocities as x, y pairs (m, m/s), spins (rad/s). (Their radii
  // are the pairs': LinearPairFields.)
  const double* position = nullptr;
  const double* velocity = nullptr;
  const double* angular_velocity = nullptr;
  // The list's contact histories, two doubles per entry (shear force N, rolling moment N m),
  // read and written.
  double* history = nullptr;
  double dt_s = 0;
  // Whether to ask the cache for the coefficients and histories of entries further on (a list
  // larger than the caches, whose many arrays the processor's own prefetching does not keep up
  // with; in a smaller one it costs 3-15 %: BasicWorld::kPrefetchFromParticles).
  bool prefetch = false;
  double vdw_cutoff_m = 0;      // van der Waals acts across gaps below it
  double min_separation_m = 0;  // Z0
  // Per lane, what the pair gives its bodies (ContactLanes), written where it is in range (and
  // perhaps elsewhere): the force on body 2 (N), added to body 2 and subtracted from body 1, x and
  // y side by side (lane k's at 2k and 2k + 1); the torques on bodies 1 and 2 (N m, added).
  double* force_xy = nullptr;
  double* torque_1 = nullptr;
  double* torque_2 = nullptr;
  // Bit k set where lane k's pair is in range (dist^2 < range^2): a pair out of range adds
  // nothing, and its springs are released. A skipped lane's bit is meaningless.
  std::uint64_t* in_range = nullptr;
};

// The walls' geometry for the wall batches, per wall kWallFields doubles: the end point a (m, x,
// y), b - a (m), |b - a|^2 (m^2), the velocity (m/s), Wall::unit_normal() (the normal of a centre
// on the wall), and one of padding. LinearRollingVdw::write_wall_geometry computes b - a and
// |b - a|^2 with Wall::closest_point's expressions, so the same bits (WallLanes tests).
constexpr int kWallFields = 10;

// One batch of particle-wall contacts, as LinearRollingVdw::wall_contact gives them with the
// closest point of the segment (Wall::closest_point): wall list entries first .. first + count,
// lane k = entry first + k, between particle[k] and wall[k] (body 1 the wall).
struct LinearWallBatch {
  LinearPairFields pair;  // the wall pairs' coefficients, by wall entry
  std::uint32_t first = 0;
  std::uint32_t count = 0;
  const std::uint32_t* particle = nullptr;  // per lane
  const std::uint32_t* wall = nullptr;      // per lane
  const double* wall_geometry = nullptr;    // kWallFields per wall
  const double* position = nullptr;         // the particles' (as LinearPairBatch)
  const double* velocity = nullptr;
  const double* angular_velocity = nullptr;
  double* history = nullptr;  // the wall list's, two doubles per entry, read and written
  double dt_s = 0;
  double vdw_cutoff_m = 0;
  double min_separation_m = 0;
  // Per lane, written where it is in range (and perhaps elsewhere): the force on the particle (N,
  // x and y side by side), the torque on the wall and on the particle (N m).
  double* force_xy = nullptr;
  double* torque_1 = nullptr;
  double* torque_2 = nullptr;
  std::uint64_t* in_range = nullptr;  // bit k set where lane k is in range
};

// The same loops for each instruction set; the CPU must have the set of the one called.
void linear_pairs_sse2(const LinearPairBatch& batch);
void linear_pairs_avx2(const LinearPairBatch& batch);
void linear_pairs_avx512(const LinearPairBatch& batch);
void linear_walls_sse2(const LinearWallBatch& batch);
void linear_walls_avx2(const LinearWallBatch& batch);
void linear_walls_avx512(const LinearWallBatch& batch);

}  // namespace repose::engine::lanes
