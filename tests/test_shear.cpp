// The shear test's pieces that need no simulation: the [shear] keys (defaults, refusals with file,
// line and key), the Mohr-Coulomb fit against a hand computation, the curve's peak and residual,
// the box's halves and the servo law.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "study/aor/test_config.hpp"
#include "study/shear/lid_servo.hpp"
#include "study/shear/mohr_coulomb.hpp"
#include "study/shear/shear_box.hpp"
#include "study/shear/shear_output.hpp"
#include "study/shear/shear_settings.hpp"
#include "study/shear/shear_test.hpp"

namespace repose::test {
namespace {

std::string write_config(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "repose_shear_tests";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& text) {
  const std::string path = write_config("bad.toml", text);
  try {
    study::load_test_config(path);
  } catch (const study::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ShearConfig, DefaultsAreThePapersStressesAndDeriveFromDmax) {
  const study::TestConfig c = study::default_test_config();
  EXPECT_EQ(c.shear.normal_stresses_pa, (std::vector<double>{100e3, 200e3, 300e3, 400e3}));
  const study::ShearSettings s = study::provisional_settings(c);
  EXPECT_DOUBLE_EQ(s.box.width_m, 30 * c.psd.max_m);
  EXPECT_DOUBLE_EQ(s.box.height_m, 12 * c.psd.max_m);
  EXPECT_DOUBLE_EQ(s.displacement_m, 0.15 * s.box.width_m);
  EXPECT_DOUBLE_EQ(s.servo_max_speed_m_s, 10 * s.shear_speed_m_s);
  // The default speed gives I = 5e-4 at the lowest stress.
  EXPECT_NEAR(study::inertial_number(s, c, 100e3), 5e-4, 1e-15);
  // I by hand: gamma_dot = v / (10 d_mean), d_mean = 60 um for the uniform 20-100 um.
  EXPECT_NEAR(study::inertial_number(s, c, 400e3),
              s.shear_speed_m_s / (10 * 60e-6) * 60e-6 * std::sqrt(1000.0 / 400e3), 1e-15);
}

TEST(ShearConfig, KeysLoadAndAnAorConfigurationIsWrittenWithoutThem) {
  const std::string path = write_config("good.toml",
                                        "[shear]\nbox_width = 9e-3\nnormal_stresses = [1e3, 2e3]\n"
                                        "shear_speed = 0.02\n");
  const study::TestConfig c = study::load_test_config(path);
  EXPECT_DOUBLE_EQ(c.shear.box_width_m, 9e-3);
  EXPECT_EQ(c.shear.normal_stresses_pa, (std::vector<double>{1e3, 2e3}));
  EXPECT_DOUBLE_EQ(c.shear.shear_speed_m_s, 0.02);
  const std::string text = study::to_toml(c, "");
  EXPECT_NE(text.find("[shear]"), std::string::npos);
  EXPECT_NE(text.find("normal_stresses = [1000.0, 2000.0]"), std::string::npos) << text;
  // The written configuration loads back to the same keys.
  const study::TestConfig back = study::load_test_config(write_config("back.toml", text));
  EXPECT_EQ(back.shear, c.shear);
  // An AOR configuration's text (and its fingerprints) has no [shear] section.
  EXPECT_EQ(study::to_toml(study::TestConfig{}, "").find("[shear]"), std::string::npos);
}

TEST(ShearConfig, BadKeysAreRefusedWithFileLineAndKey) {
  const std::string file =
      (std::filesystem::temp_directory_path() / "repose_shear_tests" / "bad.toml").string();
  const struct {
    std::string text, expected;
  } cases[] = {
      {"[shear]\nbox_widht = 1e-2\n",
       ":2: unknown key 'shear.box_widht' (did you mean 'shear.box_width'?)"},
      {"[shear]\n\nbox_width = -1e-2\n", ":3: shear.box_width must not be negative"},
      {"[shear]\nbox_height = 3e-4\n",
       ":2: shear.box_height = 0.0003 m must be at least 4 psd.max"},
      {"[shear]\nnormal_stresses = 1e5\n", ":2: shear.normal_stresses must be an array"},
      {"[shear]\nnormal_stresses = [1e5]\n", ":2: shear.normal_stresses must hold at least two"},
      {"[shear]\nnormal_stresses = [2e5, 1e5]\n", ":2: shear.normal_stresses must be increasing"},
      {"[shear]\nnormal_stresses = [0, 1e5]\n", ":2: shear.normal_stresses must be positive"},
      {"[shear]\nshear_displacement = 5e-3\n",
       ":2: shear.shear_displacement = 0.005 m must not exceed half the box width"},
      {"[shear]\nsample_count = 12.5\n", ":2: shear.sample_count must be an integer"},
      {"[shear]\nresidual_fraction = 1\n", ":2: shear.residual_fraction must be in (0, 1)"},
      {"[shear]\nconsolidation_time_limit = 0\n",
       ":2: shear.consolidation_time_limit must be positive"},
      {"[shear]\nservo_gain = -1\n", ":2: shear.servo_gain must not be negative"},
  };
  for (const auto& c : cases) {
    const std::string message = error_of(c.text);
    EXPECT_NE(message.find(file + c.expected), std::string::npos) << "for\n"
                                                                  << c.text << "got: " << message;
  }
}

TEST(ShearConfig, TheAutomaticServoGainNeedsTheLinearLawOrAGivenGain) {
  // The automatic gain comes from the linear law's wall spring: under Hertz-Mindlin it is refused,
  // naming the key, and a given gain is used as it is.
  const std::vector<study::Override> hertz = {{"material.contact_law", "hertz_mindlin"},
                                              {"material.mass_model", "sphere"}};
  const study::TestConfig automatic = study::default_test_config(hertz);
  try {
    study::resolve_shear_settings(automatic, 1e-7);
    FAIL() << "the automatic gain must be refused under hertz_mindlin";
  } catch (const study::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("shear.servo_gain (default) = 0 (automatic) needs"),
              std::string::npos)
        << e.what();
  }
  std::vector<study::Override> given = hertz;
  given.push_back({"shear.servo_gain", "1e-6"});
  EXPECT_EQ(
      study::resolve_shear_settings(study::default_test_config(given), 1e-7).servo_gain_m_s_per_pa,
      1e-6);
}

TEST(MohrCoulomb, FitMatchesAHandComputation) {
  // x = 100..400, y = 60, 110, 170, 210: Sxx = 50000, Sxy = 25500, slope 0.51, intercept 10;
  // residuals -1, -2, 7, -4: SS_res = 70, s^2 = 35; SS_tot = 13075.
  const std::vector<double> sigma = {100, 200, 300, 400}, tau = {60, 110, 170, 210};
  const study::MohrCoulombFit f = study::fit_mohr_coulomb(sigma, tau);
  EXPECT_NEAR(f.friction, 0.51, 1e-12);
  EXPECT_NEAR(f.cohesion_pa, 10, 1e-10);
  EXPECT_NEAR(f.friction_angle_deg, std::atan(0.51) * 180 / M_PI, 1e-10);
  EXPECT_NEAR(f.r2, 1 - 70.0 / 13075, 1e-12);
  EXPECT_NEAR(f.friction_se, std::sqrt(35.0 / 50000), 1e-12);
  EXPECT_NEAR(f.cohesion_se, std::sqrt(35.0 * (0.25 + 250.0 * 250 / 50000)), 1e-10);
}

TEST(MohrCoulomb, TwoPointsHaveNoStandardErrorAndOneStressIsRefused) {
  const study::MohrCoulombFit f =
      study::fit_mohr_coulomb(std::vector<double>{1, 3}, std::vector<double>{2, -1});
  EXPECT_NEAR(f.friction, -1.5, 1e-12);
  EXPECT_NEAR(f.cohesion_pa, 3.5, 1e-12);
  EXPECT_TRUE(std::isnan(f.friction_se));
  EXPECT_TRUE(std::isnan(f.cohesion_se));
  EXPECT_THROW(study::fit_mohr_coulomb(std::vector<double>{2, 2}, std::vector<double>{1, 3}),
               std::invalid_argument);
}

TEST(ShearCurve, PeakIsTheLargestSampleAndResidualTheMeanOfTheLastPart) {
  study::ShearStressResult r;
  const double tau[] = {1, 4, 6, 5, 3, 3.5, 2.5, 3, 2, 4};
  for (int k = 0; k < 10; ++k) r.curve.push_back({0.1 * (k + 1), tau[k], 0, 0, 0, 0});
  study::summarize_curve(r, 0.3);  // displacements 0.7, 0.8, 0.9, 1.0
  EXPECT_DOUBLE_EQ(r.peak_shear_stress_pa, 6);
  EXPECT_DOUBLE_EQ(r.peak_displacement_m, 0.30000000000000004);
  EXPECT_DOUBLE_EQ(r.residual_shear_stress_pa, (2.5 + 3 + 2 + 4) / 4);
}

TEST(ShearBox, HalvesAndLipsCloseTheBox) {
  const std::vector<engine::WallDef> w = study::shear_box_walls({10e-3, 4e-3, 3e-3}, 4.1e-3);
  ASSERT_EQ(w.size(), study::kShearWallCount);
  EXPECT_EQ(w[study::kLid].name, "lid");
  EXPECT_DOUBLE_EQ(w[study::kLid].a.y(), 4.1e-3);
  // The lower half's side walls end at the shear plane, where the upper half's begin.
  EXPECT_DOUBLE_EQ(w[study::kLowerLeft].b.y(), 2e-3);
  EXPECT_DOUBLE_EQ(w[study::kUpperLeft].a.y(), 2e-3);
  EXPECT_DOUBLE_EQ(w[study::kLowerLip].a.x(), -5e-3 - 3e-3);
  EXPECT_DOUBLE_EQ(w[study::kUpperLip].b.x(), 5e-3 + 3e-3);
  int lower = 0, upper = 0;
  for (std::size_t k = 0; k < w.size(); ++k) {
    lower += study::in_lower_half(k);
    upper += study::in_upper_half(k);
    EXPECT_FALSE(study::in_lower_half(k) && study::in_upper_half(k));
  }
  EXPECT_EQ(lower, 4);
  EXPECT_EQ(upper, 3);
  EXPECT_FALSE(study::in_upper_half(study::kLid));
}

TEST(LidServo, MovesDownUnderTooLittleStressAndIsLimited) {
  const study::LidServo servo{1000, 1e-4, 0.05, 0.01};             // 1 kPa on 0.01 m^2
  EXPECT_DOUBLE_EQ(servo.velocity_m_s(9.0), 1e-4 * (900 - 1000));  // 100 Pa short: down
  EXPECT_DOUBLE_EQ(servo.velocity_m_s(10.5), 1e-4 * 50);           // 50 Pa over: up
  EXPECT_DOUBLE_EQ(servo.velocity_m_s(0), -0.05);                  // the limit
  // G = alpha d t / (k dt + c), alpha = 1.
  EXPECT_DOUBLE_EQ(study::automatic_servo_gain(1e-4, 1, 2e5, 2, 1e-6), 1e-4 / (0.2 + 2));
}

TEST(ShearOutput, ResultColumnsAreTheFieldsInOrder) {
  const std::vector<std::string> columns = study::shear_result_columns();
  ASSERT_GE(columns.size(), 12u);
  EXPECT_EQ(columns[0], "internal_friction");
  EXPECT_EQ(columns[1], "internal_friction_angle_deg");
  EXPECT_EQ(columns[2], "cohesion_pa");
  EXPECT_NE(std::find(columns.begin(), columns.end(), "residual_friction"), columns.end());
  EXPECT_NE(std::find(columns.begin(), columns.end(), "seed"), columns.end());
}

}  // namespace
}  // namespace repose::test
