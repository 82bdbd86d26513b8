// The output directory of one AOR test: new, or the same configuration's, is written; another
// configuration's is refused naming the keys that differ; a study's never.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "study/runner/aor_directory.hpp"

namespace repose::test {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "repose_aor_directory_tests" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

TEST(AorDirectory, NewOrSameConfigurationIsWritten) {
  const study::TestConfig c = study::default_test_config();
  EXPECT_FALSE(study::aor_directory_conflict(fresh_dir("new") / "absent", c));
  const fs::path same = fresh_dir("same");
  write(same / "config.toml", study::to_toml(c, "# Effective configuration of this run\n"));
  write(same / "result.csv", "aor_mean_deg\n30\n");
  EXPECT_FALSE(study::aor_directory_conflict(same, c));
}

TEST(AorDirectory, AnotherConfigurationIsRefusedNamingTheKeys) {
  const study::TestConfig recorded =
      study::default_test_config({study::parse_override("material.friction=0.3")});
  const fs::path dir = fresh_dir("other");
  write(dir / "config.toml", study::to_toml(recorded, "# Effective configuration of this run\n"));
  const study::TestConfig now = study::default_test_config(
      {study::parse_override("material.friction=0.5"), study::parse_override("solver.seed=4")});
  const auto conflict = study::aor_directory_conflict(dir, now);
  ASSERT_TRUE(conflict);
  EXPECT_FALSE(conflict->study);
  EXPECT_NE(conflict->message.find("another configuration (material.friction = 0.5 now, 0.3 "
                                   "there; solver.seed = 4 now, 1 there)"),
            std::string::npos)
      << conflict->message;
  // A result without its configuration cannot be told apart: refused too.
  const fs::path bare = fresh_dir("bare");
  write(bare / "result.csv", "aor_mean_deg\n30\n");
  ASSERT_TRUE(study::aor_directory_conflict(bare, now));
}

TEST(AorDirectory, AStudysDirectoryIsNeverWritten) {
  const study::TestConfig c = study::default_test_config();
  for (const char* marker : {"fingerprint.txt", "runs.csv", "calibration.md"}) {
    const fs::path dir = fresh_dir(std::string("study_") + marker);
    write(dir / marker, "x\n");
    const auto conflict = study::aor_directory_conflict(dir, c);
    ASSERT_TRUE(conflict) << marker;
    EXPECT_TRUE(conflict->study) << marker;
    EXPECT_NE(conflict->message.find(marker), std::string::npos) << conflict->message;
  }
}

}  // namespace
}  // namespace repose::test
