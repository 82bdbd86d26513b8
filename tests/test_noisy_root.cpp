// The noisy root finder on cheap synthetic responses whose root is known: y = a + b x + noise.
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "study/stats/noisy_root.hpp"

namespace repose::study {
namespace {

struct Synthetic {
  double a = 20, b = 15;  // response 20 + 15 x; root of 27.5 at x = 0.5
  double sd = 2.0;        // noise of one simulation
  double shared = 0.0;    // sd of a per-replicate offset shared by every x (common seeds)
  std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng{gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free};
  std::vector<double> offsets;
  std::size_t calls = 0;

  explicit Synthetic(unsigned long seed) { gsl_rng_set(rng.get(), seed); }
  double offset(std::size_t q) {
    while (offsets.size() <= q) offsets.push_back(gsl_ran_gaussian(rng.get(), shared));
    return offsets[q];
  }
  NoisyEvaluator evaluator() {
    return [this](const std::vector<double>& xs, std::size_t first, std::size_t count) {
      ++calls;
      std::vector<std::vector<double>> out;
      for (double x : xs) {
        std::vector<double> v;
        for (std::size_t q = first; q < first + count; ++q)
          v.push_back(a + b * x + offset(q) + gsl_ran_gaussian(rng.get(), sd));
        out.push_back(v);
      }
      return out;
    };
  }
};

NoisyRootOptions options() {
  NoisyRootOptions o;
  o.target = 27.5;
  o.tolerance = 0.3;
  o.max_evaluations = 12;
  o.replicates = 4;
  o.max_replicates = 16;
  return o;
}

TEST(NoisyRoot, ConvergesWithinItsStatedUncertaintyOverManySeeds) {
  // A monotone line over 300 seeds: nearly every answer is a point, and its stated uncertainty
  // is honest: the answer lies within 2 u of the true root in at least 95 % of them (u is the
  // conservative one of target_set.hpp, x +- k u covering the consistent interval), the root
  // mean square of (x - root) / u is below 1, and the uncertainties are small (the noise allows
  // better than 0.1 in x).
  const double root = 0.5;
  int within = 0, points = 0;
  std::vector<double> uncertainties;
  double z2 = 0;  // sum of squared standardised errors
  for (unsigned long seed = 1; seed <= 300; ++seed) {
    Synthetic s(seed);
    const NoisyRootResult r = find_noisy_root(0.0, 1.0, s.evaluator(), options());
    ASSERT_NE(r.status, NoisyRootStatus::out_of_range) << seed;
    std::size_t n = 0;
    for (const NoisyEvaluation& e : r.evaluations) n += e.values.size();
    EXPECT_EQ(n, r.simulations);
    if (!r.set.is_point()) {
      EXPECT_TRUE(std::isinf(r.x_se)) << seed;
      continue;
    }
    ++points;
    EXPECT_GT(r.x_se, 0.0);
    EXPECT_EQ(r.x, r.set.x);
    if (std::abs(r.x - root) <= 2 * r.x_se) ++within;
    z2 += std::pow((r.x - root) / r.x_se, 2);
    uncertainties.push_back(r.x_se);
  }
  EXPECT_GE(points, 285) << "point answers: " << points << " of 300";
  const double rms_z = std::sqrt(z2 / points);
  EXPECT_GT(rms_z, 0.2);
  EXPECT_LT(rms_z, 1.0);
  std::sort(uncertainties.begin(), uncertainties.end());
  EXPECT_GE(within, points * 95 / 100) << "coverage of +-2u: " << within << " of " << points;
  EXPECT_LT(uncertainties[uncertainties.size() / 2], 0.1);
}

TEST(NoisyRoot, CommonSeedsAreUsedForTheDifference) {
  // A large offset shared by every x (sd 5, as the same packing would give) with little
  // independent noise: the paired difference sees through it, so the bracket keeps shrinking,
  // the paired trend test finds the slope and the answer is a point near this seed set's root.
  int points = 0, ranged = 0;
  for (unsigned long seed = 1; seed <= 50; ++seed) {
    Synthetic s(seed);
    s.sd = 0.3;
    s.shared = 5.0;
    NoisyRootOptions o = options();
    o.paired = true;
    const NoisyRootResult r = find_noisy_root(0.0, 1.0, s.evaluator(), o);
    if (r.status == NoisyRootStatus::out_of_range) continue;  // the shared offset moved it out
    ++ranged;
    EXPECT_TRUE(r.set.trend.significant) << seed;
    if (!r.set.is_point()) continue;
    ++points;
    // The root of this seed set's mean line, 20 + 15 x + (mean offset of the n replicates).
    const std::size_t n = r.at_answer ? r.at_answer->response.n : o.max_replicates;
    double offset = 0;
    for (std::size_t q = 0; q < n; ++q) offset += s.offset(q) / static_cast<double>(n);
    const double root = (27.5 - 20 - offset) / 15;
    EXPECT_LE(std::abs(r.x - root), 2 * r.x_se) << seed << ": " << r.x << " +- " << r.x_se;
  }
  EXPECT_GE(points, ranged * 8 / 10) << points << " points of " << ranged;
}

TEST(NoisyRoot, FlatResponseGivesASetNeverAPoint) {
  // y = 27 + noise (sd 2) whatever x, target 27: every value is consistent. Over 100 seeds the
  // answer is never a point: the slope is not significant (or the set reaches an end), and the
  // set, with advice, is reported instead.
  int points = 0, flat = 0, ranged = 0;
  for (unsigned long seed = 1; seed <= 100; ++seed) {
    Synthetic s(seed);
    s.a = 27;
    s.b = 0;
    NoisyRootOptions o = options();
    o.target = 27;
    const NoisyRootResult r = find_noisy_root(0.0, 1.0, s.evaluator(), o);
    if (r.status == NoisyRootStatus::out_of_range) continue;
    ++ranged;
    if (r.set.is_point()) {
      ++points;
      continue;
    }
    if (r.set.shape == TargetSetShape::flat) ++flat;
    EXPECT_TRUE(std::isinf(r.x_se));
    EXPECT_FALSE(r.set.intervals.empty());
    EXPECT_FALSE(r.set.advice.empty());
  }
  EXPECT_LE(points, 2);
  EXPECT_GE(flat, ranged * 8 / 10) << flat << " flat of " << ranged;
}

TEST(NoisyRoot, AKneeWithAFlatTailGivesASetOverTheTail) {
  // The quick calibration's shape: y = 25 + 7 min(x / 0.3, 1) (a rise, then flat at 32) with
  // noise sd 2.3, target 31.5: the tail (0.3 .. 1) is within the noise of the target at n = 4..16,
  // so the answer is mostly a set that reaches the range's end, not the point of one lucky mean.
  int points = 0, ranged = 0;
  for (unsigned long seed = 1; seed <= 100; ++seed) {
    Synthetic s(seed);
    s.sd = 2.3;
    NoisyRootOptions o = options();
    o.target = 31.5;
    o.paired = false;
    const NoisyEvaluator knee = [&](const std::vector<double>& xs, std::size_t first,
                                    std::size_t count) {
      std::vector<std::vector<double>> out;
      for (double x : xs) {
        std::vector<double> v;
        for (std::size_t q = first; q < first + count; ++q)
          v.push_back(25 + 7 * std::min(x / 0.3, 1.0) + gsl_ran_gaussian(s.rng.get(), s.sd));
        out.push_back(v);
      }
      return out;
    };
    const NoisyRootResult r = find_noisy_root(0.0, 1.0, knee, o);
    if (r.status == NoisyRootStatus::out_of_range) continue;
    ++ranged;
    if (r.set.is_point()) ++points;
  }
  // Measured 16 of 81: where the search leaves the tail's start unevaluated and chance
  // exclusions bracket a tail value, the interpolation between evaluations cannot see the
  // flatness (the sweep, with its fixed points, does; README "Calibration").
  EXPECT_LE(points, ranged / 4) << points << " points of " << ranged;
}

TEST(NoisyRoot, RefusesATargetOutsideTheRange) {
  Synthetic s(7);
  NoisyRootOptions o = options();
  o.target = 50;  // the response ends at 35
  const NoisyRootResult r = find_noisy_root(0.0, 1.0, s.evaluator(), o);
  EXPECT_EQ(r.status, NoisyRootStatus::out_of_range);
  EXPECT_NE(r.message.find("outside what the range reaches"), std::string::npos) << r.message;
  EXPECT_FALSE(r.at_answer.has_value());
  EXPECT_EQ(r.evaluations.size(), 2u);  // only the ends were simulated
}

TEST(NoisyRoot, NoiseLimitedWhenTheNoiseHidesTheSlopeAndTheAnswerIsTheWholeRange) {
  // Response 20 + x (20 .. 21 over the range) with replicate noise +-2 alternating, the same at
  // every x: each end's mean is exact but its 95 % half-width is t(3) sd / 2 = 3.18 * 2.31 / 2
  // = 3.67, so the ends' means (1 apart) do not differ significantly, |21 - 20| <= hypot(3.67,
  // 3.67). The target 20.5 lies between them but 0.5 from each, more than the tolerance: the
  // finder must stop at once, interpolate the secant root 0.5 and evaluate it once more. The
  // answer is no point: the slope 1 is not significant and every value is consistent.
  const NoisyEvaluator flat = [](const std::vector<double>& xs, std::size_t first,
                                 std::size_t count) {
    std::vector<std::vector<double>> out;
    for (double x : xs) {
      std::vector<double> v;
      for (std::size_t q = first; q < first + count; ++q) v.push_back(20 + x + (q % 2 ? -2 : 2));
      out.push_back(v);
    }
    return out;
  };
  NoisyRootOptions o = options();
  o.target = 20.5;
  o.tolerance = 0.01;
  o.max_replicates = 4;
  const NoisyRootResult r = find_noisy_root(0.0, 1.0, flat, o);
  ASSERT_EQ(r.status, NoisyRootStatus::noise_limited) << r.message;
  ASSERT_EQ(r.evaluations.size(), 3u);  // the two ends, then the interpolated root
  EXPECT_EQ(r.evaluations[2].x, 0.5);
  EXPECT_EQ(r.x, 0.5);
  ASSERT_TRUE(r.at_answer.has_value());
  EXPECT_DOUBLE_EQ(r.at_answer->response.mean, 20.5);
  EXPECT_EQ(r.set.shape, TargetSetShape::flat);
  EXPECT_TRUE(std::isinf(r.x_se));
  ASSERT_EQ(r.set.intervals.size(), 1u);
  EXPECT_EQ(r.set.intervals[0].lo, 0.0);
  EXPECT_EQ(r.set.intervals[0].hi, 1.0);
  EXPECT_EQ(r.simulations, 12u);     // four replicates each, never doubled (max_replicates = 4)
  EXPECT_NEAR(r.slope, 1.0, 1e-12);  // every replicate's line through the three x has slope 1
  EXPECT_EQ(r.bracket_lo, 0.0);
  EXPECT_EQ(r.bracket_hi, 1.0);
  EXPECT_EQ(r.message.rfind("noise-limited: the bracket [0, 1] is so narrow that its ends' means "
                            "do not differ significantly; interpolated to 0.5",
                            0),
            0u)
      << r.message;
}

TEST(NoisyRoot, DoublesReplicatesWhileUndecided) {
  Synthetic s(11);
  NoisyRootOptions o = options();
  o.max_replicates = 32;
  const NoisyRootResult r = find_noisy_root(0.0, 1.0, s.evaluator(), o);
  for (const NoisyEvaluation& e : r.evaluations) {
    const std::size_t n = e.values.size();
    EXPECT_TRUE(n == 4 || n == 8 || n == 16 || n == 32) << n;
    if (n > 4) {
      // Doubled only because the smaller sample's interval held the target (however near the
      // mean was: one mean within the tolerance with a wide interval is no answer).
      const SampleStats half = sample_stats(
          std::vector<double>(e.values.begin(), e.values.begin() + static_cast<long>(n / 2)));
      EXPECT_LE(std::abs(half.mean - o.target), half.half_width);
    }
  }
}

TEST(NoisyRoot, RejectsBadOptions) {
  Synthetic s(1);
  NoisyRootOptions o = options();
  EXPECT_THROW(find_noisy_root(1.0, 0.0, s.evaluator(), o), std::invalid_argument);
  o.replicates = 1;
  EXPECT_THROW(find_noisy_root(0.0, 1.0, s.evaluator(), o), std::invalid_argument);
}

}  // namespace
}  // namespace repose::study
