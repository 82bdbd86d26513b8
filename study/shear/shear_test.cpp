// The virtual direct shear test's procedure (see shear_test.hpp).
#include "study/shear/shear_test.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "engine/laws/linear_rolling_vdw.hpp"
#include "study/aor/blowup_guard.hpp"
#include "study/aor/packing.hpp"
#include "study/aor/psd.hpp"
#include "study/aor/test_world.hpp"
#include "study/common/number_text.hpp"
#include "study/shear/lid_servo.hpp"
#include "study/shear/mohr_coulomb.hpp"
#include "study/shear/shear_box.hpp"
#include "study/shear/shear_settings.hpp"

namespace repose::study {

namespace {

using Clock = std::chrono::steady_clock;

// Steps between two looks at ShearOptions::cancelled.
constexpr std::int64_t kStepsPerCancelPoll = 1024;
// Consolidated: the lid's stress, averaged over a check interval, within this of the target.
constexpr double kConsolidationTolerance = 0.01;

// Deposits disks into the box up to its height by drop and roll. Deterministic for a seed: the
// sample is redrawn from the start with a larger count if the first estimate falls short.
std::vector<DepositedDisk> fill_box(const TestConfig& config, const ShearSettings& s) {
  const double d_mean = target_summary(config.psd).number_mean_m;
  double estimate =
      1.3 * s.box.width_m * s.box.height_m / (0.25 * std::numbers::pi * d_mean * d_mean);
  for (int attempt = 0; attempt < 8; ++attempt, estimate *= 1.5) {
    PsdSampler sampler(config.psd, config.solver.seed);
    std::vector<double> radii(static_cast<std::size_t>(estimate) + 16);
    for (double& r : radii) r = 0.5 * sampler.next_diameter_m();
    std::vector<DepositedDisk> deposit =
        drop_and_roll_deposition(radii, -0.5 * s.box.width_m, 0.5 * s.box.width_m, 0.0,
                                 s.box.height_m, [&sampler] { return sampler.uniform01(); });
    if (10 * deposit.size() < 9 * radii.size()) return deposit;
  }
  throw ConfigError(config.where("shear.box_height") + " could not be filled by deposition");
}

engine::WorldDef shear_world(const TestConfig& config, const ShearSettings& s,
                             const std::vector<DepositedDisk>& deposit) {
  engine::WorldDef def = test_world_definition(config, deposit, -s.d_max_m);
  double top = 0;
  for (const DepositedDisk& d : deposit) top = std::max(top, d.position.y() + d.radius_m);
  def.walls = shear_box_walls(s.box, top + 0.1 * s.d_max_m);  // the lid just above the powder
  return def;
}

BlowUpLimits shear_blowup_limits(const TestConfig& config, const ShearSettings& s) {
  BlowUpLimits limits;
  limits.max_speed_m_s =
      config.solver.blowup_speed_m_s > 0
          ? config.solver.blowup_speed_m_s
          : std::max(1.0, 100 * std::max(s.shear_speed_m_s, s.servo_max_speed_m_s));
  limits.half_width_m = s.box.width_m + s.displacement_m + s.box.lip_length_m;
  limits.max_height_m = 3 * s.box.height_m;
  limits.floor_height_m = -s.d_max_m;
  limits.gravity_m_s2 = config.solver.gravity_m_s2;
  return limits;
}

// Largest overlap of a touching contact over the smaller diameter (the particle's on a wall).
double max_overlap_over_d(const engine::World& world) {
  const std::vector<double>& r = world.particles().radius;
  double worst = 0;
  for (const engine::ContactRecord& c : world.contacts()) {
    double radius = r[c.particle];
    if (c.other >= 0) radius = std::min(radius, r[static_cast<std::size_t>(c.other)]);
    worst = std::max(worst, c.overlap_m / (2 * radius));
  }
  return worst;
}

// One normal stress: consolidation and shear of a world built from the fill.
class StressRun {
 public:
  StressRun(engine::World& world, const TestConfig& config, const ShearSettings& s,
            const ShearOptions& options, double sigma_pa)
      : world_(world),
        config_(config),
        s_(s),
        options_(options),
        guard_(shear_blowup_limits(config, s)),
        servo_{sigma_pa, s.servo_gain_m_s_per_pa, s.servo_max_speed_m_s,
               s.box.width_m * config.material.thickness_m},
        label_(significant_digits_text(sigma_pa * 1e-3, 6) + " kPa") {}

  ShearStressResult run() {
    ShearStressResult r;
    r.normal_stress_pa = servo_.target_pa;
    r.inertial_number = inertial_number(s_, config_, servo_.target_pa);
    const std::size_t particles = world_.particle_count();
    consolidate(r);
    shear(r);
    r.particles_lost = particles - world_.particle_count();
    r.steps = world_.step_count();
    return r;
  }

 private:
  // One step, the lid's velocity set by the servo from the force of the step before.
  void servo_step() {
    world_.set_wall_velocity(kLid,
                             engine::Vec(0, servo_.velocity_m_s(world_.wall_forces()[kLid].y())));
    world_.step();
    if (world_.step_count() % kStepsPerCancelPoll == 0 && options_.cancelled &&
        options_.cancelled()) {
      throw RunCancelled();
    }
  }

  void use_threads() {
    if (!options_.threads) return;
    const auto useful = static_cast<int>(std::max<std::size_t>(
        1, world_.particle_count() / std::max<std::size_t>(1, options_.particles_per_thread)));
    world_.set_threads(std::clamp(options_.threads(), 1, useful));
  }

  void report(const std::string& what) const {
    if (options_.progress) options_.progress(what);
  }

  // The lid comes down and the powder comes to rest under the target stress.
  void consolidate(ShearStressResult& r) {
    guard_.start_phase(world_, "consolidate", false);  // the lid moves: it does work
    const auto steps_per_check = std::max<std::int64_t>(
        1, static_cast<std::int64_t>(config_.solver.check_interval_s / world_.time_step_s()));
    const double start = world_.time_s();
    for (;;) {
      use_threads();
      double lid_sum_n = 0;
      for (std::int64_t k = 0; k < steps_per_check; ++k) {
        servo_step();
        lid_sum_n += world_.wall_forces()[kLid].y();
      }
      guard_.check(world_);
      const double sigma = lid_sum_n / static_cast<double>(steps_per_check) / servo_.area_m2;
      const bool on_target =
          std::abs(sigma - servo_.target_pa) < kConsolidationTolerance * servo_.target_pa;
      r.consolidation_time_s = world_.time_s() - start;
      report("consolidate " + label_ + ": " + significant_digits_text(sigma * 1e-3, 4) +
             " kPa at t = " + significant_digits_text(r.consolidation_time_s, 3) + " s");
      if (on_target && world_.observe().max_speed_m_s < config_.solver.rest_speed_m_s) {
        r.consolidated = true;
        return;
      }
      if (r.consolidation_time_s >= s_.consolidation_time_limit_s) return;
    }
  }

  void shear(ShearStressResult& r);

  engine::World& world_;
  const TestConfig& config_;
  const ShearSettings& s_;
  const ShearOptions& options_;
  BlowUpGuard guard_;
  LidServo servo_;
  std::string label_;
};

// The lower half moves at the shear speed; the curve is sampled sample_count times.
void StressRun::shear(ShearStressResult& r) {
  guard_.start_phase(world_, "shear", false);
  const double dt = world_.time_step_s();
  const auto samples = static_cast<std::int64_t>(config_.shear.sample_count);
  const auto total =
      static_cast<std::int64_t>(std::ceil(s_.displacement_m / (s_.shear_speed_m_s * dt)));
  const std::int64_t per_sample = std::max<std::int64_t>(1, (total + samples - 1) / samples);
  const double x0 = world_.walls()[kBottom].a.x();
  r.lid_height_start_m = lid_height_m(world_);
  double push_total = 0, imbalance_total = 0, normal_total = 0;
  move_lower_half(world_, s_.shear_speed_m_s);
  for (std::int64_t k = 0; k < samples; ++k) {
    use_threads();
    double push = 0, receive = 0, lid = 0;
    for (std::int64_t n = 0; n < per_sample; ++n) {
      servo_step();
      const BoxForces f = box_forces(world_);
      push += f.lower_push_n;
      receive += f.upper_receive_n;
      lid += f.lid_n;
    }
    guard_.check(world_);
    const double steps = static_cast<double>(per_sample);
    ShearCurveSample c;
    c.displacement_m = world_.walls()[kBottom].a.x() - x0;
    c.shear_stress_pa = receive / steps / servo_.area_m2;
    c.normal_stress_pa = lid / steps / servo_.area_m2;
    c.lid_height_m = lid_height_m(world_);
    c.lower_push_n = push / steps;
    c.upper_receive_n = receive / steps;
    r.curve.push_back(c);
    push_total += push;
    imbalance_total += push - receive;
    normal_total += lid;
    r.max_overlap_over_d = std::max(r.max_overlap_over_d, max_overlap_over_d(world_));
    r.normal_stress_max_deviation =
        std::max(r.normal_stress_max_deviation,
                 std::abs(c.normal_stress_pa - servo_.target_pa) / servo_.target_pa);
    report("shear " + label_ + " " + std::to_string(100 * (k + 1) / samples) + " %");
  }
  move_lower_half(world_, 0);
  world_.set_wall_velocity(kLid, engine::Vec(0, 0));
  r.lid_height_end_m = lid_height_m(world_);
  r.measured_normal_stress_pa =
      normal_total / static_cast<double>(samples * per_sample) / servo_.area_m2;
  r.force_imbalance = std::abs(imbalance_total) / std::abs(push_total);
  summarize_curve(r, config_.shear.residual_fraction);
}

void log_header(std::ostream& log, const TestConfig& config, const ShearSettings& s,
                const engine::World& world, const ShearResult& result) {
  const double t = config.material.thickness_m;
  log << "shear box " << s.box.width_m * 1e3 << " mm wide (W) x " << s.box.height_m * 1e3
      << " mm high (H, both halves; shear plane at H/2), thickness t = " << t
      << " m (material.thickness); stress = force / (W t)\n"
      << result.particles << " disks; time step " << world.time_step_s() << " s (stability limit "
      << world.stability_limit_s() << " s)\n"
      << "shear at " << s.shear_speed_m_s << " m/s over " << s.displacement_m * 1e3
      << " mm; servo gain " << s.servo_gain_m_s_per_pa << " m/s/Pa, lid speed limit "
      << s.servo_max_speed_m_s << " m/s\n"
      << "inertial number I = gamma_dot d sqrt(rho / sigma), gamma_dot = v / "
      << s.band_height_m * 1e3
      << " mm (the shear band: 10 mean diameters, at most H), d = " << s.mean_diameter_m * 1e6
      << " um:";
  for (double sigma : config.shear.normal_stresses_pa) {
    log << " " << inertial_number(s, config, sigma) << " at " << sigma * 1e-3 << " kPa;";
  }
  log << "\n";
  if (result.inertial_number_max > kQuasiStaticInertialNumber) {
    log << "warning: the inertial number " << result.inertial_number_max << " is above "
        << kQuasiStaticInertialNumber
        << ": the shear is not quasi-static; lower shear.shear_speed\n";
  }
}

void fit_lines(ShearResult& r) {
  std::vector<double> sigma, peak, residual;
  for (const ShearStressResult& s : r.stresses) {
    sigma.push_back(s.measured_normal_stress_pa);
    peak.push_back(s.peak_shear_stress_pa);
    residual.push_back(s.residual_shear_stress_pa);
  }
  const MohrCoulombFit p = fit_mohr_coulomb(sigma, peak);
  r.internal_friction = p.friction;
  r.internal_friction_angle_deg = p.friction_angle_deg;
  r.cohesion_pa = p.cohesion_pa;
  r.fit_r2 = p.r2;
  r.internal_friction_se = p.friction_se;
  r.cohesion_se = p.cohesion_se;
  const MohrCoulombFit q = fit_mohr_coulomb(sigma, residual);
  r.residual_friction = q.friction;
  r.residual_friction_angle_deg = q.friction_angle_deg;
  r.residual_cohesion_pa = q.cohesion_pa;
  r.residual_fit_r2 = q.r2;
  r.residual_friction_se = q.friction_se;
  r.residual_cohesion_se = q.cohesion_se;
}

}  // namespace

void summarize_curve(ShearStressResult& r, double residual_fraction) {
  if (r.curve.empty()) return;
  const double end = r.curve.back().displacement_m;
  double residual_sum = 0;
  int residual_count = 0;
  r.peak_shear_stress_pa = -std::numeric_limits<double>::infinity();
  for (const ShearCurveSample& c : r.curve) {
    if (c.shear_stress_pa > r.peak_shear_stress_pa) {
      r.peak_shear_stress_pa = c.shear_stress_pa;
      r.peak_displacement_m = c.displacement_m;
    }
    if (c.displacement_m >= (1 - residual_fraction) * end) {
      residual_sum += c.shear_stress_pa;
      ++residual_count;
    }
  }
  r.residual_shear_stress_pa = residual_sum / std::max(1, residual_count);
}

ShearResult run_shear_test(const TestConfig& config, const ShearOptions& options) {
  if (config.test.dimensions == 3) {
    throw ConfigError(config.where("test.dimensions") +
                      " = 3: the shear test runs in 2D only (its box in space is not built yet); "
                      "use test.dimensions = 2 for it");
  }
  const auto wall_start = Clock::now();
  check_time_step(config);
  const std::vector<DepositedDisk> deposit = fill_box(config, provisional_settings(config));
  ShearResult result;
  result.seed = config.solver.seed;
  result.particles = deposit.size();
  std::optional<ShearSettings> settings;
  for (double sigma : config.shear.normal_stresses_pa) {
    std::optional<engine::World> world;
    try {
      world.emplace(shear_world(config, provisional_settings(config), deposit));
    } catch (const engine::DefinitionError& e) {
      throw ConfigError(config.source + ": the shear box's world: " + e.what());
    }
    if (!settings) {
      settings = resolve_shear_settings(config, world->time_step_s());
      result.time_step_s = world->time_step_s();
      result.box_width_m = settings->box.width_m;
      result.box_height_m = settings->box.height_m;
      for (double s : config.shear.normal_stresses_pa) {
        result.inertial_number_max =
            std::max(result.inertial_number_max, inertial_number(*settings, config, s));
      }
      if (options.log) log_header(*options.log, config, *settings, *world, result);
    }
    result.stresses.push_back(StressRun(*world, config, *settings, options, sigma).run());
  }
  fit_lines(result);
  result.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  return result;
}

}  // namespace repose::study
