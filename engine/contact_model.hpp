// The contact law: PFC "linear" + "rrlinear" + Hamaker van der Waals, for disks in 2D.
//
// One contact is evaluated by evaluate_contact() in a fixed order (as MercuryDPM's
// Interaction::computeForce does): geometry, then the normal part, then friction and rolling, which
// read the normal spring force, then van der Waals, which acts across small gaps as well as in
// contact. Each part is a few lines with the paper's equation next to it.
//
// Conventions. A contact joins body 1 and body 2 (for a particle-wall contact body 1 is the wall);
// n is the unit normal from body 1 to body 2 and t = perpendicular(n). The force returned acts on
// body 2; body 1 receives its opposite. Choices where codes differ, stated once here:
//  - the normal spring has no tension (F = kn delta, delta > 0) and the normal dashpot acts in full
//    while the bodies overlap (PFC linear, dashpot mode 0), so the restitution coefficient is
//    exactly exp(-pi beta / sqrt(1 - beta^2));
//  - the Coulomb limit and the rolling-torque limit (eq. 13) use the linear spring's normal force,
//    as PFC does; the van der Waals force is added outside the contact law, as the paper's Fish
//    function did, so it enters the limits only through the overlap it causes;
//  - the limits apply to the total shear force and rolling moment (spring plus dashpot, as LAMMPS
//    does): a sliding contact carries exactly mu F_n, its spring set to that and its dashpot off,
//    and likewise a contact rolling at the limit carries exactly mu_r Rbar F_n.
#pragma once

#include <cmath>

#include "engine/definitions.hpp"
#include "engine/space.hpp"

namespace repose::engine {

// What a contact remembers from step to step; kept across neighbour-list rebuilds.
struct ContactHistory {
  double shear_force_n = 0;       // incremental shear spring force along t (on body 2)
  double rolling_moment_n_m = 0;  // rolling spring moment M_r^k (on body 1; body 2 gets -M)
};

// The motion of one body at the contact.
struct ContactBody {
  Vec velocity{0, 0};  // m/s
  Rotation omega = 0;  // rad/s
  double lever_m = 0;  // distance from the body's centre to the contact point
};

// Shared geometry, computed once per contact.
struct ContactGeometry {
  Vec normal{1, 0};               // unit, body 1 -> body 2
  double overlap_m = 0;           // delta = R1 + R2 - distance (> 0 in contact); negative: the gap
  double effective_radius_m = 0;  // Rbar, eq. 11: 1/Rbar = 1/R1 + 1/R2; R for a wall
};

// Per-contact coefficients, from the radii and masses of the two bodies.
struct ContactCoefficients {
  double kn = 0;                  // N/m
  double ks = 0;                  // N/m
  double kr = 0;                  // N m/rad, eq. 10: k_r = ks Rbar^2
  double normal_dashpot = 0;      // N s/m, 2 beta_n sqrt(m_eff kn)
  double shear_dashpot = 0;       // N s/m, 2 beta_s sqrt(m_eff ks)
  double rolling_dashpot = 0;     // N m s/rad, eqs. 14-15: eta_r sqrt(I_r k_r)
  double friction = 0;            // mu
  double rolling_resistance = 0;  // mu_r
};

// Coefficients of a touching contact from its springs (N/m), effective mass m_eff (kg), effective
// radius Rbar (m) and the rolling inertia I_r of eq. 16 (kg m^2).
inline ContactCoefficients touching_coefficients(const ContactModelDef& def, double kn, double ks,
                                                 double m_eff, double rbar, double inertia_r,
                                                 double friction, double rolling_resistance) {
  ContactCoefficients k;
  k.kn = kn;
  k.ks = ks;
  k.kr = ks * rbar * rbar;  // eq. 10: k_r = ks Rbar^2
  k.normal_dashpot = 2.0 * def.normal_damping_ratio * std::sqrt(m_eff * kn);
  k.shear_dashpot =
      def.shear_damping_ratio > 0 ? 2.0 * def.shear_damping_ratio * std::sqrt(m_eff * ks) : 0.0;
  // eqs. 14-15: C_r = eta_r C_crit, C_crit = sqrt(I_r k_r)
  k.rolling_dashpot =
      def.rolling_damping_ratio > 0 ? def.rolling_damping_ratio * std::sqrt(inertia_r * k.kr) : 0.0;
  k.friction = friction;
  k.rolling_resistance = rolling_resistance;
  return k;
}

struct ContactResult {
  Vec force_on_2{0, 0};  // N; body 1 receives -force_on_2
  double torque_1 = 0;   // N m
  double torque_2 = 0;   // N m
  bool touching = false;
  double normal_spring_force_n = 0;  // kn delta
  double elastic_energy_j = 0;       // stored in the normal, shear and rolling springs
};

// PFC deformability: kn = A E* / L with A = 2 r t in 2D (r = min(R1, R2)), or pi r^2 for the sphere
// mass model; L = R1 + R2 for two particles, L = R for a particle and a wall (pass r2 = infinity).
double normal_stiffness_from_modulus(const ContactModelDef& def, MassModel mass_model,
                                     double thickness_m, double radius_1_m, double radius_2_m);

// van der Waals attraction between two spheres of diameters d1, d2 with surface gap Z (eq. 6):
// F = Q / (12 Z^2) d1 d2 / (d1 + d2), Z = max(gap, Z0), zero beyond the cutoff gap.
// For a particle and a wall, d2 -> infinity (eq. 7): F = Q d / (12 Z^2); pass d2 = infinity.
inline double van_der_waals_force(const ContactModelDef& def, double diameter_1_m,
                                  double diameter_2_m, double gap_m) {
  if (def.hamaker_j <= 0 || gap_m >= def.vdw_cutoff_m) return 0;
  const double z = std::max(gap_m, def.min_separation_m);
  const double size = std::isinf(diameter_2_m)
                          ? diameter_1_m
                          : diameter_1_m * diameter_2_m / (diameter_1_m + diameter_2_m);
  return def.hamaker_j / (12.0 * z * z) * size;
}

// Evaluates one contact over one time step dt (s), updating its history. Geometry and coefficients
// come from the caller (World), which knows whether body 1 is a particle or a wall.
ContactResult evaluate_contact(const ContactGeometry& geometry, const ContactCoefficients& k,
                               const ContactBody& body_1, const ContactBody& body_2,
                               double vdw_force_n, double dt_s, ContactHistory& history);

}  // namespace repose::engine
