// Measured data: repeated angle-of-repose readings (paper Table 1) and direct shear tests (paper
// eq. 2, Table 2), with the statistics a calibration needs.
//
// Sample statistics use the unbiased standard deviation and Student's t quantile (GSL, through
// f_distribution.hpp) for the
// 95 % interval of the mean. The shear fit is an ordinary least-squares line tau = mu sigma + c
// (GSL's gsl_fit_linear); the standard errors come from its covariance, scaled by the residual
// variance (n - 2 degrees of freedom). The friction angle is atan(mu), its standard error
// se(mu) / (1 + mu^2) by the delta method.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace repose::study {

struct SampleStats {
  std::size_t n = 0;
  double mean = 0;
  double sd = 0;          // unbiased (n - 1); 0 when n = 1
  double se = 0;          // sd / sqrt(n)
  double half_width = 0;  // of the 95 % interval of the mean, t(0.975, n - 1) se; 0 when n = 1
};

// Throws std::invalid_argument when values is empty or holds a non-finite value.
SampleStats sample_stats(const std::vector<double>& values);

struct ShearFit {
  std::size_t n = 0;
  double mu = 0, mu_se = 0;                // internal friction coefficient (slope)
  double cohesion = 0, cohesion_se = 0;    // intercept c (Pa or the unit of the input)
  double angle_deg = 0, angle_se_deg = 0;  // atan(mu)
  double r2 = 0;
};

// (normal stress, shear stress) pairs, in any one unit; at least three pairs with two distinct
// normal stresses. Throws std::invalid_argument otherwise.
ShearFit fit_shear(const std::vector<std::pair<double, double>>& sigma_tau);

// Reads rows of numbers from a file: separated by spaces, tabs, commas or semicolons; '#' starts a
// comment; lines before the first numeric one are headers. Throws std::invalid_argument naming file
// and line.
std::vector<std::vector<double>> read_number_rows(const std::string& path);

}  // namespace repose::study
