// A LAMMPS data file of disks or spheres (atom_style sphere): one atom type, each particle's
// diameter, density and position, read by read_data. Disks lie in a 2D box (z = 0), spheres in a
// 3D one.
#pragma once

#include <string>
#include <vector>

#include "study/aor/packing.hpp"
#include "study/aor/sphere_packing.hpp"

namespace repose::study {

struct LammpsBox {
  double x_lo_m, x_hi_m, y_lo_m, y_hi_m;
  double z_lo_m = -0.5, z_hi_m = 0.5;  // disks: -0.5..0.5 (periodic, 2D)
};

// The data file's text: a title line, the counts, the box and "id type diameter density x y z"
// per disk (17 significant digits, so that LAMMPS reads Repose's positions exactly).
std::string lammps_data_file(const std::string& title, const std::vector<DepositedDisk>& disks,
                             double density_kg_m3, const LammpsBox& box);
// The same for spheres in space (test.dimensions = 3), z up.
std::string lammps_data_file(const std::string& title, const std::vector<DepositedSphere>& spheres,
                             double density_kg_m3, const LammpsBox& box);

}  // namespace repose::study
