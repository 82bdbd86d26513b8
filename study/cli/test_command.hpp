// What the commands that run one test (repose aor, repose shear) share: the configuration of the
// command line (the file, --set, then --seed) and the log that goes to stderr and DIR/log.txt.
#pragma once

#include <cstdint>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "study/aor/test_config.hpp"

namespace repose::cli {

// The run's header goes to stderr as soon as it is known (unless echo is off, --quiet), and is
// kept for DIR/log.txt.
struct Tee : std::streambuf {
  std::ostringstream copy;
  bool echo = true;
  int overflow(int c) override {
    if (c != EOF) {
      if (echo) std::cerr.put(static_cast<char>(c));
      copy.put(static_cast<char>(c));
    }
    return c;
  }
};

// The configuration file (none: the defaults) with the --set overrides applied, then --seed
// (refused when negative); throws ConfigError.
inline study::TestConfig command_line_config(const std::string& path,
                                             const std::vector<std::string>& sets,
                                             const std::optional<std::int64_t>& seed) {
  std::vector<study::Override> overrides;
  for (const std::string& s : sets) overrides.push_back(study::parse_override(s));
  study::TestConfig config = path.empty() ? study::default_test_config(overrides)
                                          : study::load_test_config(path, overrides);
  if (seed) {
    if (*seed < 0) {
      throw study::ConfigError("--seed must be a non-negative integer, got " +
                               std::to_string(*seed));
    }
    config.solver.seed = static_cast<unsigned long>(*seed);
    config.origin["solver.seed"] = "--seed";
  }
  return config;
}

}  // namespace repose::cli
