// Study designs: the shipped designs resolve as the paper's, and malformed designs are refused
// with file, line and what is wrong.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "study/runner/design.hpp"
#include "study/runner/study_directory.hpp"
#include "study/runner/study_runner.hpp"

namespace repose::test {
namespace {

namespace fs = std::filesystem;

TEST(Design, PapersL8ResolvesToTheFullFactorialOfAAndB) {
  const study::StudyDesign d = study::load_design(REPOSE_SOURCE_DIR "/designs/pa3200_l8.toml");
  EXPECT_EQ(d.name, "pa3200_l8");
  EXPECT_EQ(d.array.name, "L8(4^1 2^4)");
  ASSERT_EQ(d.factors.size(), 2u);
  EXPECT_EQ(d.factors[0].column, 0u);
  EXPECT_EQ(d.factors[1].column, 1u);
  EXPECT_EQ(d.empty_columns, (std::vector<std::size_t>{2, 3, 4}));
  EXPECT_TRUE(d.full_factorial);
  EXPECT_NE(study::describe_plan(d).find("carry their interactions"), std::string::npos);
  // Table 7: run 5 is A3 B1 (60-80 um, uniform).
  const study::TestConfig run5 = d.run_config(4, 0);
  EXPECT_DOUBLE_EQ(run5.psd.min_m, 60e-6);
  EXPECT_DOUBLE_EQ(run5.psd.max_m, 80e-6);
  EXPECT_EQ(run5.psd.kind, study::PsdKind::uniform);
  EXPECT_EQ(d.run_config(5, 0).psd.kind, study::PsdKind::gaussian);
  EXPECT_DOUBLE_EQ(run5.material.contact.friction, 0.5);  // from the base, Table 5
  EXPECT_NO_THROW(study::load_design(REPOSE_SOURCE_DIR "/designs/quickstart.toml"));
}

TEST(Design, JobSeedsDependOnRunAndReplicateOnly) {
  EXPECT_EQ(study::job_seed(2021, 3, 1), study::job_seed(2021, 3, 1));
  EXPECT_NE(study::job_seed(2021, 3, 1), study::job_seed(2021, 3, 0));
  EXPECT_NE(study::job_seed(2021, 3, 1), study::job_seed(2021, 2, 1));
  EXPECT_NE(study::job_seed(2021, 3, 1), study::job_seed(2022, 3, 1));
}

class MalformedDesign : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    // One directory per test: ctest runs the tests in parallel processes.
    const fs::path dir = fs::temp_directory_path() / "repose_design_tests" /
                         ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::create_directories(dir);
    fs::copy_file(REPOSE_SOURCE_DIR "/designs/pa3200_base.toml", dir / "base.toml",
                  fs::copy_options::overwrite_existing);
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  }
  std::string error_of(const std::string& name, const std::string& text) {
    const std::string path = write(name, text);
    try {
      study::load_design(path);
    } catch (const study::ConfigError& e) {
      return e.what();
    }
    return "";
  }
  static constexpr const char* kStudy = "[study]\nname = \"t\"\nbase = \"base.toml\"\n";
  static constexpr const char* kFactorA =
      "[[factor]]\nname = \"A\"\nlevels = [\n"
      "  { label = \"lo\", set = { \"material.friction\" = 0.3 } },\n"
      "  { label = \"hi\", set = { \"material.friction\" = 0.6 } },\n]\n";
};

TEST_F(MalformedDesign, EachIsRefusedWithAClearMessage) {
  const std::string ok = std::string(kStudy) + kFactorA;
  EXPECT_EQ(error_of("ok.toml", ok), "");
  struct Case {
    std::string name, text, expected;
  };
  const std::vector<Case> cases = {
      {"unknown_study_key.toml", std::string(kStudy) + "replicate = 2\n" + kFactorA,
       "unknown_study_key.toml:4: unknown key 'study.replicate' (did you mean 'study.replicates'?"},
      {"unknown_section.toml", std::string(kStudy) + kFactorA + "[analysis]\nx = 1\n",
       "unknown section 'analysis'"},
      {"no_levels.toml", std::string(kStudy) + "[[factor]]\nname = \"A\"\n",
       "factor A needs at least two levels"},
      {"one_level.toml",
       std::string(kStudy) +
           "[[factor]]\nname = \"A\"\nlevels = [ { label = \"x\", set = { \"material.friction\" = "
           "0.3 } } ]\n",
       "factor A needs at least two levels"},
      {"bad_key.toml",
       std::string(kStudy) + "[[factor]]\nname = \"A\"\nlevels = [\n  { label = \"a\", set = { "
                             "\"psd.minimum\" = 1e-5 "
                             "} },\n  { label = \"b\", set = { \"psd.min\" = 3e-5 } },\n]\n",
       "bad_key.toml:7: factor A, level a: unknown key 'psd.minimum' (did you mean 'psd.min'?)"},
      {"bad_value.toml",
       std::string(kStudy) +
           "[[factor]]\nname = \"A\"\nlevels = [\n  { label = \"a\", set = { \"psd.min\" = -1.0 } "
           "},\n  { label = \"b\", set = { \"psd.min\" = 3e-5 } },\n]\n",
       "factor A, level a gives an invalid configuration"},
      {"bad_array.toml", std::string(kStudy) + "array = \"L7(2^3)\"\n" + kFactorA,
       "study.array: unknown array \"L7(2^3)\""},
      {"level_count.toml",
       std::string(kStudy) + "array = \"L8(4^1 2^4)\"\n" +
           "[[factor]]\nname = \"A\"\ncolumn = 1\nlevels = [\n"
           "  { label = \"lo\", set = { \"material.friction\" = 0.3 } },\n"
           "  { label = \"hi\", set = { \"material.friction\" = 0.6 } },\n]\n",
       "factor A has 2 levels but column 1 has 4"},
      {"duplicate_column.toml",
       std::string(kStudy) + "array = \"L4(2^3)\"\n" +
           "[[factor]]\nname = \"A\"\ncolumn = 2\nlevels = [\n"
           "  { label = \"lo\", set = { \"material.friction\" = 0.3 } },\n"
           "  { label = \"hi\", set = { \"material.friction\" = 0.6 } },\n]\n"
           "[[factor]]\nname = \"B\"\ncolumn = 2\nlevels = [\n"
           "  { label = \"lo\", set = { \"material.rolling_resistance\" = 0.3 } },\n"
           "  { label = \"hi\", set = { \"material.rolling_resistance\" = 0.6 } },\n]\n",
       "factors A and B both ask for column 2"},
      {"column_beyond.toml",
       std::string(kStudy) + "array = \"L4(2^3)\"\n" +
           "[[factor]]\nname = \"A\"\ncolumn = 9\nlevels = [\n"
           "  { label = \"lo\", set = { \"material.friction\" = 0.3 } },\n"
           "  { label = \"hi\", set = { \"material.friction\" = 0.6 } },\n]\n",
       "asks for column 9 of an array with 3"},
      {"duplicate_name.toml", std::string(kStudy) + kFactorA + kFactorA,
       "factor name 'A' is used twice"},
      {"duplicate_label.toml",
       std::string(kStudy) + "[[factor]]\nname = \"A\"\nlevels = [\n"
                             "  { label = \"lo\", set = { \"material.friction\" = 0.3 } },\n"
                             "  { label = \"lo\", set = { \"material.friction\" = 0.6 } },\n]\n",
       "level label 'lo' is used twice"},
      {"missing_base.toml",
       "[study]\nname = \"t\"\nbase = \"nowhere.toml\"\n" + std::string(kFactorA), "nowhere.toml"},
      {"no_base.toml", "[study]\nname = \"t\"\n" + std::string(kFactorA), "needs base"},
      {"bad_response.toml", std::string(kStudy) + "response = \"angle\"\n" + kFactorA,
       "study.response 'angle' is not a column of the aor test's result.csv"},
      {"bad_test.toml", std::string(kStudy) + "test = \"slump\"\n" + kFactorA,
       "study.test 'slump' is not a test (aor or shear)"},
      {"shear_response.toml",
       std::string(kStudy) + "test = \"shear\"\nresponse = \"aor_mean_deg\"\n" + kFactorA,
       "study.response 'aor_mean_deg' is not a column of the shear test's result.csv"},
      {"bad_objective.toml", std::string(kStudy) + "objective = \"lowest\"\n" + kFactorA,
       "study.objective must be smaller, larger or nominal"},
      {"no_factors.toml", kStudy, "the design has no [[factor]] blocks"},
      {"syntax.toml", std::string(kStudy) + "replicates = = 2\n", "syntax.toml:4"},
      {"unknown_level_key.toml",
       std::string(kStudy) +
           "[[factor]]\nname = \"A\"\nlevels = [\n"
           "  { label = \"lo\", value = 0.3 },\n  { label = \"hi\", value = 0.6 },\n]\n",
       "unknown key 'level.value'"},
      {"time_step.toml",
       std::string(kStudy) + "[[factor]]\nname = \"A\"\nlevels = [\n"
                             "  { label = \"a\", set = { \"solver.time_step\" = 1e-9 } },\n"
                             "  { label = \"b\", set = { \"solver.time_step\" = 1e-6 } },\n]\n",
       "is above the stability limit"},
      {"no_fit.toml",
       std::string(kStudy) + "array = \"L4(2^3)\"\n" +
           "[[factor]]\nname = \"A\"\nlevels = [\n"
           "  { label = \"a\", set = { \"material.friction\" = 0.3 } },\n"
           "  { label = \"b\", set = { \"material.friction\" = 0.4 } },\n"
           "  { label = \"c\", set = { \"material.friction\" = 0.5 } },\n]\n",
       "cannot hold factors with levels 3^1"},
  };
  for (const Case& c : cases) {
    const std::string e = error_of(c.name, c.text);
    EXPECT_NE(e.find(c.expected), std::string::npos) << c.name << ": got \"" << e << "\"";
  }
}

TEST_F(MalformedDesign, AutoPicksTheSmallestArrayThatHoldsTheFactors) {
  std::string text = std::string(kStudy);
  for (const char* name : {"A", "B", "C"}) {
    text += std::string("[[factor]]\nname = \"") + name +
            "\"\nlevels = [\n  { label = \"1\", set = { \"material.friction\" = 0.3 } },\n"
            "  { label = \"2\", set = { \"material.friction\" = 0.4 } },\n"
            "  { label = \"3\", set = { \"material.friction\" = 0.5 } },\n]\n";
  }
  const study::StudyDesign d = study::load_design(write("auto.toml", text));
  EXPECT_EQ(d.array.name, "L9(3^4)");
  EXPECT_EQ(d.empty_columns, (std::vector<std::size_t>{3}));
  EXPECT_FALSE(d.full_factorial);
  const study::StudyDesign two =
      study::load_design(write("two.toml", std::string(kStudy) + kFactorA));
  EXPECT_EQ(two.array.name, "L4(2^3)");
}

// [study] test names what every job runs; its result columns are the study's responses.
TEST_F(MalformedDesign, TheTestDecidesTheResponsesAndTheRunsColumns) {
  const study::StudyDesign aor =
      study::load_design(write("aor.toml", std::string(kStudy) + kFactorA));
  EXPECT_EQ(aor.test, study::TestKind::aor);
  EXPECT_EQ(aor.response, "aor_mean_deg");
  const study::StudyDesign shear = study::load_design(
      write("shear.toml", std::string(kStudy) + "test = \"shear\"\n" + kFactorA));
  EXPECT_EQ(shear.test, study::TestKind::shear);
  EXPECT_EQ(shear.response, "internal_friction");  // the shear test's main response
  const std::string header = study::runs_csv_header(shear);
  EXPECT_NE(header.find(",status,internal_friction,"), std::string::npos) << header;
  EXPECT_EQ(header.find("aor_mean_deg"), std::string::npos) << header;
  // The fingerprint tells the two apart (a study directory of one is refused to the other),
  // and an AOR study's is what it was before tests had names (no "test" line).
  EXPECT_NE(study::study_fingerprint(aor), study::study_fingerprint(shear));
}

}  // namespace
}  // namespace repose::test
