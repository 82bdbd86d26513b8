// Scenario benchmarks (issue 7's suite): the lift phase of the paper's AOR test, and settling
// boxes from 3,000 to 1,000,000 disks for scaling and memory. Each prints particles, particle-
// steps per second, nanoseconds per particle-step, contacts per particle, nanoseconds per contact
// (all the work of a step divided by its touching contacts) and bytes per particle (resident
// memory added by building the world, per disk).
//
//   ./build/bench/bench_scenarios --benchmark_repetitions=3 --benchmark_report_aggregates_only
//
// Lift: designs/pa3200_base.toml (Table 5's contact model, van der Waals on, disks of t = 1 m),
// the 2 mm cylinder filled to 6 mm by drop-and-roll deposition (20-100 um: about 3,000 disks;
// 20-40 um: about 13,000), both walls lifted at V from the first step. The measured steps start
// from the deposit, not from a settled fill: the contact network is the same dense packing.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <fstream>

#include "engine/world.hpp"
#include "study/aor/packing.hpp"
#include "study/aor/psd.hpp"
#include "study/aor/test_config.hpp"

namespace {

using repose::engine::Vec;

// Resident set size (bytes) from /proc/self/statm.
double resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(::sysconf(_SC_PAGESIZE));
}

repose::engine::WorldDef with_disks(const repose::study::TestConfig& c,
                                    const std::vector<repose::study::DepositedDisk>& disks) {
  repose::engine::WorldDef def;
  def.mass_model = c.material.mass_model;
  def.thickness_m = c.material.thickness_m;
  def.gravity = Vec(0, -c.solver.gravity_m_s2);
  def.contact = c.material.contact;
  def.damping = c.material.damping;
  def.time_step_safety = c.solver.time_step_safety;
  for (const auto& d : disks) {
    repose::engine::ParticleDef p;
    p.position = d.position;
    p.radius_m = d.radius_m;
    p.density_kg_m3 = c.material.density_kg_m3;
    def.particles.push_back(p);
  }
  return def;
}

// The paper's cylinder filled by deposition, its walls moving up at the lift speed.
repose::engine::WorldDef lift_world(double psd_max_m) {
  repose::study::TestConfig c =
      repose::study::load_test_config(REPOSE_SOURCE_DIR "/designs/pa3200_base.toml");
  c.psd.max_m = psd_max_m;
  repose::study::PsdSampler sampler(c.psd, 7);
  const double d = c.test.cylinder_diameter_m, h = c.test.fill_height();
  // 1.5 x the disks that fill the cylinder at a packing fraction of 0.8 (the rest are not placed).
  const double mean_d2 =
      (c.psd.min_m * c.psd.min_m + c.psd.min_m * c.psd.max_m + c.psd.max_m * c.psd.max_m) /
      3;  // uniform by number
  std::vector<double> radii(static_cast<std::size_t>(1.5 * 0.8 * d * h / (0.785398 * mean_d2)));
  for (double& r : radii) r = 0.5 * sampler.next_diameter_m();
  const auto disks = repose::study::drop_and_roll_deposition(
      radii, -0.5 * d, 0.5 * d, 0.0, h, [&sampler] { return sampler.uniform01(); });
  repose::engine::WorldDef def = with_disks(c, disks);
  const double l = c.test.plate_width_m, v = c.test.lift_speed_m_s;
  def.walls = {{"plate", Vec(-0.5 * l, 0), Vec(0.5 * l, 0), Vec(0, 0)},
               {"cylinder_left", Vec(-0.5 * d, 0), Vec(-0.5 * d, h), Vec(0, v)},
               {"cylinder_right", Vec(0.5 * d, 0), Vec(0.5 * d, h), Vec(0, v)}};
  def.deletion_height_m = -2 * psd_max_m;
  return def;
}

// A box of `count` disks of 20-100 um, as wide as keeps the fill about 2 mm high.
repose::engine::WorldDef settling_box(std::size_t count) {
  repose::study::TestConfig c =
      repose::study::load_test_config(REPOSE_SOURCE_DIR "/designs/pa3200_base.toml");
  repose::study::PsdSampler sampler(c.psd, 42);
  std::vector<double> radii(count);
  for (double& r : radii) r = 0.5 * sampler.next_diameter_m();
  const double width = 2e-3 * static_cast<double>(count) / 3000.0;
  const auto disks = repose::study::drop_and_roll_deposition(
      radii, 0.0, width, 0.0, 1.0, [&sampler] { return sampler.uniform01(); });
  repose::engine::WorldDef def = with_disks(c, disks);
  def.walls = {{"floor", Vec(0, 0), Vec(width, 0), Vec(0, 0)},
               {"left", Vec(0, 0), Vec(0, 0.01), Vec(0, 0)},
               {"right", Vec(width, 0), Vec(width, 0.01), Vec(0, 0)}};
  return def;
}

void measure(benchmark::State& state, repose::engine::WorldDef def, std::int64_t steps_per_it,
             int threads = 1) {
  const double before = resident_bytes();
  repose::engine::World world(def);
  world.set_threads(threads);
  def = {};  // the definition's memory is not the world's
  const double bytes = resident_bytes() - before;
  const std::int64_t rebuilds_before = world.neighbor_rebuilds();
  double contacts = 0, seconds = 0;  // wall time of the steps alone (not of observe())
  std::int64_t iterations = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    world.run(steps_per_it);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    contacts += static_cast<double>(world.observe().contact_count);
    ++iterations;
  }
  const double steps = static_cast<double>(iterations * steps_per_it);
  const double n = static_cast<double>(world.particle_count());
  const double contacts_per_step = contacts / static_cast<double>(iterations);
  state.counters["particles"] = n;
  state.counters["threads"] = threads;
  state.counters["Mparticle_steps_per_s"] = steps * n / seconds * 1e-6;
  state.counters["ns_per_particle_step"] = seconds * 1e9 / (steps * n);
  state.counters["contacts_per_particle"] = contacts_per_step / n;
  state.counters["ns_per_contact"] = seconds * 1e9 / (steps * contacts_per_step);
  state.counters["bytes_per_particle"] = bytes / n;
  state.counters["rebuilds_per_1000_steps"] =
      1000.0 * static_cast<double>(world.neighbor_rebuilds() - rebuilds_before) / steps;
}

void BM_AorLift_20_100um(benchmark::State& state) {
  measure(state, lift_world(100e-6), 500);
}
void BM_AorLift_20_40um(benchmark::State& state) {
  measure(state, lift_world(40e-6), 200, static_cast<int>(state.range(0)));
}
void BM_SettlingBox(benchmark::State& state) {
  const auto count = static_cast<std::size_t>(state.range(0));
  // The same 200 steps from the deposit for every size (one iteration per repetition, each from
  // a new deposit), so that the sizes are compared in the same state.
  measure(state, settling_box(count), 200);
}

BENCHMARK(BM_AorLift_20_100um)->Unit(benchmark::kMillisecond)->MinTime(2.0);
// Argument: threads of the one run (1 and 2: the 2-thread target).
BENCHMARK(BM_AorLift_20_40um)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0)
    ->UseRealTime();
BENCHMARK(BM_SettlingBox)
    ->Arg(3000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
