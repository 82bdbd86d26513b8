#include "study/runner/checkpointed_run.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "study/common/atomic_file.hpp"

namespace repose::study {

std::optional<AorCheckpoint> read_checkpoint_file(const std::string& path) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  try {
    std::ifstream in(path, std::ios::binary);
    return parse_checkpoint(std::string(std::istreambuf_iterator<char>(in), {}));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "warning: ignoring %s (%s); the run starts again\n", path.c_str(),
                 e.what());
    return std::nullopt;
  }
}

std::function<void(const AorCheckpoint&)> checkpoint_writer(const std::string& path) {
  return [path](const AorCheckpoint& c) {
    try {
      write_file_atomically(path, checkpoint_bytes(c));
    } catch (const std::exception& e) {  // the run goes on; only its checkpoint is lost
      std::fprintf(stderr, "warning: %s\n", e.what());
    }
  };
}

AorResult run_aor_resuming(const TestConfig& config, AorOptions& options,
                           const std::string& checkpoint_name) {
  try {
    return run_aor_test(config, options);
  } catch (const CheckpointMismatch& e) {
    std::fprintf(stderr, "warning: ignoring %s (%s); the run starts again\n",
                 checkpoint_name.c_str(), e.what());
    options.resume = nullptr;
    return run_aor_test(config, options);
  }
}

}  // namespace repose::study
