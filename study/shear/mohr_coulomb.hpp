// The Mohr-Coulomb line of a shear test (the paper's eq. 2): tau = c + mu_i sigma, fitted by least
// squares (GSL gsl_fit_linear) to (normal stress, shear stress at failure) pairs. The internal
// friction coefficient is the slope mu_i, the internal friction angle atan(mu_i) (eq. 1), the
// cohesion the intercept c (negative allowed: a fit, not a material's tensile strength).
#pragma once

#include <span>

namespace repose::study {

struct MohrCoulombFit {
  double friction = 0;  // slope mu_i = tan(phi)
  double friction_angle_deg = 0;
  double cohesion_pa = 0;  // intercept c
  double r2 = 0;           // 1 - SS_res / SS_tot
  // Standard errors from the fit's covariance, s^2 (X'X)^-1 with s^2 = SS_res / (n - 2): NaN for
  // two points (a line through them has no residual to estimate s from).
  double friction_se = 0;
  double cohesion_se = 0;
};

// normal_pa and shear_pa of the same length, at least two points and two distinct normal
// stresses (std::invalid_argument otherwise).
MohrCoulombFit fit_mohr_coulomb(std::span<const double> normal_pa,
                                std::span<const double> shear_pa);

}  // namespace repose::study
