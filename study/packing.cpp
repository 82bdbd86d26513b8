#include "study/packing.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace repose::study {

std::vector<DepositedDisk> ballistic_deposition(const std::vector<double>& radii, double x_min_m,
                                                double x_max_m, double floor_y_m,
                                                const std::function<double()>& uniform01) {
  std::vector<DepositedDisk> out;
  if (radii.empty()) return out;
  const double r_max = *std::max_element(radii.begin(), radii.end());
  if (x_max_m - x_min_m < 2 * r_max) {
    throw std::invalid_argument("ballistic_deposition: the gap is narrower than the largest disk");
  }
  // Columns of width 2 r_max index the disks already placed, so that a falling disk only looks at
  // the columns it can touch.
  const double column_width = 2 * r_max;
  const auto columns = static_cast<std::size_t>(std::ceil((x_max_m - x_min_m) / column_width));
  std::vector<std::vector<std::size_t>> by_column(columns);
  auto column_of = [&](double x) {
    const auto c = static_cast<std::ptrdiff_t>(std::floor((x - x_min_m) / column_width));
    return static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(c, 0, columns - 1));
  };
  out.reserve(radii.size());
  for (double r : radii) {
    const double x = x_min_m + r + (x_max_m - x_min_m - 2 * r) * uniform01();
    double y = floor_y_m + r;
    const std::size_t c0 = column_of(x - r - r_max), c1 = column_of(x + r + r_max);
    for (std::size_t c = c0; c <= c1; ++c) {
      for (std::size_t k : by_column[c]) {
        const double reach = r + out[k].radius_m;
        const double dx = x - out[k].position.x();
        if (std::abs(dx) >= reach) continue;
        // Resting on disk k: centres exactly `reach` apart.
        y = std::max(y, out[k].position.y() + std::sqrt(reach * reach - dx * dx));
      }
    }
    // A hair above touching, so that rounding leaves no overlap.
    out.push_back({engine::Vec(x, y + 1e-9 * r), r});
    by_column[column_of(x)].push_back(out.size() - 1);
  }
  return out;
}

}  // namespace repose::study
