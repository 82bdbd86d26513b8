// The tiny AOR test in space the 3D scenario tests run (about 480 spheres in a 7 mm tube, seconds
// a run): the keys that make it, then the test's own keys on top, validated.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "study/aor/test_config.hpp"

namespace repose::test {

// About 480 spheres of 0.8-1.0 mm in a 7 mm tube on a 20 mm plate (the quick3d design's
// material, free flowing).
inline study::TestConfig tiny3d(const std::vector<std::pair<std::string, std::string>>& keys = {}) {
  study::TestConfig c;
  const std::vector<std::pair<std::string, std::string>> base = {
      {"test.dimensions", "3"},
      {"material.mass_model", "\"sphere\""},
      {"material.effective_modulus", "1e5"},
      {"material.rolling_resistance", "0.5"},
      {"material.wall_rolling_resistance", "0.5"},
      {"material.rolling_damping", "0.3"},
      {"material.hamaker", "0"},
      {"psd.kind", "\"uniform\""},
      {"psd.min", "0.8e-3"},
      {"psd.max", "1.0e-3"},
      {"test.fill", "\"porosity\""},
      {"test.porosity", "0.4"},
      {"test.cylinder_diameter", "7e-3"},
      {"test.cylinder_height", "14e-3"},
      {"test.fill_height", "8e-3"},
      {"test.plate_width", "20e-3"},
      {"test.lift_speed", "0.05"},
      {"solver.rest_speed", "2e-3"},
      {"solver.settle_time_limit", "0.15"},
      {"solver.rest_time_limit", "0.5"},
      {"solver.check_interval", "5e-3"},
      {"solver.seed", "3"}};
  for (const auto& [k, v] : base) study::apply_key(c, k, v, "test");
  for (const auto& [k, v] : keys) study::apply_key(c, k, v, "test");
  study::validate(c);
  return c;
}

}  // namespace repose::test
