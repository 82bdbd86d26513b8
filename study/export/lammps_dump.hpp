// Reading a LAMMPS text dump (dump custom or write_dump ... custom): the last snapshot's disks, or
// spheres in space.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/space.hpp"

namespace repose::study {

struct DumpSnapshot {
  std::int64_t timestep = 0;
  std::vector<std::int64_t> id;         // ascending
  std::vector<engine::Vec> position;    // m (units si): x, y of the disks (2D)
  std::vector<engine::Vec3> position3;  // m: x, y, z of the spheres (3D)
  std::vector<double> radius;           // m
};

// The last snapshot of the dump at path: its atoms' id, x, y and radius columns (and z for
// dimensions = 3), in whatever order the ITEM: ATOMS header gives them (other columns are
// ignored), sorted by id. Throws ConfigError naming the file and line of what is missing or
// malformed, or the file when it holds no snapshot; also for a dump of the other space: in 2D a
// non-zero z, in 3D every z 0 (of two or more atoms).
DumpSnapshot read_last_dump_snapshot(const std::string& path, int dimensions = 2);

}  // namespace repose::study
