#include "study/export/lammps_data.hpp"

#include <sstream>

namespace repose::study {

namespace {

// The header of the data file up to the first atom line.
void write_header(std::ostream& data, const std::string& title, std::size_t atoms,
                  const LammpsBox& box) {
  data << title << "\n\n"
       << atoms << " atoms\n1 atom types\n\n"
       << box.x_lo_m << " " << box.x_hi_m << " xlo xhi\n"
       << box.y_lo_m << " " << box.y_hi_m << " ylo yhi\n"
       << box.z_lo_m << " " << box.z_hi_m << " zlo zhi\n\nAtoms # sphere\n\n";
}

}  // namespace

std::string lammps_data_file(const std::string& title, const std::vector<DepositedDisk>& disks,
                             double density_kg_m3, const LammpsBox& box) {
  std::ostringstream data;
  data.precision(17);
  write_header(data, title, disks.size(), box);
  for (std::size_t i = 0; i < disks.size(); ++i) {
    data << i + 1 << " 1 " << 2 * disks[i].radius_m << " " << density_kg_m3 << " "
         << disks[i].position.x() << " " << disks[i].position.y() << " 0\n";
  }
  return data.str();
}

std::string lammps_data_file(const std::string& title, const std::vector<DepositedSphere>& spheres,
                             double density_kg_m3, const LammpsBox& box) {
  std::ostringstream data;
  data.precision(17);
  write_header(data, title, spheres.size(), box);
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const engine::Vec3& p = spheres[i].position;
    data << i + 1 << " 1 " << 2 * spheres[i].radius_m << " " << density_kg_m3 << " " << p.x() << " "
         << p.y() << " " << p.z() << "\n";
  }
  return data.str();
}

}  // namespace repose::study
