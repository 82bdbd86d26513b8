#include "study/stats/target_set.hpp"

#include <gsl/gsl_fit.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "study/common/number_text.hpp"
#include "study/stats/f_distribution.hpp"

namespace repose::study {

const char* to_string(TargetSetShape shape) {
  switch (shape) {
    case TargetSetShape::point:
      return "point";
    case TargetSetShape::flat:
      return "flat";
    case TargetSetShape::not_monotonic:
      return "not monotonic";
    case TargetSetShape::open:
      return "open";
    case TargetSetShape::empty:
      return "empty";
  }
  return "?";
}

double difference_half_width(const NoisyEvaluation& a, const NoisyEvaluation& b, bool paired) {
  const std::size_t n = std::min(a.values.size(), b.values.size());
  if (paired && n >= 2) {
    std::vector<double> d;
    for (std::size_t q = 0; q < n; ++q) d.push_back(b.values[q] - a.values[q]);
    return sample_stats(d).half_width;
  }
  return std::hypot(a.response.half_width, b.response.half_width);
}

namespace {

double t95(std::size_t n) {
  return t_critical_two_sided(0.05, static_cast<double>(n - 1));
}

// Sorted by x; of repeated x the evaluation with the most replicates.
std::vector<NoisyEvaluation> prepared(std::vector<NoisyEvaluation> e) {
  std::stable_sort(e.begin(), e.end(),
                   [](const NoisyEvaluation& l, const NoisyEvaluation& r) { return l.x < r.x; });
  std::vector<NoisyEvaluation> out;
  for (NoisyEvaluation& v : e) {
    if (v.values.size() < 2) throw std::invalid_argument("an evaluation needs two replicates");
    v.response = sample_stats(v.values);
    if (!out.empty() && out.back().x == v.x) {
      if (v.values.size() > out.back().values.size()) out.back() = std::move(v);
    } else {
      out.push_back(std::move(v));
    }
  }
  if (out.size() < 2) throw std::invalid_argument("a target set needs two distinct values");
  return out;
}

// The 95 % half-width of the miss m_i - T at an evaluation: t(0.975, n - 1) sqrt(se_i^2 + se_T^2).
double miss_half_width(const NoisyEvaluation& e, const TargetSpec& t) {
  return t95(e.values.size()) * std::hypot(e.response.se, t.se);
}

// The w in [0, 1] where c + s w <= 0: [lo, hi], or lo > hi when none.
std::pair<double, double> linear_nonpositive(double c, double s) {
  if (s == 0) return c <= 0 ? std::pair{0.0, 1.0} : std::pair{1.0, 0.0};
  const double r = -c / s;
  return s > 0 ? std::pair{0.0, std::min(1.0, r)} : std::pair{std::max(0.0, r), 1.0};
}

double at(const NoisyEvaluation& a, const NoisyEvaluation& b, double w) {
  return w <= 0 ? a.x : w >= 1 ? b.x : a.x + w * (b.x - a.x);
}

// The consistent part of the segment a-b, |d(w)| <= h(w) with d and h linear in w (the model in
// target_set.hpp): two linear inequalities, one interval or none. Appended to `out`, merged with
// the previous interval where they touch.
void segment_set(const NoisyEvaluation& a, const NoisyEvaluation& b, const TargetSpec& t,
                 std::vector<ValueInterval>& out) {
  const double d0 = a.response.mean - t.mean, dd = b.response.mean - a.response.mean;
  const double h0 = miss_half_width(a, t), dh = miss_half_width(b, t) - h0;
  const auto [lo1, hi1] = linear_nonpositive(d0 - h0, dd - dh);    // d(w) <= h(w)
  const auto [lo2, hi2] = linear_nonpositive(-d0 - h0, -dd - dh);  // -d(w) <= h(w)
  const double w0 = std::max(lo1, lo2), w1 = std::min(hi1, hi2);
  if (w0 > w1) return;
  const double lo = at(a, b, w0), hi = at(a, b, w1);
  if (!out.empty() && out.back().hi >= lo)
    out.back().hi = std::max(out.back().hi, hi);
  else
    out.push_back({lo, hi, false, false});
}

// Where the interpolated means equal the target (each crossing once).
std::vector<double> mean_crossings(const std::vector<NoisyEvaluation>& e, double target) {
  std::vector<double> out;
  for (std::size_t i = 0; i + 1 < e.size(); ++i) {
    const double da = e[i].response.mean - target, db = e[i + 1].response.mean - target;
    if (da == 0) {
      out.push_back(e[i].x);
    } else if (da * db < 0) {
      out.push_back(e[i].x + da / (da - db) * (e[i + 1].x - e[i].x));
    }
  }
  if (e.back().response.mean == target) out.push_back(e.back().x);
  return out;
}

TrendTest paired_trend(const std::vector<NoisyEvaluation>& e, std::size_t q) {
  double xbar = 0;
  for (const NoisyEvaluation& v : e) xbar += v.x;
  xbar /= static_cast<double>(e.size());
  double sxx = 0;
  for (const NoisyEvaluation& v : e) sxx += (v.x - xbar) * (v.x - xbar);
  std::vector<double> slopes;
  for (std::size_t r = 0; r < q; ++r) {
    double sxy = 0;
    for (const NoisyEvaluation& v : e) sxy += (v.x - xbar) * v.values[r];
    slopes.push_back(sxy / sxx);
  }
  const SampleStats s = sample_stats(slopes);
  return {s.mean, s.se, s.half_width, static_cast<double>(q - 1), false};
}

TrendTest weighted_trend(const std::vector<NoisyEvaluation>& e) {
  std::vector<double> x, y, w;
  std::size_t n_min = e[0].values.size();
  for (const NoisyEvaluation& v : e) {
    x.push_back(v.x);
    y.push_back(v.response.mean);
    const double se = std::max(v.response.se, 1e-12 * (1.0 + std::abs(v.response.mean)));
    w.push_back(1.0 / (se * se));
    n_min = std::min(n_min, v.values.size());
  }
  double c0, c1, cov00, cov01, cov11, chisq;
  gsl_fit_wlinear(x.data(), 1, w.data(), 1, y.data(), 1, x.size(), &c0, &c1, &cov00, &cov01, &cov11,
                  &chisq);
  const double dof = static_cast<double>(e.size()) - 2;
  const double se = std::sqrt(cov11 * (dof > 0 ? std::max(1.0, chisq / dof) : 1.0));
  return {c1, se, t95(n_min) * se, static_cast<double>(n_min - 1), false};
}

// The trend test of target_set.hpp.
TrendTest trend_test(const std::vector<NoisyEvaluation>& e, bool paired) {
  std::size_t q = e[0].values.size();
  for (const NoisyEvaluation& v : e) q = std::min(q, v.values.size());
  TrendTest t = paired ? paired_trend(e, q) : weighted_trend(e);
  t.significant = std::abs(t.slope) > t.half_width;
  return t;
}

// Significant neighbouring differences of opposite signs: the x where each turn begins.
std::vector<double> reversals(const std::vector<NoisyEvaluation>& e, bool paired) {
  std::vector<double> out;
  int last = 0;
  for (std::size_t i = 0; i + 1 < e.size(); ++i) {
    const double d = e[i + 1].response.mean - e[i].response.mean;
    if (std::abs(d) <= difference_half_width(e[i], e[i + 1], paired)) continue;
    const int sign = d > 0 ? 1 : -1;
    if (last != 0 && sign != last) out.push_back(e[i].x);
    last = sign;
  }
  return out;
}

}  // namespace

std::string intervals_text(const std::vector<ValueInterval>& intervals) {
  if (intervals.empty()) return "none";
  std::string s;
  for (std::size_t i = 0; i < intervals.size(); ++i) {
    const ValueInterval& v = intervals[i];
    s += (i == 0 ? "" : i + 1 == intervals.size() ? " and " : ", ");
    s += "[" + significant_digits_text(v.lo, 3) + (v.open_lo ? " or below" : "") + ", " +
         significant_digits_text(v.hi, 3) + (v.open_hi ? " or above" : "") + "]";
  }
  return s;
}

bool answers_agree(const TargetSet& a, const TargetSet& b) {
  if (a.is_point() && b.is_point()) return std::abs(a.x - b.x) <= 2 * std::hypot(a.u, b.u);
  for (const ValueInterval& p : a.intervals) {
    for (const ValueInterval& q : b.intervals) {
      const double lo = std::max(p.open_lo ? -INFINITY : p.lo, q.open_lo ? -INFINITY : q.lo);
      const double hi = std::min(p.open_hi ? INFINITY : p.hi, q.open_hi ? INFINITY : q.hi);
      if (lo <= hi) return true;
    }
  }
  return false;
}

namespace {

std::string trend_text(const TrendTest& t) {
  return "slope " + significant_digits_text(t.slope, 3) + " +- " +
         significant_digits_text(t.half_width, 2) + " (95 %) per unit";
}

// The trend test over the evaluations inside the one interval and the nearest one outside it on
// each side: the response must change significantly there too, not only over the whole range.
TrendTest local_trend(const TargetSet& s, const std::vector<NoisyEvaluation>& e) {
  const ValueInterval& v = s.intervals[0];
  std::size_t first = 0, last = e.size() - 1;
  while (first + 1 < e.size() && e[first + 1].x < v.lo) ++first;
  while (last > 0 && e[last - 1].x > v.hi) --last;
  const std::vector<NoisyEvaluation> near(e.begin() + static_cast<long>(first),
                                          e.begin() + static_cast<long>(last) + 1);
  TrendTest t = trend_test(near, s.paired);
  return t;
}

// The shape (the rule in target_set.hpp) and the advice that goes with it.
void classify(TargetSet& s, const std::vector<NoisyEvaluation>& e) {
  const std::string lo = significant_digits_text(e.front().x, 3),
                    hi = significant_digits_text(e.back().x, 3);
  const std::string replicates = "or more replicates per value (max_replicates)";
  s.intervals = s.pieces;
  if (s.pieces.empty()) {
    s.shape = TargetSetShape::empty;
    s.advice = "no value in [" + lo + ", " + hi + "] gives the target: widen the range";
    return;
  }
  if (!s.reversals.empty()) {
    s.shape = TargetSetShape::not_monotonic;
    s.advice =
        "the response is not monotonic over [" + lo + ", " + hi + "] (it turns significantly at";
    for (double x : s.reversals) s.advice += " " + significant_digits_text(x, 3);
    s.advice += "): narrow the range to one side of the turn, " + replicates;
    return;
  }
  if (!s.trend.significant) {
    s.shape = TargetSetShape::flat;
    s.advice = "the response does not change significantly over [" + lo + ", " + hi + "] (" +
               trend_text(s.trend) +
               "): this test cannot tell these values apart. Use another test that is sensitive "
               "to the parameter, a narrower range where the response changes, " +
               replicates;
    return;
  }
  // Monotone: every value between two consistent ones is consistent too.
  s.intervals = {
      {s.pieces.front().lo, s.pieces.back().hi, s.pieces.front().open_lo, s.pieces.back().open_hi}};
  const ValueInterval& v = s.intervals[0];
  if (v.open_lo || v.open_hi) {
    s.shape = TargetSetShape::open;
    s.advice =
        "the consistent values reach the end of the range, where they may go on: widen "
        "the range past " +
        (v.open_lo ? lo : hi) + ", " + replicates;
  } else if (!local_trend(s, e).significant) {
    s.shape = TargetSetShape::flat;
    s.advice = "the response does not change significantly about the consistent values " +
               intervals_text(s.intervals) +
               " (the evaluations there and the nearest outside): it may be flat there and the "
               "set wider than it looks. Use another test, a narrower range, " +
               replicates;
  } else if (s.crossings.empty()) {
    s.shape = TargetSetShape::not_monotonic;
    s.advice =
        "the means come within the noise of the target without crossing it: add "
        "replicates or evaluate more values";
  } else {
    s.shape = TargetSetShape::point;
  }
}

// k of the segment holding x: t(0.975, min(n_a, n_b) - 1).
double coverage_factor_at(const std::vector<NoisyEvaluation>& e, double x) {
  std::size_t i = 0;
  while (i + 2 < e.size() && x > e[i + 1].x) ++i;
  return t95(std::min(e[i].values.size(), e[i + 1].values.size()));
}

}  // namespace

TargetSet target_set(std::vector<NoisyEvaluation> evaluations, const TargetSpec& target,
                     bool paired, const double* point_x) {
  if (!std::isfinite(target.mean) || !(target.se >= 0))
    throw std::invalid_argument("the target needs a finite mean and se >= 0");
  const std::vector<NoisyEvaluation> e = prepared(std::move(evaluations));
  TargetSet s;
  for (std::size_t i = 0; i + 1 < e.size(); ++i) segment_set(e[i], e[i + 1], target, s.pieces);
  s.crossings = mean_crossings(e, target.mean);
  for (ValueInterval& v : s.pieces) {
    v.open_lo = v.lo <= e.front().x;
    v.open_hi = v.hi >= e.back().x;
  }
  s.paired = paired;
  s.trend = trend_test(e, paired);
  s.reversals = reversals(e, paired);
  classify(s, e);
  s.description = "values consistent with the target " + significant_digits_text(target.mean, 4) +
                  " at 95 %: " + intervals_text(s.intervals) + "; " + trend_text(s.trend) +
                  (s.trend.significant ? "" : ", not significant");
  if (s.is_point()) {
    const ValueInterval& v = s.intervals[0];
    // Several crossings inside the one interval are wiggles within the noise: their middle.
    const double crossing = 0.5 * (s.crossings.front() + s.crossings.back());
    s.x = point_x && v.lo <= *point_x && *point_x <= v.hi ? *point_x : crossing;
    s.u = std::max(s.x - v.lo, v.hi - s.x) / coverage_factor_at(e, s.x);
  }
  return s;
}

}  // namespace repose::study
