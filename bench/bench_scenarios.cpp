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

#include "bench/scenes.hpp"
#include "engine/world.hpp"

namespace {

using repose::bench::lift_world;
using repose::bench::resident_bytes;
using repose::bench::settling_box;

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
// Argument: threads of the one run (1 and 2: the 2-thread target). A fixed number of
// iterations, so that both thread counts time the same 8,000 steps from the same deposit (with a
// minimum time the faster one ran further, into a lift with fewer contacts per disk).
BENCHMARK(BM_AorLift_20_40um)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(40)
    ->UseRealTime();
BENCHMARK(BM_SettlingBox)
    ->Arg(3000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
