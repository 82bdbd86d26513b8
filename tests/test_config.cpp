// Test configuration files: keys, defaults, overrides and clear refusals with file, line and key.
#include "study/aor/test_config.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace repose::test {
namespace {

std::string write_config(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "repose_config_tests";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& path, const std::vector<study::Override>& o = {}) {
  try {
    study::load_test_config(path, o);
  } catch (const study::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(TestConfig, ShippedDesignLoadsWithThePapersValues) {
  const study::TestConfig c =
      study::load_test_config(REPOSE_SOURCE_DIR "/designs/pa3200_base.toml");
  EXPECT_DOUBLE_EQ(c.material.contact.effective_modulus_pa, 1e7);
  EXPECT_DOUBLE_EQ(c.material.contact.stiffness_ratio, 1.5);
  EXPECT_DOUBLE_EQ(c.material.contact.friction, 0.5);
  EXPECT_DOUBLE_EQ(c.psd.min_m, 20e-6);
  EXPECT_DOUBLE_EQ(c.psd.max_m, 100e-6);
  EXPECT_DOUBLE_EQ(c.test.cylinder_diameter_m, 2e-3);
  EXPECT_DOUBLE_EQ(c.test.lift_speed_m_s, 6e-3);
  EXPECT_EQ(c.material.mass_model, engine::MassModel::disk);
  EXPECT_NO_THROW(study::load_test_config(REPOSE_SOURCE_DIR "/designs/quick.toml"));
}

TEST(TestConfig, UnknownKeyNamesFileLineAndSuggestsTheNearestKey) {
  const std::string path =
      write_config("unknown.toml", "[material]\ndensity = 1000.0\nfricton = 0.4\n");
  const std::string e = error_of(path);
  EXPECT_NE(e.find(path + ":3"), std::string::npos) << e;
  EXPECT_NE(e.find("material.fricton"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'material.friction'"), std::string::npos) << e;
  const std::string section = error_of(write_config("section.toml", "[materials]\nx = 1\n"));
  EXPECT_NE(section.find("materials.x"), std::string::npos) << section;
}

TEST(TestConfig, BadValuesAreRefusedWithTheirLine) {
  const std::string swapped =
      error_of(write_config("swapped.toml", "[psd]\nmin = 100e-6\nmax = 20e-6\n"));
  EXPECT_NE(swapped.find(":3: psd.max"), std::string::npos) << swapped;
  EXPECT_NE(swapped.find("larger than psd.min"), std::string::npos) << swapped;
  const std::string density =
      error_of(write_config("density.toml", "[material]\n\ndensity = -5.0\n"));
  EXPECT_NE(density.find(":3: material.density must be positive"), std::string::npos) << density;
  const std::string plate = error_of(
      write_config("plate.toml", "[test]\ncylinder_diameter = 2e-3\nplate_width = 1e-3\n"));
  EXPECT_NE(plate.find(":3: test.plate_width must be at least the cylinder diameter"),
            std::string::npos)
      << plate;
  const std::string type = error_of(write_config("type.toml", "[material]\nfriction = \"high\"\n"));
  EXPECT_NE(type.find(":2: material.friction must be a number"), std::string::npos) << type;
  const std::string kind = error_of(write_config("kind.toml", "[psd]\nkind = \"normal\"\n"));
  EXPECT_NE(kind.find("must be one of uniform, gaussian"), std::string::npos) << kind;
  const std::string syntax = error_of(write_config("syntax.toml", "[psd]\nmin = = 3\n"));
  EXPECT_NE(syntax.find("syntax.toml:2"), std::string::npos) << syntax;
  const std::string missing = error_of("/nonexistent/file.toml");
  EXPECT_NE(missing.find("/nonexistent/file.toml"), std::string::npos) << missing;
  const std::string negative_friction =
      error_of(write_config("mu.toml", "[material]\nwall_friction = -0.1\n"));
  EXPECT_NE(negative_friction.find(":2: material.wall_friction must not be negative"),
            std::string::npos)
      << negative_friction;
}

TEST(TestConfig, OverridesApplyAndAreNamedInErrors) {
  const std::string path = write_config("plain.toml", "[psd]\nmin = 20e-6\n");
  const study::TestConfig c = study::load_test_config(
      path, {study::parse_override("psd.kind=gaussian"), study::parse_override("psd.max=60e-6"),
             study::parse_override("material.mass_model=\"sphere\"")});
  EXPECT_EQ(c.psd.kind, study::PsdKind::gaussian);
  EXPECT_DOUBLE_EQ(c.psd.max_m, 60e-6);
  EXPECT_EQ(c.material.mass_model, engine::MassModel::sphere);
  const std::string e = error_of(path, {study::parse_override("psd.max=10e-6")});
  EXPECT_NE(e.find("--set psd.max: psd.max"), std::string::npos) << e;
  EXPECT_THROW(study::parse_override("no-equals-sign"), study::ConfigError);
  const std::string unknown = error_of(path, {study::parse_override("test.lift_sped=1")});
  EXPECT_NE(unknown.find("did you mean 'test.lift_speed'"), std::string::npos) << unknown;
}

TEST(TestConfig, DocumentedDefaultsListEveryKeyAndLoadBack) {
  const std::string text = study::documented_defaults();
  for (const std::string& key : study::known_keys()) {
    const std::string name = key.substr(key.find('.') + 1);
    EXPECT_NE(text.find("\n" + name + " = "), std::string::npos) << key;
  }
  const study::TestConfig c = study::load_test_config(write_config("defaults.toml", text));
  const study::TestConfig d;
  EXPECT_DOUBLE_EQ(c.material.contact.hamaker_j, d.material.contact.hamaker_j);
  EXPECT_DOUBLE_EQ(c.solver.rest_speed_m_s, d.solver.rest_speed_m_s);
  EXPECT_EQ(c.psd.kind, d.psd.kind);
}

}  // namespace
}  // namespace repose::test
