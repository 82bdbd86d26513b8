#include "study/stats/noisy_root.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "study/common/number_text.hpp"

namespace repose::study {

const char* to_string(NoisyRootStatus status) {
  switch (status) {
    case NoisyRootStatus::converged:
      return "converged";
    case NoisyRootStatus::noise_limited:
      return "noise-limited";
    case NoisyRootStatus::max_evaluations:
      return "out of evaluations";
    case NoisyRootStatus::out_of_range:
      return "out of range";
  }
  return "?";
}

namespace {

// "34.2 +- 0.61 (n = 3) at 0.45": an evaluation's mean, its 95 % half-width, replicates, x.
std::string describe(const NoisyEvaluation& e) {
  return significant_digits_text(e.response.mean, 4) + " +- " +
         significant_digits_text(e.response.half_width, 3) +
         " (n = " + std::to_string(e.response.n) + ") at " + significant_digits_text(e.x, 6);
}

void check_options(double lo, double hi, const NoisyRootOptions& o) {
  if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi)) {
    throw std::invalid_argument("the range needs min < max");
  }
  if (!(o.tolerance >= 0) || o.max_evaluations < 3 || !(o.target_se >= 0) || o.replicates < 2 ||
      o.max_replicates < o.replicates) {
    throw std::invalid_argument(
        "tolerance >= 0, target_se >= 0, max_evaluations >= 3 and 2 <= replicates <= "
        "max_replicates");
  }
}

}  // namespace

namespace {

// One search (the method in noisy_root.hpp): the range, the evaluator, the options and the result
// that collects every evaluation as it is made.
class NoisyRootSearch {
 public:
  NoisyRootSearch(double lo, double hi, const NoisyEvaluator& evaluate, const NoisyRootOptions& o)
      : lo_(lo), hi_(hi), evaluate_(evaluate), o_(o) {}

  NoisyRootResult run() {
    search();
    if (r_.evaluations.size() >= 2) answer_from_every_evaluation();
    return r_;
  }

 private:
  void search() {
    const std::vector<NoisyEvaluation> ends = evaluate({lo_, hi_});
    NoisyEvaluation a = ends[0], b = ends[1];
    r_.bracket_lo = lo_;
    r_.bracket_hi = hi_;
    r_.slope = (b.response.mean - a.response.mean) / (b.x - a.x);
    if (miss(a) * miss(b) > 0) {
      r_.message = out_of_range_message(a, b);
      return;
    }
    for (const NoisyEvaluation* e : {&a, &b}) {
      if (std::abs(miss(*e)) <= o_.tolerance) {
        converge(*e, "converged at an end of the range: " + describe(*e));
        return;
      }
    }
    narrow_bracket(a, b);
  }

  // The set of values consistent with the target from every evaluation (target_set.hpp); the
  // candidate is the answer only when that set is a point.
  void answer_from_every_evaluation() {
    const bool has_candidate = r_.at_answer.has_value();
    r_.set = target_set(r_.evaluations, {o_.target, o_.target_se}, o_.paired,
                        has_candidate ? &r_.x : nullptr);
    r_.slope = r_.set.trend.slope;
    if (r_.status == NoisyRootStatus::out_of_range) return;
    if (r_.set.is_point()) {
      if (r_.set.x != r_.x) r_.at_answer.reset();  // the crossing, not an evaluated value
      r_.x = r_.set.x;
      r_.x_se = r_.set.u;
    } else {
      r_.x_se = INFINITY;
    }
  }

  double miss(const NoisyEvaluation& e) const { return e.response.mean - o_.target; }

  // Evaluates xs with the initial replicates (one batch), then doubles them where the side of the
  // target is not known yet.
  std::vector<NoisyEvaluation> evaluate(const std::vector<double>& xs) {
    const std::vector<std::vector<double>> first = evaluate_(xs, 0, o_.replicates);
    if (first.size() != xs.size()) throw std::logic_error("the evaluator returned a wrong count");
    std::vector<NoisyEvaluation> out;
    for (std::size_t i = 0; i < xs.size(); ++i) {
      NoisyEvaluation e{xs[i], first[i], {}};
      add_replicates_until_the_side_is_known(e);
      out.push_back(e);
      r_.evaluations.push_back(e);
      r_.simulations += e.values.size();
    }
    return out;
  }

  void add_replicates_until_the_side_is_known(NoisyEvaluation& e) {
    for (;;) {
      if (e.values.size() < 2) throw std::invalid_argument("an evaluation needs two replicates");
      e.response = sample_stats(e.values);
      const double distance = std::abs(miss(e));
      const std::size_t n = e.values.size();
      const bool settled = distance > e.response.half_width || n >= o_.max_replicates;
      if (o_.on_evaluation) o_.on_evaluation(e, settled);
      if (settled) return;
      const std::size_t more = std::min(n, o_.max_replicates - n);
      const std::vector<double> added = evaluate_({e.x}, n, more).at(0);
      e.values.insert(e.values.end(), added.begin(), added.end());
    }
  }

  // Each step evaluates the safeguarded secant root and keeps the end on the other side of the
  // target, until converged, noise-limited or out of evaluations.
  void narrow_bracket(NoisyEvaluation a, NoisyEvaluation b) {
    for (;;) {
      const double w = b.x - a.x;
      const double slope = (b.response.mean - a.response.mean) / w;
      r_.slope = slope;
      r_.bracket_lo = a.x;
      r_.bracket_hi = b.x;
      const bool noise_limited =
          std::abs(b.response.mean - a.response.mean) <= difference_half_width(a, b, o_.paired);
      if (noise_limited || r_.evaluations.size() + 1 >= o_.max_evaluations) {
        interpolate_final_bracket(a, b, noise_limited);
        return;
      }
      double c = a.x + (o_.target - a.response.mean) / slope;
      c = to_resolution(std::clamp(c, a.x + 0.15 * w, b.x - 0.15 * w));
      const NoisyEvaluation e = evaluate({c})[0];
      if (std::abs(miss(e)) <= o_.tolerance) {
        converge(e, "converged: the mean " + significant_digits_text(e.response.mean, 4) + " at " +
                        significant_digits_text(c, 6) + " is within " +
                        significant_digits_text(o_.tolerance, 3) + " of the target " +
                        significant_digits_text(o_.target, 4));
        return;
      }
      if (miss(e) * miss(a) > 0)
        a = e;
      else
        b = e;
    }
  }

  // The secant root of the final bracket, evaluated once more.
  void interpolate_final_bracket(const NoisyEvaluation& a, const NoisyEvaluation& b,
                                 bool noise_limited) {
    const double w = b.x - a.x;
    const double wa = (o_.target - a.response.mean) / (b.response.mean - a.response.mean);
    const double x = to_resolution(a.x + wa * w);
    const NoisyEvaluation e = evaluate({x})[0];
    set_answer(e);
    r_.status = noise_limited ? NoisyRootStatus::noise_limited : NoisyRootStatus::max_evaluations;
    r_.message = std::string(to_string(r_.status)) + ": the bracket [" +
                 significant_digits_text(a.x, 6) + ", " + significant_digits_text(b.x, 6) +
                 "] is " +
                 (noise_limited ? "so narrow that its ends' means do not differ significantly"
                                : "what the evaluation budget left") +
                 "; interpolated to " + significant_digits_text(x, 6) +
                 ", where the evaluation gives " + describe(e);
  }

  void converge(const NoisyEvaluation& e, std::string message) {
    r_.status = NoisyRootStatus::converged;
    set_answer(e);
    r_.message = std::move(message);
  }

  // The candidate at an evaluated x (answer_from_every_evaluation decides whether it is one).
  void set_answer(const NoisyEvaluation& e) {
    r_.x = e.x;
    r_.at_answer = e;
  }

  // Printed with the decimals of the resolution and read back: the shortest text of the result is
  // that decimal.
  double to_resolution(double x) const {
    if (o_.resolution <= 0) return x;
    const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(o_.resolution))));
    return std::clamp(std::strtod(decimals_text(x, decimals).c_str(), nullptr), lo_, hi_);
  }

  std::string out_of_range_message(const NoisyEvaluation& a, const NoisyEvaluation& b) const {
    const NoisyEvaluation& near = std::abs(miss(a)) < std::abs(miss(b)) ? a : b;
    return "the target " + significant_digits_text(o_.target, 4) +
           " is outside what the range reaches: " + describe(a) + ", " + describe(b) +
           (std::abs(miss(near)) <= near.response.half_width
                ? " (it lies inside the interval of the nearer end: widen the range a "
                  "little, or add replicates)"
                : "; widen the range or check the other parameters");
  }

  double lo_, hi_;
  const NoisyEvaluator& evaluate_;
  const NoisyRootOptions& o_;
  NoisyRootResult r_;
};

}  // namespace

NoisyRootResult find_noisy_root(double lo, double hi, const NoisyEvaluator& evaluate,
                                const NoisyRootOptions& o) {
  check_options(lo, hi, o);
  return NoisyRootSearch(lo, hi, evaluate, o).run();
}

}  // namespace repose::study
