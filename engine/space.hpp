// The geometry of the space the engine simulates in.
//
// The engine is 2D: particles are disks moving in the x-y plane, rotating about z. What depends on
// the dimension is meant to read it from here: the vector type, the type of a rotation, and
// kDimension, over which the cell grid (cell_grid.hpp), the checkpoints' vectors
// (world_state.cpp) and the state hash loop. What still assumes 2D, for a 3D variant to replace:
// Rotation as a scalar (spin, torque and angle about z), perpendicular() below (the contact
// tangent; the contact law's tangential and rolling parts are written with scalar spins, and its
// contact-point velocity and torques as omega * lever and lever * force), the PFC contact area
// 2 r t and the disk mass model, walls as segments with one normal, and the local damping of x, y
// and the spin in World::finish_particle.
#pragma once

#include <Eigen/Core>

namespace repose::engine {

inline constexpr int kDimension = 2;

using Vec = Eigen::Matrix<double, kDimension, 1>;  // positions (m), velocities (m/s), forces (N)
using Rotation = double;  // angle about z (rad), angular velocity (rad/s), torque (N m)

// The in-plane unit vector 90 degrees counter-clockwise from n: the contact tangent.
inline Vec perpendicular(const Vec& n) {
  return Vec(-n.y(), n.x());
}

}  // namespace repose::engine
