// The angle of repose of a cone in space (see cone_measure.hpp).
#include "study/aor/cone_measure.hpp"

#include <gsl/gsl_fit.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace repose::study {

namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

// The heap's spheres within half a column of the vertical plane through the axis at `azimuth`
// (rad), in that plane's coordinates (s, z).
void section(const std::vector<engine::Vec3>& position, const std::vector<double>& radius,
             double azimuth, double half_width_m, std::vector<engine::Vec>& in_plane,
             std::vector<double>& in_plane_radius) {
  const double cx = std::cos(azimuth), cy = std::sin(azimuth);
  for (std::size_t i = 0; i < position.size(); ++i) {
    const engine::Vec3& p = position[i];
    const double across = -cy * p.x() + cx * p.y();
    if (!(std::abs(across) <= half_width_m)) continue;  // also skips non-finite positions
    in_plane.emplace_back(cx * p.x() + cy * p.y(), p.z());
    in_plane_radius.push_back(radius[i]);
  }
}

// The cone fitted to the surface cells (see cone_measure.hpp).
ConeFit fit_cone(const std::vector<engine::Vec3>& position, const std::vector<double>& radius,
                 const ConeSettings& s, double width_m) {
  ConeFit fit;
  const double half = 0.5 * s.plate_diameter_m;
  const auto across = static_cast<std::size_t>(std::floor(s.plate_diameter_m / width_m));
  if (across < 8) return fit;
  const double x0 = -0.5 * static_cast<double>(across) * width_m;
  std::vector<double> top(across * across, 0.0);
  std::vector<char> occupied(across * across, 0);
  for (std::size_t i = 0; i < position.size(); ++i) {
    const double u = (position[i].x() - x0) / width_m, v = (position[i].y() - x0) / width_m;
    if (!(u >= 0) || !(v >= 0) || u >= static_cast<double>(across) ||
        v >= static_cast<double>(across) || !(position[i].z() >= -radius[i])) {
      continue;
    }
    const std::size_t c = static_cast<std::size_t>(v) * across + static_cast<std::size_t>(u);
    top[c] = std::max(top[c], position[i].z() + radius[i]);
    occupied[c] = 1;
  }
  const double height = *std::max_element(top.begin(), top.end());
  std::vector<double> rho, z;
  for (std::size_t c = 0; c < top.size(); ++c) {
    const double cx = x0 + (static_cast<double>(c % across) + 0.5) * width_m;
    const double cy = x0 + (static_cast<double>(c / across) + 0.5) * width_m;
    const double r = std::hypot(cx, cy);
    if (!occupied[c] || r > half - width_m) continue;
    if (top[c] < s.fit_low * height || top[c] > s.fit_high * height) continue;
    rho.push_back(r);
    z.push_back(top[c]);
  }
  fit.points = rho.size();
  if (rho.size() < 3) return fit;
  double c0, c1, cov00, cov01, cov11, sumsq;
  gsl_fit_linear(rho.data(), 1, z.data(), 1, rho.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  double mean = 0;
  for (double v : z) mean += v / static_cast<double>(z.size());
  double total = 0;
  for (double v : z) total += (v - mean) * (v - mean);
  fit.ok = true;
  fit.apex_height_m = c0;
  fit.angle_deg = std::atan(std::max(0.0, -c1)) * kDegrees;
  fit.r2 = total > 0 ? 1.0 - sumsq / total : 0.0;
  return fit;
}

}  // namespace

double azimuth_step_deg(int directions) {
  return (directions % 2 == 1 ? 360.0 : 180.0) / directions;
}

ConeMeasurement measure_cone(const std::vector<engine::Vec3>& position,
                             const std::vector<double>& radius, const ConeSettings& s) {
  ConeMeasurement m;
  double d_max = 0;
  for (double r : radius) d_max = std::max(d_max, 2 * r);
  const double width = s.column_width_m > 0 ? s.column_width_m : 2 * d_max;
  HeapMeasurement& all = m.combined;
  all.ok = true;
  all.left.ok = all.right.ok = true;
  all.left.r2 = all.right.r2 = 1;
  for (std::size_t i = 0; i < position.size(); ++i) {
    if (std::hypot(position[i].x(), position[i].y()) <= 0.5 * s.plate_diameter_m &&
        position[i].z() >= -radius[i]) {
      ++all.particles;
    }
  }
  const double directions = s.directions;
  for (int k = 0; k < s.directions; ++k) {
    DirectionProfile d;
    d.azimuth_deg = azimuth_step_deg(s.directions) * k;
    std::vector<engine::Vec> in_plane;
    std::vector<double> in_plane_radius;
    section(position, radius, d.azimuth_deg / kDegrees, 0.5 * width, in_plane, in_plane_radius);
    d.heap =
        measure_heap(in_plane, in_plane_radius, {s.plate_diameter_m, width, s.fit_low, s.fit_high});
    // (Not when the plate is too narrow for the columns: that is refused in every direction.)
    if (!d.heap.ok && all.particles > 0 && (d.heap.particles == 0 || !d.heap.contour.empty())) {
      // Spheres on the plate, none in this section (or only at the plate's rim): the section
      // sees a flat heap, as the plane's flat heap of scattered disks reads about 0 degrees.
      d.heap.ok = true;
      d.heap.shape = HeapShape::flat;
      d.heap.left.ok = d.heap.right.ok = true;
    }
    const HeapMeasurement& h = d.heap;
    if (!h.ok && all.ok) {
      all.ok = false;
      all.problem = "in the direction at " + std::to_string(static_cast<int>(d.azimuth_deg)) +
                    " degrees: " + h.problem;
    }
    if (h.shape == HeapShape::flat) all.shape = HeapShape::flat;
    for (auto [mean, one] : {std::pair{&all.left, &h.left}, std::pair{&all.right, &h.right}}) {
      mean->angle_deg += one->angle_deg / directions;
      mean->r2 = std::min(mean->r2, one->r2);
      mean->residual_m = std::max(mean->residual_m, one->residual_m);
      mean->ok = mean->ok && one->ok;
      mean->points += one->points;
    }
    all.heap_height_m += h.heap_height_m / directions;
    m.directions.push_back(std::move(d));
  }
  if (!m.directions.empty()) all.contour = m.directions.front().heap.contour;
  all.aor_mean_deg = 0.5 * (all.left.angle_deg + all.right.angle_deg);
  all.fixed_base_angle_deg = std::atan(2 * all.heap_height_m / s.plate_diameter_m) * kDegrees;
  if (all.particles == 0 && all.ok) {
    all.ok = false;
    all.problem = "no particles are left on the plate";
  }
  if (all.particles > 0) m.cone = fit_cone(position, radius, s, width);
  return m;
}

}  // namespace repose::study
