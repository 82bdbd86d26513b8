// The stability limit of the explicit time integration.
//
// For a linear spring of stiffness k on mass m, velocity Verlet is stable for dt < 2 sqrt(m/k). A
// particle in a dense packing has several contacts at once, so, as PFC does, the engine takes
// sqrt(m/k) of the lightest, stiffest contact as the limit: per particle the largest of the
// normal mode (kn/m) and the shear mode that couples translation and spin (ks (1/m + R^2/I)); the
// rolling spring (k_r = ks Rbar^2 on I) is never stiffer than the latter. The default step is a
// safety factor (0.2) times that limit, which resolves a contact by about 15 steps or more.
#pragma once

#include <vector>

#include "engine/definitions.hpp"

namespace repose::engine {

struct StabilityLimit {
  double time_step_s;        // sqrt(m/k) of the critical particle
  double critical_radius_m;  // the particle that sets it
};

// The limit for the particles of def (infinite when there are none).
StabilityLimit stability_limit(const WorldDef& def);

// The shortest normal contact among def's particles: half the period of the damped linear
// oscillator, t_c = pi / (omega_n sqrt(1 - beta_n^2)) with omega_n = sqrt(kn / m_eff), for each
// particle against an equal one (m_eff = m / 2) and, if there are walls, against a wall
// (m_eff = m). Infinite when there are no particles.
struct ContactDuration {
  double duration_s;
  double radius_m;  // the particle that sets it
};
ContactDuration shortest_contact_duration(const WorldDef& def);

// The time step def gets: time_step_s if given, else time_step_safety x the stability limit.
// Throws DefinitionError (field time_step_s or time_step_safety, whichever set it) when the step
// is above the stability limit or resolves the shortest contact by fewer than
// def.min_steps_per_contact steps, or when it cannot be derived (no particles).
double checked_time_step(const WorldDef& def);

// Stiffnesses of a contact (N/m) for particle radii r1, r2 (r2 = infinity for a wall).
struct SpringStiffness {
  double kn;
  double ks;
};
SpringStiffness spring_stiffness(const ContactModelDef& contact, MassModel mass_model,
                                 double thickness_m, double radius_1_m, double radius_2_m);

}  // namespace repose::engine
