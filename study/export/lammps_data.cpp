#include "study/export/lammps_data.hpp"

#include <sstream>

namespace repose::study {

std::string lammps_data_file(const std::string& title, const std::vector<DepositedDisk>& disks,
                             double density_kg_m3, const LammpsBox& box) {
  std::ostringstream data;
  data.precision(17);
  data << title << "\n\n"
       << disks.size() << " atoms\n1 atom types\n\n"
       << box.x_lo_m << " " << box.x_hi_m << " xlo xhi\n"
       << box.y_lo_m << " " << box.y_hi_m << " ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n";
  for (std::size_t i = 0; i < disks.size(); ++i) {
    data << i + 1 << " 1 " << 2 * disks[i].radius_m << " " << density_kg_m3 << " "
         << disks[i].position.x() << " " << disks[i].position.y() << " 0\n";
  }
  return data.str();
}

}  // namespace repose::study
