// The F distribution from GSL, made safe to call: p-values are the upper tail Q (never 1 - P),
// and critical values come from gsl_cdf_fdist_Qinv checked against Q, with a bisection on Q as
// the fallback where GSL's iterative inverse fails (its default error handler would abort).
#pragma once

namespace repose::study {

// P(F > f) for F(df1, df2).
double f_upper_tail(double f, double df1, double df2);
// The f with P(F > f) = alpha for F(df1, df2), for any df from 1 to 1e6 and more.
double f_critical(double alpha, double df1, double df2);
// The two-sided Student t critical value t_{alpha/2}(df) = sqrt(F_alpha(1, df)).
double t_critical_two_sided(double alpha, double df);

}  // namespace repose::study
