#include "engine/time_step.hpp"

#include <cmath>
#include <limits>

#include "engine/contact_model.hpp"
#include "engine/mass_model.hpp"

namespace repose::engine {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}

SpringStiffness spring_stiffness(const ContactModelDef& c, MassModel mass_model, double thickness_m,
                                 double radius_1_m, double radius_2_m) {
  if (c.stiffness_input == StiffnessInput::direct) {
    return {c.normal_stiffness_n_per_m, c.shear_stiffness_n_per_m};
  }
  const double kn =
      normal_stiffness_from_modulus(c, mass_model, thickness_m, radius_1_m, radius_2_m);
  return {kn, kn / c.stiffness_ratio};
}

StabilityLimit stability_limit(const WorldDef& def) {
  StabilityLimit limit{std::numeric_limits<double>::infinity(), 0};
  for (const ParticleDef& p : def.particles) {
    const MassProperties mp =
        mass_properties(*def.mass_model, p.radius_m, p.density_kg_m3, def.thickness_m);
    // The stiffest contact this particle can have: with an equal particle (kn(R, R) is the largest
    // kn over partner sizes) or, if there are walls, with a wall.
    SpringStiffness k =
        spring_stiffness(def.contact, *def.mass_model, def.thickness_m, p.radius_m, p.radius_m);
    if (!def.walls.empty()) {
      const SpringStiffness kw =
          spring_stiffness(def.contact, *def.mass_model, def.thickness_m, p.radius_m, kInfinity);
      k = {std::max(k.kn, kw.kn), std::max(k.ks, kw.ks)};
    }
    const double r2 = p.radius_m * p.radius_m;
    const double omega_sq =
        std::max(k.kn / mp.mass_kg, k.ks * (1.0 / mp.mass_kg + r2 / mp.inertia_kg_m2));
    const double dt = 1.0 / std::sqrt(omega_sq);
    if (dt < limit.time_step_s) limit = {dt, p.radius_m};
  }
  return limit;
}

}  // namespace repose::engine
