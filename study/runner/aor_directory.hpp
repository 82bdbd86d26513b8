// The output directory of one `repose aor` test (result.csv, profile.csv, pile.svg, config.toml,
// log.txt): a test writes into a directory only when it is new, empty of results or holds the
// results of the same configuration, so that results are never silently replaced by another
// configuration's or mixed into a study's.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "study/aor/test_config.hpp"

namespace repose::study {

struct AorDirectoryConflict {
  bool study = false;   // a study's or a calibration's directory: never written into
  std::string message;  // what DIR holds and why the test would not write there
};

// Why `repose aor --out dir` with this configuration must not write into dir (nullopt: it may).
// dir/config.toml is read back and compared key by key; the message names the keys that differ.
std::optional<AorDirectoryConflict> aor_directory_conflict(const std::filesystem::path& dir,
                                                           const TestConfig& config);

}  // namespace repose::study
