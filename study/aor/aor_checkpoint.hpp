// A running AOR test's checkpoint: where the procedure stood and the world's state, so that an
// interrupted run continues where it stopped, bit for bit, instead of starting again (the finest
// runs of the paper's study take about 11 hours).
//
// A checkpoint is taken at a step boundary inside the settle, lift or rest phase (the fill is
// recomputed, deterministically, from the seed). run_aor_test writes one through
// AorOptions::checkpoint every AorOptions::checkpoint_every_s of wall time and when the run is
// cancelled, and continues from AorOptions::resume. The bytes are a short text header (doubles in
// hexadecimal, exact) followed by engine::World::save_state's bytes: a file for the same build of
// Repose to read back (run_aor_test refuses another build's, study/build_fingerprint.hpp), not an
// exchange format.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "study/aor/aor_test.hpp"
#include "study/aor/blowup_guard.hpp"

namespace repose::study {

struct AorCheckpoint {
  std::string build;          // build_fingerprint() of the build that wrote it
  std::string configuration;  // configuration_fingerprint of the run's configuration
  unsigned long seed = 0;     // the run's seed
  std::int64_t step = 0;      // the world's step count and simulated time (s), as saved
  double time_s = 0;
  AorPhase phase = AorPhase::settle;  // settle, lift or rest
  double phase_start_s = 0;           // simulated time at which the phase began
  std::int64_t steps_into_check = 0;  // steps of the current check interval already taken
  BlowUpGuard::PhaseState guard;      // the phase's energy test
  // What the run had found before this phase (AorResult's fields of the same names).
  bool settled = false;
  bool lifted = false;
  double settle_time_s = 0, lift_time_s = 0;
  double wall_mass_end_of_lift_kg = 0;
  PsdSummary sampled;
  std::size_t particles_generated = 0;
  double porosity_settled = 0;
  double wall_time_s = 0;   // wall time the run had taken when the checkpoint was taken
  std::string world_state;  // engine::World::save_state

  // Field by field (doubles bit for bit, but for -0 == 0): a round trip through the bytes must
  // give an equal checkpoint, so a field added here and not saved fails the tests.
  bool operator==(const AorCheckpoint&) const = default;
};

// Identifies a run's configuration (every key, resolved): a checkpoint resumes only the run of the
// same configuration. 16 hexadecimal digits (FNV-1a of to_toml).
std::string configuration_fingerprint(const TestConfig& config);

std::string checkpoint_bytes(const AorCheckpoint& checkpoint);
// Throws std::runtime_error saying what is wrong (not a checkpoint, another format version,
// truncated).
AorCheckpoint parse_checkpoint(std::string_view bytes);

}  // namespace repose::study
