#include "study/stats/noisy_root.hpp"

#include <gsl/gsl_fit.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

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

std::string describe(const NoisyEvaluation& e) {
  char text[128];
  std::snprintf(text, sizeof text, "%.4g +- %.3g (n = %zu) at %.6g", e.response.mean,
                e.response.half_width, e.response.n, e.x);
  return text;
}

}  // namespace

static double fitted_slope(const std::vector<NoisyEvaluation>& evaluations) {
  std::vector<double> x, y, w;
  for (const NoisyEvaluation& e : evaluations) {
    x.push_back(e.x);
    y.push_back(e.response.mean);
    const double se = std::max(e.response.se, 1e-12 * (1.0 + std::abs(e.response.mean)));
    w.push_back(1.0 / (se * se));
  }
  double c0, c1, cov00, cov01, cov11, chisq;
  gsl_fit_wlinear(x.data(), 1, w.data(), 1, y.data(), 1, x.size(), &c0, &c1, &cov00, &cov01, &cov11,
                  &chisq);
  return c1;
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

NoisyRootResult find_noisy_root(double lo, double hi, const NoisyEvaluator& evaluate,
                                const NoisyRootOptions& o) {
  if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi)) {
    throw std::invalid_argument("the range needs min < max");
  }
  if (!(o.tolerance >= 0) || o.max_evaluations < 3 || !(o.target_se >= 0) || o.replicates < 2 ||
      o.max_replicates < o.replicates) {
    throw std::invalid_argument(
        "tolerance >= 0, target_se >= 0, max_evaluations >= 3 and 2 <= replicates <= "
        "max_replicates");
  }
  NoisyRootResult r;
  const auto T = o.target;
  // Evaluates xs with the initial replicates, then doubles them where the side of the target is
  // not known yet.
  auto run = [&](const std::vector<double>& xs) {
    const std::vector<std::vector<double>> first = evaluate(xs, 0, o.replicates);
    if (first.size() != xs.size()) throw std::logic_error("the evaluator returned a wrong count");
    std::vector<NoisyEvaluation> out;
    for (std::size_t i = 0; i < xs.size(); ++i) {
      NoisyEvaluation e{xs[i], first[i], {}};
      for (;;) {
        if (e.values.size() < 2) throw std::invalid_argument("an evaluation needs two replicates");
        e.response = sample_stats(e.values);
        const double miss = std::abs(e.response.mean - T);
        const std::size_t n = e.values.size();
        if (miss <= o.tolerance || miss > e.response.half_width || n >= o.max_replicates) break;
        const std::size_t more = std::min(n, o.max_replicates - n);
        const std::vector<double> added = evaluate({xs[i]}, n, more).at(0);
        e.values.insert(e.values.end(), added.begin(), added.end());
      }
      out.push_back(e);
      r.evaluations.push_back(e);
      r.simulations += e.values.size();
    }
    return out;
  };
  // The answer at an evaluated x: its standard uncertainty from the miss m - T, the noise of m
  // and of the target, over the fitted slope.
  auto answer = [&](const NoisyEvaluation& e) {
    r.x = e.x;
    r.at_answer = e;
    r.slope = fitted_slope(r.evaluations);
    const double miss = e.response.mean - T;
    r.x_se = std::sqrt(miss * miss + e.response.se * e.response.se + o.target_se * o.target_se) /
             std::abs(r.slope);
  };
  auto round = [&](double x) {
    if (o.resolution <= 0) return x;
    // Printed with the decimals of the resolution and read back: the shortest text of the
    // result is that decimal.
    const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(o.resolution))));
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, x);
    return std::clamp(std::strtod(text, nullptr), lo, hi);
  };
  const std::vector<NoisyEvaluation> ends = run({lo, hi});
  NoisyEvaluation a = ends[0], b = ends[1];
  r.bracket_lo = lo;
  r.bracket_hi = hi;
  r.slope = (b.response.mean - a.response.mean) / (b.x - a.x);
  char text[512];
  if ((a.response.mean - T) * (b.response.mean - T) > 0) {
    const NoisyEvaluation& near =
        std::abs(a.response.mean - T) < std::abs(b.response.mean - T) ? a : b;
    std::snprintf(text, sizeof text, "the target %.4g is outside what the range reaches: %s, %s%s",
                  T, describe(a).c_str(), describe(b).c_str(),
                  std::abs(near.response.mean - T) <= near.response.half_width
                      ? " (it lies inside the interval of the nearer end: widen the range a "
                        "little, or add replicates)"
                      : "; widen the range or check the other parameters");
    r.message = text;
    return r;
  }
  // Converged at an end already?
  for (const NoisyEvaluation* e : {&a, &b}) {
    if (std::abs(e->response.mean - T) <= o.tolerance) {
      r.status = NoisyRootStatus::converged;
      answer(*e);
      r.message = "converged at an end of the range: " + describe(*e);
      return r;
    }
  }
  for (;;) {
    const double w = b.x - a.x;
    const double slope = (b.response.mean - a.response.mean) / w;
    r.slope = slope;
    r.bracket_lo = a.x;
    r.bracket_hi = b.x;
    const bool noise_limited =
        std::abs(b.response.mean - a.response.mean) <= difference_half_width(a, b, o.paired);
    if (noise_limited || r.evaluations.size() + 1 >= o.max_evaluations) {
      // The secant root of the final bracket, evaluated once more.
      const double wa = (T - a.response.mean) / (b.response.mean - a.response.mean);
      const double x = round(a.x + wa * w);
      const NoisyEvaluation e = run({x})[0];
      answer(e);
      r.status = noise_limited ? NoisyRootStatus::noise_limited : NoisyRootStatus::max_evaluations;
      std::snprintf(text, sizeof text,
                    "%s: the bracket [%.6g, %.6g] is %s; interpolated to %.6g, where the "
                    "evaluation gives %s",
                    to_string(r.status), a.x, b.x,
                    noise_limited ? "so narrow that its ends' means do not differ significantly"
                                  : "what the evaluation budget left",
                    x, describe(e).c_str());
      r.message = text;
      return r;
    }
    double c = a.x + (T - a.response.mean) / slope;
    c = round(std::clamp(c, a.x + 0.15 * w, b.x - 0.15 * w));
    const NoisyEvaluation e = run({c})[0];
    if (std::abs(e.response.mean - T) <= o.tolerance) {
      r.status = NoisyRootStatus::converged;
      answer(e);
      std::snprintf(text, sizeof text,
                    "converged: the mean %.4g at %.6g is within %.3g of the target %.4g",
                    e.response.mean, c, o.tolerance, T);
      r.message = text;
      return r;
    }
    if ((e.response.mean - T) * (a.response.mean - T) > 0)
      a = e;
    else
      b = e;
  }
}

}  // namespace repose::study
