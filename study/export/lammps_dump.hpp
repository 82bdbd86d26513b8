// Reading a LAMMPS text dump (dump custom or write_dump ... custom): the last snapshot's disks.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/space.hpp"

namespace repose::study {

struct DumpSnapshot {
  std::int64_t timestep = 0;
  std::vector<std::int64_t> id;       // ascending
  std::vector<engine::Vec> position;  // m (units si)
  std::vector<double> radius;         // m
};

// The last snapshot of the dump at path: its atoms' id, x, y and radius columns, in whatever order
// the ITEM: ATOMS header gives them (other columns are ignored), sorted by id. Throws ConfigError
// naming the file and line of what is missing or malformed, or the file when it holds no snapshot.
DumpSnapshot read_last_dump_snapshot(const std::string& path);

}  // namespace repose::study
