// Measured data: Table 1's AOR readings and the direct shear fit of eq. 2 / Table 2, against
// values computed independently here (plain sums, and the closed-form least-squares line).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "scratch_directory.hpp"
#include "study/stats/measurements.hpp"

namespace repose::study {
namespace {

TEST(Measurements, Table1Readings) {
  // Table 1: three experiments at 0, 120 and 240 degrees; the paper's mean is 35.49 deg.
  const std::vector<double> v = {36.1, 35.3, 35.3, 36.5, 35.1, 34.8, 36.2, 35.6, 34.5};
  const SampleStats s = sample_stats(v);
  double sum = 0, ss = 0;
  for (double x : v) sum += x;
  const double mean = sum / 9;
  for (double x : v) ss += (x - mean) * (x - mean);
  EXPECT_EQ(s.n, 9u);
  EXPECT_NEAR(s.mean, 35.49, 0.005);  // the paper's rounding
  EXPECT_DOUBLE_EQ(s.mean, mean);
  EXPECT_NEAR(s.sd, std::sqrt(ss / 8), 1e-12);
  // t(0.975, 8) = 2.306004 (tables).
  EXPECT_NEAR(s.half_width, 2.306004 * s.sd / 3.0, 1e-5);
}

TEST(Measurements, OneReadingHasNoInterval) {
  const SampleStats s = sample_stats({35.0});
  EXPECT_EQ(s.sd, 0.0);
  EXPECT_EQ(s.half_width, 0.0);
  EXPECT_THROW(sample_stats({}), std::invalid_argument);
  EXPECT_THROW(sample_stats({1.0, NAN}), std::invalid_argument);
}

TEST(Measurements, ShearFitOfTable2Relation) {
  // On the fitted relation tau = 0.5 sigma + c at the paper's four normal stresses (100-400 kPa),
  // mu = 0.50 and atan(mu) = 26.57 deg, with no scatter.
  std::vector<std::pair<double, double>> d;
  for (double s : {100.0, 200.0, 300.0, 400.0}) d.emplace_back(s, 0.5 * s + 8.0);
  const ShearFit f = fit_shear(d);
  EXPECT_NEAR(f.mu, 0.50, 1e-12);
  EXPECT_NEAR(f.angle_deg, 26.565051, 1e-5);
  EXPECT_NEAR(f.cohesion, 8.0, 1e-9);
  EXPECT_NEAR(f.mu_se, 0.0, 1e-9);
}

TEST(Measurements, ShearFitStandardErrorsMatchClosedForm) {
  const std::vector<std::pair<double, double>> d = {
      {100, 52}, {200, 98}, {300, 151}, {400, 199}, {250, 126}};
  const ShearFit f = fit_shear(d);
  // Closed form: slope = Sxy / Sxx, se^2 = s^2 / Sxx with s^2 = RSS / (n - 2).
  double mx = 0, my = 0;
  for (const auto& [x, y] : d) {
    mx += x / 5;
    my += y / 5;
  }
  double sxx = 0, sxy = 0;
  for (const auto& [x, y] : d) {
    sxx += (x - mx) * (x - mx);
    sxy += (x - mx) * (y - my);
  }
  const double slope = sxy / sxx, intercept = my - slope * mx;
  double rss = 0;
  for (const auto& [x, y] : d) rss += std::pow(y - intercept - slope * x, 2);
  const double s2 = rss / 3;
  EXPECT_NEAR(f.mu, slope, 1e-12);
  EXPECT_NEAR(f.mu_se, std::sqrt(s2 / sxx), 1e-12);
  double sum_x2 = 0;
  for (const auto& [x, y] : d) sum_x2 += x * x;
  EXPECT_NEAR(f.cohesion_se, std::sqrt(s2 * sum_x2 / (5 * sxx)), 1e-9);
  EXPECT_NEAR(f.angle_se_deg, f.mu_se / (1 + slope * slope) * 180 / std::numbers::pi, 1e-12);
}

TEST(Measurements, ShearFitRefusesTooLittleData) {
  EXPECT_THROW(fit_shear({{100, 50}, {200, 100}}), std::invalid_argument);
  EXPECT_THROW(fit_shear({{100, 50}, {100, 51}, {100, 52}}), std::invalid_argument);
  EXPECT_THROW(fit_shear({{-100, 50}, {100, 51}, {200, 52}}), std::invalid_argument);
}

TEST(Measurements, ReadsNumberFiles) {
  // Of this process's own: ctest runs other tests, and other checkouts, beside it.
  const std::string dir = (test::scratch_directory() / "measurements").string();
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/readings.csv";
  std::ofstream(path) << "normal_kpa,shear_kpa\n100, 52  # first\n200;98\n\n300\t151\n";
  const auto rows = read_number_rows(path);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1], (std::vector<double>{200, 98}));
  std::ofstream(path) << "1 2\n3 x\n";
  try {
    read_number_rows(path);
    FAIL() << "a word after numbers must be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("readings.csv:2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace repose::study
