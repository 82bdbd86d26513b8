// The engine world of a test configuration: what every test (the AOR test, the shear test) builds
// the same way. The test adds its walls.
#pragma once

#include <vector>

#include "engine/definitions.hpp"
#include "study/aor/packing.hpp"
#include "study/aor/sphere_packing.hpp"
#include "study/aor/test_config.hpp"

namespace repose::study {

// The configuration's material (mass model, thickness, contact law, damping) and solver settings
// (gravity along -y, the time step), the deposited disks at the configuration's density, and the
// deletion height (m): no walls.
engine::WorldDef test_world_definition(const TestConfig& config,
                                       const std::vector<DepositedDisk>& disks,
                                       double deletion_height_m);
// The same in space (test.dimensions = 3): spheres, gravity along -z.
engine::WorldDef3 test_world_definition3(const TestConfig& config,
                                         const std::vector<DepositedSphere>& spheres,
                                         double deletion_height_m);

}  // namespace repose::study
