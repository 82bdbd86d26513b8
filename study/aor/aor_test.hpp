// The virtual angle-of-repose test: the paper's cylinder-lift procedure (section 4.1, Figure 9).
//
// Geometry (2D, an axial section): a plate of width L on y = 0 centred on x = 0, the cylinder's two
// walls at x = +-D/2 from the plate up to H. The procedure:
//   fill   - test.fill = "dense": disks sampled from the PSD are deposited into the cylinder by
//            drop and roll (no overlaps, no simulated pour: see packing.hpp) up to 1.1 times the
//            fill height (the walls reach that high while it settles); test.fill = "porosity":
//            radii are drawn until their area is (1 - test.porosity) D x fill height, and those
//            disks are spread loosely over the cylinder up to the fill height (loose_deposition);
//            they are not trimmed after the settle, the count being the porosity's;
//   settle - the deposit settles under gravity until the fastest particle is slower than
//            solver.rest_speed, or solver.settle_time_limit; then (dense fill) particles reaching
//            above the fill height are removed;
//   lift   - the walls rise at V until their lower ends are a d_max above the highest particle
//            of the heap or in flight (place_particles in aor_measure.hpp: what clings to the
//            walls does not hold them back), or solver.lift_time_limit (default 2 H / V);
//            particles that drop from the walls later land on the heap, as in the real test;
//   rest   - the heap runs out until the rest criterion holds again, or solver.rest_time_limit;
//   measure- particles that fell off the plate are deleted on the way (below y = -d_max); the
//            contour method of aor_measure.hpp measures the heap that is left, without the
//            particles still carried by the walls (their mass is reported).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>

#include "engine/world.hpp"
#include "study/aor/aor_measure.hpp"
#include "study/aor/blowup_guard.hpp"
#include "study/aor/cone_measure.hpp"
#include "study/aor/packing.hpp"
#include "study/aor/psd.hpp"
#include "study/aor/sphere_packing.hpp"
#include "study/aor/test_config.hpp"

namespace repose::study {

enum class AorPhase { fill, settle, lift, rest, measure };
const char* to_string(AorPhase phase);

struct AorProgress {
  AorPhase phase;
  double simulated_time_s;
  std::size_t particles;
  double steps_per_second;
  double phase_eta_s;  // wall seconds left in this phase (an upper bound for settle and rest)
  int threads = 1;     // threads the world steps on now
};

struct AorCheckpoint;  // aor_checkpoint.hpp

struct AorOptions {
  std::function<void(const AorProgress&)> progress;   // called every check interval
  std::function<void(const engine::World&)> frame;    // called every frame_every steps
  std::function<void(const engine::World3&)> frame3;  // the same, for test.dimensions = 3
  std::int64_t frame_every = 0;
  std::ostream* log = nullptr;  // the run's header: mass model, Bond numbers, PSD, time step
  // Polled every check interval; when it returns true the run stops by throwing RunCancelled.
  std::function<bool()> cancelled;
  // Polled every check interval: the threads the run may use now (unset: 1). The engine's results
  // do not depend on it; a world gets at most one thread per kParticlesPerThread disks.
  std::function<int()> threads;
  // Checkpoints (aor_checkpoint.hpp): checkpoint hears where the run stands every
  // checkpoint_every_s of wall time (at a check interval's end; 0: never) and when the run is
  // cancelled, just before RunCancelled. A run given resume, a checkpoint of the same
  // configuration, continues from it: its result is bit-identical to the uninterrupted run's.
  std::function<void(const AorCheckpoint&)> checkpoint;
  double checkpoint_every_s = 0;
  const AorCheckpoint* resume = nullptr;
};

// Below this many disks per thread, the per-step synchronisation costs more than it saves.
inline constexpr std::size_t kParticlesPerThread = 1000;

struct RunCancelled : std::runtime_error {
  RunCancelled() : std::runtime_error("the run was cancelled") {}
};

// AorOptions::resume is a checkpoint of another run (another seed or world).
struct CheckpointMismatch : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct BondNumber {
  double diameter_m;
  double bond;  // van der Waals at contact between two equal particles / weight
};

struct AorResult {
  HeapMeasurement heap;
  PsdSummary sampled, target;
  std::vector<BondNumber> bond_numbers;
  std::size_t particles_generated = 0;
  std::size_t particles_retained = 0;
  // 2D porosity of the fill (1 - disk area / region area): as generated, in the cylinder up to the
  // fill height; after the settle (and the dense fill's trim), up to the settled bed's surface
  // (the mean, over columns a d_max wide, of the highest disk top in each).
  double porosity_generated = 0, porosity_settled = 0;
  std::int64_t steps = 0;
  double simulated_time_s = 0;
  double wall_time_s = 0;
  double time_step_s = 0;
  double settle_time_s = 0, lift_time_s = 0, rest_time_s = 0;  // simulated time of each phase
  unsigned long seed = 0;
  bool settled = false;  // rest criterion met before the lift
  bool lifted = false;   // the walls cleared the powder within the lift time limit
  bool at_rest = false;  // rest criterion met at the end
  // Mass (kg) of the particles carried by the cylinder's walls (ParticlePlace::on_wall) when the
  // lift ended and at the end of the run, and their count at the end.
  double wall_mass_end_of_lift_kg = 0, wall_mass_kg = 0;
  std::size_t wall_particles = 0;
  // The final heap, for outputs: position in 2D, position3 in 3D.
  std::vector<engine::Vec> position;
  std::vector<engine::Vec3> position3;
  std::vector<double> radius;
  // 3D (test.dimensions = 3): each direction's section and the cone fitted to the surface
  // (cone_measure.hpp); `heap` then holds the directions together (ConeMeasurement::combined).
  int dimensions = 2;
  std::vector<DirectionProfile> directions;
  ConeFit cone;
};

// The Bond number (eq. 8 at contact over the weight, under the mass model) for a diameter.
double bond_number(const MaterialConfig& material, double gravity_m_s2, double diameter_m);

// A rough cost of a run before it starts (estimate_cost in aor_test.cpp: each phase's simulated
// time from the geometry, as measured on the quick test and the paper's L8, docs/performance.md):
// the particle count of the fill (at the porosity, or a packing fraction of 0.8 for the dense
// fill) and of the heap that stays (a heap at kNominalHeapAngleDeg over the plate), the time
// step, the phases, and the wall time of one thread at kEstimatedParticleStepsPerSecond.
inline constexpr double kNominalHeapAngleDeg = 35;
// Particle-steps per second of one thread over a whole run (settle to rest), in the estimate's
// particle-steps: the paper's L8 runs 5 and 7 with the engine of December 25 ran at 8.0e7 and
// 7.2e7 of them per second, and the first 720 s of a 20-40 um run at about 6.3e7 (its
// particle-steps counted, 5.6e7 per second, are about 0.88 of the estimate's); the figure puts
// every one of the paper's configurations within 30 % (docs/performance.md). designs/quick.toml
// (a dense fill, a small heap) runs at about 3.8e7 of them, and its estimate is 40 % short.
inline constexpr double kEstimatedParticleStepsPerSecond = 6.4e7;
// The same for spheres in space (test.dimensions = 3), measured on designs/quick3d.toml with one
// thread (4.65e8 particle-steps in 56.6 s, December 18): World3 runs the scalar path, with 27
// neighbour cells, and its contacts turn in three dimensions.
inline constexpr double kEstimatedParticleStepsPerSecond3 = 8.2e6;
struct AorCostEstimate {
  double particles;           // in the fill (the dense fill's once trimmed to the fill height)
  double particles_retained;  // on the plate at the end
  double time_step_s;
  double stability_limit_s;
  double settle_time_s, lift_time_s, rest_time_s;  // simulated, s
  double simulated_time_s;
  double steps;
  double particle_steps;             // the sum over steps of the particles present
  double wall_time_s;                // one thread
  double particle_steps_per_second;  // the rate wall_time_s assumes
};
AorCostEstimate estimate_cost(const TestConfig& config);

// The fill phase of the test for a seed: the disks deposited into the cylinder (test.fill: the
// dense deposit up to 1.1 times the fill height, or the porosity fill up to it), before they
// settle, and the walls they settle between. run_aor_test starts from it; `repose export lammps`
// writes it for LAMMPS. In 3D, the spheres of the porosity inserted into the tube up to
// insertion_top_m (sphere_packing.hpp) instead of the disks.
struct AorFill {
  std::vector<DepositedDisk> disks;
  std::vector<DepositedSphere> spheres;
  double insertion_top_m = 0;      // 3D: the top of the region the spheres were inserted into
  double fill_height_m = 0;        // test.fill_height (or H)
  double wall_height_m = 0;        // the cylinder walls' height: max(H, 1.1 fill height)
  double d_max_m = 0;              // the largest diameter deposited
  bool trim_after_settle = false;  // dense fill: disks reaching above the fill height are removed
  double porosity_generated = 0;   // in the cylinder up to the fill height
};
AorFill generate_fill(const TestConfig& config, unsigned long seed);

// The world of the test at the start of the settle: the plate, the cylinder's walls (at rest) and
// the fill, with the configuration's contact law, mass model, damping and time step. Particles
// falling below -d_max are deleted.
engine::WorldDef aor_world_definition(const TestConfig& config, const AorFill& fill);
// The same in space (test.dimensions = 3): the plate a disk of diameter L at z = 0, the tube of
// diameter D about the z axis from the plate up to the fill's wall height, the spheres.
engine::WorldDef3 aor_world_definition3(const TestConfig& config, const AorFill& fill);

// Refuses, before anything runs, a time step above the stability limit or one that resolves the
// shortest contact (the smallest disks of the size distribution, against each other and a wall)
// by fewer than solver.min_steps_per_contact steps: ConfigError naming the key to change.
void check_time_step(const TestConfig& config);

// A run that blew up: the SimulationBlowUp, with the run as it stood (the particles, the contour of
// what was on the plate) for the failed run's pile.svg and profile.csv.
struct AorBlowUp : SimulationBlowUp {
  AorBlowUp(const SimulationBlowUp& e, std::shared_ptr<const AorResult> at_failure_)
      : SimulationBlowUp(e), at_failure(std::move(at_failure_)) {}
  std::shared_ptr<const AorResult> at_failure;
};

// Runs the whole test (or its rest, from options.resume). Throws ConfigError for a configuration
// the engine refuses (for example a time step above the stability limit), CheckpointMismatch for
// a checkpoint of another run, AorBlowUp for a run that blew up.
AorResult run_aor_test(const TestConfig& config, const AorOptions& options = {});

}  // namespace repose::study
