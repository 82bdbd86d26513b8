#include "study/stats/f_distribution.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>

#include <cmath>

namespace repose::study {

namespace {

// GSL reports failures through its error handler, which aborts by default; the analysis checks
// every result itself instead.
struct ErrorHandlerOff {
  ErrorHandlerOff() { gsl_set_error_handler_off(); }
};
const ErrorHandlerOff error_handler_off;

}  // namespace

double f_upper_tail(double f, double df1, double df2) {
  if (!(f > 0)) return 1.0;
  return gsl_cdf_fdist_Q(f, df1, df2);
}

double f_critical(double alpha, double df1, double df2) {
  const double gsl = gsl_cdf_fdist_Qinv(alpha, df1, df2);
  if (std::isfinite(gsl) && gsl > 0 &&
      std::abs(gsl_cdf_fdist_Q(gsl, df1, df2) - alpha) <= 1e-10 * std::max(alpha, 1e-3)) {
    return gsl;
  }
  // Bisection on the upper tail, which falls monotonically from 1 at f = 0.
  double lo = 0, hi = 1;
  while (gsl_cdf_fdist_Q(hi, df1, df2) > alpha && hi < 1e12) hi *= 2;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (gsl_cdf_fdist_Q(mid, df1, df2) > alpha ? lo : hi) = mid;
    if (hi - lo <= 1e-14 * hi) break;
  }
  return 0.5 * (lo + hi);
}

double t_critical_two_sided(double alpha, double df) {
  return std::sqrt(f_critical(alpha, 1, df));
}

}  // namespace repose::study
