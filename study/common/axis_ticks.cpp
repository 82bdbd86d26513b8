// Round tick values (axis_ticks.hpp).
#include "study/common/axis_ticks.hpp"

#include <algorithm>
#include <cmath>

#include "study/common/number_text.hpp"

namespace repose::study {

namespace {

// The round step for about five ticks over a span: the least of 1, 2, 5 x 10^k not below span / 5.
double round_step(double span) {
  const double raw = span / 5;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * magnitude >= raw) return m * magnitude;
  }
  return 10 * magnitude;
}

int decimals_of(double step) {
  return std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
}

bool usable(double lo, double hi) {
  return std::isfinite(lo) && std::isfinite(hi) && hi > lo;
}

}  // namespace

double AxisTicks::value(int k) const {
  const double v = first + step * k;
  return std::abs(v) < 1e-9 * step ? 0.0 : v;
}

std::string AxisTicks::label(int k) const {
  // Fixed decimals read best; for very small or large values (a Hamaker constant of 1e-20 J)
  // they would be long, so those get 4 significant digits ("2e-20").
  const double v = value(k);
  if (decimals > 6 || std::abs(first) >= 1e6 || std::abs(last()) >= 1e6) {
    return significant_digits_text(v, 4);
  }
  return decimals_text(v, decimals);
}

AxisTicks ticks_covering(double lo, double hi) {
  AxisTicks t;
  if (!usable(lo, hi)) return t;
  t.step = round_step(hi - lo);
  t.first = std::floor(lo / t.step) * t.step;
  t.count = static_cast<int>(std::ceil(hi / t.step - 1e-9) - std::floor(lo / t.step)) + 1;
  t.decimals = decimals_of(t.step);
  return t;
}

AxisTicks ticks_within(double lo, double hi) {
  AxisTicks t;
  if (!usable(lo, hi)) return t;
  t.step = round_step(hi - lo);
  const double first = std::ceil(lo / t.step - 1e-9), last = std::floor(hi / t.step + 1e-9);
  t.first = first * t.step;
  t.count = std::max(0, static_cast<int>(last - first) + 1);
  t.decimals = decimals_of(t.step);
  return t;
}

}  // namespace repose::study
