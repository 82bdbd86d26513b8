// Engine baseline: a settling packing of about 3,000 polydisperse disks (radius ratio 5:1, the
// paper's 20-100 um uniform range, E* = 1e7 Pa, disk mass model with t = 1 m), in a box.
// Prints particle-steps per second, contacts per particle and nanoseconds per contact.
#include <benchmark/benchmark.h>

#include <random>

#include "engine/world.hpp"

namespace {

using repose::engine::Vec;

repose::engine::WorldDef settling_packing(std::size_t count) {
  repose::engine::WorldDef def;
  def.mass_model = repose::engine::MassModel::disk;
  const double r_min = 10e-6, r_max = 50e-6;
  const double pitch = 2.05 * r_max;
  const auto columns = static_cast<std::size_t>(std::sqrt(static_cast<double>(count)));
  const double width = static_cast<double>(columns) * pitch;
  const double height = static_cast<double>(count / columns + 2) * pitch;
  def.walls = {{"floor", Vec(0, 0), Vec(width, 0), Vec(0, 0)},
               {"left", Vec(0, 0), Vec(0, 2 * height), Vec(0, 0)},
               {"right", Vec(width, 0), Vec(width, 2 * height), Vec(0, 0)}};
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (std::size_t k = 0; k < count; ++k) {
    repose::engine::ParticleDef p;
    p.radius_m = r_min + (r_max - r_min) * unit(rng);
    p.position = Vec((static_cast<double>(k % columns) + 0.5) * pitch,
                     (static_cast<double>(k / columns) + 0.5) * pitch);
    def.particles.push_back(p);
  }
  return def;
}

// The lattice is first collapsed under strong gravity with local damping, so that the measured
// world is a packing with contacts rather than a cloud in free fall.
repose::engine::WorldDef collapsed_packing(std::size_t count) {
  repose::engine::WorldDef def = settling_packing(count);
  repose::engine::WorldDef strong = def;
  strong.gravity = Vec(0, -2000.0);
  strong.damping.local = 0.5;
  repose::engine::World collapse(strong);
  collapse.run(60000);
  def.particles.clear();
  for (std::size_t i = 0; i < collapse.particle_count(); ++i) {
    repose::engine::ParticleDef p;
    p.position = collapse.particles().position[i];
    p.radius_m = collapse.particles().radius[i];
    def.particles.push_back(p);
  }
  return def;
}

void BM_SettlingPacking(benchmark::State& state) {
  const auto count = static_cast<std::size_t>(state.range(0));
  repose::engine::World world(collapsed_packing(count));
  const std::int64_t steps_per_iteration = 100;
  double contacts = 0;
  std::int64_t iterations = 0;
  for (auto _ : state) {
    world.run(steps_per_iteration);
    contacts += static_cast<double>(world.observe().contact_count);
    ++iterations;
  }
  const double particle_steps =
      static_cast<double>(iterations * steps_per_iteration) * static_cast<double>(count);
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(particle_steps, benchmark::Counter::kIsRate);
  state.counters["contacts_per_particle"] =
      contacts / static_cast<double>(iterations) / static_cast<double>(count);
  state.counters["ns_per_contact"] =
      benchmark::Counter(contacts * steps_per_iteration / 1e9,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SettlingPacking)->Arg(3000)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
