// Round tick values of the plots' axes (study/common/axis_ticks.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "study/common/axis_ticks.hpp"

using repose::study::AxisTicks;
using repose::study::ticks_covering;
using repose::study::ticks_within;

namespace {

std::vector<std::string> labels(const AxisTicks& t) {
  std::vector<std::string> out;
  for (int k = 0; k < t.count; ++k) out.push_back(t.label(k));
  return out;
}

}  // namespace

TEST(AxisTicks, WithinAParameterRangeTheTicksAreItsRoundValues) {
  // A sweep's panel: 0.4 .. 0.8 padded by 6 % (the values the old axis printed: 0.376, 0.488 ...).
  EXPECT_EQ(labels(ticks_within(0.376, 0.824)),
            (std::vector<std::string>{"0.4", "0.5", "0.6", "0.7", "0.8"}));
  EXPECT_EQ(labels(ticks_within(0.388, 0.612)),
            (std::vector<std::string>{"0.40", "0.45", "0.50", "0.55", "0.60"}));
  // Ends on a tick are kept, whatever the rounding of ceil(lo / step).
  EXPECT_EQ(labels(ticks_within(0.0, 2.4)),
            (std::vector<std::string>{"0.0", "0.5", "1.0", "1.5", "2.0"}));
}

TEST(AxisTicks, CoveringTicksEncloseTheRangeInStepsOfOneTwoOrFive) {
  const AxisTicks t = ticks_covering(25.94, 36.92);
  EXPECT_LE(t.first, 25.94);
  EXPECT_GE(t.last(), 36.92);
  EXPECT_EQ(labels(t), (std::vector<std::string>{"25", "30", "35", "40"}));
  for (double span : {0.013, 0.7, 3.3, 48.0, 2.1e5}) {
    const AxisTicks c = ticks_covering(1.0, 1.0 + span);
    const double mantissa = c.step / std::pow(10.0, std::floor(std::log10(c.step) + 1e-9));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 ||
                std::abs(mantissa - 5) < 1e-9)
        << "span " << span << ": step " << c.step;
    EXPECT_GE(c.count, 3) << span;
    EXPECT_LE(c.count, 7) << span;
    EXPECT_LE(c.first, 1.0);
    EXPECT_GE(c.last(), 1.0 + span);
  }
}

TEST(AxisTicks, ZeroIsLabelledZeroNotMinusZero) {
  const AxisTicks t = ticks_covering(-0.3, 0.7);
  EXPECT_EQ(labels(t),
            (std::vector<std::string>{"-0.4", "-0.2", "0.0", "0.2", "0.4", "0.6", "0.8"}));
}

TEST(AxisTicks, VerySmallOrLargeValuesAreLabelledWithSignificantDigits) {
  EXPECT_EQ(labels(ticks_within(0.9e-20, 5.1e-20)),
            (std::vector<std::string>{"1e-20", "2e-20", "3e-20", "4e-20", "5e-20"}));
  EXPECT_EQ(labels(ticks_within(0.0, 4.2e6)),
            (std::vector<std::string>{"0", "1e+06", "2e+06", "3e+06", "4e+06"}));
}

TEST(AxisTicks, AnEmptyOrUndefinedRangeHasNoTicks) {
  EXPECT_EQ(ticks_within(1.0, 1.0).count, 0);
  EXPECT_EQ(ticks_within(2.0, 1.0).count, 0);
  EXPECT_EQ(ticks_covering(std::nan(""), 1.0).count, 0);
  EXPECT_EQ(ticks_within(0.0, INFINITY).count, 0);
}
