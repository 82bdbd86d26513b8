// Results are written whole or not at all: to a temporary file beside the target, flushed, then
// renamed over it, so an interrupted run never leaves a half-written result that looks real.
#pragma once

#include <string>

namespace repose::study {

// Writes text to path atomically; throws std::runtime_error naming the path on failure.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace repose::study
