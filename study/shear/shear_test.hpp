// The virtual direct shear test (the paper's Figures 5 and 6, equations 1-2): the internal friction
// of the configuration's material from a 2D shear box at several normal stresses.
//
// For each normal stress of [shear] normal_stresses (one run of the procedure each, every one from
// the same fill: same seed, same packing, so the runs differ by the stress alone):
//   fill        - disks sampled from the PSD are deposited into the box (width W, height H) by drop
//                 and roll (packing.hpp), as the AOR test's dense fill;
//   consolidate - the lid (shear_box.hpp) comes down under its servo (lid_servo.hpp) until the
//                 normal stress on it is within 1 % of the target and the fastest particle is
//                 slower than solver.rest_speed, or shear.consolidation_time_limit;
//   shear       - the lower half (bottom, its two side walls and its lip) moves horizontally at
//                 shear.shear_speed while the upper half (two side walls and its lip) is held and
//                 the servo keeps the normal stress; the curve is sampled shear.sample_count times
//                 over shear.shear_displacement.
// Stress in 2D is force / (W t): t = material.thickness (PFC2D's unit thickness, the disks'
// thickness in the disk mass model). The shear stress is the horizontal force the upper half and
// the lid receive over W t; the normal stress the lid's vertical force over W t.
// The peak shear stresses (the largest sample of each curve) against the measured normal stresses
// give the Mohr-Coulomb line tau = c + tan(phi) sigma (eq. 2; mohr_coulomb.hpp); the residual
// stresses (the mean over the last shear.residual_fraction of the displacement) give another.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "study/aor/aor_test.hpp"  // RunCancelled, kParticlesPerThread
#include "study/aor/test_config.hpp"

namespace repose::study {

struct ShearOptions {
  std::function<bool()> cancelled;  // polled often; when true the run throws RunCancelled
  std::function<int()> threads;     // threads the world may use now (unset: 1), like AorOptions
  std::function<void(const std::string& status)> progress;  // e.g. "shear 200 kPa 40 %"
  std::ostream* log = nullptr;  // header lines (box, particles, time step, inertial number)
  // A world gets at most one thread per this many disks (tests lower it to exercise threads).
  std::size_t particles_per_thread = kParticlesPerThread;
};

// One sample of a shear curve: means over the steps since the previous sample.
struct ShearCurveSample {
  double displacement_m;    // of the lower half since the shear began
  double shear_stress_pa;   // horizontal force on the upper half and the lid / (W t)
  double normal_stress_pa;  // vertical force on the lid / (W t)
  double lid_height_m;      // the lid's height (dilation: its change)
  double lower_push_n;      // horizontal force the lower half exerts on the powder
  double upper_receive_n;   // horizontal force the upper half and the lid receive
};

struct ShearStressResult {
  double normal_stress_pa = 0;           // the target
  double measured_normal_stress_pa = 0;  // mean over the shear
  double peak_shear_stress_pa = 0;       // the largest sample
  double residual_shear_stress_pa = 0;   // mean over the last residual_fraction of the shear
  double peak_displacement_m = 0;        // displacement at the peak
  double max_overlap_over_d = 0;         // largest contact overlap / the smaller diameter
  // Servo and balance over the shear: the normal stress's largest sample deviation from the
  // target (relative), and |mean(push - receive)| / mean(push) of the horizontal forces.
  double normal_stress_max_deviation = 0;
  double force_imbalance = 0;
  double inertial_number = 0;       // I = gamma_dot d sqrt(rho / sigma), gamma_dot = v / (10 d)
  double consolidation_time_s = 0;  // simulated
  bool consolidated = false;        // rest and the target within 1 % before the shear limit
  double lid_height_start_m = 0, lid_height_end_m = 0;
  std::size_t particles_lost = 0;  // fell out of the box (deleted below the bottom)
  std::int64_t steps = 0;
  std::vector<ShearCurveSample> curve;
};

struct ShearResult {
  std::vector<ShearStressResult> stresses;
  // The peak fit (GSL gsl_fit_linear of peak shear stress on measured normal stress; standard
  // errors from its covariance; NaN with fewer than three stresses).
  double internal_friction = 0, internal_friction_angle_deg = 0, cohesion_pa = 0, fit_r2 = 0,
         internal_friction_se = 0, cohesion_se = 0;
  // The residual fit.
  double residual_friction = 0, residual_friction_angle_deg = 0, residual_cohesion_pa = 0,
         residual_fit_r2 = 0, residual_friction_se = 0, residual_cohesion_se = 0;
  std::size_t particles = 0;
  double wall_time_s = 0;
  unsigned long seed = 0;
  double inertial_number_max = 0;
  double time_step_s = 0;
  double box_width_m = 0, box_height_m = 0;  // as resolved from the defaults
};

// The peak (the largest sample, and its displacement) and the residual (the mean of the samples
// from (1 - residual_fraction) of the last sample's displacement on) of r.curve.
void summarize_curve(ShearStressResult& r, double residual_fraction);

// Runs the whole test (one fill per normal stress, same seed => same fill) for config.solver.seed.
// Throws ConfigError for bad settings, SimulationBlowUp (a std::runtime_error) on a blow-up,
// RunCancelled when options.cancelled says so.
ShearResult run_shear_test(const TestConfig& config, const ShearOptions& options = {});

// result.csv's columns and one row's values as text, in order (the study runner records these
// as runs.csv result columns, like result_fields / result_columns of study/aor/aor_output.hpp).
// Defined in shear_output.cpp.
std::vector<std::string> shear_result_columns();
std::vector<std::pair<std::string, std::string>> shear_result_fields(const ShearResult& result,
                                                                     const TestConfig& config);

}  // namespace repose::study
