// The geometry of the space the engine simulates in.
//
// The engine is 2D: particles are disks moving in the x-y plane, rotating about z. Everything that
// depends on the dimension (vector type, the type of a rotation, the cross products used for
// torques and contact-point velocities) lives here, so that a 3D sphere variant replaces this file
// (Vec = Eigen::Vector3d, Rotation = Eigen::Vector3d, cross = a.cross(b)) and the contact geometry
// in contact_model.hpp, not the whole engine.
#pragma once

#include <Eigen/Core>

namespace repose::engine {

inline constexpr int kDimension = 2;

using Vec = Eigen::Vector2d;  // positions (m), velocities (m/s), forces (N)
using Rotation = double;      // angle about z (rad), angular velocity (rad/s), torque (N m)

// z component of a x b for in-plane vectors: the torque of force b at branch vector a.
inline double cross(const Vec& a, const Vec& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// omega (about z) x r for an in-plane r: the velocity of a point at r on a body spinning at omega.
inline Vec cross(Rotation omega, const Vec& r) {
  return Vec(-omega * r.y(), omega * r.x());
}

// The in-plane unit vector 90 degrees counter-clockwise from n: the contact tangent.
inline Vec perpendicular(const Vec& n) {
  return Vec(-n.y(), n.x());
}

}  // namespace repose::engine
