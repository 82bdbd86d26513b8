// The parameter values at which several fitted responses meet their targets at once (a joint
// calibration: as many targets as parameters, for example the angle of repose and the internal
// friction for the sliding friction and the rolling resistance).
//
// Given one response surface f_k per target T_k (response_surface.hpp), in the box lo..hi:
//   - the consistent set: the points of a fine grid over the box (kSetGrid per parameter) where
//       chi^2(x) = sum_k (f_k(x) - T_k)^2 / s_k(x)^2 <= chi^2_{0.95}(K),
//     s_k^2 = se(T_k)^2 + se(f_k(x))^2 (the target's and the fit's standard errors),
//     chi^2_{0.95}(K) the 95 % quantile with K = number of targets degrees of freedom (GSL);
//   - the roots: F(x) = f(x) - T = 0 by damped Newton from a grid of starts, kept when inside the
//   box;
//   - the answer is a point only when there is exactly one root, the sensitivities are not nearly
//     parallel and the point's 95 % interval x_i +- 1.96 u_i leaves out some of every
//     parameter's range (an interval covering the whole range excludes nothing: no answer). The
//     sensitivities are the rows of the Jacobian J_ki = df_k/dx_i, each scaled by 1/s_k and each
//     column by the box width: their independence is the ratio of the smallest to the largest
//     singular value of that matrix (for two targets, the sine of the angle between the scaled
//     gradients); below kMinIndependence the targets do not determine the parameters. The point's
//     covariance is, to first order,
//       Cov(x) = J^-1 diag(s_k^2) J^-T
//     (the targets' and the fits' errors carried through the sensitivities); its standard
//     uncertainties are the square roots of its diagonal. Otherwise the answer is the consistent
//     set (its range per parameter), with the reason, and no point is reported.
#pragma once

#include <string>
#include <vector>

#include "study/stats/response_surface.hpp"

namespace repose::study {

struct JointTarget {
  double mean = 0;
  double se = 0;  // standard error of the target; 0: exact
};

inline constexpr double kMinIndependence = 0.2;  // sin(11.5 degrees) for two targets
inline constexpr std::size_t kSetGrid = 61;      // consistent-set grid points per parameter

enum class JointKind { point, set, none };
const char* to_string(JointKind kind);  // "point", "set", "none"

struct JointSolution {
  JointKind kind = JointKind::none;
  std::vector<double> x;                   // the point (kind point), else the best root or empty
  std::vector<double> x_se;                // its standard uncertainties
  std::vector<double> covariance;          // parameters x parameters, row-major
  double independence = 0;                 // of the sensitivities at x (0..1)
  std::vector<std::vector<double>> roots;  // every root found inside the box
  std::vector<std::vector<double>> set;    // the consistent set's grid points
  std::vector<double> set_lo, set_hi;      // its range per parameter (empty set: empty)
  std::string reason;                      // in words, why it is (or is not) a point
};

// chi^2(x) of the consistent set (above), and its 95 % limit chi^2_{0.95}(K).
double joint_chi2(const std::vector<ResponseSurface>& surfaces,
                  const std::vector<JointTarget>& targets, const std::vector<double>& x);
double joint_chi2_limit(std::size_t targets);

// Throws std::invalid_argument unless there is one surface per target and as many targets as
// parameters.
JointSolution solve_joint(const std::vector<ResponseSurface>& surfaces,
                          const std::vector<JointTarget>& targets, const std::vector<double>& lo,
                          const std::vector<double>& hi);

}  // namespace repose::study
