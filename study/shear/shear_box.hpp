// The 2D direct shear box (the paper's Figure 5 as a section): its walls, which half each belongs
// to, and the forces on each half.
//
//          upper_left |                    | upper_right          lid: a segment across the box
//                     |=======  lid =======|                      at the powder's top, moved by
//                     |                    |                      the servo (lid_servo.hpp)
//   y = H/2 ----------+ . . shear plane . .+------------ upper_lip
//     lower_lip       |                    |
//          lower_left |____________________| lower_right
//                           bottom (y = 0)
//
// The box spans x = -W/2 .. W/2. The lower half (bottom, lower_left, lower_right, lower_lip) moves
// in +x during the shear; the upper half (upper_left, upper_right, upper_lip) and the lid are held
// horizontally. The lips, horizontal segments at the shear plane as long as the displacement and
// two d_max, close the gaps the shear opens: lower_lip (left of the lower half, moving with it)
// carries the upper powder over the gap at the left, upper_lip (right of the upper half) holds the
// lower powder down at the right. The upper walls reach 2 H, above any lid position.
#pragma once

#include <cstddef>
#include <vector>

#include "engine/definitions.hpp"
#include "engine/world.hpp"

namespace repose::study {

// Wall indices in the world, in the order shear_box_walls gives them.
enum ShearWall : std::size_t {
  kBottom,
  kLowerLeft,
  kLowerRight,
  kLowerLip,
  kUpperLeft,
  kUpperRight,
  kUpperLip,
  kLid,
  kShearWallCount
};

struct ShearBoxGeometry {
  double width_m;       // W
  double height_m;      // H, both halves
  double lip_length_m;  // displacement + 2 d_max
};

// The walls, at rest, with the lid at height lid_height_m.
std::vector<engine::WallDef> shear_box_walls(const ShearBoxGeometry& box, double lid_height_m);

bool in_lower_half(std::size_t wall);
bool in_upper_half(std::size_t wall);  // the lid not included

// Forces (N) the powder exerts on the box, at the last force pass.
struct BoxForces {
  double lower_push_n;     // horizontal force the lower half exerts on the powder (-sum F_x)
  double upper_receive_n;  // horizontal force the upper half and the lid receive (sum F_x)
  double lid_n;            // vertical force on the lid, upwards
};
BoxForces box_forces(const engine::World& world);

// The lower half moves at speed (m/s) along x, or stops at 0.
void move_lower_half(engine::World& world, double speed_m_s);

double lid_height_m(const engine::World& world);

}  // namespace repose::study
