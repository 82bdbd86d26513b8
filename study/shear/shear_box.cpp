// The shear box's walls and forces (see shear_box.hpp).
#include "study/shear/shear_box.hpp"

namespace repose::study {

std::vector<engine::WallDef> shear_box_walls(const ShearBoxGeometry& box, double lid_height_m) {
  using engine::Vec;
  const double w = 0.5 * box.width_m, mid = 0.5 * box.height_m, top = 2 * box.height_m;
  const double lip = box.lip_length_m;
  const Vec rest(0, 0);
  std::vector<engine::WallDef> walls(kShearWallCount);
  walls[kBottom] = {"bottom", Vec(-w, 0), Vec(w, 0), rest};
  walls[kLowerLeft] = {"lower_left", Vec(-w, 0), Vec(-w, mid), rest};
  walls[kLowerRight] = {"lower_right", Vec(w, 0), Vec(w, mid), rest};
  walls[kLowerLip] = {"lower_lip", Vec(-w - lip, mid), Vec(-w, mid), rest};
  walls[kUpperLeft] = {"upper_left", Vec(-w, mid), Vec(-w, top), rest};
  walls[kUpperRight] = {"upper_right", Vec(w, mid), Vec(w, top), rest};
  walls[kUpperLip] = {"upper_lip", Vec(w, mid), Vec(w + lip, mid), rest};
  walls[kLid] = {"lid", Vec(-w, lid_height_m), Vec(w, lid_height_m), rest};
  return walls;
}

bool in_lower_half(std::size_t wall) {
  return wall == kBottom || wall == kLowerLeft || wall == kLowerRight || wall == kLowerLip;
}

bool in_upper_half(std::size_t wall) {
  return wall == kUpperLeft || wall == kUpperRight || wall == kUpperLip;
}

BoxForces box_forces(const engine::World& world) {
  const std::vector<engine::Vec>& f = world.wall_forces();
  BoxForces out{0, 0, f[kLid].y()};
  for (std::size_t w = 0; w < kShearWallCount; ++w) {
    if (in_lower_half(w)) out.lower_push_n -= f[w].x();
    if (in_upper_half(w) || w == kLid) out.upper_receive_n += f[w].x();
  }
  return out;
}

void move_lower_half(engine::World& world, double speed_m_s) {
  for (std::size_t w = 0; w < kShearWallCount; ++w) {
    if (in_lower_half(w)) world.set_wall_velocity(w, engine::Vec(speed_m_s, 0));
  }
}

double lid_height_m(const engine::World& world) {
  return world.walls()[kLid].a.y();
}

}  // namespace repose::study
