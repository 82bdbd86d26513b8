// The scaled AOR test the scenario tests run (about 400 disks of 0.3-0.6 mm in an 8 mm cylinder,
// seconds a run): the keys that make it, then the test's own keys on top, validated.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "study/aor/test_config.hpp"

namespace repose::test {

inline study::TestConfig scaled(const std::vector<std::pair<std::string, std::string>>& keys) {
  study::TestConfig c;
  const std::vector<std::pair<std::string, std::string>> base = {
      {"material.effective_modulus", "1e5"},
      {"psd.min", "0.3e-3"},
      {"psd.max", "0.6e-3"},
      {"test.cylinder_diameter", "8e-3"},
      {"test.cylinder_height", "14e-3"},
      {"test.plate_width", "16e-3"},
      {"test.lift_speed", "0.05"},
      {"solver.rest_speed", "2e-3"},
      {"solver.settle_time_limit", "0.1"},
      {"solver.rest_time_limit", "0.6"},
      {"solver.check_interval", "2e-3"}};
  for (const auto& [k, v] : base) study::apply_key(c, k, v, "test");
  for (const auto& [k, v] : keys) study::apply_key(c, k, v, "test");
  study::validate(c);
  return c;
}

}  // namespace repose::test
