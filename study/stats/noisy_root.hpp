// Root finding on a noisy response: the parameter value x in [lo, hi] whose mean simulated
// response equals a target, where every evaluation is a set of replicate simulations (their mean
// and its 95 % interval).
//
// Method: safeguarded false position on replicate means. Both ends are evaluated first; the
// target must lie between their means, else the range cannot reach it and nothing is invented.
// Every evaluation starts with `replicates` simulations; while the target lies inside the 95 %
// interval of the mean but farther than `tolerance` from it (the side is not known), the
// replicates are doubled, up to max_replicates. Each step evaluates the secant root of the bracket,
// kept at least 15 % of the bracket away from either end (so the bracket shrinks geometrically even
// where the response is curved), and replaces the end whose mean lies on the same side of the
// target. It stops when
//   - converged: the mean at the candidate lies within `tolerance` of the target;
//   - noise-limited: the two ends' means no longer differ significantly, |m_b - m_a| <= h_d, so
//     no evaluation with this many replicates could tell candidates between them apart; the
//     answer is the secant root of the final bracket, evaluated once more. h_d is the 95 %
//     half-width of the difference: with common random numbers (every evaluation has the same
//     replicate seeds, values[q] paired across evaluations) it is t sd(b_q - a_q) / sqrt(n) over
//     the replicates both have, which removes the noise they share; otherwise sqrt(h_a^2 + h_b^2);
//   - out of evaluations (max_evaluations, the first two included).
//
// Standard uncertainty of the answer x (first order, GUM-style): with m the mean simulated at x,
// se_m its standard error, se_T the target's and s the slope,
//   u_x = sqrt((m - T)^2 + se_m^2 + se_T^2) / |s|,
// the miss that remains plus the noise of both means, carried into x by the slope. The slope is
// the weighted (1 / se^2) least-squares line through every evaluation: the secant of a narrow
// bracket would carry the noise of both its ends.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "study/stats/measurements.hpp"

namespace repose::study {

struct NoisyEvaluation {
  double x = 0;
  std::vector<double> values;  // the replicates' responses, in replicate (seed) order
  SampleStats response;        // of values
};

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
};

enum class NoisyRootStatus { converged, noise_limited, max_evaluations, out_of_range };
const char* to_string(NoisyRootStatus status);

struct NoisyRootResult {
  NoisyRootStatus status = NoisyRootStatus::out_of_range;
  std::string message;  // what happened, in a sentence
  double x = 0;         // the answer (not set when out of range)
  double x_se = 0;      // its standard uncertainty
  double slope = 0;     // response per unit x, fitted through every evaluation
  double bracket_lo = 0, bracket_hi = 0;
  std::optional<NoisyEvaluation> at_answer;  // the evaluation at x
  std::vector<NoisyEvaluation> evaluations;  // every evaluation, in order
  std::size_t simulations = 0;               // sum of the replicates of every evaluation
};

// The 95 % half-width of the difference of two evaluations' means (see above).
double difference_half_width(const NoisyEvaluation& a, const NoisyEvaluation& b, bool paired);

// Requires lo < hi. Throws std::invalid_argument on bad options.
NoisyRootResult find_noisy_root(double lo, double hi, const NoisyEvaluator& evaluate,
                                const NoisyRootOptions& options);

}  // namespace repose::study
