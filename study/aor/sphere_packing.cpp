// Random sequential addition of spheres into a tube (see sphere_packing.hpp).
#include "study/aor/sphere_packing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <unordered_map>

namespace repose::study {

namespace {

double sphere_volume(double r) {
  return 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

// The spheres placed so far, hashed by cells as wide as the largest diameter: a new sphere can
// only overlap those in its own and the 26 neighbouring cells.
class SphereGrid {
 public:
  explicit SphereGrid(double cell_m) : cell_(cell_m) {}

  bool overlaps(const engine::Vec3& p, double r, const std::vector<DepositedSphere>& placed) const {
    const Key k = key_of(p);
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(pack(k.x + dx, k.y + dy, k.z + dz));
          if (it == cells_.end()) continue;
          for (std::uint32_t j : it->second) {
            const double reach = r + placed[j].radius_m;
            if ((placed[j].position - p).squaredNorm() < reach * reach) return true;
          }
        }
      }
    }
    return false;
  }

  void add(const engine::Vec3& p, std::uint32_t index) {
    const Key k = key_of(p);
    cells_[pack(k.x, k.y, k.z)].push_back(index);
  }

 private:
  struct Key {
    std::int64_t x, y, z;
  };
  Key key_of(const engine::Vec3& p) const {
    return {static_cast<std::int64_t>(std::floor(p.x() / cell_)),
            static_cast<std::int64_t>(std::floor(p.y() / cell_)),
            static_cast<std::int64_t>(std::floor(p.z() / cell_))};
  }
  static std::uint64_t pack(std::int64_t x, std::int64_t y, std::int64_t z) {
    // 21 bits a cell index: the fill spans far fewer cells than 2^20 along each axis.
    const auto u = [](std::int64_t v) {
      return static_cast<std::uint64_t>(v + (1 << 20)) & 0x1fffff;
    };
    return u(x) | u(y) << 21 | u(z) << 42;
  }

  double cell_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
};

}  // namespace

std::vector<double> radii_for_volume(double volume_m3, const std::function<double()>& next_radius) {
  std::vector<double> radii;
  double volume = 0;
  while (volume < volume_m3) {
    radii.push_back(next_radius());
    volume += sphere_volume(radii.back());
  }
  return radii;
}

std::vector<DepositedSphere> random_sequential_fill(std::vector<double> radii, double tube_radius_m,
                                                    double top_m,
                                                    const std::function<double()>& uniform01) {
  // Largest first: the small ones find room in the gaps the large ones leave.
  std::stable_sort(radii.begin(), radii.end(), std::greater<>());
  std::vector<DepositedSphere> placed;
  if (radii.empty()) return placed;
  placed.reserve(radii.size());
  SphereGrid grid(2 * radii.front());
  for (double r : radii) {
    const double reach = tube_radius_m - r;  // the centre's distance from the axis, at most
    if (reach <= 0 || top_m < 2 * r) return {};
    bool found = false;
    for (int attempt = 0; attempt < kInsertionTries && !found; ++attempt) {
      // A uniform point of the disk of radius `reach` (by rejection from its square), at a
      // uniform height between r and top - r.
      const double x = reach * (2 * uniform01() - 1), y = reach * (2 * uniform01() - 1);
      const double z = r + (top_m - 2 * r) * uniform01();
      if (x * x + y * y > reach * reach) continue;
      const engine::Vec3 p(x, y, z);
      if (grid.overlaps(p, r, placed)) continue;
      grid.add(p, static_cast<std::uint32_t>(placed.size()));
      placed.push_back({p, r});
      found = true;
    }
    if (!found) return {};
  }
  return placed;
}

double sphere_volume_below(double z_m, double radius_m, double top_m) {
  const double c = top_m - (z_m - radius_m);  // height of the cap below the plane
  if (c <= 0) return 0;
  if (c >= 2 * radius_m) return sphere_volume(radius_m);
  return std::numbers::pi * c * c * (3 * radius_m - c) / 3;
}

double porosity_in_tube(const std::vector<engine::Vec3>& position,
                        const std::vector<double>& radius, double tube_radius_m, double top_m) {
  double solid = 0;
  for (std::size_t i = 0; i < position.size(); ++i) {
    solid += sphere_volume_below(position[i].z(), radius[i], top_m);
  }
  return 1 - solid / (std::numbers::pi * tube_radius_m * tube_radius_m * top_m);
}

}  // namespace repose::study
