// The parts that several contact laws share (engine/laws/): the motion of a body at the contact
// point, the Hamaker van der Waals attraction (paper eqs. 5-8) and the cap of a force or moment at
// its Coulomb-type limit.
#pragma once

#include <algorithm>
#include <cmath>

#include "engine/definitions.hpp"
#include "engine/space.hpp"

namespace repose::engine {

// The motion of one body at the contact point (lever_m: from its centre to the contact point).
struct ContactBody {
  Vec velocity{0, 0};  // m/s
  Rotation omega = 0;  // rad/s
  double lever_m = 0;  // distance from the body's centre to the contact point
};

// van der Waals attraction between two spheres of diameters d1, d2 with surface gap Z (eq. 6):
// F = Q / (12 Z^2) d1 d2 / (d1 + d2), Z = max(gap, Z0), zero beyond the cutoff gap.
// For a particle and a wall, d2 -> infinity (eq. 7): F = Q d / (12 Z^2); pass d2 = infinity.
// The size part is constant for a pair: van_der_waals_prefactor (N m^2) is computed once, and
// van_der_waals_force_at applies the gap.
inline double van_der_waals_prefactor(const ContactModelDef& def, double diameter_1_m,
                                      double diameter_2_m) {
  if (def.hamaker_j <= 0) return 0;
  return std::isinf(diameter_2_m)
             ? def.hamaker_j / 12.0 * diameter_1_m
             : def.hamaker_j / 12.0 * diameter_1_m * diameter_2_m / (diameter_1_m + diameter_2_m);
}

inline double van_der_waals_force_at(const ContactModelDef& def, double prefactor_n_m2,
                                     double gap_m) {
  if (prefactor_n_m2 <= 0 || gap_m >= def.vdw_cutoff_m) return 0;
  const double z = std::max(gap_m, def.min_separation_m);
  return prefactor_n_m2 / (z * z);
}

inline double van_der_waals_force(const ContactModelDef& def, double diameter_1_m,
                                  double diameter_2_m, double gap_m) {
  return van_der_waals_force_at(def, van_der_waals_prefactor(def, diameter_1_m, diameter_2_m),
                                gap_m);
}

namespace detail {
// Caps |value| at limit (>= 0); returns whether it was capped (the contact slips). Written as a
// clamp and a select, without a branch: whether a contact slips changes from pair to pair, so a
// branch would be mispredicted often. Same value as copysign(limit, value) when capped.
inline bool cap_magnitude(double& value, double limit) {
  const bool capped = !(std::abs(value) <= limit);
  value = std::min(std::max(value, -limit), limit);
  return capped;
}
}  // namespace detail

}  // namespace repose::engine
