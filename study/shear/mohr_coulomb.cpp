// The least-squares Mohr-Coulomb line (see mohr_coulomb.hpp).
#include "study/shear/mohr_coulomb.hpp"

#include <gsl/gsl_fit.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace repose::study {

MohrCoulombFit fit_mohr_coulomb(std::span<const double> normal_pa,
                                std::span<const double> shear_pa) {
  const std::size_t n = normal_pa.size();
  if (n != shear_pa.size() || n < 2) {
    throw std::invalid_argument("a Mohr-Coulomb fit needs at least two (sigma, tau) pairs");
  }
  const auto [lo, hi] = std::minmax_element(normal_pa.begin(), normal_pa.end());
  if (!(*hi > *lo)) {
    throw std::invalid_argument("a Mohr-Coulomb fit needs two distinct normal stresses");
  }
  double c0 = 0, c1 = 0, cov00 = 0, cov01 = 0, cov11 = 0, ss_res = 0;
  gsl_fit_linear(normal_pa.data(), 1, shear_pa.data(), 1, n, &c0, &c1, &cov00, &cov01, &cov11,
                 &ss_res);
  double mean = 0;
  for (double t : shear_pa) mean += t / static_cast<double>(n);
  double ss_tot = 0;
  for (double t : shear_pa) ss_tot += (t - mean) * (t - mean);
  MohrCoulombFit fit;
  fit.friction = c1;
  fit.friction_angle_deg = std::atan(c1) * 180.0 / std::numbers::pi;
  fit.cohesion_pa = c0;
  fit.r2 = ss_tot > 0 ? 1 - ss_res / ss_tot : 1.0;
  // gsl_fit_linear scales the covariance by SS_res / (n - 2), which is 0 / 0 for two points.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  fit.friction_se = n > 2 ? std::sqrt(cov11) : nan;
  fit.cohesion_se = n > 2 ? std::sqrt(cov00) : nan;
  return fit;
}

}  // namespace repose::study
