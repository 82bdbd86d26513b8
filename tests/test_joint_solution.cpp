// The response surface fit and the joint solution (study/stats/response_surface.hpp,
// joint_solution.hpp) against responses whose roots and uncertainties are known by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "study/stats/joint_solution.hpp"
#include "study/stats/response_surface.hpp"

namespace repose::study {
namespace {

using Response = std::function<double(double, double)>;

// Observations of f on an n x n grid over [lo, hi], each with standard error se.
std::vector<SurfaceObservation> grid(const Response& f, std::vector<double> lo,
                                     std::vector<double> hi, std::size_t n, double se) {
  std::vector<SurfaceObservation> o;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      const double a =
          lo[0] + (hi[0] - lo[0]) * static_cast<double>(i) / static_cast<double>(n - 1);
      const double b =
          lo[1] + (hi[1] - lo[1]) * static_cast<double>(j) / static_cast<double>(n - 1);
      o.push_back({{a, b}, f(a, b), se});
    }
  }
  return o;
}

TEST(ResponseSurface, ReproducesAQuadraticExactly) {
  const Response f = [](double a, double b) {
    return 1 + 2 * a + 3 * b + 0.5 * a * a - a * b + 4 * b * b;
  };
  const std::vector<double> lo{0, 0}, hi{1, 2};
  const ResponseSurface s = ResponseSurface::fit(grid(f, lo, hi, 3, 0.01), lo, hi);
  EXPECT_TRUE(s.quadratic());
  EXPECT_EQ(s.terms(), 6u);
  for (double a : {0.1, 0.55, 0.9}) {
    for (double b : {0.2, 1.3}) {
      EXPECT_NEAR(s.value({a, b}), f(a, b), 1e-9);
      const std::vector<double> g = s.gradient({a, b});
      EXPECT_NEAR(g[0], 2 + a - b, 1e-8);      // df/da
      EXPECT_NEAR(g[1], 3 - a + 8 * b, 1e-8);  // df/db
      EXPECT_GT(s.value_se({a, b}), 0.0);
      EXPECT_LT(s.value_se({a, b}), 0.02);  // no larger than a few observations' se
    }
  }
}

TEST(ResponseSurface, FallsBackToAPlaneWithFewPointsAndRefusesTooFew) {
  const std::vector<double> lo{0, 0}, hi{1, 1};
  const std::vector<SurfaceObservation> four{
      {{0, 0}, 1, 0.1}, {{1, 0}, 3, 0.1}, {{0, 1}, 4, 0.1}, {{1, 1}, 6, 0.1}};
  const ResponseSurface s = ResponseSurface::fit(four, lo, hi);
  EXPECT_FALSE(s.quadratic());
  EXPECT_NEAR(s.value({0.5, 0.5}), 3.5, 1e-12);  // 1 + 2 a + 3 b
  EXPECT_THROW(ResponseSurface::fit({four[0], four[1]}, lo, hi), std::invalid_argument);
  EXPECT_THROW(ResponseSurface::fit({{{0, 0}, 1, 0}, four[1], four[2]}, lo, hi),
               std::invalid_argument);  // se 0
}

TEST(ResponseSurface, ScatterBeyondTheReplicatesWidensTheUncertainty) {
  const std::vector<double> lo{0, 0}, hi{1, 1};
  const Response plane = [](double a, double b) { return 1 + a + b; };
  std::vector<SurfaceObservation> clean = grid(plane, lo, hi, 3, 0.01), noisy = clean;
  for (std::size_t i = 0; i < noisy.size(); ++i) noisy[i].mean += (i % 2 ? 0.1 : -0.1);
  const ResponseSurface c = ResponseSurface::fit(clean, lo, hi);
  const ResponseSurface n = ResponseSurface::fit(noisy, lo, hi);
  EXPECT_GT(n.chi2_per_dof(), 10.0);
  EXPECT_GT(n.value_se({0.5, 0.5}), 3 * c.value_se({0.5, 0.5}));
}

// Two linear responses f1 = 10 + 20 a + 5 b, f2 = 1 + 0.5 a + 2 b with the targets they take at
// (0.4, 0.3): the root, and Cov = J^-1 S J^-T by hand (J = [[20, 5], [0.5, 2]], det 37.5,
// J^-1 = [[2, -5], [-0.5, 20]] / 37.5, S = diag(0.5^2, 0.05^2)).
TEST(JointSolution, SolvesTwoLinearResponsesWithTheirCovariance) {
  const std::vector<double> lo{0, 0}, hi{1, 1};
  const double tiny = 1e-7;  // the fits' own error, negligible beside the targets'
  const ResponseSurface f1 = ResponseSurface::fit(
      grid([](double a, double b) { return 10 + 20 * a + 5 * b; }, lo, hi, 3, tiny), lo, hi);
  const ResponseSurface f2 = ResponseSurface::fit(
      grid([](double a, double b) { return 1 + 0.5 * a + 2 * b; }, lo, hi, 3, tiny), lo, hi);
  const JointSolution s = solve_joint({f1, f2}, {{19.5, 0.5}, {1.8, 0.05}}, lo, hi);
  ASSERT_EQ(s.kind, JointKind::point) << s.reason;
  EXPECT_NEAR(s.x[0], 0.4, 1e-9);
  EXPECT_NEAR(s.x[1], 0.3, 1e-9);
  const double det2 = 37.5 * 37.5;
  const double c00 = (2 * 2 * 0.25 + 5 * 5 * 0.0025) / det2;
  const double c11 = (0.5 * 0.5 * 0.25 + 20 * 20 * 0.0025) / det2;
  const double c01 = (2 * -0.5 * 0.25 + -5 * 20 * 0.0025) / det2;
  EXPECT_NEAR(s.x_se[0], std::sqrt(c00), 1e-6);
  EXPECT_NEAR(s.x_se[1], std::sqrt(c11), 1e-6);
  EXPECT_NEAR(s.covariance[1], c01, 1e-8);
  EXPECT_NEAR(s.covariance[2], c01, 1e-8);
  // Independence: the unit rows of J scaled by the box widths (1, 1): |det| = 37.5 / (|r1| |r2|).
  EXPECT_NEAR(s.independence, 37.5 / (std::hypot(20, 5) * std::hypot(0.5, 2)), 1e-9);
  // The consistent set holds the root and lies within a few standard uncertainties of it.
  ASSERT_FALSE(s.set.empty());
  EXPECT_LE(s.set_lo[0], 0.4);
  EXPECT_GE(s.set_hi[0], 0.4);
  EXPECT_GT(s.set_lo[0], 0.4 - 4 * std::sqrt(c00));
  EXPECT_LT(s.set_hi[1], 0.3 + 4 * std::sqrt(c11));
}

TEST(JointSolution, NearlyParallelSensitivitiesGiveASetNotAPoint) {
  const std::vector<double> lo{0, 0}, hi{1, 1};
  const ResponseSurface f1 =
      ResponseSurface::fit(grid([](double a, double b) { return a + b; }, lo, hi, 3, 0.01), lo, hi);
  const ResponseSurface f2 = ResponseSurface::fit(
      grid([](double a, double b) { return 2 * a + 2.1 * b; }, lo, hi, 3, 0.01), lo, hi);
  // Both targets hold along the line a + b = 1 up to the small difference: (0.5, 0.5) is a root.
  const JointSolution s = solve_joint({f1, f2}, {{1.0, 0.05}, {2.05, 0.1}}, lo, hi);
  EXPECT_EQ(s.kind, JointKind::set) << s.reason;
  EXPECT_LT(s.independence, kMinIndependence);
  ASSERT_FALSE(s.set.empty());
  EXPECT_GT(s.set_hi[0] - s.set_lo[0], 0.5);  // a long stretch of the line a + b = 1
  EXPECT_NE(s.reason.find("parallel"), std::string::npos);
}

TEST(JointSolution, TargetsOutOfReachGiveNothing) {
  const std::vector<double> lo{0, 0}, hi{1, 1};
  const ResponseSurface f1 =
      ResponseSurface::fit(grid([](double a, double b) { return a + b; }, lo, hi, 3, 0.01), lo, hi);
  const ResponseSurface f2 =
      ResponseSurface::fit(grid([](double a, double b) { return a - b; }, lo, hi, 3, 0.01), lo, hi);
  const JointSolution s = solve_joint({f1, f2}, {{5.0, 0.1}, {0.0, 0.1}}, lo, hi);
  EXPECT_EQ(s.kind, JointKind::none);
  EXPECT_TRUE(s.set.empty());
  EXPECT_TRUE(s.roots.empty());
}

TEST(JointSolution, TwoRootsGiveASet) {
  const std::vector<double> lo{0, 0}, hi{1, 1};
  const ResponseSurface f1 = ResponseSurface::fit(
      grid([](double a, double b) { return 4 * (a - 0.5) * (a - 0.5) + b; }, lo, hi, 3, 1e-4), lo,
      hi);
  const ResponseSurface f2 =
      ResponseSurface::fit(grid([](double, double b) { return b; }, lo, hi, 3, 1e-4), lo, hi);
  // b = 0.2 and 4 (a - 0.5)^2 = 0.25: a = 0.25 or 0.75.
  const JointSolution s = solve_joint({f1, f2}, {{0.45, 0.001}, {0.2, 0.001}}, lo, hi);
  EXPECT_EQ(s.kind, JointKind::set) << s.reason;
  ASSERT_EQ(s.roots.size(), 2u);
  EXPECT_NEAR(s.roots[0][0], 0.25, 1e-7);
  EXPECT_NEAR(s.roots[1][0], 0.75, 1e-7);
}

TEST(JointSolution, RefusesMoreTargetsThanParameters) {
  const std::vector<double> lo{0, 0}, hi{1, 1};
  const ResponseSurface f =
      ResponseSurface::fit(grid([](double a, double b) { return a + b; }, lo, hi, 3, 0.01), lo, hi);
  EXPECT_THROW(solve_joint({f, f, f}, {{1, 0}, {1, 0}, {1, 0}}, lo, hi), std::invalid_argument);
}

}  // namespace
}  // namespace repose::study
