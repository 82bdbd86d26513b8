// Another code's final heap (a LAMMPS dump, lammps_dump.hpp) measured as repose aor measures its
// own: the same AorResult fields, so that result.csv, profile.csv and pile.svg are written by the
// same functions (aor_output.hpp).
#pragma once

#include "study/aor/aor_test.hpp"
#include "study/export/lammps_dump.hpp"

namespace repose::study {

// The heap of snapshot under config's plate and measure.* keys: in the plane (test.dimensions =
// 2) by the contour method (aor_measure.hpp), in space in measure.directions vertical planes and
// by the cone fit (cone_measure.hpp). Every particle of the snapshot is measured: a dump has no
// contacts, so what the walls carry cannot be told apart (without van der Waals they carry
// nothing once the tube has cleared the heap). Sets the positions, radii, particles_retained,
// dimensions, heap, directions and cone; the run's other fields keep their defaults.
AorResult measure_dump_snapshot(const TestConfig& config, const DumpSnapshot& snapshot);

}  // namespace repose::study
