// Fuzz target: the checkpoint reader. The bytes are read as an AOR checkpoint (parse_checkpoint)
// and, if accepted, its world state is restored into a small fixed world (World::restore_state);
// a state that is accepted must save back to the same bytes, and is then stepped a few times.
// Refusals are std::runtime_error (the header) and engine::DefinitionError (the state).
//
// Seed: tests/fuzz_corpus/checkpoint/, a checkpoint of this world after 300 steps, written by
//   REPOSE_FUZZ_WRITE_SEED=tests/fuzz_corpus/checkpoint/world_300_steps build/fuzz/fuzz_checkpoint
//   /dev/null
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "engine/world.hpp"
#include "fuzz/fuzz_input.hpp"
#include "study/aor/aor_checkpoint.hpp"

namespace {

using repose::engine::Vec;

// Six disks dropped into a box of four walls, with every part of the contact law switched on.
repose::engine::WorldDef box() {
  repose::engine::WorldDef def;
  def.mass_model = repose::engine::MassModel::disk;
  def.gravity = Vec(0, -9.81);
  def.contact.effective_modulus_pa = 1e5;
  def.walls = {{"floor", Vec(0, 0), Vec(4e-3, 0), Vec(0, 0)},
               {"right", Vec(4e-3, 0), Vec(4e-3, 4e-3), Vec(0, 0)},
               {"ceiling", Vec(4e-3, 4e-3), Vec(0, 4e-3), Vec(0, 0)},
               {"left", Vec(0, 4e-3), Vec(0, 0), Vec(0, 1e-3)}};
  for (int k = 0; k < 6; ++k) {
    repose::engine::ParticleDef p;
    p.radius_m = (0.3 + 0.04 * k) * 1e-3;
    p.position = Vec(0.6e-3 + 0.9e-3 * (k % 4), 0.5e-3 + 1.0e-3 * (k / 4));
    def.particles.push_back(p);
  }
  return def;
}

void write_seed(const char* path) {
  repose::engine::World world(box());
  world.run(300);
  repose::study::AorCheckpoint c;
  c.build = "fedcba9876543210";
  c.configuration = "0123456789abcdef";
  c.seed = 1;
  c.step = world.step_count();
  c.time_s = world.time_s();
  c.phase = repose::study::AorPhase::lift;
  c.phase_start_s = 0.001;
  c.steps_into_check = 17;
  c.settled = true;
  c.sampled.count = 6;
  c.particles_generated = 6;
  c.wall_time_s = 1.5;
  c.world_state = world.save_state();
  std::ofstream(path, std::ios::binary) << repose::study::checkpoint_bytes(c);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool seeded = [] {
    if (const char* path = std::getenv("REPOSE_FUZZ_WRITE_SEED")) write_seed(path);
    return true;
  }();
  (void)seeded;
  static const repose::engine::WorldDef def = box();
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  repose::study::AorCheckpoint c;
  try {
    c = repose::study::parse_checkpoint(bytes);
  } catch (const std::runtime_error&) {
    return 0;
  }
  repose::engine::World world(def);
  try {
    world.restore_state(c.world_state);
  } catch (const repose::engine::DefinitionError&) {
    return 0;
  }
  if (world.save_state() != c.world_state) {
    std::fprintf(stderr, "a restored state saves to other bytes\n");
    std::abort();
  }
  (void)world.observe();
  // A restored world is stepped too: whatever finite values it holds (disks 1e300 m away, speeds
  // that overflow to infinity within a step), the step must not misbehave (the neighbour grid
  // clamps its cells; the AOR test's blow-up guard would stop such a run).
  world.run(3);
  return 0;
}
