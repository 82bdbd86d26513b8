// Round tick values for a plot's axis: steps of 1, 2 or 5 x 10^k, about five ticks, labelled
// with as many decimals as the step needs (0.45, 0.5, 0.55; 30, 32, 34), so that a reader reads
// values off the axis rather than the range divided in four.
#pragma once

#include <string>

namespace repose::study {

struct AxisTicks {
  double first = 0;  // the first tick's value
  double step = 1;   // 1, 2 or 5 x 10^k
  int count = 0;     // number of ticks
  int decimals = 0;  // decimals of the labels

  double value(int k) const;  // the k-th tick (0 at a tick that is zero up to rounding)
  double last() const { return value(count - 1); }
  // "%.*f" with `decimals`; 4 significant digits when that would need more than 6 decimals or
  // the ticks reach 1e6.
  std::string label(int k) const;
};

// Ticks that cover [lo, hi]: the first at or below lo, the last at or above hi, for an axis
// extended to them.
AxisTicks ticks_covering(double lo, double hi);

// Ticks inside [lo, hi], for an axis whose ends are fixed (a parameter's range). None when the
// range is empty or not finite.
AxisTicks ticks_within(double lo, double hi);

}  // namespace repose::study
