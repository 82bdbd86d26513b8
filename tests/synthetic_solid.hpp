// A synthetic heap in space for the measurement tests: spheres filling the solid under a surface.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "engine/space.hpp"

namespace repose::test {

// Spheres of 40-50 um on a square lattice of 100 um filling the solid under the surface
// height(x, y) over the disk of radius `plate_radius`: a sphere is kept when its top is under
// the surface.
template <class Height>
void synthetic_solid(Height height, double plate_radius, std::vector<engine::Vec3>& x,
                     std::vector<double>& r) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> radius(40e-6, 50e-6);
  const double pitch = 100e-6;
  const int n = static_cast<int>(plate_radius / pitch);
  for (int i = -n; i <= n; ++i) {
    for (int j = -n; j <= n; ++j) {
      const double px = i * pitch, py = j * pitch;
      if (std::hypot(px, py) > plate_radius - 50e-6) continue;
      const double surface = height(px, py);
      for (int k = 0;; ++k) {
        const double rad = radius(rng);
        const double z = rad + k * pitch;
        if (z + rad > surface) break;
        x.emplace_back(px, py, z);
        r.push_back(rad);
      }
    }
  }
}

}  // namespace repose::test
