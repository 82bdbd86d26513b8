#include "study/aor/aor_measure.hpp"

#include <gsl/gsl_fit.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace repose::study {

const char* to_string(HeapShape shape) {
  return shape == HeapShape::flat ? "flat" : "normal";
}

namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

// Least-squares line through the occupied columns [from, to) whose height lies in [low, high];
// fewer than `fewest` points leave the fit not ok.
FlankFit fit_flank(const std::vector<ContourColumn>& columns, std::size_t from, std::size_t to,
                   double low_m, double high_m, std::size_t fewest) {
  std::vector<double> x, y;
  for (std::size_t c = from; c < to; ++c) {
    const double h = columns[c].height_m;
    if (columns[c].occupied && h >= low_m && h <= high_m) {
      x.push_back(columns[c].x_m);
      y.push_back(h);
    }
  }
  FlankFit fit;
  fit.points = x.size();
  if (x.size() < fewest) return fit;
  fit.ok = true;
  if (x.size() < 2) return fit;  // one column of a flat heap: nothing rises, the angle is 0
  double c0, c1, cov00, cov01, cov11, sumsq;
  gsl_fit_linear(x.data(), 1, y.data(), 1, x.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  double mean = 0;
  for (double v : y) mean += v;
  mean /= static_cast<double>(y.size());
  double total = 0;
  for (double v : y) total += (v - mean) * (v - mean);
  fit.intercept_m = c0;
  fit.slope = c1;
  fit.r2 = total > 0 ? 1.0 - sumsq / total : 0.0;
  fit.residual_m = x.size() > 2 ? std::sqrt(sumsq / static_cast<double>(x.size() - 2)) : 0.0;
  fit.angle_deg = std::atan(std::abs(c1)) * kDegrees;
  fit.x_from_m = x.front();
  fit.x_to_m = x.back();
  return fit;
}

// The contour: columns of `width` centred on the plate, each holding its highest particle top.
std::vector<ContourColumn> contour_of(const std::vector<engine::Vec>& position,
                                      const std::vector<double>& radius, double width,
                                      std::size_t count) {
  const double x0 = -0.5 * static_cast<double>(count) * width;
  std::vector<ContourColumn> contour(count);
  for (std::size_t c = 0; c < count; ++c) {
    contour[c] = {x0 + (static_cast<double>(c) + 0.5) * width, 0.0, false};
  }
  for (std::size_t i = 0; i < position.size(); ++i) {
    const double rel = (position[i].x() - x0) / width;
    // !(rel >= 0) also skips a blown-up run's non-finite positions.
    if (!(rel >= 0) || rel >= static_cast<double>(count) || !(position[i].y() >= -radius[i])) {
      continue;
    }
    ContourColumn& col = contour[static_cast<std::size_t>(rel)];
    col.height_m = std::max(col.height_m, position[i].y() + radius[i]);
    col.occupied = true;
  }
  return contour;
}

}  // namespace

HeapMeasurement measure_heap(const std::vector<engine::Vec>& position,
                             const std::vector<double>& radius, const MeasureSettings& s) {
  HeapMeasurement m;
  const double half = 0.5 * s.plate_width_m;
  double d_max = 0;
  for (std::size_t i = 0; i < position.size(); ++i) {
    if (std::abs(position[i].x()) <= half && position[i].y() >= -radius[i]) {
      d_max = std::max(d_max, 2 * radius[i]);
      ++m.particles;
    }
  }
  if (m.particles == 0) {
    m.problem = "no particles are left on the plate";
    return m;
  }
  const double width = s.column_width_m > 0 ? s.column_width_m : 2 * d_max;
  const auto count = static_cast<std::size_t>(std::floor(s.plate_width_m / width));
  if (count < 8) {
    m.problem = "the plate holds only " + std::to_string(count) +
                " contour columns; use narrower columns (measure.column_width) or a wider plate";
    return m;
  }
  m.contour = contour_of(position, radius, width, count);
  std::size_t peak = 0;
  for (std::size_t c = 0; c < count; ++c) {
    if (m.contour[c].height_m > m.contour[peak].height_m) peak = c;
  }
  m.heap_height_m = m.contour[peak].height_m;
  m.fixed_base_angle_deg = std::atan(2 * m.heap_height_m / s.plate_width_m) * kDegrees;
  // The flanks, without the two columns at the plate's edges.
  const std::size_t first = 1, end = count - 1;
  const std::size_t top = std::clamp(peak, first, end - 1);
  const double low = s.fit_low * m.heap_height_m, high = s.fit_high * m.heap_height_m;
  m.left = fit_flank(m.contour, first, top + 1, low, high, 3);
  m.right = fit_flank(m.contour, top, end, low, high, 3);
  if (!m.left.ok || !m.right.ok) {
    // Flat: each flank from all its occupied columns, the peak's included.
    m.shape = HeapShape::flat;
    m.left = fit_flank(m.contour, first, top + 1, 0, m.heap_height_m, 1);
    m.right = fit_flank(m.contour, top, end, 0, m.heap_height_m, 1);
    if (!m.left.ok && !m.right.ok) {
      m.problem = "only the columns at the plate's edges hold particles";
      return m;
    }
    if (!m.left.ok) m.left = m.right;  // a flank without particles reads as the other
    if (!m.right.ok) m.right = m.left;
  }
  m.aor_mean_deg = 0.5 * (m.left.angle_deg + m.right.angle_deg);
  m.ok = true;
  return m;
}

std::vector<ParticlePlace> place_particles(std::size_t particles,
                                           const std::vector<engine::ContactRecord>& contacts,
                                           std::size_t plate_wall) {
  // Union-find over the particle-particle contacts (path halving; the smaller index is the root,
  // so the clusters do not depend on the order of the contacts).
  std::vector<std::size_t> root(particles);
  std::iota(root.begin(), root.end(), std::size_t{0});
  auto find = [&root](std::size_t i) {
    while (root[i] != i) i = root[i] = root[root[i]];
    return i;
  };
  for (const engine::ContactRecord& c : contacts) {
    if (c.other < 0) continue;
    const std::size_t a = find(c.particle), b = find(static_cast<std::size_t>(c.other));
    if (a != b) root[std::max(a, b)] = std::min(a, b);
  }
  std::vector<std::uint8_t> on_plate(particles, 0), on_wall(particles, 0);
  for (const engine::ContactRecord& c : contacts) {
    if (c.other >= 0) continue;
    const auto wall = static_cast<std::size_t>(-(c.other + 1));
    (wall == plate_wall ? on_plate : on_wall)[find(c.particle)] = 1;
  }
  std::vector<ParticlePlace> place(particles);
  for (std::size_t i = 0; i < particles; ++i) {
    const std::size_t r = find(i);
    place[i] = on_plate[r]  ? ParticlePlace::heap
               : on_wall[r] ? ParticlePlace::on_wall
                            : ParticlePlace::in_flight;
  }
  return place;
}

}  // namespace repose::study
