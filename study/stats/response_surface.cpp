#include "study/stats/response_surface.hpp"

#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit.h>
#include <gsl/gsl_vector.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace repose::study {

namespace {

std::size_t quadratic_terms(std::size_t dimension) {
  return 1 + dimension + dimension * (dimension + 1) / 2;
}

struct GslMatrix {
  gsl_matrix* m;
  GslMatrix(std::size_t rows, std::size_t columns) : m(gsl_matrix_alloc(rows, columns)) {}
  ~GslMatrix() { gsl_matrix_free(m); }
  GslMatrix(const GslMatrix&) = delete;
  GslMatrix& operator=(const GslMatrix&) = delete;
};

struct GslVector {
  gsl_vector* v;
  explicit GslVector(std::size_t n) : v(gsl_vector_alloc(n)) {}
  ~GslVector() { gsl_vector_free(v); }
  GslVector(const GslVector&) = delete;
  GslVector& operator=(const GslVector&) = delete;
};

}  // namespace

std::vector<double> ResponseSurface::scaled(const std::vector<double>& x) const {
  if (x.size() != lo_.size()) throw std::invalid_argument("a point of another dimension");
  std::vector<double> u(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    u[i] = (2 * x[i] - lo_[i] - hi_[i]) / (hi_[i] - lo_[i]);
  return u;
}

std::vector<double> ResponseSurface::terms_at(const std::vector<double>& u) const {
  std::vector<double> t{1.0};
  for (double ui : u) t.push_back(ui);
  if (quadratic_) {
    for (std::size_t i = 0; i < u.size(); ++i)
      for (std::size_t j = i; j < u.size(); ++j) t.push_back(u[i] * u[j]);
  }
  return t;
}

ResponseSurface ResponseSurface::fit(const std::vector<SurfaceObservation>& observations,
                                     const std::vector<double>& lo, const std::vector<double>& hi) {
  const std::size_t d = lo.size();
  if (d == 0 || hi.size() != d)
    throw std::invalid_argument("the box needs lo and hi per parameter");
  for (std::size_t i = 0; i < d; ++i) {
    if (!(lo[i] < hi[i])) throw std::invalid_argument("an empty parameter range");
  }
  const std::size_t n = observations.size();
  if (n < d + 1) {
    throw std::invalid_argument("a response surface in " + std::to_string(d) +
                                " parameters needs at least " + std::to_string(d + 1) +
                                " points, not " + std::to_string(n));
  }
  ResponseSurface s;
  s.lo_ = lo;
  s.hi_ = hi;
  s.quadratic_ = n >= quadratic_terms(d) + 1;
  s.observations_ = n;
  const std::size_t p = s.quadratic_ ? quadratic_terms(d) : d + 1;
  GslMatrix X(n, p), cov(p, p);
  GslVector y(n), w(n), c(p);
  for (std::size_t r = 0; r < n; ++r) {
    const SurfaceObservation& o = observations[r];
    if (o.x.size() != d) throw std::invalid_argument("a point of another dimension");
    if (!(o.se > 0) || !std::isfinite(o.mean)) {
      throw std::invalid_argument("every point needs a finite mean and a positive standard error");
    }
    const std::vector<double> t = s.terms_at(s.scaled(o.x));
    for (std::size_t k = 0; k < p; ++k) gsl_matrix_set(X.m, r, k, t[k]);
    gsl_vector_set(y.v, r, o.mean);
    gsl_vector_set(w.v, r, 1.0 / (o.se * o.se));
  }
  std::unique_ptr<gsl_multifit_linear_workspace, decltype(&gsl_multifit_linear_free)> work(
      gsl_multifit_linear_alloc(n, p), gsl_multifit_linear_free);
  double chi2 = 0;
  if (gsl_multifit_wlinear(X.m, w.v, y.v, c.v, cov.m, &chi2, work.get()) != 0) {
    throw std::runtime_error("the response surface fit failed (the points do not span the box)");
  }
  const std::size_t dof = n - p;
  s.chi2_per_dof_ = dof > 0 ? chi2 / static_cast<double>(dof) : 0.0;
  const double inflate = std::max(1.0, s.chi2_per_dof_);
  s.coefficients_.resize(p);
  s.covariance_.resize(p * p);
  for (std::size_t k = 0; k < p; ++k) {
    s.coefficients_[k] = gsl_vector_get(c.v, k);
    for (std::size_t l = 0; l < p; ++l)
      s.covariance_[k * p + l] = inflate * gsl_matrix_get(cov.m, k, l);
  }
  return s;
}

double ResponseSurface::value(const std::vector<double>& x) const {
  const std::vector<double> t = terms_at(scaled(x));
  double y = 0;
  for (std::size_t k = 0; k < t.size(); ++k) y += coefficients_[k] * t[k];
  return y;
}

std::vector<double> ResponseSurface::gradient(const std::vector<double>& x) const {
  const std::vector<double> u = scaled(x);
  const std::size_t d = u.size();
  std::vector<double> g(d);
  for (std::size_t i = 0; i < d; ++i) g[i] = coefficients_[1 + i];
  if (quadratic_) {
    std::size_t k = 1 + d;
    for (std::size_t i = 0; i < d; ++i) {
      for (std::size_t j = i; j < d; ++j, ++k) {
        // d(u_i u_j)/du_i = u_j (2 u_i when i = j)
        g[i] += coefficients_[k] * u[j];
        g[j] += coefficients_[k] * u[i];
      }
    }
  }
  for (std::size_t i = 0; i < d; ++i) g[i] *= 2 / (hi_[i] - lo_[i]);  // du_i/dx_i
  return g;
}

double ResponseSurface::value_se(const std::vector<double>& x) const {
  const std::vector<double> t = terms_at(scaled(x));
  const std::size_t p = t.size();
  double var = 0;
  for (std::size_t k = 0; k < p; ++k)
    for (std::size_t l = 0; l < p; ++l) var += t[k] * covariance_[k * p + l] * t[l];
  return std::sqrt(std::max(0.0, var));
}

std::string ResponseSurface::describe() const {
  char text[160];
  std::snprintf(text, sizeof text, "%s in %zu parameter%s, %zu points, chi2/dof %.2f",
                quadratic_ ? "quadratic" : "plane", lo_.size(), lo_.size() == 1 ? "" : "s",
                observations_, chi2_per_dof_);
  return text;
}

}  // namespace repose::study
