// A LAMMPS data file of disks (atom_style sphere): one atom type, each disk's diameter, density
// and position (z = 0) in a 2D box, read by read_data.
#pragma once

#include <string>
#include <vector>

#include "study/aor/packing.hpp"

namespace repose::study {

struct LammpsBox {
  double x_lo_m, x_hi_m, y_lo_m, y_hi_m;  // z spans -0.5..0.5 (periodic, 2D)
};

// The data file's text: a title line, the counts, the box and "id type diameter density x y z"
// per disk (17 significant digits, so that LAMMPS reads Repose's positions exactly).
std::string lammps_data_file(const std::string& title, const std::vector<DepositedDisk>& disks,
                             double density_kg_m3, const LammpsBox& box);

}  // namespace repose::study
