#include "engine/time_step.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "engine/contact_model.hpp"
#include "engine/mass_model.hpp"

namespace repose::engine {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();

std::string seconds(double value) {
  std::ostringstream out;
  out.precision(4);
  out << value << " s";
  return out.str();
}

std::string number(double value) {
  std::ostringstream out;
  out.precision(4);
  out << value;
  return out.str();
}
}  // namespace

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

ContactDuration shortest_contact_duration(const WorldDef& def) {
  ContactDuration shortest{kInfinity, 0};
  const double beta = def.contact.normal_damping_ratio;
  const double damped = std::sqrt(std::max(0.0, 1.0 - beta * beta));
  auto consider = [&](double kn, double m_eff, double radius_m) {
    const double t_c = std::numbers::pi / (std::sqrt(kn / m_eff) * damped);
    if (t_c < shortest.duration_s) shortest = {t_c, radius_m};
  };
  for (const ParticleDef& p : def.particles) {
    const double m =
        mass_properties(*def.mass_model, p.radius_m, p.density_kg_m3, def.thickness_m).mass_kg;
    consider(
        spring_stiffness(def.contact, *def.mass_model, def.thickness_m, p.radius_m, p.radius_m).kn,
        0.5 * m, p.radius_m);
    if (!def.walls.empty()) {
      consider(
          spring_stiffness(def.contact, *def.mass_model, def.thickness_m, p.radius_m, kInfinity).kn,
          m, p.radius_m);
    }
  }
  return shortest;
}

double checked_time_step(const WorldDef& def) {
  const StabilityLimit limit = stability_limit(def);
  const bool given = def.time_step_s > 0;
  double dt = def.time_step_s;
  if (given) {
    if (dt > limit.time_step_s) {
      throw DefinitionError("time_step_s",
                            seconds(dt) + " is above the stability limit " +
                                seconds(limit.time_step_s) +
                                " (sqrt(m/k) of the lightest, stiffest contact, particle radius " +
                                number(limit.critical_radius_m) +
                                " m); use at most that, or leave it 0 for the automatic step");
    }
  } else {
    if (def.particles.empty()) {
      throw DefinitionError("time_step_s",
                            "cannot be derived automatically without particles; give it");
    }
    dt = def.time_step_safety * limit.time_step_s;
  }
  if (def.min_steps_per_contact > 0 && !def.particles.empty()) {
    const ContactDuration t_c = shortest_contact_duration(def);
    const double steps = t_c.duration_s / dt;
    if (steps < def.min_steps_per_contact) {
      const double largest = t_c.duration_s / def.min_steps_per_contact;
      throw DefinitionError(
          given ? "time_step_s" : "time_step_safety",
          "gives a time step of " + seconds(dt) + ", which resolves the shortest contact (" +
              seconds(t_c.duration_s) + ", particle radius " + number(t_c.radius_m) +
              " m) by only " + number(steps) +
              " steps, fewer than min_steps_per_contact = " + number(def.min_steps_per_contact) +
              "; use a time step of at most " + seconds(largest) +
              (given ? std::string()
                     : " (time_step_safety at most " + number(largest / limit.time_step_s) + ")"));
    }
  }
  return dt;
}

}  // namespace repose::engine
