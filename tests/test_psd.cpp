// Size distributions: what is sampled against the target, on number and volume bases.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <numeric>

#include "study/aor/psd.hpp"

namespace repose::test {
namespace {

std::vector<double> sample(const study::PsdDef& def, std::size_t n, unsigned long seed = 3) {
  study::PsdSampler sampler(def, seed);
  std::vector<double> d(n);
  for (double& v : d) v = sampler.next_diameter_m();
  return d;
}

double mean(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

TEST(Psd, UniformByNumberHasTheAnalyticMeanAndVolumeQuantiles) {
  study::PsdDef def;  // uniform 20-100 um
  const std::vector<double> d = sample(def, 200000);
  for (double v : d) {
    ASSERT_GE(v, def.min_m);
    ASSERT_LE(v, def.max_m);
  }
  EXPECT_NEAR(mean(d), 60e-6, 0.2e-6);
  // Volume-weighted CDF of U(a, b): (d^4 - a^4) / (b^4 - a^4); D50 solves it at 1/2.
  const double a = 20e-6, b = 100e-6;
  const double d50 = std::pow(0.5 * (std::pow(a, 4) + std::pow(b, 4)), 0.25);
  const study::PsdSummary got = study::summarize(d);
  const study::PsdSummary target = study::target_summary(def);
  EXPECT_NEAR(target.d50_m, d50, 0.05e-6);
  EXPECT_NEAR(got.d50_m, d50, 0.5e-6);
  EXPECT_NEAR(got.d10_m, target.d10_m, 0.5e-6);
  EXPECT_NEAR(got.d90_m, target.d90_m, 0.5e-6);
  EXPECT_NEAR(target.number_mean_m, 60e-6, 0.01e-6);
}

TEST(Psd, UniformByVolumeFavoursSmallParticlesByNumber) {
  study::PsdDef def;
  def.basis = study::PsdBasis::volume;
  def.basis_given = true;
  const std::vector<double> d = sample(def, 200000);
  // Number density proportional to d^-3 on [a, b]: mean = 2 a b / (a + b).
  const double a = 20e-6, b = 100e-6;
  EXPECT_NEAR(mean(d), 2 * a * b / (a + b), 0.3e-6);
  // By volume it is uniform: D50 at the centre.
  EXPECT_NEAR(study::summarize(d).d50_m, 60e-6, 0.6e-6);
  EXPECT_NEAR(study::target_summary(def).d50_m, 60e-6, 0.1e-6);
}

TEST(Psd, GaussianIsCentredWithSigmaOneSixthOfTheRange) {
  study::PsdDef def;
  def.kind = study::PsdKind::gaussian;
  def.min_m = 40e-6;
  def.max_m = 60e-6;
  const std::vector<double> d = sample(def, 200000);
  EXPECT_NEAR(mean(d), 50e-6, 0.02e-6);
  double var = 0;
  for (double v : d) var += (v - 50e-6) * (v - 50e-6);
  var /= static_cast<double>(d.size());
  // Truncation at +-3 sigma: sigma_t = sigma sqrt(1 - 2 z phi(z) / erf(z / sqrt 2)), z = 3.
  const double sigma = 20e-6 / 6;
  const double z = 3, phi = std::exp(-0.5 * z * z) / std::sqrt(2 * std::numbers::pi);
  const double truncated = sigma * std::sqrt(1 - 2 * z * phi / std::erf(z / std::sqrt(2.0)));
  EXPECT_NEAR(std::sqrt(var), truncated, 0.01 * truncated);
  for (double v : d) {
    ASSERT_GE(v, def.min_m);
    ASSERT_LE(v, def.max_m);
  }
}

TEST(Psd, TableReproducesTheMeasuredCumulativeCurve) {
  // A laser-diffraction-like curve (by volume): D10 = 25.6, D50 = 49.5, D90 = 90 um (section 2.1).
  study::PsdDef def;
  def.kind = study::PsdKind::table;
  def.min_m = 20e-6;
  def.max_m = 120e-6;
  def.table_diameter_m = {20e-6, 25.6e-6, 49.5e-6, 90e-6, 120e-6};
  def.table_cumulative_percent = {0, 10, 50, 90, 100};
  def.validate();
  EXPECT_EQ(def.effective_basis(), study::PsdBasis::volume);
  const study::PsdSummary got = study::summarize(sample(def, 300000));
  EXPECT_NEAR(got.d10_m, 25.6e-6, 0.5e-6);
  EXPECT_NEAR(got.d50_m, 49.5e-6, 0.8e-6);
  EXPECT_NEAR(got.d90_m, 90e-6, 1.0e-6);
  const study::PsdSummary target = study::target_summary(def);
  EXPECT_NEAR(target.d50_m, 49.5e-6, 0.2e-6);
}

TEST(Psd, LognormalAndRosinRammlerStayInRangeAndCentreWhereDefined) {
  study::PsdDef log_normal;
  log_normal.kind = study::PsdKind::lognormal;
  log_normal.median_m = 45e-6;
  log_normal.geometric_sd = 1.3;
  std::vector<double> d = sample(log_normal, 100000);
  std::sort(d.begin(), d.end());
  EXPECT_NEAR(d[d.size() / 2], 45e-6, 0.5e-6);  // number median (truncation is far out)
  study::PsdDef rr;
  rr.kind = study::PsdKind::rosin_rammler;
  rr.d63_m = 60e-6;
  rr.spread = 4;
  EXPECT_EQ(rr.effective_basis(), study::PsdBasis::volume);
  // Q(d63) = 1 - 1/e of the volume below d63 before truncation; the target summary agrees with
  // the sample.
  const study::PsdSummary got = study::summarize(sample(rr, 200000));
  const study::PsdSummary target = study::target_summary(rr);
  EXPECT_NEAR(got.d50_m, target.d50_m, 0.8e-6);
  EXPECT_NEAR(got.d90_m, target.d90_m, 0.8e-6);
}

TEST(Psd, SameSeedSameSample) {
  study::PsdDef def;
  def.kind = study::PsdKind::gaussian;
  EXPECT_EQ(sample(def, 1000, 9), sample(def, 1000, 9));
  EXPECT_NE(sample(def, 1000, 9), sample(def, 1000, 10));
}

TEST(Psd, InvalidDefinitionsNameTheKey) {
  auto key_of = [](const study::PsdDef& def) -> std::string {
    try {
      def.validate();
    } catch (const std::invalid_argument& e) {
      const std::string s = e.what();
      return s.substr(0, s.find(' '));
    }
    return "";
  };
  study::PsdDef swapped;
  swapped.min_m = 100e-6;
  swapped.max_m = 20e-6;
  EXPECT_EQ(key_of(swapped), "psd.max");
  study::PsdDef negative;
  negative.min_m = -1e-6;
  EXPECT_EQ(key_of(negative), "psd.min");
  study::PsdDef table;
  table.kind = study::PsdKind::table;
  table.table_diameter_m = {30e-6, 20e-6};
  table.table_cumulative_percent = {0, 100};
  EXPECT_EQ(key_of(table), "psd.table");
}

}  // namespace
}  // namespace repose::test
