// Plausibility of a test configuration: values that are valid but far outside what a powder test
// uses, most often a unit slip (SI units throughout: 50 for a lift speed is 50 m/s, not mm/s).
// The checks warn and do not refuse: a user may mean an unusual test. `repose aor` prints them
// before it runs.
#pragma once

#include <string>
#include <vector>

#include "study/aor/test_config.hpp"

namespace repose::study {

// Fewer of the largest particles than this across the cylinder is not a powder in a cylinder.
inline constexpr double kMinParticlesAcrossCylinder = 5;
// A Bond number (van der Waals at contact / weight) above this: cohesion dominates the weight.
inline constexpr double kMaxPlausibleBond = 100;
// In 3D a test.porosity below this (by volume) is denser than random packings of spheres settle
// to (random close packing of equal spheres: 0.36).
inline constexpr double kLowestSettledSpherePorosity = 0.35;

// One sentence per implausible value, naming the key (with where it was set), the value with its
// unit and what it means; empty when nothing looks wrong.
std::vector<std::string> plausibility_warnings(const TestConfig& config);

}  // namespace repose::study
