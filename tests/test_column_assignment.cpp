// Factors assigned to the columns of an orthogonal array (study/doe/column_assignment.hpp), on the
// paper's L8(4^1 2^4): one four-level column, four two-level ones.
#include <gtest/gtest.h>

#include "study/doe/column_assignment.hpp"

namespace repose::test {
namespace {

using study::ColumnRequest;

const study::OrthogonalArray& l8() {
  static const study::OrthogonalArray a = study::catalogue_array("L8(4^1 2^4)");
  return a;
}

TEST(ColumnAssignment, FactorsTakeTheFirstFreeColumnOfTheirLevels) {
  // The paper's particle size (four levels) and one two-level factor, in either order.
  const study::ColumnAssignment a = study::assign_columns(l8(), {{"A", 4, {}}, {"B", 2, {}}});
  ASSERT_TRUE(a.fits()) << a.problem;
  EXPECT_EQ(a.columns, (std::vector<std::size_t>{0, 1}));
  const study::ColumnAssignment b = study::assign_columns(l8(), {{"B", 2, {}}, {"A", 4, {}}});
  ASSERT_TRUE(b.fits()) << b.problem;
  EXPECT_EQ(b.columns, (std::vector<std::size_t>{1, 0}));
  // The paper's five factors fill the array.
  const study::ColumnAssignment c = study::assign_columns(
      l8(), {{"A", 4, {}}, {"B", 2, {}}, {"C", 2, {}}, {"D", 2, {}}, {"E", 2, {}}});
  ASSERT_TRUE(c.fits()) << c.problem;
  EXPECT_EQ(c.columns, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
}

TEST(ColumnAssignment, RequestedColumnsComeFirst) {
  // B asks for column 2 (0-based 1), so C, given first, moves on to column 3.
  const study::ColumnAssignment a =
      study::assign_columns(l8(), {{"C", 2, {}}, {"B", 2, std::size_t{1}}, {"A", 4, {}}});
  ASSERT_TRUE(a.fits()) << a.problem;
  EXPECT_EQ(a.columns, (std::vector<std::size_t>{2, 1, 0}));
  const study::ColumnAssignment b =
      study::assign_columns(l8(), {{"A", 4, std::size_t{0}}, {"B", 2, std::size_t{4}}});
  ASSERT_TRUE(b.fits()) << b.problem;
  EXPECT_EQ(b.columns, (std::vector<std::size_t>{0, 4}));
}

TEST(ColumnAssignment, ARequestedColumnTwiceIsRefusedNamingBothFactors) {
  const study::ColumnAssignment a = study::assign_columns(
      l8(), {{"A", 4, {}}, {"B", 2, std::size_t{2}}, {"C", 2, std::size_t{2}}});
  EXPECT_FALSE(a.fits());
  EXPECT_TRUE(a.columns.empty());
  EXPECT_EQ(a.problem, "factors B and C both ask for column 3");
}

TEST(ColumnAssignment, ARequestedColumnMustExistAndHaveTheFactorsLevels) {
  EXPECT_EQ(study::assign_columns(l8(), {{"A", 4, {}}, {"B", 2, std::size_t{5}}}).problem,
            "factor B asks for column 6 of an array with 5");
  EXPECT_EQ(study::assign_columns(l8(), {{"A", 4, std::size_t{1}}, {"B", 2, {}}}).problem,
            "factor A has 4 levels but column 2 has 2");
}

TEST(ColumnAssignment, LevelCountsTheColumnsCannotHoldAreRefused) {
  // A three-level factor: L8(4^1 2^4) has no three-level column.
  EXPECT_EQ(study::assign_columns(l8(), {{"A", 3, {}}, {"B", 2, {}}}).problem,
            "its columns (4^1 2^4) cannot hold factors with levels 3^1 2^1");
  // Five two-level factors: four two-level columns only.
  EXPECT_EQ(study::assign_columns(
                l8(), {{"B", 2, {}}, {"C", 2, {}}, {"D", 2, {}}, {"E", 2, {}}, {"F", 2, {}}})
                .problem,
            "its columns (4^1 2^4) cannot hold factors with levels 2^5");
  // Two four-level factors, one four-level column.
  EXPECT_EQ(study::assign_columns(l8(), {{"A", 4, {}}, {"G", 4, {}}}).problem,
            "its columns (4^1 2^4) cannot hold factors with levels 4^2");
}

}  // namespace
}  // namespace repose::test

namespace repose::test {
namespace {

// array = "auto": the full factorial when it has no more runs than the smallest catalogue array
// that holds the factors (issue 26: a 2 x 3 study got L18's 18 runs for its 6 combinations).
TEST(ColumnAssignment, AutoTakesTheFullFactorialWhenItIsNoLarger) {
  const std::optional<study::AutoArray> two_by_three =
      study::choose_auto_array({{"A", 2, {}}, {"B", 3, {}}});
  ASSERT_TRUE(two_by_three);
  EXPECT_EQ(two_by_three->array.runs(), 6u);
  EXPECT_EQ(two_by_three->array.columns(), 2u);
  EXPECT_NE(two_by_three->choice.find("the full factorial (6 runs) is no larger than the "
                                      "smallest catalogue array that holds the factors, L18"),
            std::string::npos)
      << two_by_three->choice;
  // 4 x 2: both have 8 runs; the full factorial wins the tie.
  const std::optional<study::AutoArray> four_by_two =
      study::choose_auto_array({{"A", 4, {}}, {"B", 2, {}}});
  ASSERT_TRUE(four_by_two);
  EXPECT_EQ(four_by_two->array.runs(), 8u);
  EXPECT_EQ(four_by_two->array.columns(), 2u);
  // Four two-level factors: 16 combinations, L8(2^7) has 8 runs.
  const std::optional<study::AutoArray> four =
      study::choose_auto_array({{"A", 2, {}}, {"B", 2, {}}, {"C", 2, {}}, {"D", 2, {}}});
  ASSERT_TRUE(four);
  EXPECT_EQ(four->array.runs(), 8u);
  EXPECT_NE(four->choice.find("the smallest catalogue array that holds the factors (their full "
                              "factorial has 16 runs)"),
            std::string::npos)
      << four->choice;
  // A requested column beyond the full factorial's two: the catalogue array.
  const std::optional<study::AutoArray> placed =
      study::choose_auto_array({{"A", 2, {}}, {"B", 3, std::size_t{4}}});
  ASSERT_TRUE(placed);
  EXPECT_EQ(placed->array.runs(), 18u);
  EXPECT_EQ(placed->assignment.columns, (std::vector<std::size_t>{0, 4}));
}

}  // namespace
}  // namespace repose::test
