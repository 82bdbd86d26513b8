// Contact adhesion of the Hertz-Mindlin law (hertz_mindlin.hpp): JKR theory and LIGGGHTS's
// simplified JKR. Both act between touching bodies, unlike Hamaker's van der Waals
// (contact_parts.hpp), which acts across gaps.
//
// JKR (Johnson, Kendall and Roberts 1971; Johnson, Contact Mechanics, 1985, section 5.5), for a
// contact of effective radius R*, modulus E* and work of adhesion w (J/m^2; w = 2 gamma for two
// surfaces of surface energy gamma), contact radius a and approach delta:
//   delta = a^2 / R* - sqrt(2 pi w a / E*)
//   F     = 4 E* a^3 / (3 R*) - sqrt(8 pi w E* a^3)          (repulsive positive)
// The force at delta = 0 is -8/9 F_c, its least value -F_c with F_c = 3/2 pi w R* the pull-off
// force under load control; under displacement control (DEM) the contact stretches to the approach
// -delta_c, delta_c = 3/4 (pi^2 w^2 R* / E*^2)^(1/3), where it breaks at F = -5/9 F_c. A contact
// forms only when the bodies touch (delta >= 0) and lasts until delta < -delta_c: the hysteresis
// of making and breaking a contact.
//
// Simplified JKR (LIGGGHTS `cohesion sjkr`): an attraction k A along the normal, k the cohesion
// energy density (J/m^3) and A the area of the circle where the two undeformed spheres intersect.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

namespace repose::engine {

// JKR's contact radius a (m) at approach delta (m, >= -delta_c): the largest root of
// x^4 - c x - R* delta = 0 for x = sqrt(a), c = R* sqrt(2 pi w / E*), by Newton's method from
// above (the polynomial is convex for x > 0, so the iterates fall monotonically to that root).
inline double jkr_contact_radius_m(double overlap_m, double r_star_m, double e_star_pa,
                                   double work_of_adhesion_j_m2) {
  const double c = r_star_m * std::sqrt(2.0 * std::numbers::pi * work_of_adhesion_j_m2 / e_star_pa);
  const double r_delta = r_star_m * overlap_m;
  // Above the root: x^4 = c x + R* delta <= 2 max(c x, R* delta).
  double x = std::max(std::cbrt(2.0 * c), std::sqrt(std::sqrt(std::max(2.0 * r_delta, 0.0))));
  for (int k = 0; k < 100; ++k) {
    const double x3 = x * x * x;
    const double slope = 4.0 * x3 - c;
    if (!(slope > 0)) break;  // at the double root (delta = -delta_c)
    const double step = (x3 * x - c * x - r_delta) / slope;
    x -= step;
    if (!(step > 1e-15 * x)) break;
  }
  return x * x;
}

// JKR's normal force (N, repulsive positive) at contact radius a.
inline double jkr_normal_force_n(double contact_radius_m, double r_star_m, double e_star_pa,
                                 double work_of_adhesion_j_m2) {
  const double a3 = contact_radius_m * contact_radius_m * contact_radius_m;
  return 4.0 * e_star_pa * a3 / (3.0 * r_star_m) -
         std::sqrt(8.0 * std::numbers::pi * work_of_adhesion_j_m2 * e_star_pa * a3);
}

// F_c = 3/2 pi w R* (N).
inline double jkr_pull_off_force_n(double r_star_m, double work_of_adhesion_j_m2) {
  return 1.5 * std::numbers::pi * work_of_adhesion_j_m2 * r_star_m;
}

// delta_c = 3/4 (pi^2 w^2 R* / E*^2)^(1/3) (m): the contact breaks at the approach -delta_c.
inline double jkr_break_separation_m(double r_star_m, double e_star_pa,
                                     double work_of_adhesion_j_m2) {
  const double pi_w = std::numbers::pi * work_of_adhesion_j_m2;
  return 0.75 * std::cbrt(pi_w * pi_w * r_star_m / (e_star_pa * e_star_pa));
}

// The area (m^2) of the circle where two spheres of radii r1, r2 whose centres are dist apart
// intersect (0 when they do not): pi/4 (-(d - r1 - r2)(d + r1 - r2)(d - r1 + r2)(d + r1 + r2)) /
// d^2.
inline double lens_area_m2(double dist_m, double r1_m, double r2_m) {
  const double d = dist_m;
  const double product =
      -(d - r1_m - r2_m) * (d + r1_m - r2_m) * (d - r1_m + r2_m) * (d + r1_m + r2_m);
  return product > 0 ? 0.25 * std::numbers::pi * product / (d * d) : 0.0;
}

// The same for a sphere of radius r whose centre is dist from a plane: pi (r^2 - dist^2).
inline double wall_lens_area_m2(double dist_m, double r_m) {
  return dist_m < r_m ? std::numbers::pi * (r_m * r_m - dist_m * dist_m) : 0.0;
}

}  // namespace repose::engine
