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
