// The particles' own work in the time step over many particles at once (issue 23): the first half
// kick and drift (BasicWorld::kick_and_drift) and the finish (BasicWorld::finish_particle, after
// the walls: body forces, damping, second half kick), for disks, written as loops without
// branches over consecutive particles so that 2, 4 or 8 of them fill the lanes of a vector
// register.
//
// As engine/laws/linear_lanes.hpp: the loops (particle_lanes_kernel.inc) are compiled once per
// instruction set (particle_lanes_sse2.cpp, _avx2.cpp, _avx512.cpp) with -ffp-contract=off, each
// lane makes the scalar code's IEEE operations in its order, and this header is the units' whole
// interface, plain pointers and doubles. The world calls the unit of its vector path.
#pragma once

#include <cstddef>
#include <cstdint>

namespace repose::engine::lanes {

// The disks' arrays: vectors as x, y pairs (particle i's at 2i and 2i + 1), angles and spins as
// one double per disk.
struct DiskMotion {
  double* position = nullptr;               // m
  double* velocity = nullptr;               // m/s
  double* angle = nullptr;                  // rad
  double* angular_velocity = nullptr;       // rad/s
  const double* inverse_mass = nullptr;     // 1/kg
  const double* inverse_inertia = nullptr;  // 1/(kg m^2)
};

// Particles begin .. end: v += (dt/2 / m) F, w += (dt/2 / I) T, x += dt v, angle += dt w; returns
// the largest squared move since the list's reference positions (m^2) in max_move_sq and whether
// any disk is now below floor_y_m.
struct DriftRange {
  DiskMotion motion;
  const double* force = nullptr;      // N, x, y pairs
  const double* torque = nullptr;     // N m
  const double* reference = nullptr;  // m, x, y pairs: the positions at the list's last rebuild
  std::size_t begin = 0;
  std::size_t end = 0;
  double dt_s = 0;
  double floor_y_m = 0;  // -infinity where no floor deletes disks
  double max_move_sq_m2 = 0;
  bool fell = false;
};

// Particles begin .. end, whose contact force and torque sums (walls included) are complete:
// F = F_contact + m g, local damping F -= alpha |F| sign(v) per component (and on the torque with
// the spin), global damping F -= rate m v and T -= rate I w, stored as the force and torque; then,
// if kick, v += (dt/2 / m) F and w += (dt/2 / I) T.
struct FinishRange {
  DiskMotion motion;
  const double* contact_force = nullptr;  // N, x, y pairs
  double* torque = nullptr;               // N m: the contact torque in, the total out
  double* force = nullptr;                // N, x, y pairs: out
  const double* mass = nullptr;           // kg
  const double* inertia = nullptr;        // kg m^2
  std::size_t begin = 0;
  std::size_t end = 0;
  double gravity_x_m_s2 = 0;
  double gravity_y_m_s2 = 0;
  double local_damping = 0;      // alpha; none unless > 0
  double global_rate_per_s = 0;  // none unless > 0
  double dt_s = 0;
  bool kick = false;
};

// The same loops for each instruction set; the CPU must have the set of the one called.
void drift_sse2(DriftRange& range);
void drift_avx2(DriftRange& range);
void drift_avx512(DriftRange& range);
void finish_sse2(const FinishRange& range);
void finish_avx2(const FinishRange& range);
void finish_avx512(const FinishRange& range);

}  // namespace repose::engine::lanes
