#include "study/aor/aor_test.hpp"

#include <chrono>
#include <cmath>
#include <numbers>
#include <tuple>
#include <utility>

#include "engine/mass_model.hpp"
#include "engine/time_step.hpp"
#include "study/aor/aor_checkpoint.hpp"
#include "study/aor/blowup_guard.hpp"
#include "study/aor/packing.hpp"
#include "study/aor/test_world.hpp"
#include "study/common/build_fingerprint.hpp"

namespace repose::study {

const char* to_string(AorPhase phase) {
  switch (phase) {
    case AorPhase::fill:
      return "fill";
    case AorPhase::settle:
      return "settle";
    case AorPhase::lift:
      return "lift";
    case AorPhase::rest:
      return "rest";
    case AorPhase::measure:
      return "measure";
  }
  return "?";
}

double bond_number(const MaterialConfig& material, double gravity_m_s2, double diameter_m) {
  const engine::ContactModelDef& c = material.contact;
  // eq. 8: two equal particles at contact, F = Q d / (24 Z0^2).
  const double vdw = c.hamaker_j * diameter_m / (24 * c.min_separation_m * c.min_separation_m);
  const double mass = engine::mass_properties(material.mass_model, 0.5 * diameter_m,
                                              material.density_kg_m3, material.thickness_m)
                          .mass_kg;
  return vdw / (mass * gravity_m_s2);
}

namespace {

using Clock = std::chrono::steady_clock;

// The deposit is dense and shrinks little when it settles; the cylinder is filled this much
// higher, settled, and trimmed to the fill height so that the fill ends level at that height.
constexpr double kDepositOverfill = 1.1;

// Deposits disks into the cylinder up to `fill` (m). Deterministic for a seed: the sample is
// redrawn from the start with a larger count if the first estimate falls short.
std::vector<DepositedDisk> fill_cylinder(const TestConfig& config, unsigned long seed,
                                         double fill) {
  const double d_mean = target_summary(config.psd).number_mean_m;
  const double width = config.test.cylinder_diameter_m;
  double estimate = 1.3 * width * fill / (0.25 * std::numbers::pi * d_mean * d_mean);
  for (int attempt = 0; attempt < 8; ++attempt, estimate *= 1.5) {
    PsdSampler sampler(config.psd, seed);
    std::vector<double> radii(static_cast<std::size_t>(estimate) + 16);
    for (double& r : radii) r = 0.5 * sampler.next_diameter_m();
    std::vector<DepositedDisk> deposit = drop_and_roll_deposition(
        radii, -0.5 * width, 0.5 * width, 0.0, fill, [&sampler] { return sampler.uniform01(); });
    // Full when the last tenth of the sample no longer fitted below the top.
    if (10 * deposit.size() < 9 * radii.size()) return deposit;
  }
  throw ConfigError(config.where("test.fill_height") + " could not be reached by deposition");
}

// Deposits the disks of porosity test.porosity into the cylinder up to `fill` (m): radii drawn
// until their area is (1 - n) D fill, spread over the cylinder by loose_deposition.
std::vector<DepositedDisk> fill_at_porosity(const TestConfig& config, unsigned long seed,
                                            double fill) {
  PsdSampler sampler(config.psd, seed);
  const double width = config.test.cylinder_diameter_m, n = config.test.porosity;
  const std::vector<double> radii = radii_for_area(
      (1 - n) * width * fill, [&sampler] { return 0.5 * sampler.next_diameter_m(); });
  try {
    return loose_deposition(radii, -0.5 * width, 0.5 * width, 0.0, fill,
                            [&sampler] { return sampler.uniform01(); });
  } catch (const PorosityTooLow& e) {
    throw ConfigError(config.where("test.porosity") + " = " + std::to_string(n) +
                      " is too dense to place: " + e.what() + " (" + std::to_string(fill * 1e3) +
                      " mm; drop and roll packs these disks to a porosity of about 0.2); use a "
                      "larger test.porosity, or test.fill = \"dense\" for the densest fill");
  }
}

// Inserts the spheres of porosity test.porosity (a volume (1 - n) pi (D/2)^2 fill) into the tube
// at random (sphere_packing.hpp), over a region h (1 - n) / kInsertionFraction high, taller by
// 15 % each time random sequential addition finds no place for one. Returns the region's top (m).
std::vector<DepositedSphere> fill_tube(const TestConfig& config, unsigned long seed, double fill,
                                       double& top_m) {
  PsdSampler sampler(config.psd, seed);
  const double tube_radius = 0.5 * config.test.cylinder_diameter_m, n = config.test.porosity;
  const std::vector<double> radii =
      radii_for_volume((1 - n) * std::numbers::pi * tube_radius * tube_radius * fill,
                       [&sampler] { return 0.5 * sampler.next_diameter_m(); });
  top_m = fill * std::max(1.0, (1 - n) / kInsertionFraction);
  for (int attempt = 0;; ++attempt) {
    std::vector<DepositedSphere> placed = random_sequential_fill(
        radii, tube_radius, top_m, [&sampler] { return sampler.uniform01(); });
    if (!placed.empty()) return placed;
    if (attempt == 11) break;
    top_m *= 1.15;
  }
  throw ConfigError(config.where("test.porosity") + " = " + std::to_string(n) + ": the " +
                    std::to_string(radii.size()) + " spheres found no place in the tube up to " +
                    std::to_string(top_m * 1e3) + " mm; use a wider test.cylinder_diameter");
}

// The porosity of the deposit in the cylinder up to the fill height.
double generated_porosity(const std::vector<DepositedDisk>& deposit, const TestConfig& config,
                          double fill) {
  std::vector<engine::Vec> position;
  std::vector<double> radius;
  for (const DepositedDisk& d : deposit) {
    position.push_back(d.position);
    radius.push_back(d.radius_m);
  }
  const double half_d = 0.5 * config.test.cylinder_diameter_m;
  return porosity_below(position, radius, -half_d, half_d, 0.0, fill);
}

// The porosity of the settled bed up to its surface: the mean, over columns d_max wide across the
// cylinder, of the highest disk top in each column (by the disks' centres).
double settled_porosity(const engine::World& world, const TestConfig& config, double d_max) {
  const engine::Particles& p = world.particles();
  const double half_d = 0.5 * config.test.cylinder_diameter_m;
  const double columns = std::max(1.0, std::floor(2 * half_d / d_max));
  std::vector<double> top(static_cast<std::size_t>(columns), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double c = std::floor((p.position[i].x() + half_d) / (2 * half_d) * columns);
    const auto k = static_cast<std::size_t>(std::clamp(c, 0.0, columns - 1.0));
    top[k] = std::max(top[k], p.position[i].y() + p.radius[i]);
  }
  double surface = 0;
  for (double t : top) surface += t / columns;
  return porosity_below(p.position, p.radius, -half_d, half_d, 0.0, surface);
}

// The porosity of the settled spheres up to the bed's surface: the mean, over the square cells
// d_max wide whose centres lie in the tube, of the highest sphere top in each.
double settled_porosity(const engine::World3& world, const TestConfig& config, double d_max) {
  const engine::Particles3& p = world.particles();
  const double tube_radius = 0.5 * config.test.cylinder_diameter_m;
  const auto across = static_cast<std::size_t>(std::max(1.0, std::floor(2 * tube_radius / d_max)));
  const double cell = 2 * tube_radius / static_cast<double>(across);
  std::vector<double> top(across * across, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto index = [&](double v) {
      return static_cast<std::size_t>(
          std::clamp(std::floor((v + tube_radius) / cell), 0.0, static_cast<double>(across) - 1));
    };
    double& t = top[index(p.position[i].y()) * across + index(p.position[i].x())];
    t = std::max(t, p.position[i].z() + p.radius[i]);
  }
  double surface = 0;
  std::size_t inside = 0;
  for (std::size_t c = 0; c < top.size(); ++c) {
    const double x = -tube_radius + (static_cast<double>(c % across) + 0.5) * cell;
    const double y = -tube_radius + (static_cast<double>(c / across) + 0.5) * cell;
    if (std::hypot(x, y) > tube_radius) continue;
    surface += top[c];
    ++inside;
  }
  surface /= static_cast<double>(std::max<std::size_t>(inside, 1));
  return porosity_in_tube(p.position, p.radius, tube_radius, surface);
}

std::string engine_key(const std::string& field) {
  if (field == "time_step_s") return "solver.time_step";
  if (field == "time_step_safety") return "solver.time_step_safety";
  return field;
}

// The engine's refusal of a definition, as the error of the configuration key that set the field.
ConfigError configuration_error(const TestConfig& config, const engine::DefinitionError& e) {
  std::string message = e.what();
  message = message.substr(message.find(": ") + 2);
  return ConfigError(config.where(engine_key(e.field())) + " " + message);
}

// Steps between two looks at AorOptions::cancelled within a check interval (a fraction of a
// second on 13,000 disks).
constexpr std::int64_t kStepsPerCancelPoll = 1024;

// The frame callback of the world's space, if set.
void frame(const AorOptions& options, const engine::World& world) {
  if (options.frame) options.frame(world);
}
void frame(const AorOptions& options, const engine::World3& world) {
  if (options.frame3) options.frame3(world);
}

template <class W>
class PhaseRunner {
 public:
  // result: the run's findings so far, which a checkpoint records; wall_before_s: the wall time
  // the run had taken before this process (a resumed run's), wall_start: when this process began.
  PhaseRunner(W& world, const TestConfig& config, const AorOptions& options,
              const BlowUpLimits& limits, const AorResult& result, std::string configuration,
              double wall_before_s, Clock::time_point wall_start)
      : world_(world),
        config_(config),
        options_(options),
        guard_(limits),
        result_(result),
        configuration_(std::move(configuration)),
        wall_before_s_(wall_before_s),
        wall_start_(wall_start),
        last_checkpoint_(wall_start),
        resume_(options.resume) {}

  // Steps until done() holds at a check, or the phase has lasted limit_s of simulated time.
  // Returns whether done() held. A phase that options.resume stopped in continues from there.
  template <class Done, class Eta>
  bool run(AorPhase phase, double limit_s, Done done, Eta eta_sim_s) {
    double start = world_.time_s();
    std::int64_t first_step = 0;  // of the first check interval
    if (resume_ && resume_->phase == phase) {
      start = resume_->phase_start_s;
      first_step = resume_->steps_into_check;
      guard_.resume_phase(to_string(phase), resume_->guard);
      resume_ = nullptr;
    } else {
      guard_.start_phase(world_, to_string(phase), phase != AorPhase::lift);  // lift: walls move
    }
    const auto steps_per_check = std::max<std::int64_t>(
        1, static_cast<std::int64_t>(config_.solver.check_interval_s / world_.time_step_s()));
    for (;; first_step = 0) {
      if (options_.threads) {
        const auto useful = static_cast<int>(
            std::max<std::size_t>(1, world_.particle_count() / kParticlesPerThread));
        world_.set_threads(std::clamp(options_.threads(), 1, useful));
      }
      const auto wall_start = Clock::now();
      for (std::int64_t s = first_step; s < steps_per_check; ++s) {
        // A check can take a minute of wall time on the finest runs: Ctrl-C is heeded sooner.
        if (s % kStepsPerCancelPoll == kStepsPerCancelPoll - 1 && cancelled()) {
          stop(phase, start, s);
        }
        world_.step();
        if (options_.frame_every > 0 && world_.step_count() % options_.frame_every == 0) {
          frame(options_, world_);
        }
      }
      const double wall = std::chrono::duration<double>(Clock::now() - wall_start).count();
      const double steps_per_second =
          static_cast<double>(steps_per_check - first_step) / std::max(wall, 1e-9);
      const double elapsed = world_.time_s() - start;
      if (options_.progress) {
        const double sim_left = std::min(limit_s - elapsed, eta_sim_s());
        const double sim_per_wall = steps_per_second * world_.time_step_s();
        options_.progress({phase, world_.time_s(), world_.particle_count(), steps_per_second,
                           std::max(0.0, sim_left) / sim_per_wall, world_.threads()});
      }
      if (cancelled()) stop(phase, start, steps_per_check);
      guard_.check(world_);
      if (done()) return true;
      if (elapsed >= limit_s) return false;
      if (options_.checkpoint && options_.checkpoint_every_s > 0 &&
          seconds_since(last_checkpoint_) >= options_.checkpoint_every_s) {
        options_.checkpoint(checkpoint(phase, start, 0));
        last_checkpoint_ = Clock::now();
      }
    }
  }

 private:
  static double seconds_since(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  }
  bool cancelled() const { return options_.cancelled && options_.cancelled(); }

  // Where the run stands, steps_into_check steps into a check interval of the phase.
  AorCheckpoint checkpoint(AorPhase phase, double phase_start_s,
                           std::int64_t steps_into_check) const {
    AorCheckpoint c;
    c.build = std::string(build_fingerprint());
    c.configuration = configuration_;
    c.seed = result_.seed;
    c.step = world_.step_count();
    c.time_s = world_.time_s();
    c.phase = phase;
    c.phase_start_s = phase_start_s;
    c.steps_into_check = steps_into_check;
    c.guard = guard_.phase_state();
    c.settled = result_.settled;
    c.lifted = result_.lifted;
    c.settle_time_s = result_.settle_time_s;
    c.lift_time_s = result_.lift_time_s;
    c.wall_mass_end_of_lift_kg = result_.wall_mass_end_of_lift_kg;
    c.sampled = result_.sampled;
    c.particles_generated = result_.particles_generated;
    c.porosity_settled = result_.porosity_settled;
    c.wall_time_s = wall_before_s_ + seconds_since(wall_start_);
    c.world_state = world_.save_state();
    return c;
  }

  // The run is cancelled: its checkpoint, then RunCancelled.
  [[noreturn]] void stop(AorPhase phase, double phase_start_s, std::int64_t steps_into_check) {
    if (options_.checkpoint)
      options_.checkpoint(checkpoint(phase, phase_start_s, steps_into_check));
    throw RunCancelled();
  }

  W& world_;
  const TestConfig& config_;
  const AorOptions& options_;
  BlowUpGuard guard_;
  const AorResult& result_;
  std::string configuration_;
  double wall_before_s_;
  Clock::time_point wall_start_;
  Clock::time_point last_checkpoint_;
  const AorCheckpoint* resume_;  // until its phase is reached
};

// The smallest disk of the size distribution on a plate, with the configuration's contact law
// and time step: the particle and contacts that set the stability limit and the shortest
// contact.
engine::WorldDef smallest_disk_on_a_plate(const TestConfig& config) {
  engine::WorldDef def;
  def.mass_model = config.material.mass_model;
  def.thickness_m = config.material.thickness_m;
  def.contact = config.material.contact;
  def.time_step_s = config.solver.time_step_s;
  def.time_step_safety = config.solver.time_step_safety;
  def.min_steps_per_contact = config.solver.min_steps_per_contact;
  def.walls = {{"plate", engine::Vec(-1, 0), engine::Vec(1, 0), engine::Vec(0, 0)}};
  engine::ParticleDef smallest;
  smallest.radius_m = 0.5 * config.psd.min_m;
  smallest.density_kg_m3 = config.material.density_kg_m3;
  def.particles = {smallest};
  return def;
}

// The smallest sphere of the size distribution on a plane, for the test in space.
engine::WorldDef3 smallest_sphere_on_a_plate(const TestConfig& config) {
  engine::WorldDef3 def;
  def.mass_model = engine::MassModel::sphere;
  def.contact = config.material.contact;
  def.time_step_s = config.solver.time_step_s;
  def.time_step_safety = config.solver.time_step_safety;
  def.min_steps_per_contact = config.solver.min_steps_per_contact;
  def.walls = {engine::Wall3::disk("plate", engine::Vec3::Zero(), engine::Vec3(0, 0, 1),
                                   std::numeric_limits<double>::infinity())};
  engine::ParticleDef3 smallest;
  smallest.radius_m = 0.5 * config.psd.min_m;
  smallest.density_kg_m3 = config.material.density_kg_m3;
  def.particles = {smallest};
  return def;
}

// The stability limit (s) of the test's smallest particle.
double stability_limit_s(const TestConfig& config) {
  if (config.test.dimensions == 3) {
    const engine::WorldDef3 def = smallest_sphere_on_a_plate(config);
    return engine::stability_limit(engine::LinearRollingVdw3(def), def).time_step_s;
  }
  return engine::stability_limit(smallest_disk_on_a_plate(config)).time_step_s;
}

}  // namespace

void check_time_step(const TestConfig& config) {
  try {
    if (config.test.dimensions == 3) {
      const engine::WorldDef3 def = smallest_sphere_on_a_plate(config);
      engine::checked_time_step(engine::LinearRollingVdw3(def), def);
    } else {
      engine::checked_time_step(smallest_disk_on_a_plate(config));
    }
  } catch (const engine::DefinitionError& e) {
    throw configuration_error(config, e);
  }
}

AorFill generate_fill(const TestConfig& config, unsigned long seed) {
  AorFill f;
  f.fill_height_m = config.test.fill_height();
  if (config.test.dimensions == 3) {
    f.spheres = fill_tube(config, seed, f.fill_height_m, f.insertion_top_m);
    // The count's porosity: the spheres' volume over the tube up to the fill height (they are
    // inserted over a taller region and settle to about it).
    double volume = 0;
    for (const DepositedSphere& d : f.spheres) {
      volume += 4.0 / 3.0 * std::numbers::pi * d.radius_m * d.radius_m * d.radius_m;
      f.d_max_m = std::max(f.d_max_m, 2 * d.radius_m);
    }
    const double tube_radius = 0.5 * config.test.cylinder_diameter_m;
    f.porosity_generated =
        1 - volume / (std::numbers::pi * tube_radius * tube_radius * f.fill_height_m);
    f.wall_height_m = std::max(config.test.cylinder_height_m, kDepositOverfill * f.insertion_top_m);
    return f;
  }
  f.trim_after_settle = config.test.fill == FillMethod::dense;
  f.disks = f.trim_after_settle ? fill_cylinder(config, seed, kDepositOverfill * f.fill_height_m)
                                : fill_at_porosity(config, seed, f.fill_height_m);
  f.porosity_generated = generated_porosity(f.disks, config, f.fill_height_m);
  for (const DepositedDisk& d : f.disks) f.d_max_m = std::max(f.d_max_m, 2 * d.radius_m);
  // The walls reach over the deposit while it settles (the cylinder's height plays no other part:
  // the lift ends when the walls' lower ends clear the heap).
  f.wall_height_m = std::max(config.test.cylinder_height_m, kDepositOverfill * f.fill_height_m);
  return f;
}

engine::WorldDef aor_world_definition(const TestConfig& config, const AorFill& fill) {
  engine::WorldDef def = test_world_definition(config, fill.disks, -fill.d_max_m);
  const double half_l = 0.5 * config.test.plate_width_m;
  const double half_d = 0.5 * config.test.cylinder_diameter_m;
  const double h = fill.wall_height_m;
  def.walls = {
      {"plate", engine::Vec(-half_l, 0), engine::Vec(half_l, 0), engine::Vec(0, 0)},
      {"cylinder_left", engine::Vec(-half_d, 0), engine::Vec(-half_d, h), engine::Vec(0, 0)},
      {"cylinder_right", engine::Vec(half_d, 0), engine::Vec(half_d, h), engine::Vec(0, 0)}};
  return def;
}

engine::WorldDef3 aor_world_definition3(const TestConfig& config, const AorFill& fill) {
  engine::WorldDef3 def = test_world_definition3(config, fill.spheres, -fill.d_max_m);
  def.walls = {engine::Wall3::disk("plate", engine::Vec3::Zero(), engine::Vec3(0, 0, 1),
                                   0.5 * config.test.plate_width_m),
               engine::Wall3::tube("cylinder", engine::Vec3::Zero(), engine::Vec3(0, 0, 1),
                                   0.5 * config.test.cylinder_diameter_m, fill.wall_height_m)};
  return def;
}

AorCostEstimate estimate_cost(const TestConfig& config) {
  AorCostEstimate e{};
  PsdSampler sampler(config.psd, 1);
  double count = 0, square = 0, cube = 0;
  for (int k = 0; k < 2000; ++k) {
    const double d = config.psd.min_m + (config.psd.max_m - config.psd.min_m) * (k + 0.5) / 2000;
    const double w = sampler.number_density(d);
    count += w;
    square += w * d * d;
    cube += w * d * d * d;
  }
  const TestGeometry& t = config.test;
  const double h_m = t.fill_height();
  const double g = config.solver.gravity_m_s2;
  const bool porosity_fill = t.fill == FillMethod::porosity;
  const double tan_heap = std::tan(kNominalHeapAngleDeg * std::numbers::pi / 180);
  double heap_height_m = 0;
  double fall_m = h_m;  // the height the fill settles from
  if (t.dimensions == 3) {
    // The spheres of the porosity in the tube, inserted over h (1 - n) / kInsertionFraction;
    // what stays is a cone at the nominal angle over the round plate, at a packing of 0.6, or
    // smaller where the settled fill does not fill it.
    const double mean_volume_m3 = std::numbers::pi / 6 * cube / count;
    const double tube_radius = 0.5 * t.cylinder_diameter_m;
    e.particles =
        (1 - t.porosity) * std::numbers::pi * tube_radius * tube_radius * h_m / mean_volume_m3;
    fall_m = h_m * std::max(1.0, (1 - t.porosity) / kInsertionFraction);
    const double settled_volume_m3 = e.particles * mean_volume_m3 / 0.6;
    heap_height_m =
        std::min(0.5 * t.plate_width_m * tan_heap,
                 std::cbrt(3 * settled_volume_m3 * tan_heap * tan_heap / std::numbers::pi));
    const double base_radius_m = heap_height_m / tan_heap;
    e.particles_retained =
        0.6 * std::numbers::pi / 3 * base_radius_m * base_radius_m * heap_height_m / mean_volume_m3;
  } else {
    // The fill: (1 - n) of the cylinder's fill area at the porosity, or a packing fraction of 0.8
    // for the dense fill; what stays is a heap over the plate at the nominal angle, at 0.8.
    const double mean_area_m2 = 0.25 * std::numbers::pi * square / count;
    const double fill_area_m2 = t.cylinder_diameter_m * h_m;
    e.particles = (porosity_fill ? 1 - t.porosity : 0.8) * fill_area_m2 / mean_area_m2;
    // The heap: a triangle at the nominal angle over the plate (area h^2 / tan), or smaller where
    // the fill (settled at 0.8) does not fill it.
    const double settled_area_m2 = e.particles * mean_area_m2 / 0.8;
    heap_height_m =
        std::min(0.5 * t.plate_width_m * tan_heap, std::sqrt(settled_area_m2 * tan_heap));
    e.particles_retained = 0.8 * heap_height_m * heap_height_m / tan_heap / mean_area_m2;
  }
  const double limit = stability_limit_s(config);
  e.stability_limit_s = limit;
  e.time_step_s = config.solver.time_step_s > 0 ? config.solver.time_step_s
                                                : config.solver.time_step_safety * limit;
  // The phases (simulated seconds), as measured (docs/performance.md): the fill settles in about
  // the time of a fall through its height (a quarter of it when dense); the walls rise until they
  // clear the heap, about 1.35 times its height (at most 1.1 fill heights, and the lift's time
  // limit); the run-out comes to rest in about 7 sqrt(L / g).
  e.settle_time_s = std::min(config.solver.settle_time_limit_s,
                             (porosity_fill ? 1.0 : 0.25) * std::sqrt(2 * fall_m / g));
  const double lift_limit_s = config.solver.lift_time_limit_s > 0
                                  ? config.solver.lift_time_limit_s
                                  : 2 * t.cylinder_height_m / t.lift_speed_m_s;
  e.lift_time_s =
      std::min(std::min(1.35 * heap_height_m, 1.1 * h_m) / t.lift_speed_m_s, lift_limit_s);
  e.rest_time_s = std::min(config.solver.rest_time_limit_s, 7.0 * std::sqrt(t.plate_width_m / g));
  e.simulated_time_s = e.settle_time_s + e.lift_time_s + e.rest_time_s;
  e.steps = e.simulated_time_s / e.time_step_s;
  // Every particle until the lift ends (the dense deposit, 1.1 fill heights, while it settles),
  // then during the run-out the mean of the fill and the heap.
  const double deposited = porosity_fill ? e.particles : kDepositOverfill * e.particles;
  const double rest_steps = e.rest_time_s / e.time_step_s;
  e.particle_steps = (deposited * e.settle_time_s + e.particles * e.lift_time_s) / e.time_step_s +
                     0.5 * (e.particles + e.particles_retained) * rest_steps;
  e.particle_steps_per_second =
      t.dimensions == 3 ? kEstimatedParticleStepsPerSecond3 : kEstimatedParticleStepsPerSecond;
  e.wall_time_s = e.particle_steps / e.particle_steps_per_second;
  return e;
}

namespace {

// A checkpoint continues only the run that wrote it, in the build that wrote it.
void check_checkpoint_fits(const AorCheckpoint& resume, const std::string& configuration,
                           unsigned long seed) {
  if (resume.build != build_fingerprint()) {
    throw CheckpointMismatch("the checkpoint was written by another build of Repose (build " +
                             resume.build + ", this one is " + std::string(build_fingerprint()) +
                             "), which would not continue it bit for bit");
  }
  if (resume.configuration != configuration) {
    throw CheckpointMismatch("the checkpoint is of another configuration (fingerprint " +
                             resume.configuration + ", this run's is " + configuration + ")");
  }
  if (resume.seed != seed) {
    throw CheckpointMismatch("the checkpoint is of another run (seed " +
                             std::to_string(resume.seed) + ", this run's is " +
                             std::to_string(seed) + ")");
  }
}

// The world's state and what the run had found before the checkpoint's phase.
template <class W>
void resume_from(const AorCheckpoint& resume, W& world, AorResult& result) {
  try {
    world.restore_state(resume.world_state);
  } catch (const engine::DefinitionError& e) {
    throw CheckpointMismatch(std::string("the checkpoint does not fit this run: ") + e.what());
  }
  result.settled = resume.settled;
  result.lifted = resume.lifted;
  result.settle_time_s = resume.settle_time_s;
  result.lift_time_s = resume.lift_time_s;
  result.wall_mass_end_of_lift_kg = resume.wall_mass_end_of_lift_kg;
  result.sampled = resume.sampled;
  result.particles_generated = resume.particles_generated;
  result.porosity_settled = resume.porosity_settled;
}

// The shortest contact of a world's definition (time_step.hpp).
engine::ContactDuration shortest_contact(const engine::World&, const engine::WorldDef& def) {
  return engine::shortest_contact_duration(def);
}
engine::ContactDuration shortest_contact(const engine::World3& world,
                                         const engine::WorldDef3& def) {
  return engine::shortest_contact_duration(world.contact_law(), def);
}

// The run's header: mass model, Bond numbers, time step against its limits, the deposit.
template <class W>
void log_run_header(std::ostream& log, const TestConfig& config, const AorResult& result,
                    const typename W::WorldDef& def, const W& world, std::size_t deposited,
                    const AorCheckpoint* resume) {
  constexpr bool in_space = W::Space::kDimension == 3;
  if (in_space) log << "in space (test.dimensions = 3): spheres in a tube on a round plate\n";
  log << "mass model: " << engine::to_string(config.material.mass_model);
  if (!in_space && config.material.mass_model == engine::MassModel::disk) {
    log << " (cylinders of thickness " << config.material.thickness_m << " m)";
  }
  const engine::ContactModelDef& contact = config.material.contact;
  log << "\ncontact law: " << engine::to_string(contact.law);
  if (contact.law == engine::ContactLawKind::hertz_mindlin) {
    const engine::HertzMindlinDef& h = contact.hertz_mindlin;
    log << " (E " << h.youngs_modulus_pa << " Pa, nu " << h.poisson_ratio << ", e " << h.restitution
        << "; walls E " << h.wall_youngs_modulus() << " Pa, nu " << h.wall_poisson() << ", e "
        << h.wall_restitution_or_default() << "; rolling " << engine::to_string(h.rolling_model)
        << "; time step sized for impacts at " << h.impact_speed_m_s << " m/s)";
  }
  log << "\nBond number (van der Waals at contact / weight):";
  for (const BondNumber& b : result.bond_numbers) {
    log << "  d = " << b.diameter_m * 1e6 << " um: " << b.bond << ";";
  }
  const engine::ContactDuration t_c = shortest_contact(world, def);
  log << "\ntime step " << world.time_step_s() << " s (stability limit "
      << world.stability_limit_s() << " s; the shortest contact, " << t_c.duration_s << " s, takes "
      << t_c.duration_s / world.time_step_s() << " steps); " << deposited
      << (in_space ? " spheres inserted\n" : " disks deposited\n");
  if (resume) {
    log << "resumed from a checkpoint in the " << to_string(resume->phase)
        << " phase at t = " << world.time_s() << " s (step " << world.step_count() << ", "
        << resume->wall_time_s << " s of wall time before)\n";
  }
}

// The settled fill's size distribution against the target's.
void log_fill(std::ostream& log, const TestConfig& config, double fill, const AorResult& result) {
  log << "PSD " << to_string(config.psd.kind) << " (" << to_string(config.psd.effective_basis())
      << " basis) " << config.psd.min_m * 1e6 << "-" << config.psd.max_m * 1e6 << " um, filled to "
      << fill * 1e3 << " mm: " << result.sampled.count << " particles, number mean "
      << result.sampled.number_mean_m * 1e6 << " um (target " << result.target.number_mean_m * 1e6
      << "), D10/D50/D90 by volume " << result.sampled.d10_m * 1e6 << "/"
      << result.sampled.d50_m * 1e6 << "/" << result.sampled.d90_m * 1e6 << " um (target "
      << result.target.d10_m * 1e6 << "/" << result.target.d50_m * 1e6 << "/"
      << result.target.d90_m * 1e6 << ")\n";
  log << (config.test.fill == FillMethod::dense ? "dense fill" : "porosity fill (target ")
      << (config.test.fill == FillMethod::dense ? "" : std::to_string(config.test.porosity) + ")")
      << ": porosity " << result.porosity_generated << " as generated (up to the fill height), "
      << result.porosity_settled << " settled (up to the bed's surface)\n";
}

// Blow-up limits: solver.blowup_speed, or 10 x the free-fall speed from the walls' top (at least
// 1 m/s and 10 x the lift speed); the domain is generous, a particle outside it has been thrown
// out.
BlowUpLimits blowup_limits(const TestConfig& config, double wall_height, double d_max) {
  const double g = config.solver.gravity_m_s2;
  BlowUpLimits limits;
  limits.max_speed_m_s =
      config.solver.blowup_speed_m_s > 0
          ? config.solver.blowup_speed_m_s
          : std::max({1.0, 10 * std::sqrt(2 * g * wall_height), 10 * config.test.lift_speed_m_s});
  limits.half_width_m = config.test.plate_width_m + wall_height;
  limits.max_height_m = 3 * wall_height + config.test.plate_width_m;
  limits.floor_height_m = -d_max;
  limits.gravity_m_s2 = g;
  return limits;
}

// The height (m) of a particle's top: its centre's height along the vertical plus its radius.
template <class P>
double top_of(const P& p, std::size_t i) {
  return p.position[i][P::Space::kVertical] + p.radius[i];
}

// Height (m) of the highest particle's top.
template <class P>
double powder_top_m(const P& p) {
  double top = 0;
  for (std::size_t i = 0; i < p.size(); ++i) top = std::max(top, top_of(p, i));
  return top;
}

template <class W>
void record_fill(const W& world, AorResult& result);

// Trims the settled fill to its height, and records the size distribution of what remains.
template <class W>
void trim_to_fill_height(W& world, double fill, AorResult& result) {
  const auto& p = world.particles();
  const double top = powder_top_m(p);
  if (top < fill) {
    throw std::runtime_error("the settled deposit reaches only " + std::to_string(top * 1e3) +
                             " mm, below the fill height of " + std::to_string(fill * 1e3) + " mm");
  }
  world.remove_particles([&p, fill](std::size_t i) { return top_of(p, i) > fill; });
  record_fill(world, result);
}

// Records the size distribution and count of the settled fill.
template <class W>
void record_fill(const W& world, AorResult& result) {
  std::vector<double> diameters;
  for (double r : world.particles().radius) diameters.push_back(2 * r);
  result.sampled = summarize(diameters);
  result.particles_generated = diameters.size();
}

// The particles' places (aor_measure.hpp); wall 0 is the plate.
template <class W>
std::vector<ParticlePlace> places_of(const W& world) {
  return place_particles(world.particle_count(), world.contacts(), 0);
}

// Height (m) of the highest top of a particle of the heap or in flight: what the walls must clear.
// Without cohesion nothing rides on the walls and this is the highest particle's top.
template <class W>
double heap_top_m(const W& world) {
  const auto& p = world.particles();
  const std::vector<ParticlePlace> place = places_of(world);
  double top = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (place[i] != ParticlePlace::on_wall) top = std::max(top, top_of(p, i));
  }
  return top;
}

// Mass (kg) and count of the particles the cylinder's walls carry.
template <class W>
std::pair<double, std::size_t> carried_by_walls(const W& world) {
  const std::vector<ParticlePlace> place = places_of(world);
  double mass = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < place.size(); ++i) {
    if (place[i] != ParticlePlace::on_wall) continue;
    mass += world.particles().mass[i];
    ++count;
  }
  return {mass, count};
}

// The lower end (m) of the cylinder: its walls' lower ends in the plane, the tube's in space.
double cylinder_bottom_m(const engine::World& world) {
  return world.walls()[1].a.y();
}
double cylinder_bottom_m(const engine::World3& world) {
  return world.walls()[1].origin.z();
}

// Moves the cylinder (walls 1 and 2 in the plane, the tube, wall 1, in space) at speed (m/s) up.
void move_cylinder(engine::World& world, double speed_m_s) {
  world.set_wall_velocity(1, engine::Vec(0, speed_m_s));
  world.set_wall_velocity(2, engine::Vec(0, speed_m_s));
}
void move_cylinder(engine::World3& world, double speed_m_s) {
  world.set_wall_velocity(1, engine::Vec3(0, 0, speed_m_s));
}

// Lifts the cylinder at test.lift_speed until its lower end clears the heap by a largest
// diameter, whatever clings to it; then stops it.
template <class W>
void lift_cylinder(PhaseRunner<W>& runner, W& world, const TestConfig& config, double d_max,
                   AorResult& result) {
  const double speed = config.test.lift_speed_m_s;
  move_cylinder(world, speed);
  auto clearance_left = [&] { return heap_top_m(world) + d_max - cylinder_bottom_m(world); };
  const double lift_limit = config.solver.lift_time_limit_s > 0
                                ? config.solver.lift_time_limit_s
                                : 2 * config.test.cylinder_height_m / speed;
  result.lifted = runner.run(
      AorPhase::lift, lift_limit, [&] { return clearance_left() < 0; },
      [&] { return std::max(0.0, clearance_left()) / speed; });
  move_cylinder(world, 0);
  result.lift_time_s = world.time_s() - result.settle_time_s;
  result.wall_mass_end_of_lift_kg = carried_by_walls(world).first;
}

// The particles (all, for the outputs) and the measurement of the heap's (without those the walls
// carry).
void measure_particles(const engine::World& world, const TestConfig& config, AorResult& result) {
  const auto& p = world.particles();
  result.position = p.position;
  result.radius = p.radius;
  const std::vector<ParticlePlace> place = places_of(world);
  std::vector<engine::Vec> heap_position;
  std::vector<double> heap_radius;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (place[i] == ParticlePlace::on_wall) continue;
    heap_position.push_back(p.position[i]);
    heap_radius.push_back(p.radius[i]);
  }
  result.heap = measure_heap(heap_position, heap_radius,
                             {config.test.plate_width_m, config.measure.column_width_m,
                              config.measure.fit_low, config.measure.fit_high});
  std::tie(result.wall_mass_kg, result.wall_particles) = carried_by_walls(world);
}

// The same in space: the cone in each direction and fitted to the surface (cone_measure.hpp).
void measure_particles(const engine::World3& world, const TestConfig& config, AorResult& result) {
  const auto& p = world.particles();
  result.dimensions = 3;
  result.position3 = p.position;
  result.radius = p.radius;
  const std::vector<ParticlePlace> place = places_of(world);
  std::vector<engine::Vec3> heap_position;
  std::vector<double> heap_radius;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (place[i] == ParticlePlace::on_wall) continue;
    heap_position.push_back(p.position[i]);
    heap_radius.push_back(p.radius[i]);
  }
  ConeMeasurement cone =
      measure_cone(heap_position, heap_radius,
                   {config.test.plate_width_m, config.measure.column_width_m,
                    config.measure.fit_low, config.measure.fit_high, config.measure.directions});
  result.heap = std::move(cone.combined);
  result.directions = std::move(cone.directions);
  result.cone = cone.cone;
  std::tie(result.wall_mass_kg, result.wall_particles) = carried_by_walls(world);
}

// The heap at rest: its angle, and the particles and counters of the run.
template <class W>
void measure_final_heap(const W& world, const TestConfig& config, AorResult& result) {
  measure_particles(world, config, result);
  result.particles_retained = world.particle_count();
  result.steps = world.step_count();
  result.simulated_time_s = world.time_s();
}

}  // namespace

namespace {

// The phases of the test on the world of the fill (its space's), from the settle on.
template <class W>
AorResult run_phases(const TestConfig& config, const AorOptions& options, const AorFill& filled,
                     const typename W::WorldDef& def, AorResult result,
                     const std::string& configuration, Clock::time_point wall_start) {
  const AorCheckpoint* resume = options.resume;
  const double fill = filled.fill_height_m;
  const bool dense = filled.trim_after_settle;
  const double d_max = filled.d_max_m;
  const double wall_height = filled.wall_height_m;
  std::optional<W> maybe_world;
  try {
    maybe_world.emplace(def);
  } catch (const engine::DefinitionError& e) {
    throw configuration_error(config, e);
  }
  W& world = *maybe_world;
  result.time_step_s = world.time_step_s();
  if (resume) {
    resume_from(*resume, world, result);
  } else {
    frame(options, world);  // the filled cylinder, step 0
  }
  // Bond numbers at the PSD's ends and its target D50.
  for (double d : {config.psd.min_m, result.target.d50_m, config.psd.max_m}) {
    result.bond_numbers.push_back({d, bond_number(config.material, config.solver.gravity_m_s2, d)});
  }
  if (options.log) {
    log_run_header(*options.log, config, result, def, world, def.particles.size(), resume);
  }

  // Settle, lift, rest.
  PhaseRunner<W> runner(world, config, options, blowup_limits(config, wall_height, d_max), result,
                        configuration, resume ? resume->wall_time_s : 0.0, wall_start);
  const double rest_speed = config.solver.rest_speed_m_s;
  auto at_rest = [&world, rest_speed] { return world.observe().max_speed_m_s < rest_speed; };
  auto unknown = [] { return std::numeric_limits<double>::infinity(); };
  const AorPhase first = resume ? resume->phase : AorPhase::settle;
  try {
    if (first == AorPhase::settle) {
      result.settled =
          runner.run(AorPhase::settle, config.solver.settle_time_limit_s, at_rest, unknown);
      result.settle_time_s = world.time_s();
      if (dense) {
        trim_to_fill_height(world, fill, result);
      } else {
        record_fill(world, result);  // the count is the porosity's: nothing is trimmed
      }
      result.porosity_settled = settled_porosity(world, config, d_max);
    }
    if (options.log) log_fill(*options.log, config, fill, result);
    if (first != AorPhase::rest) lift_cylinder(runner, world, config, d_max, result);
    result.at_rest = runner.run(AorPhase::rest, config.solver.rest_time_limit_s, at_rest, unknown);
    result.rest_time_s = world.time_s() - result.settle_time_s - result.lift_time_s;
  } catch (const SimulationBlowUp& e) {
    auto at_failure = std::make_shared<AorResult>(result);
    measure_final_heap(world, config, *at_failure);
    throw AorBlowUp(e, std::move(at_failure));
  }

  // Measure.
  if (options.progress) {
    options.progress({AorPhase::measure, world.time_s(), world.particle_count(), 0, 0});
  }
  frame(options, world);  // the final heap
  measure_final_heap(world, config, result);
  result.wall_time_s = (resume ? resume->wall_time_s : 0.0) +
                       std::chrono::duration<double>(Clock::now() - wall_start).count();
  return result;
}

}  // namespace

AorResult run_aor_test(const TestConfig& config, const AorOptions& options) {
  const auto wall_start = Clock::now();
  check_time_step(config);
  AorResult result;
  result.seed = config.solver.seed;
  const AorCheckpoint* resume = options.resume;
  const std::string configuration = configuration_fingerprint(config);
  if (resume) check_checkpoint_fits(*resume, configuration, result.seed);
  if (options.progress) options.progress({AorPhase::fill, 0, 0, 0, 0});

  // Fill: the deposit, and the world of the plate, the cylinder and the deposit.
  const AorFill filled = generate_fill(config, result.seed);
  result.porosity_generated = filled.porosity_generated;
  result.target = target_summary(config.psd);
  if (config.test.dimensions == 3) {
    return run_phases<engine::World3>(config, options, filled,
                                      aor_world_definition3(config, filled), std::move(result),
                                      configuration, wall_start);
  }
  return run_phases<engine::World>(config, options, filled, aor_world_definition(config, filled),
                                   std::move(result), configuration, wall_start);
}

}  // namespace repose::study
