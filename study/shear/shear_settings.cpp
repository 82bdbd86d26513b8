// The [shear] keys resolved (see shear_settings.hpp).
#include "study/shear/shear_settings.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/laws/linear_rolling_vdw.hpp"
#include "engine/mass_model.hpp"
#include "study/aor/psd.hpp"
#include "study/common/config_error.hpp"
#include "study/shear/lid_servo.hpp"

namespace repose::study {

ShearSettings provisional_settings(const TestConfig& config) {
  const ShearConfig& c = config.shear;
  ShearSettings s;
  s.d_max_m = config.psd.max_m;
  s.mean_diameter_m = target_summary(config.psd).number_mean_m;
  s.displacement_m = c.resolved_shear_displacement_m(s.d_max_m);
  s.box = {c.resolved_box_width_m(s.d_max_m), c.resolved_box_height_m(s.d_max_m),
           s.displacement_m + 2 * s.d_max_m};
  s.band_height_m = std::min(kShearBandDiameters * s.mean_diameter_m, s.box.height_m);
  const double sigma_min =
      *std::min_element(c.normal_stresses_pa.begin(), c.normal_stresses_pa.end());
  s.shear_speed_m_s = c.shear_speed_m_s > 0
                          ? c.shear_speed_m_s
                          : kDefaultInertialNumber * s.band_height_m / s.mean_diameter_m *
                                std::sqrt(sigma_min / config.material.density_kg_m3);
  s.servo_max_speed_m_s =
      c.servo_max_speed_m_s > 0 ? c.servo_max_speed_m_s : 10 * s.shear_speed_m_s;
  s.servo_gain_m_s_per_pa = c.servo_gain_m_s_per_pa;
  s.consolidation_time_limit_s = c.consolidation_time_limit_s;
  return s;
}

ShearSettings resolve_shear_settings(const TestConfig& config, double time_step_s) {
  ShearSettings s = provisional_settings(config);
  if (s.servo_gain_m_s_per_pa > 0) return s;
  const MaterialConfig& m = config.material;
  if (m.contact.law != engine::ContactLawKind::linear) {
    // The automatic gain below is derived from the linear law's wall spring and dashpot.
    throw ConfigError(config.where("shear.servo_gain") + " = 0 (automatic) needs material." +
                      "contact_law = \"linear\": the automatic gain comes from the linear law's "
                      "springs; with " +
                      engine::to_string(m.contact.law) +
                      " give shear.servo_gain (m/s/Pa, docs/shear.md)");
  }
  const double r = 0.5 * s.mean_diameter_m;
  const double k_wall = engine::spring_stiffness(m.contact, m.mass_model, m.thickness_m, r,
                                                 std::numeric_limits<double>::infinity())
                            .kn;
  const double mass =
      engine::mass_properties(m.mass_model, r, m.density_kg_m3, m.thickness_m).mass_kg;
  const double dashpot = 2 * m.contact.normal_damping_ratio * std::sqrt(mass * k_wall);
  s.servo_gain_m_s_per_pa =
      automatic_servo_gain(s.mean_diameter_m, m.thickness_m, k_wall, dashpot, time_step_s);
  return s;
}

double inertial_number(const ShearSettings& s, const TestConfig& config, double normal_stress_pa) {
  const double shear_rate_per_s = s.shear_speed_m_s / s.band_height_m;
  return shear_rate_per_s * s.mean_diameter_m *
         std::sqrt(config.material.density_kg_m3 / normal_stress_pa);
}

}  // namespace repose::study
