// The [shear] keys resolved for one configuration: the derived defaults (box from psd.max, the
// quasi-static shear speed, the servo's gain and speed limit) and the inertial number.
//
// Inertial number (GDR MiDi 2004): I = gamma_dot d sqrt(rho / sigma), with d the number-mean
// diameter of the size distribution, rho the particle density, sigma the normal stress and
// gamma_dot = v / h the shear rate across the shear band, h = 10 mean diameters (the usual
// thickness of a granular shear band), at most the sample height H. Below I = 1e-3 the shear is
// quasi-static (the stresses do not depend on the rate). The default shear speed gives I = 5e-4 at
// the lowest normal stress: v = I h / d sqrt(sigma_min / rho).
#pragma once

#include "study/aor/test_config.hpp"
#include "study/shear/shear_box.hpp"

namespace repose::study {

inline constexpr double kQuasiStaticInertialNumber = 1e-3;  // above: a warning
inline constexpr double kDefaultInertialNumber = 5e-4;      // the default shear speed's
inline constexpr double kShearBandDiameters = 10;           // h = 10 d_mean (at most H)

struct ShearSettings {
  ShearBoxGeometry box;
  double d_max_m = 0;
  double mean_diameter_m = 0;
  double band_height_m = 0;  // h of gamma_dot = v / h
  double shear_speed_m_s = 0;
  double displacement_m = 0;
  double servo_gain_m_s_per_pa = 0;  // 0 until the time step is known
  double servo_max_speed_m_s = 0;
  double consolidation_time_limit_s = 0;
};

// Everything but the automatic servo gain (which needs the time step).
ShearSettings provisional_settings(const TestConfig& config);
// All of it, for the world's time step.
ShearSettings resolve_shear_settings(const TestConfig& config, double time_step_s);

double inertial_number(const ShearSettings& s, const TestConfig& config, double normal_stress_pa);

}  // namespace repose::study
