// One AOR test that resumes from a checkpoint and writes new ones (study/aor/aor_checkpoint.hpp):
// the logic repose aor (DIR/checkpoint) and a study's jobs (DIR/runs/<job>.checkpoint) share.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "study/aor/aor_checkpoint.hpp"
#include "study/aor/aor_test.hpp"

namespace repose::study {

// The checkpoint at `path`, or none when there is no file; one that cannot be read is reported
// on stderr ("warning: ignoring PATH (why); the run starts again") and none is returned.
std::optional<AorCheckpoint> read_checkpoint_file(const std::string& path);

// Writes each checkpoint atomically to `path`; a write that fails is reported on stderr and the
// run goes on (only its checkpoint is lost).
std::function<void(const AorCheckpoint&)> checkpoint_writer(const std::string& path);

// run_aor_test from options.resume; a checkpoint that does not fit the configuration (another
// configuration or build) is reported ("warning: ignoring NAME (why); the run starts again") and
// the run starts again from the beginning, options.resume cleared.
AorResult run_aor_resuming(const TestConfig& config, AorOptions& options,
                           const std::string& checkpoint_name);

}  // namespace repose::study
