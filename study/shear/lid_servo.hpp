// The servo that holds the shear box's normal stress: the lid's vertical velocity from the error
// between the stress it measures and the target (the servo-controlled wall of PFC's shear tests,
// Itasca's "servo" mechanism):
//   v_lid = clamp(G (sigma_measured - sigma_target), -v_max, +v_max)    (up positive)
// so that a lid under too little stress moves down and one under too much moves up. The lid's
// stress is its vertical wall force over W t, read after each step and applied to the next.
//
// The automatic gain (shear.servo_gain = 0): a lid whose velocity changes by dv between two steps
// changes the force of each of its N contacts by (k_w dt + c_w) dv: the spring by k_w dv dt over
// the step, the normal dashpot (c_w = 2 beta_n sqrt(m k_w)) at once. The gain that corrects a
// fraction alpha of a stress error in one step is then G = alpha W t / (N (k_w dt + c_w)); with
// N = W / d_mean contacts across the lid:
//   G = alpha d_mean t / (k_w dt + c_w),  alpha = 1
// (k_w, c_w and m of a mean disk on a wall). Above about twice that the lid chatters, one step up
// and one down. The powder behind the lid is far softer than the lid's contacts, so the loop is
// overdamped: the error decays over many steps, and a lid that follows a dilating sample at speed
// u lags by u / G in stress.
#pragma once

#include <algorithm>

namespace repose::study {

struct LidServo {
  double target_pa = 0;        // the normal stress to hold
  double gain_m_s_per_pa = 0;  // G
  double max_speed_m_s = 0;    // v_max
  double area_m2 = 0;          // W t: force / area is the stress

  // The lid's vertical velocity (m/s, up positive) for the upward force the powder exerts on it.
  double velocity_m_s(double lid_force_n) const {
    const double error_pa = lid_force_n / area_m2 - target_pa;
    return std::clamp(gain_m_s_per_pa * error_pa, -max_speed_m_s, max_speed_m_s);
  }
};

inline constexpr double kServoCorrectionPerStep = 1.0;  // alpha of the automatic gain

// G = alpha d_mean t / (k_w dt + c_w), see above.
inline double automatic_servo_gain(double mean_diameter_m, double thickness_m,
                                   double wall_stiffness_n_per_m, double wall_dashpot_n_s_per_m,
                                   double time_step_s) {
  return kServoCorrectionPerStep * mean_diameter_m * thickness_m /
         (wall_stiffness_n_per_m * time_step_s + wall_dashpot_n_s_per_m);
}

}  // namespace repose::study
