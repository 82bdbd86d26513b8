// A simulated response over a box of parameters, fitted as a quadratic polynomial by weighted
// least squares: the model a joint calibration solves on (joint_solution.hpp).
//
// Each observation is a point x in the box with the mean of its replicate simulations and that
// mean's standard error se (> 0). With the parameters scaled to u_i = (2 x_i - lo_i - hi_i) /
// (hi_i - lo_i), in [-1, 1], the model is
//   y(u) = b_0 + sum_i b_i u_i + sum_{i <= j} b_ij u_i u_j
// fitted with weights 1 / se^2 (GSL's gsl_multifit_wlinear). With fewer observations than the
// quadratic's terms plus one the model is the plane y = b_0 + sum_i b_i u_i. The coefficients'
// covariance (X^T W X)^-1 is scaled by chi^2 / dof when that exceeds 1 (scatter about the fit
// beyond the replicates' own, a lack of fit, widens the uncertainty, never narrows it). The
// standard error of the fitted value at x follows from it, sqrt(g^T C g) with g the terms at x.
//
// Common random numbers make the observations' errors positively correlated; treating them as
// independent, as here, overstates the uncertainty of differences (slopes), so the intervals
// derived from the fit are on the safe side.
#pragma once

#include <string>
#include <vector>

namespace repose::study {

struct SurfaceObservation {
  std::vector<double> x;  // the parameters' values
  double mean = 0;        // the replicates' mean response
  double se = 0;          // its standard error (> 0)
};

class ResponseSurface {
 public:
  // Throws std::invalid_argument for fewer observations than a plane needs (dimension + 1), a
  // point of another dimension, an se that is not positive, or an empty box (lo_i >= hi_i).
  static ResponseSurface fit(const std::vector<SurfaceObservation>& observations,
                             const std::vector<double>& lo, const std::vector<double>& hi);

  double value(const std::vector<double>& x) const;
  // d y / d x_i, per unit of each parameter.
  std::vector<double> gradient(const std::vector<double>& x) const;
  // The standard error of value(x).
  double value_se(const std::vector<double>& x) const;

  bool quadratic() const { return quadratic_; }
  std::size_t terms() const { return coefficients_.size(); }
  std::size_t observations() const { return observations_; }
  double chi2_per_dof() const { return chi2_per_dof_; }  // of the fit; 0 with no dof left
  // In words: "quadratic in 2 parameters, 10 points, chi2/dof 1.3".
  std::string describe() const;

 private:
  std::vector<double> scaled(const std::vector<double>& x) const;
  std::vector<double> terms_at(const std::vector<double>& u) const;

  std::vector<double> lo_, hi_;
  bool quadratic_ = false;
  std::vector<double> coefficients_;
  std::vector<double> covariance_;  // terms x terms, row-major
  std::size_t observations_ = 0;
  double chi2_per_dof_ = 0;
};

}  // namespace repose::study
