// A synthetic heap of known angle for the measurement's tests (test_aor_measure.cpp,
// test_lammps_export.cpp).
#pragma once

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "engine/space.hpp"

namespace repose::test {

// Disks of diameter 20-40 um on a hexagonal lattice filling a symmetric triangle of base L and
// base angle `angle_deg` centred on x = 0 (a disk is kept when its whole body is inside).
inline void synthetic_heap(double angle_deg, double plate_m, std::vector<engine::Vec>& x,
                           std::vector<double>& r) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> radius(10e-6, 20e-6);
  const double slope = std::tan(angle_deg * std::numbers::pi / 180);
  const double pitch = 40e-6;
  const double half = 0.5 * plate_m;
  for (int row = 0;; ++row) {
    const double y = 20e-6 + row * pitch * std::sqrt(3.0) / 2;
    if (y > slope * half) break;
    for (double xc = -half + (row % 2 ? pitch / 2 : 0); xc < half; xc += pitch) {
      const double rad = radius(rng);
      // Inside the triangle: the disk's top stays below the flank line (normal distance).
      const double flank = slope * (half - std::abs(xc));
      if ((flank - y) * std::cos(std::atan(slope)) < rad) continue;
      x.emplace_back(xc, y);
      r.push_back(rad);
    }
  }
}

}  // namespace repose::test
