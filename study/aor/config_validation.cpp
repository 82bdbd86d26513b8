// Validation of test configurations (validate, test_config.hpp): every value in its range, with the
// file, line and key of the value refused.
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "study/aor/test_config.hpp"
#include "study/common/number_text.hpp"

namespace repose::study {

namespace {

// Refuses a configuration: fail(key, message) throws ConfigError naming where the key was set.
using Fail = std::function<void(const std::string&, const std::string&)>;

// "20 m": a value as messages show it, with its unit.
std::string quantity(double value, const std::string& unit) {
  return significant_digits_text(value, 6) + (unit == "-" ? "" : " " + unit);
}

// A length far above a powder test's (above 10 cm): probably given in um or mm, not metres.
std::string metres_hint(double length_m) {
  if (!(length_m > 0.1)) return "";
  const std::string v = significant_digits_text(length_m, 6);
  return "; lengths are in metres (" + v + " um is " + v + "e-6, " + v + " mm is " + v + "e-3)";
}

// Range checks with the value and its unit in the message.
void check_positive(const Fail& fail, const std::string& key, double v, const char* unit) {
  if (!(v > 0)) fail(key, "must be positive, got " + quantity(v, unit));
}
void check_non_negative(const Fail& fail, const std::string& key, double v, const char* unit) {
  if (v < 0) fail(key, "must not be negative, got " + quantity(v, unit));
}

// The stiffness in one of its two forms: the modulus (effective_modulus, stiffness_ratio) or the
// direct springs (normal_stiffness and shear_stiffness, both).
void check_stiffness_form(const TestConfig& c, const Fail& fail) {
  const auto given = [&c](const char* key) { return c.origin.count(key) > 0; };
  const bool kn = given("material.normal_stiffness"), ks = given("material.shear_stiffness");
  if (!kn && !ks) return;
  const std::string direct = kn ? "material.normal_stiffness" : "material.shear_stiffness";
  for (const char* modulus_key : {"material.effective_modulus", "material.stiffness_ratio"}) {
    if (given(modulus_key)) {
      fail(direct, "and " + c.where(modulus_key) +
                       " are both given: the stiffness is either the modulus form "
                       "(effective_modulus, stiffness_ratio) or the direct form "
                       "(normal_stiffness, shear_stiffness); remove one");
    }
  }
  if (!kn || !ks) {
    fail(direct, std::string("needs ") +
                     (kn ? "material.shear_stiffness" : "material.normal_stiffness") +
                     " too (the direct stiffness form gives both springs, in N/m)");
  }
}

// Sizes against each other and against the cylinder, with the values and a hint at units.
void check_sizes(const TestConfig& c, const Fail& fail) {
  const double d_min = c.psd.min_m, d_max = c.psd.max_m;
  if (d_min > 0 && !(d_max > d_min)) {
    const bool min_off = d_min > 0.1 && !(d_max > 0.1);
    fail(min_off ? "psd.min" : "psd.max",
         "= " + quantity(min_off ? d_min : d_max, "m") + " must be " +
             (min_off ? "smaller than psd.max = " + quantity(d_max, "m")
                      : "larger than psd.min = " + quantity(d_min, "m")) +
             metres_hint(min_off ? d_min : d_max));
  }
  try {
    c.psd.validate();
  } catch (const std::invalid_argument& e) {
    const std::string text = e.what();
    const auto space = text.find(' ');
    fail(text.substr(0, space), text.substr(space + 1));
  }
  if (d_max >= c.test.cylinder_diameter_m) {
    fail("psd.max", "= " + quantity(d_max, "m") +
                        " must be smaller than the cylinder diameter (test.cylinder_diameter = " +
                        quantity(c.test.cylinder_diameter_m, "m") + ")" + metres_hint(d_max));
  }
}

// The [shear] keys: lengths and speeds non-negative (0: derived), the box a few d_max across and
// high, the displacement within the lips, at least two distinct positive normal stresses.
void check_shear(const TestConfig& c, const Fail& fail) {
  const ShearConfig& s = c.shear;
  check_non_negative(fail, "shear.box_width", s.box_width_m, "m");
  check_non_negative(fail, "shear.box_height", s.box_height_m, "m");
  check_non_negative(fail, "shear.shear_speed", s.shear_speed_m_s, "m/s");
  check_non_negative(fail, "shear.shear_displacement", s.shear_displacement_m, "m");
  check_non_negative(fail, "shear.servo_gain", s.servo_gain_m_s_per_pa, "m/s/Pa");
  check_non_negative(fail, "shear.servo_max_speed", s.servo_max_speed_m_s, "m/s");
  const double d_max = c.psd.max_m;
  const double width = s.resolved_box_width_m(d_max), height = s.resolved_box_height_m(d_max);
  if (width < 5 * d_max) {
    fail("shear.box_width", "= " + quantity(width, "m") + " must be at least 5 psd.max (" +
                                quantity(5 * d_max, "m") + ")" + metres_hint(width));
  }
  if (height < 4 * d_max) {
    fail("shear.box_height", "= " + quantity(height, "m") + " must be at least 4 psd.max (" +
                                 quantity(4 * d_max, "m") + ", two diameters a half)" +
                                 metres_hint(height));
  }
  if (s.resolved_shear_displacement_m(d_max) > 0.5 * width) {
    fail("shear.shear_displacement", "= " + quantity(s.resolved_shear_displacement_m(d_max), "m") +
                                         " must not exceed half the box width (" +
                                         quantity(0.5 * width, "m") + ")");
  }
  if (s.normal_stresses_pa.size() < 2) {
    fail("shear.normal_stresses", "must hold at least two stresses (a line is fitted to them)");
  }
  for (double sigma : s.normal_stresses_pa) {
    if (!(sigma > 0))
      fail("shear.normal_stresses", "must be positive, got " + quantity(sigma, "Pa"));
  }
  if (std::adjacent_find(s.normal_stresses_pa.begin(), s.normal_stresses_pa.end(),
                         [](double a, double b) { return !(b > a); }) !=
      s.normal_stresses_pa.end()) {
    fail("shear.normal_stresses", "must be increasing (each stress once)");
  }
  if (!(s.consolidation_time_limit_s > 0)) {
    fail("shear.consolidation_time_limit",
         "must be positive, got " + quantity(s.consolidation_time_limit_s, "s"));
  }
  if (!(s.sample_count >= 10 && s.sample_count <= 1e6 &&
        std::floor(s.sample_count) == s.sample_count)) {
    fail("shear.sample_count",
         "must be an integer from 10 to 1e6, got " + quantity(s.sample_count, "-"));
  }
  if (!(s.residual_fraction > 0 && s.residual_fraction < 1)) {
    fail("shear.residual_fraction", "must be in (0, 1), got " + quantity(s.residual_fraction, "-"));
  }
}

// [test]: the cylinder, the plate, the lift and the fill.
void check_geometry(const TestConfig& c, const Fail& fail) {
  check_positive(fail, "test.cylinder_diameter", c.test.cylinder_diameter_m, "m");
  check_positive(fail, "test.cylinder_height", c.test.cylinder_height_m, "m");
  check_positive(fail, "test.plate_width", c.test.plate_width_m, "m");
  check_positive(fail, "test.lift_speed", c.test.lift_speed_m_s, "m/s");
  check_non_negative(fail, "test.fill_height", c.test.fill_height_m, "m");
  if (c.test.plate_width_m < c.test.cylinder_diameter_m) {
    fail("test.plate_width", "= " + quantity(c.test.plate_width_m, "m") +
                                 " must be at least the cylinder diameter (" +
                                 quantity(c.test.cylinder_diameter_m, "m") + ")");
  }
  if (c.test.fill_height() > c.test.cylinder_height_m) {
    fail("test.fill_height", "= " + quantity(c.test.fill_height_m, "m") +
                                 " must not exceed the cylinder height (" +
                                 quantity(c.test.cylinder_height_m, "m") + ")");
  }
  if (!(c.test.porosity > 0.1 && c.test.porosity < 0.9)) {
    fail("test.porosity",
         "= " + quantity(c.test.porosity, "-") + " must be in (0.1, 0.9) (" +
             (c.test.dimensions == 3 ? "1 - sphere volume / region volume)"
                                     : "a 2D porosity: 1 - disk area / region area)"));
  }
}

// test.dimensions and what the test in space needs (docs/space3d.md).
void check_dimensions(const TestConfig& c, const Fail& fail) {
  if (c.test.dimensions != 2 && c.test.dimensions != 3) {
    fail("test.dimensions", "must be 2 (disks in the plane) or 3 (spheres in space), got " +
                                std::to_string(c.test.dimensions));
  }
  // (measure.directions is ignored in 2D, so that a design's factor may switch a 3D base to 2D.)
  if (c.test.dimensions == 2) return;
  if (c.material.mass_model != engine::MassModel::sphere) {
    fail("test.dimensions", "= 3 needs material.mass_model = \"sphere\" (" +
                                c.where("material.mass_model") +
                                " is \"disk\"): in space the particles are spheres");
  }
  if (c.test.fill != FillMethod::porosity) {
    fail("test.dimensions", "= 3 needs test.fill = \"porosity\" (" + c.where("test.fill") +
                                " is \"dense\", the plane's drop and roll): spheres are "
                                "inserted at random into the tube and settle "
                                "(docs/space3d.md); a random packing of spheres settles to a "
                                "porosity of about 0.36-0.42");
  }
  if (c.material.contact.law != engine::ContactLawKind::linear) {
    fail("material.contact_law", "= \"" + std::string(engine::to_string(c.material.contact.law)) +
                                     "\" is not yet available with test.dimensions = 3: the "
                                     "linear law (rolling resistance, van der Waals) is");
  }
  if (!(c.measure.directions >= 1 && c.measure.directions <= 36)) {
    fail("measure.directions", "must be from 1 to 36, got " + std::to_string(c.measure.directions));
  }
}

// [solver] and [measure].
void check_solver_and_measure(const TestConfig& c, const Fail& fail) {
  check_non_negative(fail, "solver.time_step", c.solver.time_step_s, "s");
  if (!(c.solver.time_step_safety > 0 && c.solver.time_step_safety <= 1)) {
    fail("solver.time_step_safety", "must be in (0, 1]");
  }
  check_non_negative(fail, "solver.min_steps_per_contact", c.solver.min_steps_per_contact, "-");
  check_non_negative(fail, "solver.blowup_speed", c.solver.blowup_speed_m_s, "m/s");
  check_non_negative(fail, "solver.gravity", c.solver.gravity_m_s2, "m/s^2");
  check_positive(fail, "solver.rest_speed", c.solver.rest_speed_m_s, "m/s");
  check_non_negative(fail, "solver.settle_time_limit", c.solver.settle_time_limit_s, "s");
  check_non_negative(fail, "solver.rest_time_limit", c.solver.rest_time_limit_s, "s");
  check_non_negative(fail, "solver.lift_time_limit", c.solver.lift_time_limit_s, "s");
  check_positive(fail, "solver.check_interval", c.solver.check_interval_s, "s");
  check_non_negative(fail, "measure.column_width", c.measure.column_width_m, "m");
  if (!(c.measure.fit_low >= 0 && c.measure.fit_low < c.measure.fit_high &&
        c.measure.fit_high <= 1)) {
    fail("measure.fit_low", "and measure.fit_high must satisfy 0 <= fit_low < fit_high <= 1");
  }
}

// The contact law's own ranges (friction, damping, Hamaker, the Hertz-Mindlin constants), checked
// by the engine's ContactModelDef::validate and named here by their keys.
void check_contact_ranges(const TestConfig& c, const Fail& fail) {
  static const std::map<std::string, std::string> engine_to_key = {
      {"contact.effective_modulus_pa", "material.effective_modulus"},
      {"contact.stiffness_ratio", "material.stiffness_ratio"},
      {"contact.normal_stiffness_n_per_m", "material.normal_stiffness"},
      {"contact.shear_stiffness_n_per_m", "material.shear_stiffness"},
      {"contact.normal_damping_ratio", "material.normal_damping"},
      {"contact.shear_damping_ratio", "material.shear_damping"},
      {"contact.rolling_damping_ratio", "material.rolling_damping"},
      {"contact.friction", "material.friction"},
      {"contact.wall_friction", "material.wall_friction"},
      {"contact.rolling_resistance", "material.rolling_resistance"},
      {"contact.wall_rolling_resistance", "material.wall_rolling_resistance"},
      {"contact.hamaker_j", "material.hamaker"},
      {"contact.min_separation_m", "material.min_separation"},
      {"contact.vdw_cutoff_m", "material.vdw_cutoff"},
      {"contact.hertz_mindlin.youngs_modulus_pa", "material.youngs_modulus"},
      {"contact.hertz_mindlin.poisson_ratio", "material.poisson_ratio"},
      {"contact.hertz_mindlin.wall_youngs_modulus_pa", "material.wall_youngs_modulus"},
      {"contact.hertz_mindlin.wall_poisson_ratio", "material.wall_poisson_ratio"},
      {"contact.hertz_mindlin.restitution", "material.restitution"},
      {"contact.hertz_mindlin.wall_restitution", "material.wall_restitution"},
      {"contact.hertz_mindlin.impact_speed_m_s", "material.impact_speed"},
      {"contact.hertz_mindlin.work_of_adhesion_j_m2", "material.work_of_adhesion"},
      {"contact.hertz_mindlin.cohesion_energy_density_j_m3", "material.cohesion_energy_density"}};
  try {
    c.material.contact.validate();
  } catch (const engine::DefinitionError& e) {
    const auto it = engine_to_key.find(e.field());
    const std::string key = it == engine_to_key.end() ? e.field() : it->second;
    std::string message = e.what();
    message = message.substr(message.find(": ") + 2);
    fail(key, message);
  }
}

// What each law needs of the rest of the configuration, and the sub-models only one law has.
void check_law_choice(const TestConfig& c, const Fail& fail) {
  if (c.material.contact.law == engine::ContactLawKind::hertz_mindlin &&
      c.material.mass_model != engine::MassModel::sphere) {
    fail("material.contact_law",
         "= \"hertz_mindlin\" needs material.mass_model = \"sphere\" (" +
             c.where("material.mass_model") +
             " is \"disk\"): Hertz's law is that of spheres touching at a point, disks of "
             "thickness t touch along a line (docs/contact_laws.md)");
  }
  if (c.material.contact.law == engine::ContactLawKind::linear &&
      c.material.contact.hertz_mindlin.rolling_model != engine::RollingModel::rrlinear) {
    fail("material.rolling_model",
         std::string("= \"") + engine::to_string(c.material.contact.hertz_mindlin.rolling_model) +
             "\" needs material.contact_law = \"hertz_mindlin\": the linear law's rolling "
             "resistance is the paper's rrlinear");
  }
  if (c.material.contact.law == engine::ContactLawKind::linear &&
      c.material.contact.hertz_mindlin.cohesion_model != engine::CohesionModel::hamaker) {
    fail("material.cohesion_model",
         std::string("= \"") + engine::to_string(c.material.contact.hertz_mindlin.cohesion_model) +
             "\" needs material.contact_law = \"hertz_mindlin\": the linear law's adhesion is "
             "the paper's Hamaker van der Waals");
  }
}

}  // namespace

void validate(const TestConfig& c) {
  const Fail fail = [&c](const std::string& key, const std::string& message) {
    throw ConfigError(c.where(key) + " " + message);
  };
  check_positive(fail, "material.density", c.material.density_kg_m3, "kg/m^3");
  check_positive(fail, "material.thickness", c.material.thickness_m, "m");
  check_geometry(c, fail);
  check_dimensions(c, fail);
  check_sizes(c, fail);
  check_stiffness_form(c, fail);
  check_solver_and_measure(c, fail);
  check_contact_ranges(c, fail);
  check_law_choice(c, fail);
  if (c.material.damping.local < 0 || c.material.damping.local >= 1) {
    fail("material.local_damping", "must be in [0, 1)");
  }
  check_non_negative(fail, "material.global_damping", c.material.damping.global_rate_per_s, "1/s");
  check_shear(c, fail);
}

}  // namespace repose::study
