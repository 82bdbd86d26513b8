// Plausibility warnings: valid values far outside a powder test (often a unit slip) are named
// with their key, value and unit, and the shipped configurations raise none.
#include <gtest/gtest.h>

#include <cmath>

#include "study/aor/aor_test.hpp"
#include "study/aor/plausibility.hpp"

namespace repose::test {
namespace {

std::string joined(const std::vector<std::string>& warnings) {
  std::string all;
  for (const std::string& w : warnings) all += w + "\n";
  return all;
}

TEST(Plausibility, ShippedConfigurationsRaiseNoWarning) {
  for (const char* file : {"/designs/quick.toml", "/designs/pa3200_base.toml",
                           "/designs/quickstart_base.toml", "/tests/data/tiny_base.toml"}) {
    const study::TestConfig c = study::load_test_config(std::string(REPOSE_SOURCE_DIR) + file);
    EXPECT_EQ(joined(study::plausibility_warnings(c)), "") << file;
  }
}

TEST(Plausibility, LiftFasterThanFreeFallOverTheCylinderHeightWarns) {
  // 50 meant in mm/s; free fall over H = 6 mm: sqrt(2 g H) = sqrt(2 x 9.81 x 6e-3) = 0.343 m/s.
  const study::TestConfig c =
      study::default_test_config({study::parse_override("test.lift_speed=50")});
  const std::vector<std::string> w = study::plausibility_warnings(c);
  ASSERT_EQ(w.size(), 1u) << joined(w);
  EXPECT_NE(w[0].find("--set test.lift_speed: test.lift_speed = 50 m/s"), std::string::npos)
      << w[0];
  EXPECT_NE(w[0].find("sqrt(2 g H) = 0.343 m/s"), std::string::npos) << w[0];
  // Just below free fall: no warning.
  const double free_fall = std::sqrt(2 * 9.81 * 6e-3);
  const study::TestConfig slow = study::default_test_config(
      {study::parse_override("test.lift_speed=" + std::to_string(0.99 * free_fall))});
  EXPECT_EQ(joined(study::plausibility_warnings(slow)), "");
}

TEST(Plausibility, ParticlesTooLargeForTheCylinderWarn) {
  // D = 2 mm, d_max = 0.5 mm: 4 across, fewer than kMinParticlesAcrossCylinder.
  const study::TestConfig c = study::default_test_config({study::parse_override("psd.max=0.5e-3")});
  const std::string w = joined(study::plausibility_warnings(c));
  EXPECT_NE(w.find("psd.max = 0.0005 m: only 4 of the largest particles fit across"),
            std::string::npos)
      << w;
  const study::TestConfig fine =
      study::default_test_config({study::parse_override("psd.max=0.35e-3")});
  EXPECT_EQ(joined(study::plausibility_warnings(fine)), "");  // 5.7 across
}

TEST(Plausibility, BondNumberAboveOneHundredWarnsWithAHint) {
  // density = 1.0 kg/m^3 (a slip for g/cm^3): the Bond number of the 20 um disks grows 1000 times.
  const std::string base = std::string(REPOSE_SOURCE_DIR) + "/designs/pa3200_base.toml";
  const study::TestConfig c =
      study::load_test_config(base, {study::parse_override("material.density=1.0")});
  const double bond = study::bond_number(c.material, c.solver.gravity_m_s2, c.psd.min_m);
  ASSERT_GT(bond, study::kMaxPlausibleBond);
  const std::string w = joined(study::plausibility_warnings(c));
  EXPECT_NE(w.find("Bond number " + std::to_string(static_cast<int>(std::round(bond)))),
            std::string::npos)
      << w;
  EXPECT_NE(w.find("at d = 20 um"), std::string::npos) << w;
  EXPECT_NE(w.find("stick to each other and to the walls"), std::string::npos) << w;
  EXPECT_NE(w.find("--set material.density: material.density = 1 kg/m^3"), std::string::npos) << w;
  // The paper's own density: about 0.1, no warning.
  const study::TestConfig paper = study::load_test_config(base);
  EXPECT_LT(study::bond_number(paper.material, paper.solver.gravity_m_s2, paper.psd.min_m), 1.0);
}

}  // namespace
}  // namespace repose::test
