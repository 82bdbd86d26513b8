// The set of parameter values consistent with a target, from noisy evaluations of a response
// along one parameter x (each evaluation: replicate simulations, their mean and its interval).
//
// Model: the response between two neighbouring evaluations a, b is the straight line through
// their means, m(w) = (1 - w) m_a + w m_b at x = x_a + w (x_b - x_a), w in [0, 1]. At an
// evaluation the miss m_i - T has the 95 % half-width h_i = t(0.975, n_i - 1) sqrt(se_i^2 +
// se_T^2) (se_T the target's standard error); between two evaluations it is interpolated
// linearly, h(w) = (1 - w) h_a + w h_b. A value x is consistent with the target at 95 % when
// |m(w) - T| <= h(w): graphically, the target lies between the lines joining the tops and the
// bottoms of neighbouring 95 % bars (widened by the target's uncertainty). The linear h(w) is
// the half-width of the interpolated mean when the two means' errors are fully correlated (the
// largest it can be, whatever common seeds do): no gap opens between two consistent evaluations,
// and the set holds whatever the correlation. On each segment it is one interval or none
// (solved exactly); the set is the union over the segments: one interval, several, or none. It
// carries the uncertainty of the slope: where the line through a and b is flat against the
// bars, the set is wide (or the whole segment), never a sharp point.
//
// Trend test: the slope of the response over every evaluation and its 95 % interval. Paired
// (common seeds): the least-squares slope of each replicate q over the evaluations (the
// replicates every evaluation has), their mean and t(0.975, Q - 1) sd / sqrt(Q) over the Q
// replicates; this removes the noise the replicates share and includes any curvature.
// Unpaired: the weighted (1 / se^2) least-squares slope, its standard error scaled by the
// residual chi^2 / (N - 2) when that exceeds 1, with t(0.975, min n - 1).
// Reversal (a sign change): two neighbouring differences m_{i+1} - m_i, each significant at 95 %
// (difference_half_width), of opposite signs, with only non-significant ones between them.
//
// The shape, in this order: empty; not monotonic (a reversal: the set is the pieces); flat (the
// slope's interval includes zero: the pieces); otherwise the response is taken as monotone and
// the set is one interval, the hull of the pieces (between two consistent values a monotone
// response is consistent too; a bar that just misses the target among clustered evaluations is
// noise, not a second root); open when that interval reaches an end of the evaluated range, where
// it could go on beyond; else a point (several crossings of the means inside it are wiggles
// within the noise: the point is their middle, or point_x). Its standard uncertainty is the larger
// distance from the point to the interval's ends over k = t(0.975, min(n_a, n_b) - 1) of the
// segment holding it, so x +- k u covers the interval.
// Otherwise the set itself is the answer, with advice.
#pragma once

#include <string>
#include <vector>

#include "study/stats/measurements.hpp"

namespace repose::study {

struct NoisyEvaluation {
  double x = 0;
  std::vector<double> values;  // the replicates' responses, in replicate (seed) order
  SampleStats response;        // of values
};

// The 95 % half-width of the difference of two evaluations' means. With common random numbers
// (paired: values[q] has the same seed in both) it is t sd(b_q - a_q) / sqrt(n) over the
// replicates both have, which removes the noise they share; otherwise sqrt(h_a^2 + h_b^2).
double difference_half_width(const NoisyEvaluation& a, const NoisyEvaluation& b, bool paired);

struct TargetSpec {
  double mean = 0;
  double se = 0;  // standard error of the target (the measurements' sd / sqrt(n)); 0: exact
};

struct ValueInterval {
  double lo = 0, hi = 0;
  bool open_lo = false, open_hi = false;  // reaches the evaluated range's end: may go on beyond
};

struct TrendTest {
  double slope = 0;       // response per unit x
  double slope_se = 0;    // its standard error
  double half_width = 0;  // of its 95 % interval
  double dof = 0;
  bool significant = false;  // the interval excludes zero
};

enum class TargetSetShape {
  point,          // one value with a finite uncertainty
  flat,           // the slope's interval includes zero
  not_monotonic,  // a significant reversal, or the means cross the target more than once
  open,           // one interval reaching an end of the evaluated range
  empty           // no value of the range is consistent with the target
};
const char* to_string(TargetSetShape shape);

struct TargetSet {
  TargetSetShape shape = TargetSetShape::empty;
  std::vector<ValueInterval> pieces;     // where |m(x) - T| <= h(x), in increasing x
  std::vector<ValueInterval> intervals;  // the answer's set: the hull of the pieces when the
                                         // response is monotone (below), else the pieces
  TrendTest trend;
  std::vector<double> crossings;  // where the interpolated means equal the target
  std::vector<double> reversals;  // x of the evaluations at which a significant reversal turns
  double x = 0, u = 0;            // the point and its standard uncertainty (shape point)
  std::string description;        // the set and why it is (not) a point, in a sentence or two
  std::string advice;             // what to do when it is not a point
  bool paired = false;            // the evaluations were paired by seed
  bool is_point() const { return shape == TargetSetShape::point; }
};

// evaluations: at least two distinct x (repeated x: the one with the most replicates is kept),
// each with at least two replicates. point_x: when the answer is a point, use this value (an
// evaluated x near the target) instead of the interpolated crossing; it must lie in the interval.
// Throws std::invalid_argument otherwise.
TargetSet target_set(std::vector<NoisyEvaluation> evaluations, const TargetSpec& target,
                     bool paired, const double* point_x = nullptr);

// "[0.1, 0.35] and [0.6, 0.8 or above]": the intervals in words, with digits significant to the
// range's width.
std::string intervals_text(const std::vector<ValueInterval>& intervals);

// Whether two answers agree: two points within 2 combined standard uncertainties; otherwise the
// sets (a point's set being its interval) overlap.
bool answers_agree(const TargetSet& a, const TargetSet& b);

}  // namespace repose::study
