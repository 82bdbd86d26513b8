#include "study/stats/joint_solution.hpp"

#include <gsl/gsl_cdf.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>

namespace repose::study {

namespace {

using Matrix = Eigen::MatrixXd;
using Vector = Eigen::VectorXd;

constexpr std::size_t kStartsPerParameter = 5;
constexpr int kNewtonIterations = 60;

struct System {
  const std::vector<ResponseSurface>& f;
  const std::vector<JointTarget>& t;
  const std::vector<double>& lo;
  const std::vector<double>& hi;

  std::size_t d() const { return lo.size(); }
  // s_k(x): the combined standard error of target k's miss at x (never exactly 0).
  double scale(std::size_t k, const std::vector<double>& x) const {
    const double se_f = f[k].value_se(x);
    const double s = std::sqrt(t[k].se * t[k].se + se_f * se_f);
    return std::max(s, 1e-12 * (1 + std::abs(t[k].mean)));
  }
  Vector misses(const std::vector<double>& x) const {  // (f_k(x) - T_k) / s_k(x)
    Vector r(static_cast<Eigen::Index>(t.size()));
    for (std::size_t k = 0; k < t.size(); ++k)
      r[static_cast<Eigen::Index>(k)] = (f[k].value(x) - t[k].mean) / scale(k, x);
    return r;
  }
  Matrix jacobian(const std::vector<double>& x) const {  // df_k/dx_i
    Matrix J(static_cast<Eigen::Index>(t.size()), static_cast<Eigen::Index>(d()));
    for (std::size_t k = 0; k < t.size(); ++k) {
      const std::vector<double> g = f[k].gradient(x);
      for (std::size_t i = 0; i < d(); ++i)
        J(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(i)) = g[i];
    }
    return J;
  }
  bool inside(const std::vector<double>& x) const {
    for (std::size_t i = 0; i < d(); ++i) {
      const double slack = 1e-9 * (hi[i] - lo[i]);
      if (x[i] < lo[i] - slack || x[i] > hi[i] + slack) return false;
    }
    return true;
  }
};

// Damped Newton on F(x) = f(x) - T from x0, each step kept inside the box; the root or none.
std::optional<std::vector<double>> newton(const System& s, std::vector<double> x) {
  const std::size_t d = s.d();
  for (int it = 0; it < kNewtonIterations; ++it) {
    Vector F(static_cast<Eigen::Index>(d));
    for (std::size_t k = 0; k < d; ++k)
      F[static_cast<Eigen::Index>(k)] = s.f[k].value(x) - s.t[k].mean;
    const double miss = s.misses(x).cwiseAbs().maxCoeff();
    if (miss < 1e-9) return x;
    const Eigen::FullPivLU<Matrix> lu(s.jacobian(x));
    if (!lu.isInvertible()) return std::nullopt;
    const Vector step = lu.solve(F);
    double lambda = 1;
    std::vector<double> next(d);
    for (; lambda > 1e-4; lambda /= 2) {
      for (std::size_t i = 0; i < d; ++i) {
        next[i] = std::clamp(x[i] - lambda * step[static_cast<Eigen::Index>(i)], s.lo[i], s.hi[i]);
      }
      if (s.misses(next).cwiseAbs().maxCoeff() < miss) break;
    }
    if (lambda <= 1e-4) return std::nullopt;  // stuck against the box or at a minimum of |F|
    x = next;
  }
  return std::nullopt;
}

// The grid point `index` of `per` points per parameter over the box.
std::vector<double> grid_point(const System& s, std::size_t index, std::size_t per, bool centres) {
  std::vector<double> x(s.d());
  for (std::size_t i = 0; i < s.d(); ++i) {
    const std::size_t j = index % per;
    index /= per;
    const double w = centres ? (static_cast<double>(j) + 0.5) / static_cast<double>(per)
                             : static_cast<double>(j) / static_cast<double>(per - 1);
    x[i] = s.lo[i] + w * (s.hi[i] - s.lo[i]);
  }
  return x;
}

std::size_t power(std::size_t base, std::size_t exponent) {
  std::size_t p = 1;
  for (std::size_t i = 0; i < exponent; ++i) p *= base;
  return p;
}

std::vector<std::vector<double>> roots_of(const System& s) {
  std::vector<std::vector<double>> roots;
  const std::size_t starts = power(kStartsPerParameter, s.d());
  for (std::size_t n = 0; n < starts; ++n) {
    const auto root = newton(s, grid_point(s, n, kStartsPerParameter, true));
    if (!root || !s.inside(*root)) continue;
    const bool known = std::any_of(roots.begin(), roots.end(), [&](const std::vector<double>& r) {
      for (std::size_t i = 0; i < s.d(); ++i) {
        if (std::abs(r[i] - (*root)[i]) > 1e-5 * (s.hi[i] - s.lo[i])) return false;
      }
      return true;
    });
    if (!known) roots.push_back(*root);
  }
  std::sort(roots.begin(), roots.end());
  return roots;
}

void consistent_set(const System& s, JointSolution& out) {
  const double limit = joint_chi2_limit(s.t.size());
  const std::size_t points = power(kSetGrid, s.d());
  for (std::size_t n = 0; n < points; ++n) {
    const std::vector<double> x = grid_point(s, n, kSetGrid, false);
    if (s.misses(x).squaredNorm() > limit) continue;
    if (out.set.empty()) {
      out.set_lo = x;
      out.set_hi = x;
    }
    for (std::size_t i = 0; i < s.d(); ++i) {
      out.set_lo[i] = std::min(out.set_lo[i], x[i]);
      out.set_hi[i] = std::max(out.set_hi[i], x[i]);
    }
    out.set.push_back(x);
  }
}

// Independence of the sensitivities and the covariance of the root x.
void point_uncertainty(const System& s, const std::vector<double>& x, JointSolution& out) {
  const std::size_t d = s.d();
  const Matrix J = s.jacobian(x);
  Matrix R = J;
  for (Eigen::Index i = 0; i < R.cols(); ++i)
    R.col(i) *= s.hi[static_cast<std::size_t>(i)] - s.lo[static_cast<std::size_t>(i)];
  for (Eigen::Index k = 0; k < R.rows(); ++k) {
    const double norm = R.row(k).norm();
    if (norm > 0) R.row(k) /= norm;
  }
  out.independence = std::abs(R.determinant());
  Matrix S = Matrix::Zero(static_cast<Eigen::Index>(d), static_cast<Eigen::Index>(d));
  for (std::size_t k = 0; k < d; ++k) {
    const double sk = s.scale(k, x);
    S(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(k)) = sk * sk;
  }
  const Eigen::FullPivLU<Matrix> lu(J);
  out.covariance.assign(d * d, std::numeric_limits<double>::infinity());
  out.x_se.assign(d, std::numeric_limits<double>::infinity());
  if (!lu.isInvertible()) return;
  const Matrix Jinv = lu.inverse();
  const Matrix C = Jinv * S * Jinv.transpose();
  for (std::size_t i = 0; i < d; ++i) {
    out.x_se[i] = std::sqrt(C(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i)));
    for (std::size_t j = 0; j < d; ++j)
      out.covariance[i * d + j] = C(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
  }
}

}  // namespace

double joint_chi2(const std::vector<ResponseSurface>& surfaces,
                  const std::vector<JointTarget>& targets, const std::vector<double>& x) {
  const System s{surfaces, targets, x, x};
  return s.misses(x).squaredNorm();
}

double joint_chi2_limit(std::size_t targets) {
  return gsl_cdf_chisq_Pinv(0.95, static_cast<double>(targets));
}

const char* to_string(JointKind kind) {
  switch (kind) {
    case JointKind::point:
      return "point";
    case JointKind::set:
      return "set";
    case JointKind::none:
      return "none";
  }
  return "?";
}

JointSolution solve_joint(const std::vector<ResponseSurface>& surfaces,
                          const std::vector<JointTarget>& targets, const std::vector<double>& lo,
                          const std::vector<double>& hi) {
  if (surfaces.size() != targets.size()) throw std::invalid_argument("one surface per target");
  if (targets.size() != lo.size() || hi.size() != lo.size()) {
    throw std::invalid_argument("a joint solution needs as many targets as parameters (" +
                                std::to_string(targets.size()) + " targets, " +
                                std::to_string(lo.size()) + " parameters)");
  }
  if (lo.empty() || lo.size() > 3) throw std::invalid_argument("one to three parameters");
  const System s{surfaces, targets, lo, hi};
  JointSolution out;
  consistent_set(s, out);
  out.roots = roots_of(s);
  if (out.roots.empty()) {
    out.kind = out.set.empty() ? JointKind::none : JointKind::set;
    out.reason = out.set.empty()
                     ? "no parameter values in the box meet the targets, not even within their "
                       "uncertainty: widen the ranges"
                     : "the fitted responses do not meet the targets exactly inside the box; the "
                       "values listed are consistent with them at 95 %";
    return out;
  }
  out.x = out.roots.front();
  point_uncertainty(s, out.x, out);
  char text[320];
  if (out.roots.size() > 1) {
    out.kind = JointKind::set;
    std::snprintf(text, sizeof text,
                  "the targets are met at %zu places in the box: the parameters are not "
                  "determined; the consistent set is the answer",
                  out.roots.size());
    out.reason = text;
    return out;
  }
  if (out.independence < kMinIndependence) {
    out.kind = JointKind::set;
    std::snprintf(text, sizeof text,
                  "the responses' sensitivities are nearly parallel (independence %.3f < %.1f): "
                  "the targets do not determine the parameters separately; the consistent set "
                  "is the answer",
                  out.independence, kMinIndependence);
    out.reason = text;
    return out;
  }
  for (std::size_t i = 0; i < lo.size(); ++i) {
    if (out.x[i] - 1.96 * out.x_se[i] <= lo[i] && out.x[i] + 1.96 * out.x_se[i] >= hi[i]) {
      out.kind = JointKind::set;
      out.reason = "the point's 95 % interval covers the whole range of parameter " +
                   std::to_string(i + 1) +
                   ": the targets exclude none of its values; more replicates are needed; the "
                   "consistent set is the answer";
      return out;
    }
  }
  out.kind = JointKind::point;
  std::snprintf(text, sizeof text,
                "one solution in the box; the sensitivities are independent (%.3f >= %.1f)",
                out.independence, kMinIndependence);
  out.reason = text;
  return out;
}

}  // namespace repose::study
