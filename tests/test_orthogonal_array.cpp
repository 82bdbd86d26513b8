// The orthogonal-array catalogue: sizes, strength 2 of every entry, the paper's L8(4^1 2^4), full
// factorials and user arrays.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "study/doe/orthogonal_array.hpp"

namespace repose::test {
namespace {

TEST(OrthogonalArrays, CatalogueHasTheListedArraysAllOfStrengthTwo) {
  const std::vector<std::pair<std::string, std::pair<std::size_t, std::size_t>>> expected = {
      {"L4(2^3)", {4, 3}},   {"L8(2^7)", {8, 7}},         {"L8(4^1 2^4)", {8, 5}},
      {"L9(3^4)", {9, 4}},   {"L12(2^11)", {12, 11}},     {"L16(2^15)", {16, 15}},
      {"L16(4^5)", {16, 5}}, {"L16(4^1 2^12)", {16, 13}}, {"L18(2^1 3^7)", {18, 8}},
      {"L25(5^6)", {25, 6}}, {"L27(3^13)", {27, 13}},     {"L32(2^31)", {32, 31}}};
  for (const auto& [name, size] : expected) {
    const study::OrthogonalArray a = study::catalogue_array(name);
    EXPECT_EQ(a.name, name);
    EXPECT_EQ(a.runs(), size.first) << name;
    EXPECT_EQ(a.columns(), size.second) << name;
    std::string problem;
    EXPECT_TRUE(study::has_strength_two(a, &problem)) << name << ": " << problem;
  }
  EXPECT_EQ(study::catalogue_names().size(), expected.size());
}

TEST(OrthogonalArrays, L8MixedIsThePapersTable) {
  // DOMAIN.md section 4 (and the paper's Table 7 in its first two columns).
  const std::vector<std::vector<int>> rows = {{1, 1, 1, 1, 1}, {1, 2, 2, 2, 2}, {2, 1, 1, 2, 2},
                                              {2, 2, 2, 1, 1}, {3, 1, 2, 1, 2}, {3, 2, 1, 2, 1},
                                              {4, 1, 2, 2, 1}, {4, 2, 1, 1, 2}};
  EXPECT_EQ(study::catalogue_array("L8(4^1 2^4)").rows, rows);
  EXPECT_EQ(study::catalogue_array("l8(4^1  2^4)").rows, rows);  // case and spaces tolerated
  // L8(2^7) in Taguchi's order: row 3 is 1 2 2 1 1 2 2.
  EXPECT_EQ(study::catalogue_array("L8(2^7)").rows[2], (std::vector<int>{1, 2, 2, 1, 1, 2, 2}));
}

TEST(OrthogonalArrays, UnknownNameListsTheCatalogue) {
  try {
    study::catalogue_array("L7(2^3)");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("L18(2^1 3^7)"), std::string::npos) << e.what();
  }
}

TEST(OrthogonalArrays, FullFactorialRunsEveryCombination) {
  const study::OrthogonalArray a = study::full_factorial({4, 2, 3});
  EXPECT_EQ(a.runs(), 24u);
  EXPECT_TRUE(study::has_strength_two(a));
  EXPECT_EQ(a.rows.front(), (std::vector<int>{1, 1, 1}));
  EXPECT_EQ(a.rows[1], (std::vector<int>{1, 1, 2}));
  EXPECT_EQ(a.rows.back(), (std::vector<int>{4, 2, 3}));
}

TEST(OrthogonalArrays, UserArraysAreCheckedForStrengthTwo) {
  const auto dir = std::filesystem::temp_directory_path() / "repose_array_tests";
  std::filesystem::create_directories(dir);
  const std::string good = (dir / "good.csv").string(), bad = (dir / "bad.csv").string(),
                    junk = (dir / "junk.csv").string();
  std::ofstream(good) << "A,B,C\n1,1,1\n1,2,2\n2,1,2\n2,2,1\n";
  std::ofstream(bad) << "A,B,C\n1,1,1\n1,2,2\n2,1,2\n2,1,1\n";
  std::ofstream(junk) << "A,B\n1,x\n";
  const study::OrthogonalArray a = study::read_array_csv(good);
  EXPECT_EQ(a.runs(), 4u);
  EXPECT_EQ(a.levels, (std::vector<int>{2, 2, 2}));
  try {
    study::read_array_csv(bad);
    FAIL() << "an unbalanced array was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not balanced"), std::string::npos) << e.what();
  }
  try {
    study::read_array_csv(junk);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("junk.csv:2"), std::string::npos) << e.what();
  }
  // More levels than runs (a fuzzer's input once overflowed the level-pair count).
  const std::string huge = (dir / "huge.csv").string();
  std::ofstream(huge) << "A,B\n1,1\n277777777,2\n";
  try {
    study::read_array_csv(huge);
    FAIL() << "a level beyond the runs was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("more than the 2 runs"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace repose::test
