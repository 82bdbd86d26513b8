#include "study/stats/measurements.hpp"

#include <gsl/gsl_fit.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "study/stats/f_distribution.hpp"

namespace repose::study {

SampleStats sample_stats(const std::vector<double>& values) {
  if (values.empty()) throw std::invalid_argument("no values");
  SampleStats s;
  s.n = values.size();
  for (double v : values) {
    if (!std::isfinite(v)) throw std::invalid_argument("a value is not a finite number");
    s.mean += v;
  }
  s.mean /= static_cast<double>(s.n);
  if (s.n > 1) {
    double ss = 0;
    for (double v : values) ss += (v - s.mean) * (v - s.mean);
    s.sd = std::sqrt(ss / static_cast<double>(s.n - 1));
    s.se = s.sd / std::sqrt(static_cast<double>(s.n));
    s.half_width = t_critical_two_sided(0.05, static_cast<double>(s.n - 1)) * s.se;
  }
  return s;
}

ShearFit fit_shear(const std::vector<std::pair<double, double>>& sigma_tau) {
  const std::size_t n = sigma_tau.size();
  if (n < 3) {
    throw std::invalid_argument("a shear fit needs at least three (normal, shear) stress pairs");
  }
  std::vector<double> x, y;
  for (const auto& [s, t] : sigma_tau) {
    if (!std::isfinite(s) || !std::isfinite(t))
      throw std::invalid_argument("a stress is not a finite number");
    if (s < 0) throw std::invalid_argument("a normal stress is negative");
    x.push_back(s);
    y.push_back(t);
  }
  bool distinct = false;
  for (double v : x) distinct = distinct || v != x[0];
  if (!distinct) throw std::invalid_argument("the normal stresses are all equal: no slope");
  double c0, c1, cov00, cov01, cov11, sumsq;
  gsl_fit_linear(x.data(), 1, y.data(), 1, n, &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  ShearFit f;
  f.n = n;
  f.mu = c1;
  f.cohesion = c0;
  // gsl_fit_linear's covariance already carries the residual variance sumsq / (n - 2).
  f.mu_se = std::sqrt(cov11);
  f.cohesion_se = std::sqrt(cov00);
  f.angle_deg = std::atan(c1) * 180.0 / std::numbers::pi;
  f.angle_se_deg = f.mu_se / (1.0 + c1 * c1) * 180.0 / std::numbers::pi;
  double mean = 0, sst = 0;
  for (double v : y) mean += v / static_cast<double>(n);
  for (double v : y) sst += (v - mean) * (v - mean);
  f.r2 = sst > 0 ? 1.0 - sumsq / sst : 1.0;
  return f;
}

std::vector<std::vector<double>> read_number_rows(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot be read");
  std::vector<std::vector<double>> rows;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    for (char& c : line) {
      if (c == ',' || c == ';' || c == '\t' || c == '\r') c = ' ';
    }
    std::istringstream words(line);
    std::vector<double> row;
    std::string word;
    bool numeric = true;
    while (words >> word) {
      char* end = nullptr;
      const double v = std::strtod(word.c_str(), &end);
      if (end == word.c_str() || *end != '\0' || !std::isfinite(v)) {
        numeric = false;
        break;
      }
      row.push_back(v);
    }
    if (!numeric) {
      if (rows.empty()) continue;  // a header
      throw std::invalid_argument(path + ":" + std::to_string(number) + ": '" + word +
                                  "' is not a number");
    }
    if (!row.empty()) rows.push_back(row);
  }
  if (rows.empty()) throw std::invalid_argument(path + ": holds no numbers");
  return rows;
}

}  // namespace repose::study
