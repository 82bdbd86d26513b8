#include "study/aor/aor_measure.hpp"

#include <gsl/gsl_fit.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace repose::study {

namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

FlankFit fit_flank(const std::vector<ContourColumn>& columns, std::size_t from, std::size_t to,
                   double low_m, double high_m) {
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
  if (x.size() < 3) return fit;
  double c0, c1, cov00, cov01, cov11, sumsq;
  gsl_fit_linear(x.data(), 1, y.data(), 1, x.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  double mean = 0;
  for (double v : y) mean += v;
  mean /= static_cast<double>(y.size());
  double total = 0;
  for (double v : y) total += (v - mean) * (v - mean);
  fit.ok = true;
  fit.intercept_m = c0;
  fit.slope = c1;
  fit.r2 = total > 0 ? 1.0 - sumsq / total : 0.0;
  fit.angle_deg = std::atan(std::abs(c1)) * kDegrees;
  fit.x_from_m = x.front();
  fit.x_to_m = x.back();
  return fit;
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
  // Columns centred on the plate.
  const double x0 = -0.5 * static_cast<double>(count) * width;
  m.contour.resize(count);
  for (std::size_t c = 0; c < count; ++c) {
    m.contour[c] = {x0 + (static_cast<double>(c) + 0.5) * width, 0.0, false};
  }
  for (std::size_t i = 0; i < position.size(); ++i) {
    const double rel = (position[i].x() - x0) / width;
    if (rel < 0 || rel >= static_cast<double>(count) || position[i].y() < -radius[i]) continue;
    ContourColumn& col = m.contour[static_cast<std::size_t>(rel)];
    col.height_m = std::max(col.height_m, position[i].y() + radius[i]);
    col.occupied = true;
  }
  std::size_t peak = 0;
  for (std::size_t c = 0; c < count; ++c) {
    if (m.contour[c].height_m > m.contour[peak].height_m) peak = c;
  }
  m.heap_height_m = m.contour[peak].height_m;
  m.fixed_base_angle_deg = std::atan(2 * m.heap_height_m / s.plate_width_m) * kDegrees;
  const double low = s.fit_low * m.heap_height_m, high = s.fit_high * m.heap_height_m;
  m.left = fit_flank(m.contour, 0, peak + 1, low, high);
  m.right = fit_flank(m.contour, peak, count, low, high);
  if (!m.left.ok || !m.right.ok) {
    m.problem = std::string("the ") + (!m.left.ok ? "left" : "right") +
                " flank has fewer than 3 contour points between " +
                std::to_string(static_cast<int>(s.fit_low * 100)) + " % and " +
                std::to_string(static_cast<int>(s.fit_high * 100)) + " % of the heap height";
    return m;
  }
  m.aor_mean_deg = 0.5 * (m.left.angle_deg + m.right.angle_deg);
  m.ok = true;
  return m;
}

}  // namespace repose::study
