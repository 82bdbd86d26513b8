// Root finding on a noisy response: the parameter value x in [lo, hi] whose mean simulated
// response equals a target, where every evaluation is a set of replicate simulations (their mean
// and its 95 % interval).
//
// Method: safeguarded false position on replicate means. Both ends are evaluated first; the
// target must lie between their means, else the range cannot reach it and nothing is invented.
// Every evaluation starts with `replicates` simulations; while the target lies inside the 95 %
// interval of the mean (the side is not known, however near the mean is), the replicates are
// doubled, up to max_replicates. Each step evaluates the secant root of the bracket,
// kept at least 15 % of the bracket away from either end (so the bracket shrinks geometrically even
// where the response is curved), and replaces the end whose mean lies on the same side of the
// target. It stops when
//   - converged: the mean at the candidate lies within `tolerance` of the target;
//   - noise-limited: the two ends' means no longer differ significantly, |m_b - m_a| <= h_d
//     (difference_half_width, target_set.hpp), so no evaluation with this many replicates could
//     tell candidates between them apart; the secant root of the final bracket is evaluated once
//     more;
//   - out of evaluations (max_evaluations, the first two included).
//
// However it stopped, the answer comes from every evaluation together (target_set.hpp): the set
// of values consistent with the target at 95 %, the trend test and the reversals. It is a point,
// the candidate x with the standard uncertainty u of that set (which carries the slope's
// uncertainty: a flat slope gives a wide set), only when the response rises or falls
// significantly, turns nowhere, crosses the target once and the set is one interval inside the
// range; otherwise the set is the answer and x_se is infinite.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "study/stats/target_set.hpp"

namespace repose::study {

// Evaluates each x of a batch (the two ends come as one batch, so they can run in parallel):
// the responses of replicates first .. first + count - 1 at each x. With `paired`, replicate q
// has the same seed at every x.
using NoisyEvaluator = std::function<std::vector<std::vector<double>>(
    const std::vector<double>& xs, std::size_t first, std::size_t count)>;

struct NoisyRootOptions {
  double target = 0;
  double target_se = 0;  // standard error of the target (the measurements' sd / sqrt(n))
  double tolerance = 0.25;
  std::size_t max_evaluations = 10;  // distinct values evaluated, the two ends included
  std::size_t replicates = 3;        // per evaluation, at first (>= 2)
  std::size_t max_replicates = 12;   // per evaluation, after doubling
  double resolution = 0;  // > 0: candidates are rounded to multiples of it (readable values)
  bool paired = false;    // replicate q has the same seed at every x (common random numbers)
  // Called after every batch with the evaluation so far (all its replicates); settled: no more
  // replicates will be added to it (the mean and n the final table shows).
  std::function<void(const NoisyEvaluation&, bool settled)> on_evaluation;
};

enum class NoisyRootStatus { converged, noise_limited, max_evaluations, out_of_range };
const char* to_string(NoisyRootStatus status);

struct NoisyRootResult {
  NoisyRootStatus status = NoisyRootStatus::out_of_range;
  std::string message;  // what happened, in a sentence
  double x = 0;         // the last candidate, or the point answer (not set when out of range)
  double x_se = 0;      // its standard uncertainty; infinite unless set.is_point()
  double slope = 0;     // response per unit x over every evaluation (set.trend)
  double bracket_lo = 0, bracket_hi = 0;
  TargetSet set;                             // the values consistent with the target
  std::optional<NoisyEvaluation> at_answer;  // the evaluation at x, when x was evaluated
  std::vector<NoisyEvaluation> evaluations;  // every evaluation, in order
  std::size_t simulations = 0;               // sum of the replicates of every evaluation
};

// Requires lo < hi. Throws std::invalid_argument on bad options.
NoisyRootResult find_noisy_root(double lo, double hi, const NoisyEvaluator& evaluate,
                                const NoisyRootOptions& options);

}  // namespace repose::study
