// The set of values consistent with a target, on synthetic evaluations whose set is known in
// closed form (monotone, flat, non-monotonic, paired), and against a brute-force scan.
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "study/stats/f_distribution.hpp"
#include "study/stats/target_set.hpp"

namespace repose::study {
namespace {

// Four replicates m - d, m - d, m + d, m + d with d = sqrt(3) se: mean m, standard error se.
NoisyEvaluation evaluation(double x, double m, double se) {
  const double d = std::sqrt(3.0) * se;
  const std::vector<double> v = {m - d, m - d, m + d, m + d};
  return {x, v, sample_stats(v)};
}

const double k3 = t_critical_two_sided(0.05, 3);  // t(0.975, 3) = 3.182

TEST(TargetSet, MonotoneLineGivesTheBandBetweenTheBarsAndAPointWithTheSlopesUncertainty) {
  // Means 20 at x = 0 and 30 at 1, se 1 each (bars +- k); target 25 (exact). Consistent where
  // |10 w - 5| <= k: the target between the lines joining the bars' tops (20 + k .. 30 + k) and
  // bottoms, w = 0.5 +- k / 10.
  const TargetSet s = target_set({evaluation(0, 20, 1), evaluation(1, 30, 1)}, {25.0, 0.0}, false);
  const double delta = k3 / 10;
  ASSERT_EQ(s.shape, TargetSetShape::point) << s.description << " / " << s.advice;
  ASSERT_EQ(s.intervals.size(), 1u);
  EXPECT_NEAR(s.intervals[0].lo, 0.5 - delta, 1e-12);
  EXPECT_NEAR(s.intervals[0].hi, 0.5 + delta, 1e-12);
  EXPECT_FALSE(s.intervals[0].open_lo);
  EXPECT_FALSE(s.intervals[0].open_hi);
  EXPECT_DOUBLE_EQ(s.x, 0.5);
  // u = delta / k = 0.1, larger than the 0.0707 of the means' noise over an exact slope
  // (sqrt(0.5) / 10): the slope's own uncertainty is in it.
  EXPECT_NEAR(s.u, 0.1, 1e-12);
  EXPECT_GT(s.u, std::sqrt(0.5) / 10);
  EXPECT_TRUE(s.trend.significant);
  EXPECT_DOUBLE_EQ(s.trend.slope, 10.0);
  ASSERT_EQ(s.crossings.size(), 1u);
  EXPECT_DOUBLE_EQ(s.crossings[0], 0.5);
}

TEST(TargetSet, TheTargetsOwnUncertaintyWidensTheSet) {
  // As above with se_T = 1: the bars become k sqrt(1 + 1) = 1.414 k, w = 0.5 +- 1.414 k / 10.
  const TargetSet s = target_set({evaluation(0, 20, 1), evaluation(1, 30, 1)}, {25.0, 1.0}, false);
  const double delta = std::sqrt(2.0) * k3 / 10;
  ASSERT_EQ(s.intervals.size(), 1u);
  EXPECT_NEAR(s.intervals[0].lo, 0.5 - delta, 1e-12);
  EXPECT_NEAR(s.intervals[0].hi, 0.5 + delta, 1e-12);
}

TEST(TargetSet, FlatResponseGivesTheWholeRangeAndNoPoint) {
  // Means 20 and 21 with se 1: the secant's slope 1 +- 4.5; every w satisfies |w - 0.5| <= k.
  const TargetSet s = target_set({evaluation(0, 20, 1), evaluation(1, 21, 1)}, {20.5, 0.0}, false);
  EXPECT_EQ(s.shape, TargetSetShape::flat);
  EXPECT_FALSE(s.is_point());
  EXPECT_FALSE(s.trend.significant);
  ASSERT_EQ(s.intervals.size(), 1u);
  EXPECT_EQ(s.intervals[0].lo, 0.0);
  EXPECT_EQ(s.intervals[0].hi, 1.0);
  EXPECT_TRUE(s.intervals[0].open_lo);
  EXPECT_TRUE(s.intervals[0].open_hi);
  EXPECT_NE(s.advice.find("another test"), std::string::npos) << s.advice;
  EXPECT_NE(s.advice.find("narrower range"), std::string::npos) << s.advice;
  EXPECT_NE(s.advice.find("more replicates"), std::string::npos) << s.advice;
  EXPECT_EQ(intervals_text(s.intervals), "[0 or below, 1 or above]");
}

TEST(TargetSet, HumpGivesTwoIntervalsAndIsNotMonotonic) {
  // 20, 30, 20 at 0, 0.5, 1 with se 0.1; target 25. On each segment |10 w - 5| <= k sigma:
  // w = 0.5 +- k sigma / 10, halved in x.
  const double sigma = 0.1;
  const TargetSet s =
      target_set({evaluation(0, 20, sigma), evaluation(0.5, 30, sigma), evaluation(1, 20, sigma)},
                 {25.0, 0.0}, false);
  const double delta = 0.5 * k3 * sigma / 10;
  EXPECT_EQ(s.shape, TargetSetShape::not_monotonic);
  ASSERT_EQ(s.intervals.size(), 2u);
  EXPECT_NEAR(s.intervals[0].lo, 0.25 - delta, 1e-12);
  EXPECT_NEAR(s.intervals[0].hi, 0.25 + delta, 1e-12);
  EXPECT_NEAR(s.intervals[1].lo, 0.75 - delta, 1e-12);
  EXPECT_NEAR(s.intervals[1].hi, 0.75 + delta, 1e-12);
  ASSERT_EQ(s.reversals.size(), 1u);
  EXPECT_EQ(s.reversals[0], 0.5);
  EXPECT_EQ(s.crossings.size(), 2u);
  EXPECT_NE(s.advice.find("turns significantly at 0.5"), std::string::npos) << s.advice;
}

TEST(TargetSet, ARiseThenAFlatTailGivesTwoPiecesNotAPoint) {
  // The quick calibration's shape: a rise (20 -> 30) then a flat tail that comes back within
  // the noise of the target (28, 27.5 with se 1): the set is around the crossing on the rise
  // and again over the tail, which reaches the range's end. Between 0.3 and 0.55 the miss
  // 5 - 2 w meets the bar 0.5 k + 0.5 k w at w = (5 - 0.5 k) / (2 + 0.5 k). The fall 30 -> 28
  // is within the noise (no reversal), and the straight line over the four means misses them by
  // far more than their noise (chi^2 / 2 = 54): its slope 12.6, with the standard error scaled
  // by that (9.1), has the interval +- 3.18 x 9.1, which includes zero: the set is the pieces.
  const TargetSet s = target_set({evaluation(0, 20, 0.5), evaluation(0.3, 30, 0.5),
                                  evaluation(0.55, 28, 1), evaluation(0.8, 27.5, 1)},
                                 {25.0, 0.0}, false);
  EXPECT_EQ(s.shape, TargetSetShape::flat) << s.description;
  EXPECT_TRUE(s.reversals.empty());
  ASSERT_EQ(s.pieces.size(), 2u) << intervals_text(s.pieces);
  EXPECT_NEAR(s.pieces[0].lo, 0.3 * (5 - 0.5 * k3) / 10, 1e-12);
  EXPECT_NEAR(s.pieces[0].hi, 0.3 * (5 + 0.5 * k3) / 10, 1e-12);
  EXPECT_NEAR(s.pieces[1].lo, 0.3 + 0.25 * (5 - 0.5 * k3) / (2 + 0.5 * k3), 1e-12);
  EXPECT_EQ(s.pieces[1].hi, 0.8);
  EXPECT_EQ(s.intervals.size(), 2u);
  EXPECT_TRUE(s.intervals[1].open_hi);
  EXPECT_EQ(intervals_text(s.intervals), "[0.102, 0.198] and [0.537, 0.8 or above]");
}

TEST(TargetSet, CommonSeedsCancelInTheSlope) {
  // Replicate q is 20 + o_q at x = 0 and 30 + o_q at x = 1 (o = -3, -1, 1, 3): the difference is
  // exact and the errors fully correlated, so the linear band is exact: se = sqrt(v) with
  // v = (20 / 3) / 4, the set 0.5 +- k sqrt(v) / 10 and u = sqrt(v) / 10. Paired, every
  // replicate's slope is 10 (slope se 0); unpaired the slope carries both means' noise.
  const std::vector<double> o = {-3, -1, 1, 3};
  std::vector<double> a, b;
  for (double q : o) {
    a.push_back(20 + q);
    b.push_back(30 + q);
  }
  const std::vector<NoisyEvaluation> e = {{0, a, sample_stats(a)}, {1, b, sample_stats(b)}};
  const double v = (20.0 / 3) / 4;
  const TargetSet paired = target_set(e, {25.0, 0.0}, true);
  ASSERT_EQ(paired.shape, TargetSetShape::point) << paired.description;
  EXPECT_NEAR(paired.intervals[0].lo, 0.5 - k3 * std::sqrt(v) / 10, 1e-12);
  EXPECT_NEAR(paired.intervals[0].hi, 0.5 + k3 * std::sqrt(v) / 10, 1e-12);
  EXPECT_NEAR(paired.u, std::sqrt(v) / 10, 1e-12);
  EXPECT_DOUBLE_EQ(paired.trend.slope, 10.0);
  EXPECT_EQ(paired.trend.slope_se, 0.0);  // every replicate's slope is 10
  const TargetSet unpaired = target_set(e, {25.0, 0.0}, false);
  EXPECT_NEAR(unpaired.trend.slope_se, std::sqrt(2 * v), 1e-12);
  EXPECT_EQ(unpaired.intervals[0].lo, paired.intervals[0].lo);
}

TEST(TargetSet, AgreesWithABruteForceScanOnRandomEvaluations) {
  // Random responses at 6 values, 4 to 16 replicates: every x of a fine grid is in the set
  // exactly when |m(x) - T| <= (1 - w) h_a + w h_b, h_i = t(n_i - 1) sqrt(se_i^2 + se_T^2).
  std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng{gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free};
  for (unsigned long seed = 1; seed <= 40; ++seed) {
    gsl_rng_set(rng.get(), seed);
    std::vector<NoisyEvaluation> e;
    for (int i = 0; i < 6; ++i) {
      const std::size_t n = 4u << gsl_rng_uniform_int(rng.get(), 3);
      std::vector<double> v;
      for (std::size_t q = 0; q < n; ++q)
        v.push_back(25 + 4 * std::sin(3.0 * i) + gsl_ran_gaussian(rng.get(), 1.5));
      e.push_back({0.2 * i, v, sample_stats(v)});
    }
    const TargetSpec t{25.0, 0.3};
    const TargetSet s = target_set(e, t, seed % 2 == 0);
    const auto h = [&](const NoisyEvaluation& v) {
      return t_critical_two_sided(0.05, double(v.response.n - 1)) * std::hypot(v.response.se, t.se);
    };
    for (int g = 0; g <= 1000; ++g) {
      const double x = 1.0 * g / 1000;
      for (std::size_t i = 0; i + 1 < e.size(); ++i) {
        const NoisyEvaluation &a = e[i], &b = e[i + 1];
        if (x < a.x || x > b.x) continue;
        const double w = (x - a.x) / (b.x - a.x);
        const double m = (1 - w) * a.response.mean + w * b.response.mean - t.mean;
        const double margin = std::abs(m) - ((1 - w) * h(a) + w * h(b));
        if (std::abs(margin) < 1e-9) continue;  // at a boundary
        bool inside = false;
        for (const ValueInterval& v : s.pieces) inside = inside || (v.lo <= x && x <= v.hi);
        EXPECT_EQ(inside, margin < 0) << "seed " << seed << " x " << x << " margin " << margin;
      }
    }
  }
}

TEST(TargetSet, ASetReachingTheRangesEndIsOpen) {
  // 20 -> 30 with se 1; target 20.5 lies within k se of the lower end: the set starts at x = 0
  // and may go on below it.
  const TargetSet s = target_set({evaluation(0, 20, 1), evaluation(1, 30, 1)}, {20.5, 0.0}, false);
  EXPECT_EQ(s.shape, TargetSetShape::open);
  ASSERT_EQ(s.intervals.size(), 1u);
  EXPECT_TRUE(s.intervals[0].open_lo);
  EXPECT_FALSE(s.intervals[0].open_hi);
  EXPECT_NE(s.advice.find("widen the range past 0"), std::string::npos) << s.advice;
}

TEST(TargetSet, NoValueReachesAnUnreachableTarget) {
  const TargetSet s =
      target_set({evaluation(0, 20, 0.1), evaluation(1, 30, 0.1)}, {50.0, 0.0}, false);
  EXPECT_EQ(s.shape, TargetSetShape::empty);
  EXPECT_TRUE(s.intervals.empty());
}

TEST(TargetSet, AnswersAgreeWhenPointsAreCloseOrSetsOverlap) {
  TargetSet p, q;
  p.shape = q.shape = TargetSetShape::point;
  p.x = 0.5;
  p.u = 0.03;
  q.x = 0.6;
  q.u = 0.04;  // 0.1 apart, 2 hypot(u) = 0.1
  EXPECT_TRUE(answers_agree(p, q));
  q.x = 0.61;
  EXPECT_FALSE(answers_agree(p, q));
  p.intervals = {{0.45, 0.55, false, false}};
  TargetSet set;
  set.shape = TargetSetShape::not_monotonic;
  set.intervals = {{0.1, 0.2, false, false}, {0.7, 0.8, false, true}};
  EXPECT_FALSE(answers_agree(p, set));
  set.intervals[1].lo = 0.5;
  EXPECT_TRUE(answers_agree(p, set));
  EXPECT_TRUE(answers_agree(set, p));
}

TEST(TargetSet, RejectsTooFewEvaluations) {
  EXPECT_THROW(target_set({evaluation(0, 20, 1)}, {20.0, 0.0}, false), std::invalid_argument);
  EXPECT_THROW(target_set({evaluation(0, 20, 1), evaluation(0, 21, 1)}, {20.0, 0.0}, false),
               std::invalid_argument);
}

}  // namespace
}  // namespace repose::study
