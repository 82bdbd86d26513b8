#include "study/aor/psd.hpp"

#include <gsl/gsl_randist.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace repose::study {

const char* to_string(PsdKind kind) {
  switch (kind) {
    case PsdKind::uniform:
      return "uniform";
    case PsdKind::gaussian:
      return "gaussian";
    case PsdKind::lognormal:
      return "lognormal";
    case PsdKind::rosin_rammler:
      return "rosin_rammler";
    case PsdKind::table:
      return "table";
  }
  return "?";
}

const char* to_string(PsdBasis basis) {
  return basis == PsdBasis::number ? "number" : "volume";
}

PsdBasis PsdDef::effective_basis() const {
  if (basis_given) return basis;
  // Rosin-Rammler and measured tables describe the volume (mass) of a powder.
  return kind == PsdKind::table || kind == PsdKind::rosin_rammler ? PsdBasis::volume
                                                                  : PsdBasis::number;
}

namespace {

void fail(const std::string& key, const std::string& message) {
  throw std::invalid_argument(key + " " + message);
}

double or_default(double value, double fallback) {
  return value > 0 ? value : fallback;
}

// Resolved parameters of each kind (defaults filled in).
struct Resolved {
  double mean, sigma, median, gsd, d63, spread;
};

Resolved resolve(const PsdDef& d) {
  return {d.mean_m > 0 ? d.mean_m : 0.5 * (d.min_m + d.max_m),
          or_default(d.sigma_m, (d.max_m - d.min_m) / 6.0),
          or_default(d.median_m, std::sqrt(d.min_m * d.max_m)),
          or_default(d.geometric_sd, 1.5),
          or_default(d.d63_m, 0.5 * (d.min_m + d.max_m)),
          or_default(d.spread, 3.0)};
}

}  // namespace

void PsdDef::validate() const {
  if (!(min_m > 0)) fail("psd.min", "must be a positive diameter (m)");
  if (!(max_m > min_m)) fail("psd.max", "must be larger than psd.min");
  if (mean_m < 0) fail("psd.mean", "must not be negative");
  if (sigma_m < 0) fail("psd.sigma", "must not be negative");
  if (median_m < 0) fail("psd.median", "must not be negative");
  if (geometric_sd != 0 && !(geometric_sd > 1)) fail("psd.geometric_sd", "must exceed 1");
  if (d63_m < 0) fail("psd.d63", "must not be negative");
  if (spread < 0) fail("psd.spread", "must not be negative");
  if (kind == PsdKind::table) {
    const auto& d = table_diameter_m;
    const auto& q = table_cumulative_percent;
    if (d.size() < 2 || d.size() != q.size()) {
      fail("psd.table", "needs at least two [diameter_m, cumulative_percent] rows");
    }
    for (std::size_t i = 0; i < d.size(); ++i) {
      if (!(d[i] > 0)) fail("psd.table", "diameters must be positive");
      if (q[i] < 0 || q[i] > 100) fail("psd.table", "cumulative percentages must be in 0..100");
      if (i > 0 && !(d[i] > d[i - 1])) fail("psd.table", "diameters must increase");
      if (i > 0 && q[i] < q[i - 1]) fail("psd.table", "cumulative percentages must not decrease");
    }
    // The table is cut to [min, max]; it must carry some volume there.
    PsdSampler probe(*this, 1);
    double mass = 0;
    for (int k = 0; k <= 200; ++k) {
      mass += probe.number_density(min_m + (max_m - min_m) * k / 200.0);
    }
    if (!(mass > 0)) fail("psd.table", "has no particles between psd.min and psd.max");
  }
}

PsdSampler::PsdSampler(const PsdDef& def, unsigned long seed)
    : def_(def), rng_(gsl_rng_alloc(gsl_rng_mt19937)) {
  gsl_rng_set(rng_, seed);
}

PsdSampler::~PsdSampler() {
  gsl_rng_free(rng_);
}

double PsdSampler::uniform01() {
  return gsl_rng_uniform(rng_);
}

// Cumulative fraction of the table at diameter d (linear between rows, 0 below, 1 above).
static double table_cdf(const PsdDef& def, double d) {
  const auto& x = def.table_diameter_m;
  const auto& q = def.table_cumulative_percent;
  if (d <= x.front()) return q.front() / 100.0;
  if (d >= x.back()) return q.back() / 100.0;
  const auto it = std::upper_bound(x.begin(), x.end(), d);
  const std::size_t i = static_cast<std::size_t>(it - x.begin());
  const double s = (d - x[i - 1]) / (x[i] - x[i - 1]);
  return (q[i - 1] + s * (q[i] - q[i - 1])) / 100.0;
}

double PsdSampler::density_on_own_basis(double d) const {
  const Resolved r = resolve(def_);
  switch (def_.kind) {
    case PsdKind::uniform:
      return 1.0;
    case PsdKind::gaussian:
      return gsl_ran_gaussian_pdf(d - r.mean, r.sigma);
    case PsdKind::lognormal:
      return gsl_ran_lognormal_pdf(d, std::log(r.median), std::log(r.gsd));
    case PsdKind::rosin_rammler:
      return gsl_ran_weibull_pdf(d, r.d63, r.spread);
    case PsdKind::table: {
      const double h = 1e-3 * (def_.max_m - def_.min_m);
      return std::max(0.0, (table_cdf(def_, d + h) - table_cdf(def_, d - h)) / (2 * h));
    }
  }
  return 0;
}

double PsdSampler::number_density(double d) const {
  if (d < def_.min_m || d > def_.max_m) return 0;
  const double f = density_on_own_basis(d);
  return def_.effective_basis() == PsdBasis::volume ? f / (d * d * d) : f;
}

double PsdSampler::draw_on_own_basis() {
  // Truncation to [min, max] by rejection from GSL's own samplers.
  const Resolved r = resolve(def_);
  for (;;) {
    double d = 0;
    switch (def_.kind) {
      case PsdKind::uniform:
        d = gsl_ran_flat(rng_, def_.min_m, def_.max_m);
        break;
      case PsdKind::gaussian:
        d = r.mean + gsl_ran_gaussian(rng_, r.sigma);
        break;
      case PsdKind::lognormal:
        d = gsl_ran_lognormal(rng_, std::log(r.median), std::log(r.gsd));
        break;
      case PsdKind::rosin_rammler:
        d = gsl_ran_weibull(rng_, r.d63, r.spread);
        break;
      case PsdKind::table: {
        // Inverse of the cumulative curve restricted to [min, max], by bisection.
        const double lo_q = table_cdf(def_, def_.min_m), hi_q = table_cdf(def_, def_.max_m);
        const double target = lo_q + (hi_q - lo_q) * gsl_rng_uniform(rng_);
        double lo = def_.min_m, hi = def_.max_m;
        for (int k = 0; k < 60; ++k) {
          const double mid = 0.5 * (lo + hi);
          (table_cdf(def_, mid) < target ? lo : hi) = mid;
        }
        d = 0.5 * (lo + hi);
        break;
      }
    }
    if (d >= def_.min_m && d <= def_.max_m) return d;
  }
}

double PsdSampler::next_diameter_m() {
  if (def_.effective_basis() == PsdBasis::number) return draw_on_own_basis();
  // Volume basis: the number density is the volume density / d^3. Draw from the volume density
  // and keep with probability (min / d)^3.
  for (;;) {
    const double d = draw_on_own_basis();
    const double keep = std::pow(def_.min_m / d, 3);
    if (gsl_rng_uniform(rng_) < keep) return d;
  }
}

namespace {

// Diameter below which `fraction` of the total weight lies, for weights on sorted diameters.
double weighted_quantile(const std::vector<double>& sorted_d, const std::vector<double>& weight,
                         double fraction) {
  double total = 0;
  for (double w : weight) total += w;
  double running = 0;
  for (std::size_t i = 0; i < sorted_d.size(); ++i) {
    running += weight[i];
    if (running >= fraction * total) return sorted_d[i];
  }
  return sorted_d.back();
}

}  // namespace

PsdSummary summarize(const std::vector<double>& diameters_m) {
  PsdSummary s;
  s.count = diameters_m.size();
  if (diameters_m.empty()) return s;
  std::vector<double> d = diameters_m;
  std::sort(d.begin(), d.end());
  std::vector<double> volume(d.size());
  double sum = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    sum += d[i];
    volume[i] = d[i] * d[i] * d[i];
  }
  s.number_mean_m = sum / static_cast<double>(d.size());
  s.d10_m = weighted_quantile(d, volume, 0.1);
  s.d50_m = weighted_quantile(d, volume, 0.5);
  s.d90_m = weighted_quantile(d, volume, 0.9);
  return s;
}

PsdSummary target_summary(const PsdDef& def) {
  // Midpoint integration of the number density on a fine grid.
  PsdSampler sampler(def, 1);
  const int n = 20000;
  std::vector<double> d(n), number(n), volume(n);
  double count = 0, sum = 0;
  for (int k = 0; k < n; ++k) {
    d[k] = def.min_m + (def.max_m - def.min_m) * (k + 0.5) / n;
    number[k] = sampler.number_density(d[k]);
    volume[k] = number[k] * d[k] * d[k] * d[k];
    count += number[k];
    sum += number[k] * d[k];
  }
  PsdSummary s;
  s.number_mean_m = sum / count;
  s.d10_m = weighted_quantile(d, volume, 0.1);
  s.d50_m = weighted_quantile(d, volume, 0.5);
  s.d90_m = weighted_quantile(d, volume, 0.9);
  return s;
}

}  // namespace repose::study
